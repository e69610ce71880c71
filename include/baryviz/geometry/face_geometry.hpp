#pragma once
// Per-face and per-corner geometry: area, unit normal, interior angles and their cotangents.
// Everything else in geometry/ is built from these arrays.
//
// Degenerate faces: a face is *degenerate* when twice its area is at most 1e-12 times its longest
// edge squared (the sine of its smallest angle is below about 1e-12: collinear or coincident
// vertices, up to rounding). Such a face gets area 0, normal (0,0,0) and cotangents 0, and is
// flagged; its corner angles are still the angles between its edge vectors (0 for a zero-length
// edge), so that no output is NaN or infinite.
#include "baryviz/mesh/mesh.hpp"

#include <array>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

namespace baryviz {

struct FaceGeometry {
    std::vector<double> area;                          // |(b − a) × (c − a)| / 2
    std::vector<glm::dvec3> normal;                    // unit, counter-clockwise right-hand rule
    std::vector<std::array<double, 3>> corner_angle;   // interior angle at corner i, radians
    std::vector<std::array<double, 3>> corner_cot;     // cot(corner_angle[i]); 0 on degenerate faces
    std::vector<std::uint8_t> degenerate;              // 1 = degenerate (see above)
    std::size_t degenerate_count = 0;
    double total_area = 0.0;                           // Σ area, summed in face order
};

// The relative threshold of the definition above.
inline constexpr double kDegenerateFaceTolerance = 1e-12;

// Linear; parallel over faces on `threads` threads (0 = as many as OpenMP offers; see
// util/threads.hpp). Each face writes only its own entries and the totals are summed afterwards in
// face order, so the result does not depend on the thread count.
FaceGeometry compute_face_geometry(const Mesh& mesh, int threads = 0);

}  // namespace baryviz
