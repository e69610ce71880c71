#pragma once
// The OpenGL twin of baryviz::draw(), for a user's own shaders: the same RenderState, the same
// vertex span and indices, drawn with a program built from the user's GLSL (Program(ProgramText)
// in program.hpp) into the framebuffer bound now (an OffscreenTarget, offscreen_target.hpp).
//
//   gl::HeadlessContext context;                       // context.hpp
//   gl::OffscreenTarget target(width, height);
//   target.bind();
//   gl::Program program(gl::ProgramText{vertex_glsl, "", fragment_glsl});
//   program.use();
//   program.set("mvp", mvp);                           // the functor's members, by name
//   gl::apply_render_state(state);                     // the CPU draw's RenderState
//   gl::clear(background);
//   gl::draw_indexed(std::span<const Vertex>(vertices), layout, indices);
//   ImageRGBA8 gpu = target.read_rgba8();             // PNG layout, like Framebuffer::read_rgba8
//
// What it does not do: textures, uniform blocks or several draws' state management (plain GL
// through libepoxy, which baryviz::gl links publicly, does those); it creates and deletes its
// buffers on every call, as a verification draw, not a fast path. Needs a current context.
#include "baryviz/pipeline/render_state.hpp"
#include "baryviz/pipeline/topology.hpp"

#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/vec4.hpp>

namespace baryviz::gl {

// One `layout(location = L) in` attribute of the vertex shader: `components` floats (1..4) at
// byte `offset` of the vertex struct, e.g. {0, 3, offsetof(Vertex, position)}. Every attribute
// is float (GL_FLOAT, not normalised), as the functors' vertex members are.
struct VertexAttribute {
    unsigned location = 0;
    int components = 0;
    std::size_t offset = 0;
};

// Sets what RenderState says, with GL's names: glViewport, glEnable/glCullFace(GL_BACK or
// GL_FRONT) with glFrontFace(GL_CCW), GL_SCISSOR_TEST + glScissor, GL_STENCIL_TEST +
// glStencilFuncSeparate, glStencilMaskSeparate and glStencilOpSeparate for GL_FRONT and GL_BACK,
// glDepthFunc (all eight) or GL_DEPTH_TEST off, glDepthMask, GL_POLYGON_OFFSET_FILL +
// glPolygonOffset, GL_BLEND + glBlendEquationSeparate + glBlendFuncSeparate, glBlendColor and
// glColorMask for every draw buffer, then, for each target i with a RenderState::target_blend[i],
// glEnablei/glDisablei(GL_BLEND, i), glBlendEquationSeparatei, glBlendFuncSeparatei and
// glColorMaski (GL 4.6 §17.3.6, §17.4.2; InputError on a context older than GL 4.0); and what the reference always does: glProvokingVertex(GL_LAST_VERTEX_CONVENTION),
// dithering, multisampling and sRGB conversion off. subpixel_bits, tile_size and threads have no GL
// counterpart (the GPU snaps to its own GL_SUBPIXEL_BITS: see GlInfo).
void apply_render_state(const RenderState& state);

// glClearColor + glClearDepth + glClearStencil + glClear of colour, depth and stencil:
// Framebuffer::clear's twin, so the whole framebuffer and every channel whatever the state (the
// scissor test and the colour, depth and stencil write masks, which glClear obeys, are lifted
// for the clear and restored).
void clear(const glm::vec4& color, float depth = 1.0f, std::uint8_t stencil = 0);

// One indexed GL_TRIANGLES draw of `vertices` (vertex_size bytes each) with the program in
// use. Throws InputError, as baryviz::draw() does, for an index count that is not a multiple
// of 3 or an index out of range, and for an attribute outside the vertex; std::runtime_error
// when GL reports an error.
void draw_indexed(const void* vertices, std::size_t vertex_size, std::size_t vertex_count,
                  std::span<const VertexAttribute> layout, std::span<const std::uint32_t> indices);

// The same, typed: draw_indexed(std::span<const Vertex>(vertices), layout, indices).
template <class Vertex>
void draw_indexed(std::span<const Vertex> vertices, std::span<const VertexAttribute> layout,
                  std::span<const std::uint32_t> indices) {
    draw_indexed(vertices.data(), sizeof(Vertex), vertices.size(), layout, indices);
}

// Points and lines (GL_POINTS, GL_LINES, GL_LINE_STRIP, GL_LINE_LOOP): `raster` is set as
// glPointSize and glLineWidth for the draw, and GL_PROGRAM_POINT_SIZE is enabled for it when
// `program_point_size` (the vertex shader writes gl_PointSize: the reference's flat `point_size`
// member); both are put back to GL's defaults (1, 1, disabled) after it.
struct PointLineDraw {
    PointLineState raster;
    bool program_point_size = false;
};

// draw_elements' twin (pipeline/draw_primitives.hpp): glDrawElements(topology) with 8-, 16- or
// 32-bit indices (index_bytes 1, 2, 4) and, when restart.enabled, GL_PRIMITIVE_RESTART with
// glPrimitiveRestartIndex(restart.index) for this draw. InputError for an index out of range
// (the restart index is not looked up) or an attribute outside the vertex.
void draw_elements(const void* vertices, std::size_t vertex_size, std::size_t vertex_count,
                   std::span<const VertexAttribute> layout, PrimitiveTopology topology, const void* indices,
                   std::size_t index_count, int index_bytes, PrimitiveRestart restart = {}, PointLineDraw points_lines = {});

template <class Vertex, DrawIndex Index>
void draw_elements(std::span<const Vertex> vertices, std::span<const VertexAttribute> layout, PrimitiveTopology topology,
                   std::span<const Index> indices, PrimitiveRestart restart = {}, PointLineDraw points_lines = {}) {
    draw_elements(vertices.data(), sizeof(Vertex), vertices.size(), layout, topology, indices.data(), indices.size(),
                  static_cast<int>(sizeof(Index)), restart, points_lines);
}

// draw_arrays' twin: glDrawArrays(topology, 0, vertex_count) of all of `vertices` (pass a
// subspan for a first vertex other than 0).
void draw_arrays(const void* vertices, std::size_t vertex_size, std::size_t vertex_count,
                 std::span<const VertexAttribute> layout, PrimitiveTopology topology, PointLineDraw points_lines = {});

template <class Vertex>
void draw_arrays(std::span<const Vertex> vertices, std::span<const VertexAttribute> layout, PrimitiveTopology topology,
                 PointLineDraw points_lines = {}) {
    draw_arrays(vertices.data(), sizeof(Vertex), vertices.size(), layout, topology, points_lines);
}

}  // namespace baryviz::gl
