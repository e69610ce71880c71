#pragma once
// Helpers for the mode tests: meshes in window coordinates, rendering a scene, reading pixels
// in GL window coordinates (y up), quantising colours as the RGBA8 framebuffer does.
#include "baryviz/image/image.hpp"
#include "baryviz/mesh/mesh.hpp"
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/vis/colormap.hpp"
#include "baryviz/vis/scene.hpp"

#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace baryviz::test {

using Rgb8 = std::array<std::uint8_t, 3>;

inline Rgb8 quantise(const glm::vec3& c) { return {unorm8_from_float(c.x), unorm8_from_float(c.y), unorm8_from_float(c.z)}; }

// A mesh whose x, y are window pixels and z is depth (for CameraMode::window).
inline Mesh window_mesh(const std::vector<glm::dvec3>& positions, const std::vector<Triangle>& triangles) {
    Mesh m;
    m.positions = positions;
    m.triangles = triangles;
    m.source = "test mesh";
    return m;
}

// An unlit, hard-edged scene in window coordinates with the given data.
inline vis::Scene window_scene(const Mesh& mesh, int size) {
    vis::Scene s;
    s.mesh = &mesh;
    s.width = s.height = size;
    s.camera_mode = vis::CameraMode::window;
    s.lit = false;
    s.antialias = false;
    s.background = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    return s;
}

// The image with row 0 at the BOTTOM, so pixel (x, y) is the window pixel whose centre is
// (x + 0.5, y + 0.5).
struct WindowImage {
    ImageRGBA8 image;
    Rgb8 at(int x, int y) const {
        const std::uint8_t* p = image.at(x, image.height - 1 - y);
        return {p[0], p[1], p[2]};
    }
    int width() const { return image.width; }
    int height() const { return image.height; }
};

inline WindowImage render_window(const vis::Scene& scene, std::string_view mode) {
    return {vis::render_image(scene, vis::render_mode_by_name(mode))};
}

// Barycentric coordinates of point p in triangle (a, b, c), in double.
inline glm::dvec3 barycentric(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, const glm::dvec2& p) {
    auto cross = [](glm::dvec2 u, glm::dvec2 v, glm::dvec2 w) { return (v.x - u.x) * (w.y - u.y) - (v.y - u.y) * (w.x - u.x); };
    const double area = cross(a, b, c);
    return {cross(b, c, p) / area, cross(c, a, p) / area, cross(a, b, p) / area};
}

}  // namespace baryviz::test
