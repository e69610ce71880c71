// Exact rational rotations for the tilted view (view_pose.hpp).
#include "baryviz/vis/view_pose.hpp"

#include "baryviz/util/error.hpp"

#include <string>

namespace baryviz::vis {

namespace {

// About x by atan(3/4), then about y by atan(5/12).
glm::dvec3 tilt(const glm::dvec3& p) {
    const double cx = 4.0 / 5.0, sx = 3.0 / 5.0, cy = 12.0 / 13.0, sy = 5.0 / 13.0;
    const glm::dvec3 a(p.x, cx * p.y - sx * p.z, sx * p.y + cx * p.z);
    return {cy * a.x + sy * a.z, a.y, -sy * a.x + cy * a.z};
}

}  // namespace

ViewPose parse_view_pose(std::string_view text) {
    if (text == "front") return ViewPose::front;
    if (text == "tilted") return ViewPose::tilted;
    throw InputError("--view: expected front or tilted, got '" + std::string(text) + "'");
}

Mesh posed_mesh(const Mesh& mesh, ViewPose pose) {
    if (pose == ViewPose::front) return mesh;
    Mesh out = mesh;
    for (glm::dvec3& p : out.positions) p = tilt(p);
    for (glm::dvec3& n : out.corner_normals) n = tilt(n);
    return out;
}

}  // namespace baryviz::vis
