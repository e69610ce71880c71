#pragma once
// Where the mesh is turned before the camera frames it (`--view`). The automatic camera looks
// down −Z; shapes built around the z axis (torus, cylinder) or over the xy plane (saddle) are then
// seen end-on. `tilted` turns the mesh first about the x axis by atan(3/4) ≈ 36.87° (top towards
// the viewer), then about the y axis by atan(5/12) ≈ 22.62°, rotations whose sines and cosines are
// the exact rationals 3/5, 4/5 and 5/13, 12/13 (Pythagorean triples): no libm call, the same
// mesh on every machine. Normals and curvature are computed from the turned mesh.
#include "baryviz/mesh/mesh.hpp"

#include <string_view>

namespace baryviz::vis {

enum class ViewPose { front, tilted };

// "front" or "tilted"; InputError otherwise.
ViewPose parse_view_pose(std::string_view text);

// The mesh turned into the pose (corner normals turned too); `front` returns it unchanged.
Mesh posed_mesh(const Mesh& mesh, ViewPose pose);

}  // namespace baryviz::vis
