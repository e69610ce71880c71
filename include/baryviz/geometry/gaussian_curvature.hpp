#pragma once
// Integrated Gaussian curvature as the angle defect (thesis §1.7 and §3.3; Meyer et al. 2003, §5):
//   interior vertex V:  K(V) = 2π − Σ_j θ_j      (θ_j: the interior angles of V's faces at V)
//   boundary vertex V:  K(V) =  π − Σ_j θ_j      (this is the vertex's *geodesic* curvature of the
//                                                boundary, not Gaussian curvature; it makes the
//                                                discrete Gauss–Bonnet theorem exact:
//                                                Σ_V K(V) = 2π χ for every mesh, closed or not)
//   isolated vertex:    0
// The pointwise value is K(V) / A(V) for a chosen vertex area (geometry/vertex_areas.hpp); see
// geometry/curvature.hpp for the division and its validity mask.
#include "baryviz/geometry/face_geometry.hpp"
#include "baryviz/mesh/topology.hpp"

#include <vector>

namespace baryviz {

// `threads`: for the per-vertex angle sums (0 = as many as OpenMP offers; results do not depend on it).
std::vector<double> compute_angle_defect(const Mesh& mesh, const MeshTopology& topology, const FaceGeometry& faces,
                                         int threads = 0);

}  // namespace baryviz
