#pragma once
// The OpenGL backend's draw: the same vis::Scene and mode as the reference's vis::render, on
// the GPU, with the GLSL counterparts of the mode's functors (mode_programs.hpp).
//
// What the scene decides, and how it reaches GL:
//   mesh, data, colour map, range, lights, overlays  vis::prepare_mode_inputs, the very buffers
//       and uniforms the reference draw function uses: vertex buffer of vis::SurfaceVertex,
//       index buffer in mesh order, per-face wedge values as an RGBA32F buffer texture;
//   camera         the caller's (vis::scene_camera(scene) for the scene's own view);
//   size           the viewport is the whole scene.width × scene.height framebuffer;
//   state          cull (glCullFace, counter-clockwise front), depth test (GL_LESS/GL_LEQUAL/
//                  GL_ALWAYS or off) and depth write (glDepthMask); blending, dithering,
//                  multisampling and scissoring off; the last vertex provokes flat outputs.
//   background     glClearColor, depth cleared to 1.
//   lines, points, --blend   the passes of vis/overlay_passes.hpp in its states: mode phong
//                  first, the mode blended (glBlendFuncSeparate, glBlendColor) at GL_LEQUAL, both
//                  with glPolygonOffset(factor, 1) under GL_LINES (glLineWidth) of the mesh's edges and
//                  GL_POINTS (glPointSize) of its vertices (position.vert.glsl + overlay_color.frag.glsl).
// What GL cannot follow: RenderState::subpixel_bits (the GPU snaps with its own
// GL_SUBPIXEL_BITS; GlInfo says which), threads and tile size (which change nothing).
//
// Needs a current OpenGL 3.3 core context; programs are compiled on first use and kept.
#include "baryviz/gl/program.hpp"
#include "baryviz/image/image.hpp"
#include "baryviz/vis/camera.hpp"
#include "baryviz/vis/scene.hpp"

#include <memory>

namespace baryviz::gl {

class Renderer {
public:
    // `overrides` replace embedded GLSL files by name (program.hpp), e.g. to try a shader.
    explicit Renderer(SourceOverrides overrides = {});
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    // Draws into the framebuffer bound now (it must be scene.width × scene.height): clears it,
    // sets the state, one indexed draw (more with lines, points or --blend). Validates the scene as vis::render does (InputError);
    // scene.geometry may be null (then it is built here). Throws InputError for a mode without
    // a GLSL counterpart.
    void draw(const vis::Scene& scene, const vis::RenderMode& mode, const vis::Camera& camera);

    // draw() into an offscreen RGBA8 + DEPTH32F target of the scene's size, read back in PNG
    // layout (row 0 at the top). No colour bar (see HeadlessRenderer::render_image).
    ImageRGBA8 render(const vis::Scene& scene, const vis::RenderMode& mode, const vis::Camera& camera);

private:
    struct State;
    std::unique_ptr<State> state_;
};

}  // namespace baryviz::gl
