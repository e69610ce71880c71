#pragma once
// The two renderers the benchmark times, behind one frame function each (vis/frame_timer.hpp):
//   cpu  vis::render_image(scene, mode): mode inputs, framebuffer allocation and clear, the
//        reference draw, read-back into an RGBA8 image -- what `baryviz render` runs;
//   gl   gl::HeadlessRenderer::render_image(scene, mode) on a context made once beforehand:
//        mode inputs, buffer upload, offscreen target, clear, draw, glReadPixels -- what
//        `baryviz render --backend gl` runs per frame. Only when the OpenGL backend is built.
#include "scenes.hpp"

#include "baryviz/vis/frame_timer.hpp"

#include <memory>
#include <string>

namespace baryviz::bench {

class FrameSource {
public:
    virtual ~FrameSource() = default;
    virtual ImageRGBA8 frame() = 0;
    virtual std::string renderer() const = 0;  // e.g. "baryviz reference" or GL_RENDERER
};

bool gl_backend_built();

// Throws InputError for an unknown backend, or gl without the OpenGL backend built in;
// gl::ContextError when no context can be made.
std::unique_ptr<FrameSource> make_frame_source(const std::string& backend, const PreparedScene& scene);

}  // namespace baryviz::bench
