#pragma once
// Vertex normals from face normals.
//
//   angle-weighted (default): n(v) ∝ Σ_f θ_f(v) · n_f, the interior angle of face f at v as weight
//     (Thürmer & Wüthrich, "Computing vertex normals from polygonal facets", JGT 1998): independent
//     of how a flat region is triangulated.
//   area-weighted: n(v) ∝ Σ_f A_f · n_f (Gouraud's average weighted by face area).
//
// Normals are unit length; a vertex whose weighted sum vanishes (isolated, or only degenerate
// faces around it) gets (0, 0, 0) rather than NaN. Summation runs over the vertex's faces in
// increasing face order, so the result does not depend on the thread count (`threads`, 0 = as
// many as OpenMP offers).
#include "baryviz/geometry/face_geometry.hpp"
#include "baryviz/mesh/topology.hpp"

#include <vector>

namespace baryviz {

enum class NormalWeighting { angle, area };

std::vector<glm::dvec3> compute_vertex_normals(const Mesh& mesh, const MeshTopology& topology,
                                               const FaceGeometry& faces,
                                               NormalWeighting weighting = NormalWeighting::angle, int threads = 0);

// Convenience: builds the topology and face geometry itself.
std::vector<glm::dvec3> compute_vertex_normals(const Mesh& mesh, NormalWeighting weighting = NormalWeighting::angle,
                                               int threads = 0);

}  // namespace baryviz
