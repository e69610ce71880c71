#include "baryviz/pipeline/draw.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/scene.hpp"
#include "baryviz/vis/shaders/debug.hpp"

#include <string>
#include <vector>

namespace baryviz::vis {

namespace {

struct FloatMesh {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
};

FloatMesh float_mesh(const Mesh& mesh) {
    FloatMesh m;
    m.positions.reserve(mesh.positions.size());
    for (const glm::dvec3& p : mesh.positions) m.positions.emplace_back(p);
    m.indices.reserve(mesh.triangles.size() * 3);
    for (const Triangle& t : mesh.triangles) m.indices.insert(m.indices.end(), t.begin(), t.end());
    return m;
}

template <class FS>
void draw_positions(const Scene& scene, const Camera& camera, Framebuffer& fb, const FS& fs) {
    const FloatMesh m = float_mesh(*scene.mesh);
    draw(fb, scene.state, PositionVertexShader{camera.view_projection}, fs, std::span<const glm::vec3>(m.positions),
         std::span<const std::uint32_t>(m.indices));
}

void draw_barycentric(const Scene& s, const Camera& c, Framebuffer& fb) { draw_positions(s, c, fb, BarycentricFragmentShader{}); }
void draw_primitive_id(const Scene& s, const Camera& c, Framebuffer& fb) { draw_positions(s, c, fb, PrimitiveIdFragmentShader{}); }
void draw_depth(const Scene& s, const Camera& c, Framebuffer& fb) { draw_positions(s, c, fb, DepthFragmentShader{}); }

const RenderMode kModes[] = {
    {"barycentric", "RGB = perspective-correct barycentric coordinates", "debug mode", draw_barycentric},
    {"primitive-id", "RGB = triangle index + 1 as a 24-bit number, R the lowest byte", "debug mode", draw_primitive_id},
    {"depth", "window depth as grey", "debug mode", draw_depth},
};

}  // namespace

Camera scene_camera(const Scene& scene) {
    return scene.camera_mode == CameraMode::window ? window_camera(scene.width, scene.height)
                                                   : fit_camera(*scene.mesh, scene.width, scene.height);
}

std::span<const RenderMode> render_modes() { return kModes; }

const RenderMode& render_mode_by_name(std::string_view name) {
    for (const RenderMode& m : kModes) {
        if (m.name == name) return m;
    }
    std::string names;
    for (const RenderMode& m : kModes) names += (names.empty() ? "" : ", ") + std::string(m.name);
    throw InputError("unknown mode '" + std::string(name) + "' (modes: " + names + ")");
}

Framebuffer render(const Scene& scene, const RenderMode& mode) {
    if (scene.mesh == nullptr) throw InputError("render: no mesh");
    Framebuffer fb(scene.width, scene.height);
    fb.clear(scene.background, 1.0f);
    Scene s = scene;
    s.state.viewport = {0, 0, scene.width, scene.height};
    mode.draw(s, scene_camera(s), fb);
    return fb;
}

}  // namespace baryviz::vis
