#pragma once
// The one-call OpenGL render: a headless EGL context (context.hpp) and a Renderer in it.
// `render_image` is vis::render_image's twin -- the same scene, the same PNG layout, the same
// colour bar when the scene asks for one -- so the two can be compared pixel for pixel.
#include "baryviz/gl/context.hpp"
#include "baryviz/gl/renderer.hpp"

namespace baryviz::gl {

class HeadlessRenderer {
public:
    // Throws ContextError when no context can be made.
    explicit HeadlessRenderer(EglPlatform platform = egl_platform_from_environment(), SourceOverrides overrides = {});

    const GlInfo& info() const { return context_.info(); }

    // The scene seen by vis::scene_camera(scene), colour bar appended when scene.colorbar.
    ImageRGBA8 render_image(const vis::Scene& scene, const vis::RenderMode& mode);
    // The scene seen by `camera` (no colour bar).
    ImageRGBA8 render(const vis::Scene& scene, const vis::RenderMode& mode, const vis::Camera& camera);

private:
    HeadlessContext context_;
    Renderer renderer_;
};

}  // namespace baryviz::gl
