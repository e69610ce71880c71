#include "baryviz/vis/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace baryviz::vis {

BoundingSphere bounding_sphere(const Mesh& mesh) {
    const BoundingBox box = bounding_box(mesh);
    BoundingSphere s;
    s.centre = box.empty ? glm::dvec3(0.0) : 0.5 * (box.min + box.max);
    double radius = 0.0;
    for (const glm::dvec3& p : mesh.positions) radius = std::max(radius, glm::length(p - s.centre));
    s.radius = radius > 0.0 ? radius : 1.0;
    return s;
}

double fit_distance(double radius) {
    const double sin_half_fov = std::sqrt(2.0 - std::sqrt(2.0)) / 2.0;  // sin 22.5°
    return radius / sin_half_fov;
}

glm::dmat4 perspective_45(double aspect, double near, double far) {
    const double cot_half_fov = std::sqrt(2.0) + 1.0;  // 1 / tan 22.5°
    glm::dmat4 projection(0.0);
    projection[0][0] = aspect >= 1.0 ? cot_half_fov / aspect : cot_half_fov;
    projection[1][1] = aspect >= 1.0 ? cot_half_fov : cot_half_fov * aspect;
    projection[2][2] = -(far + near) / (far - near);
    projection[2][3] = -1.0;
    projection[3][2] = -2.0 * far * near / (far - near);
    return projection;
}

Camera fit_camera(const Mesh& mesh, int width, int height) { return fit_camera(bounding_sphere(mesh), width, height); }

Camera fit_camera(const BoundingSphere& sphere, int width, int height) {
    const double distance = fit_distance(sphere.radius);
    const double near = 0.9 * (distance - sphere.radius), far = 1.1 * (distance + sphere.radius);
    const glm::dmat4 projection = perspective_45(static_cast<double>(width) / height, near, far);

    const glm::dvec3 eye = sphere.centre + glm::dvec3(0.0, 0.0, distance);
    glm::dmat4 view(1.0);
    view[3] = glm::dvec4(-eye, 1.0);

    Camera c;
    c.view = glm::mat4(view);
    c.projection = glm::mat4(projection);
    c.view_projection = glm::mat4(projection * view);
    c.eye = glm::vec3(eye);
    return c;
}

Camera window_camera(int width, int height) {
    // x_clip = x · 2/W − 1, y_clip = y · 2/H − 1, z_clip = 2z − 1, w = 1.
    glm::mat4 m(1.0f);
    m[0][0] = 2.0f / static_cast<float>(width);
    m[1][1] = 2.0f / static_cast<float>(height);
    m[2][2] = 2.0f;
    m[3] = glm::vec4(-1.0f, -1.0f, -1.0f, 1.0f);
    Camera c;
    c.view_projection = m;
    c.projection = m;
    c.eye = glm::vec3(0.0f, 0.0f, 1.0e6f);
    c.orthographic_window = true;
    return c;
}

}  // namespace baryviz::vis
