// The OpenGL twin of baryviz::draw() for user programs (draw.hpp).
#include "baryviz/gl/draw.hpp"

#include "baryviz/util/error.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <string>

namespace baryviz::gl {

namespace {

GLenum gl_depth_func(DepthTest t) {
    switch (t) {
        case DepthTest::never: return GL_NEVER;
        case DepthTest::less: return GL_LESS;
        case DepthTest::equal: return GL_EQUAL;
        case DepthTest::less_equal: return GL_LEQUAL;
        case DepthTest::greater: return GL_GREATER;
        case DepthTest::not_equal: return GL_NOTEQUAL;
        case DepthTest::greater_equal: return GL_GEQUAL;
        case DepthTest::always:
        case DepthTest::off: return GL_ALWAYS;
    }
    return GL_ALWAYS;
}

GLenum gl_stencil_func(StencilFunction f) {
    switch (f) {
        case StencilFunction::never: return GL_NEVER;
        case StencilFunction::less: return GL_LESS;
        case StencilFunction::equal: return GL_EQUAL;
        case StencilFunction::less_equal: return GL_LEQUAL;
        case StencilFunction::greater: return GL_GREATER;
        case StencilFunction::not_equal: return GL_NOTEQUAL;
        case StencilFunction::greater_equal: return GL_GEQUAL;
        case StencilFunction::always: return GL_ALWAYS;
    }
    return GL_ALWAYS;
}

GLenum gl_stencil_op(StencilOp op) {
    switch (op) {
        case StencilOp::keep: return GL_KEEP;
        case StencilOp::zero: return GL_ZERO;
        case StencilOp::replace: return GL_REPLACE;
        case StencilOp::incr: return GL_INCR;
        case StencilOp::incr_wrap: return GL_INCR_WRAP;
        case StencilOp::decr: return GL_DECR;
        case StencilOp::decr_wrap: return GL_DECR_WRAP;
        case StencilOp::invert: return GL_INVERT;
    }
    return GL_KEEP;
}

void apply_stencil_face(GLenum face, const StencilFace& f) {
    // GL clamps ref to [0, 2^8 - 1] itself (GL 4.6 §17.3.3); the reference clamps the same way.
    glStencilFuncSeparate(face, gl_stencil_func(f.function), f.ref, f.value_mask);
    glStencilMaskSeparate(face, f.write_mask);
    glStencilOpSeparate(face, gl_stencil_op(f.sfail), gl_stencil_op(f.dpfail), gl_stencil_op(f.dppass));
}

GLenum gl_blend_equation(BlendEquation e) {
    switch (e) {
        case BlendEquation::add: return GL_FUNC_ADD;
        case BlendEquation::subtract: return GL_FUNC_SUBTRACT;
        case BlendEquation::reverse_subtract: return GL_FUNC_REVERSE_SUBTRACT;
        case BlendEquation::min: return GL_MIN;
        case BlendEquation::max: return GL_MAX;
    }
    return GL_FUNC_ADD;
}

GLenum gl_blend_factor(BlendFactor f) {
    switch (f) {
        case BlendFactor::zero: return GL_ZERO;
        case BlendFactor::one: return GL_ONE;
        case BlendFactor::src_color: return GL_SRC_COLOR;
        case BlendFactor::one_minus_src_color: return GL_ONE_MINUS_SRC_COLOR;
        case BlendFactor::dst_color: return GL_DST_COLOR;
        case BlendFactor::one_minus_dst_color: return GL_ONE_MINUS_DST_COLOR;
        case BlendFactor::src_alpha: return GL_SRC_ALPHA;
        case BlendFactor::one_minus_src_alpha: return GL_ONE_MINUS_SRC_ALPHA;
        case BlendFactor::dst_alpha: return GL_DST_ALPHA;
        case BlendFactor::one_minus_dst_alpha: return GL_ONE_MINUS_DST_ALPHA;
        case BlendFactor::constant_color: return GL_CONSTANT_COLOR;
        case BlendFactor::one_minus_constant_color: return GL_ONE_MINUS_CONSTANT_COLOR;
        case BlendFactor::constant_alpha: return GL_CONSTANT_ALPHA;
        case BlendFactor::one_minus_constant_alpha: return GL_ONE_MINUS_CONSTANT_ALPHA;
        case BlendFactor::src_alpha_saturate: return GL_SRC_ALPHA_SATURATE;
    }
    return GL_ONE;
}

}  // namespace

void apply_render_state(const RenderState& s) {
    glViewport(s.viewport.x, s.viewport.y, s.viewport.width, s.viewport.height);
    glDisable(GL_DITHER);
    // Multisample rasterization on, GL's default: it acts only on a target with samples (a
    // multisampled OffscreenTarget, the twin of a multisampled Framebuffer, which the reference
    // draws per sample); a single-sample target is rasterized as before (GL 4.6 §14.3.1).
    glEnable(GL_MULTISAMPLE);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
    glFrontFace(GL_CCW);
    if (s.cull == CullMode::none) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(s.cull == CullMode::back ? GL_BACK : GL_FRONT);
    }
    if (s.scissor.enabled) {
        glEnable(GL_SCISSOR_TEST);
        glScissor(s.scissor.x, s.scissor.y, s.scissor.width, s.scissor.height);
    } else {
        glDisable(GL_SCISSOR_TEST);
    }
    if (s.stencil.enabled) {
        glEnable(GL_STENCIL_TEST);
    } else {
        glDisable(GL_STENCIL_TEST);
    }
    apply_stencil_face(GL_FRONT, s.stencil.front);
    apply_stencil_face(GL_BACK, s.stencil.back);
    if (s.depth_test == DepthTest::off) {
        glDisable(GL_DEPTH_TEST);  // as the reference: no test and no depth write
    } else {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(gl_depth_func(s.depth_test));
    }
    glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
    if (s.polygon_offset.fill) {
        glEnable(GL_POLYGON_OFFSET_FILL);
    } else {
        glDisable(GL_POLYGON_OFFSET_FILL);
    }
    glPolygonOffset(s.polygon_offset.factor, s.polygon_offset.units);
    const BlendState& b = s.blend;
    if (b.enabled) {
        glEnable(GL_BLEND);
    } else {
        glDisable(GL_BLEND);
    }
    glBlendEquationSeparate(gl_blend_equation(b.equation_rgb), gl_blend_equation(b.equation_alpha));
    glBlendFuncSeparate(gl_blend_factor(b.src_rgb), gl_blend_factor(b.dst_rgb), gl_blend_factor(b.src_alpha),
                        gl_blend_factor(b.dst_alpha));
    glBlendColor(s.blend_constant.r, s.blend_constant.g, s.blend_constant.b, s.blend_constant.a);
    glColorMask(b.write_mask.r ? GL_TRUE : GL_FALSE, b.write_mask.g ? GL_TRUE : GL_FALSE,
                b.write_mask.b ? GL_TRUE : GL_FALSE, b.write_mask.a ? GL_TRUE : GL_FALSE);
    // Per-target state (RenderState::target_blend): after the non-indexed calls above, which set
    // every draw buffer, the indexed ones for each target with its own entry (glEnablei and
    // glColorMaski: GL 3.0; glBlendEquationSeparatei and glBlendFuncSeparatei: GL 4.0, §17.3.6).
    for (int i = 0; i < kMaxColorTargets; ++i) {
        const std::optional<BlendState>& own = s.target_blend[static_cast<std::size_t>(i)];
        if (!own) continue;
        if (epoxy_gl_version() < 40) {
            throw InputError("per-target blending needs OpenGL 4.0 (glBlendFuncSeparatei), the context has " +
                             std::to_string(epoxy_gl_version()));
        }
        const GLuint buffer = static_cast<GLuint>(i);
        if (own->enabled) {
            glEnablei(GL_BLEND, buffer);
        } else {
            glDisablei(GL_BLEND, buffer);
        }
        glBlendEquationSeparatei(buffer, gl_blend_equation(own->equation_rgb), gl_blend_equation(own->equation_alpha));
        glBlendFuncSeparatei(buffer, gl_blend_factor(own->src_rgb), gl_blend_factor(own->dst_rgb),
                             gl_blend_factor(own->src_alpha), gl_blend_factor(own->dst_alpha));
        const ColorMask& m = own->write_mask;
        glColorMaski(buffer, m.r ? GL_TRUE : GL_FALSE, m.g ? GL_TRUE : GL_FALSE, m.b ? GL_TRUE : GL_FALSE,
                     m.a ? GL_TRUE : GL_FALSE);
    }
    // Multisample shading state (render_state.hpp): alpha-to-coverage and glMinSampleShading (GL
    // 4.0); both act only on a multisampled target, as the reference's.
    if (s.alpha_to_coverage) {
        glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    } else {
        glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);
    }
    if (epoxy_gl_version() >= 40) {
        if (s.min_sample_shading > 0.0f) {
            glEnable(GL_SAMPLE_SHADING);
            glMinSampleShading(s.min_sample_shading);
        } else {
            glDisable(GL_SAMPLE_SHADING);
        }
    } else if (s.min_sample_shading > 0.0f) {
        throw InputError("min sample shading needs OpenGL 4.0 (glMinSampleShading), the context has " +
                         std::to_string(epoxy_gl_version()));
    }
}

void clear(const glm::vec4& color, float depth, std::uint8_t stencil) {
    // Framebuffer::clear's twin: the whole framebuffer, every channel, whatever the state says.
    // glClear obeys the scissor test and the colour, depth and (front) stencil write masks, so
    // they are lifted for the clear and put back after it.
    GLboolean color_mask[4], depth_mask;
    GLint stencil_front_mask = 0, stencil_back_mask = 0;
    glGetBooleanv(GL_COLOR_WRITEMASK, color_mask);
    glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask);
    glGetIntegerv(GL_STENCIL_WRITEMASK, &stencil_front_mask);
    glGetIntegerv(GL_STENCIL_BACK_WRITEMASK, &stencil_back_mask);
    const GLboolean scissor = glIsEnabled(GL_SCISSOR_TEST);
    glDisable(GL_SCISSOR_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);
    glStencilMask(0xFF);
    glClearColor(color.r, color.g, color.b, color.a);
    glClearDepth(depth);
    glClearStencil(stencil);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glColorMask(color_mask[0], color_mask[1], color_mask[2], color_mask[3]);
    glDepthMask(depth_mask);
    glStencilMaskSeparate(GL_FRONT, static_cast<GLuint>(stencil_front_mask));
    glStencilMaskSeparate(GL_BACK, static_cast<GLuint>(stencil_back_mask));
    if (scissor) glEnable(GL_SCISSOR_TEST);
}

namespace {

GLenum gl_topology(PrimitiveTopology t) {
    switch (t) {
        case PrimitiveTopology::triangles: return GL_TRIANGLES;
        case PrimitiveTopology::triangle_strip: return GL_TRIANGLE_STRIP;
        case PrimitiveTopology::triangle_fan: return GL_TRIANGLE_FAN;
        case PrimitiveTopology::points: return GL_POINTS;
        case PrimitiveTopology::lines: return GL_LINES;
        case PrimitiveTopology::line_strip: return GL_LINE_STRIP;
        case PrimitiveTopology::line_loop: return GL_LINE_LOOP;
    }
    throw InputError("unknown primitive topology " + std::to_string(static_cast<int>(t)));
}

void check_layout(const char* who, std::size_t vertex_size, std::span<const VertexAttribute> layout) {
    for (const VertexAttribute& a : layout) {
        if (a.components < 1 || a.components > 4 || a.offset + a.components * sizeof(float) > vertex_size) {
            throw InputError(std::string(who) + ": attribute at location " + std::to_string(a.location) +
                             " does not fit in a vertex of " + std::to_string(vertex_size) + " bytes");
        }
    }
}

// Indices of `index_bytes` each, read as unsigned integers.
std::uint32_t index_at(const void* indices, int index_bytes, std::size_t i) {
    switch (index_bytes) {
        case 1: return static_cast<const std::uint8_t*>(indices)[i];
        case 2: return static_cast<const std::uint16_t*>(indices)[i];
        default: return static_cast<const std::uint32_t*>(indices)[i];
    }
}

// Throws InputError for an index (other than the restart index) out of range.
void check_index_range(const char* who, const void* indices, std::size_t index_count, int index_bytes,
                       std::size_t vertex_count, PrimitiveRestart restart) {
    for (std::size_t i = 0; i < index_count; ++i) {
        const std::uint32_t v = index_at(indices, index_bytes, i);
        if (restart.enabled && v == restart.index) continue;
        if (v >= vertex_count) {
            throw InputError(std::string(who) + ": index " + std::to_string(v) + " at position " + std::to_string(i) +
                             " is out of range (" + std::to_string(vertex_count) + " vertices)");
        }
    }
}

// Uploads the vertices (and the indices, when `indices` is not null) and draws them with the
// program in use: glDrawElements with restart as asked, or glDrawArrays of all vertices.
void submit(const char* who, const void* vertices, std::size_t vertex_size, std::size_t vertex_count,
            std::span<const VertexAttribute> layout, GLenum mode, const void* indices, std::size_t index_count,
            int index_bytes, PrimitiveRestart restart, PointLineDraw points_lines = {}) {
    const bool point_or_line = mode == GL_POINTS || mode == GL_LINES || mode == GL_LINE_STRIP || mode == GL_LINE_LOOP;
    if (point_or_line) {
        glPointSize(points_lines.raster.point_size);
        glLineWidth(points_lines.raster.line_width);
        if (points_lines.program_point_size) glEnable(GL_PROGRAM_POINT_SIZE);
    }
    GLuint vertex_array = 0, buffers[2] = {0, 0};
    glGenVertexArrays(1, &vertex_array);
    glGenBuffers(2, buffers);
    glBindVertexArray(vertex_array);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertex_size * vertex_count), vertices, GL_STREAM_DRAW);
    for (const VertexAttribute& a : layout) {
        glEnableVertexAttribArray(a.location);
        glVertexAttribPointer(a.location, a.components, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(vertex_size),
                              reinterpret_cast<const void*>(a.offset));
    }
    if (indices != nullptr) {
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(index_count * static_cast<std::size_t>(index_bytes)),
                     indices, GL_STREAM_DRAW);
        if (restart.enabled) {
            glEnable(GL_PRIMITIVE_RESTART);
            glPrimitiveRestartIndex(restart.index);
        }
        const GLenum type = index_bytes == 1 ? GL_UNSIGNED_BYTE : index_bytes == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
        glDrawElements(mode, static_cast<GLsizei>(index_count), type, nullptr);
        if (restart.enabled) glDisable(GL_PRIMITIVE_RESTART);
    } else {
        glDrawArrays(mode, 0, static_cast<GLsizei>(vertex_count));
    }
    glBindVertexArray(0);
    glDeleteBuffers(2, buffers);
    glDeleteVertexArrays(1, &vertex_array);
    if (point_or_line) {
        glPointSize(1.0f);
        glLineWidth(1.0f);
        glDisable(GL_PROGRAM_POINT_SIZE);
    }
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
        throw std::runtime_error(std::string(who) + ": OpenGL error " + std::to_string(error));
    }
}

}  // namespace

void draw_indexed(const void* vertices, std::size_t vertex_size, std::size_t vertex_count,
                  std::span<const VertexAttribute> layout, std::span<const std::uint32_t> indices) {
    if (indices.size() % 3 != 0) {
        throw InputError("gl::draw_indexed: index count " + std::to_string(indices.size()) + " is not a multiple of 3");
    }
    check_index_range("gl::draw_indexed", indices.data(), indices.size(), 4, vertex_count, {});
    check_layout("gl::draw_indexed", vertex_size, layout);
    if (indices.empty()) return;
    submit("gl::draw_indexed", vertices, vertex_size, vertex_count, layout, GL_TRIANGLES, indices.data(), indices.size(),
           4, {});
}

void draw_elements(const void* vertices, std::size_t vertex_size, std::size_t vertex_count,
                   std::span<const VertexAttribute> layout, PrimitiveTopology topology, const void* indices,
                   std::size_t index_count, int index_bytes, PrimitiveRestart restart, PointLineDraw points_lines) {
    const GLenum mode = gl_topology(topology);
    if (index_bytes != 1 && index_bytes != 2 && index_bytes != 4) {
        throw InputError("gl::draw_elements: indices of " + std::to_string(index_bytes) + " bytes (1, 2 or 4)");
    }
    check_index_range("gl::draw_elements", indices, index_count, index_bytes, vertex_count, restart);
    check_layout("gl::draw_elements", vertex_size, layout);
    if (index_count == 0) return;
    submit("gl::draw_elements", vertices, vertex_size, vertex_count, layout, mode, indices, index_count, index_bytes,
           restart, points_lines);
}

void draw_arrays(const void* vertices, std::size_t vertex_size, std::size_t vertex_count,
                 std::span<const VertexAttribute> layout, PrimitiveTopology topology, PointLineDraw points_lines) {
    const GLenum mode = gl_topology(topology);
    check_layout("gl::draw_arrays", vertex_size, layout);
    if (vertex_count == 0) return;
    submit("gl::draw_arrays", vertices, vertex_size, vertex_count, layout, mode, nullptr, 0, 0, {}, points_lines);
}

}  // namespace baryviz::gl
