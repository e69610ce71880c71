#pragma once
// A scene: everything that decides an image, in one description that both backends read
// (the CPU reference here, the OpenGL backend of issue 5): mesh, camera, image size, fixed-
// function state, background, and the mode with its options.
#include "baryviz/mesh/mesh.hpp"
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/pipeline/render_state.hpp"
#include "baryviz/vis/camera.hpp"

#include <span>
#include <string>
#include <string_view>

#include <glm/vec4.hpp>

namespace baryviz::vis {

enum class CameraMode { automatic, window };

struct Scene {
    const Mesh* mesh = nullptr;
    int width = 512, height = 512;
    CameraMode camera_mode = CameraMode::automatic;
    glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
    RenderState state;  // viewport is set from width/height by render()
};

// The camera a scene implies.
Camera scene_camera(const Scene& scene);

struct RenderMode {
    std::string_view name;
    std::string_view summary;   // one line, for --help
    std::string_view citation;  // where the technique is specified
    void (*draw)(const Scene& scene, const Camera& camera, Framebuffer& fb);
};

// Every mode, in the order --help and the gallery list them.
std::span<const RenderMode> render_modes();

// Throws InputError listing the valid names for an unknown one.
const RenderMode& render_mode_by_name(std::string_view name);

// Clears a framebuffer of the scene's size to its background and draws the mode into it.
Framebuffer render(const Scene& scene, const RenderMode& mode);

}  // namespace baryviz::vis
