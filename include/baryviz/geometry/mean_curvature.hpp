#pragma once
// Integrated mean curvature, two ways. Convention: H = (k1 + k2) / 2, positive on a sphere whose
// normals point outwards.
//
// Edge-based (thesis §1.8; Meyer et al. 2003 §5.2 discuss the same edge formula):
//   θ_E      signed dihedral angle at edge E: the angle between the unit normals n1, n2 of its two
//            faces, positive where the surface is convex (bends away from the normals):
//            θ_E = atan2((n1 × n2) · ê, n1 · n2), ê the unit edge vector in face 1's winding order.
//   H(E)   = θ_E · |E| / 2                  integrated mean curvature of the edge
//   H(V)   = ½ Σ_{E ∋ V} H(E)               each edge's share split evenly between its ends
// Σ_V H(V) = Σ_E H(E) = ½ Σ_E θ_E |E|, the polyhedral integral of mean curvature (Steiner).
//
// Cotangent Laplacian (Meyer et al. 2003, §3.5, eq. 8): the mean-curvature normal
//   2 H(V) n(V) · A(V) = ½ Σ_j (cot α_j + cot β_j) (x_V − x_j)
// (α_j, β_j: the angles opposite edge V–j). H(V) is half its length, signed by its direction
// against the vertex normal. At boundary vertices this vector is not a curvature (it has a
// boundary term); such vertices are flagged by the topology and should be masked.
#include "baryviz/geometry/face_geometry.hpp"
#include "baryviz/mesh/topology.hpp"

#include <vector>

namespace baryviz {

struct EdgeCurvature {
    std::vector<double> length;          // |E|
    std::vector<double> dihedral_angle;  // θ_E, radians, in (−π, π]; 0 where not valid
    std::vector<double> mean_curvature;  // H(E) = θ_E |E| / 2; 0 where not valid
    // 1 where the edge has exactly two non-degenerate, consistently oriented faces. Boundary and
    // non-manifold edges, and edges of degenerate faces, are 0.
    std::vector<std::uint8_t> valid;
    std::size_t invalid_count = 0;
};

// `threads` below: how many threads the loop over edges or vertices runs on (0 = as many as OpenMP
// offers); each element is computed on its own, so results do not depend on it.

EdgeCurvature compute_edge_curvature(const Mesh& mesh, const MeshTopology& topology, const FaceGeometry& faces,
                                     int threads = 0);

// H(V) = ½ Σ H(E_i) over the vertex's edges, in edge order.
std::vector<double> integrated_mean_curvature_from_edges(const MeshTopology& topology, const EdgeCurvature& edges,
                                                         int threads = 0);

// ½ Σ_j (cot α_j + cot β_j)(x_V − x_j) per vertex (= 2 H A n), summed face by face in face order.
std::vector<glm::dvec3> compute_mean_curvature_normal(const Mesh& mesh, const MeshTopology& topology,
                                                      const FaceGeometry& faces, int threads = 0);

// H(V) from the cotangent formula: |vector| / 2, negative where vector · normal < 0.
std::vector<double> integrated_mean_curvature_cotan(const std::vector<glm::dvec3>& mean_curvature_normal,
                                                    const std::vector<glm::dvec3>& vertex_normals);

}  // namespace baryviz
