// The viewer's orbit camera (orbit_camera.hpp).
#include "baryviz/gl/orbit_camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace baryviz::gl {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

void OrbitCamera::orbit(double dx, double dy) {
    yaw_ -= dx * (0.5 * kPi / 180.0);
    pitch_ = std::clamp(pitch_ - dy * (0.5 * kPi / 180.0), -89.0 * kPi / 180.0, 89.0 * kPi / 180.0);
}

void OrbitCamera::pan(double dx, double dy, int height) {
    // The bounding sphere spans about the window's height at zoom 1.
    const double per_pixel = 2.0 * zoom_ / std::max(height, 1);
    pan_x_ -= dx * per_pixel;
    pan_y_ += dy * per_pixel;
}

void OrbitCamera::zoom(double steps) { zoom_ = std::clamp(zoom_ * std::pow(0.9, steps), 0.05, 20.0); }

bool OrbitCamera::at_rest() const { return yaw_ == 0.0 && pitch_ == 0.0 && zoom_ == 1.0 && pan_x_ == 0.0 && pan_y_ == 0.0; }

vis::Camera OrbitCamera::camera(const Mesh& mesh, int width, int height) const {
    if (at_rest()) return vis::fit_camera(mesh, width, height);
    // fit_camera's bounding sphere and frustum.
    const vis::BoundingSphere sphere = vis::bounding_sphere(mesh);
    const glm::dvec3 centre = sphere.centre;
    const double radius = sphere.radius;
    const double distance = vis::fit_distance(radius) * zoom_;
    const double near = distance > 1.2 * radius ? 0.9 * (distance - radius) : 0.01 * radius;
    const double far = 1.1 * (distance + radius);
    const glm::dmat4 projection = vis::perspective_45(static_cast<double>(width) / height, near, far);

    glm::dmat4 rotation = glm::rotate(glm::dmat4(1.0), yaw_, glm::dvec3(0.0, 1.0, 0.0));
    rotation = glm::rotate(rotation, pitch_, glm::dvec3(1.0, 0.0, 0.0));
    const glm::dvec3 right(rotation[0]), up(rotation[1]), back(rotation[2]);
    const glm::dvec3 target = centre + (pan_x_ * right + pan_y_ * up) * radius;
    const glm::dvec3 eye = target + back * distance;
    const glm::dmat4 view = glm::lookAt(eye, target, up);

    vis::Camera c;
    c.view = glm::mat4(view);
    c.projection = glm::mat4(projection);
    c.view_projection = glm::mat4(projection * view);
    c.eye = glm::vec3(eye);
    return c;
}

}  // namespace baryviz::gl
