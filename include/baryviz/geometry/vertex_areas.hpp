#pragma once
// The surface area each vertex stands for: the region S(V) a pointwise curvature is averaged
// over (thesis §3.3.1; Meyer, Desbrun, Schröder, Barr, "Discrete Differential-Geometry Operators
// for Triangulated 2-Manifolds", VisMath 2002/2003, §3.3 and Fig. 4).
//
// Each face hands a part of its area to each of its three corners; a vertex's area is the sum
// over its faces. Per face T = [P, Q, R] with area A_T and the corner at P:
//   barycentric  A_T / 3                                (the barycentric cell)
//   voronoi      (|PR|² cot∠Q + |PQ|² cot∠R) / 8         (thesis §3.3.1: the Voronoi cell, exact
//                                                        only for non-obtuse T; negative for an
//                                                        obtuse T's far corners)
//   mixed        Meyer et al.'s A_Mixed (thesis Listing 6):
//                  T non-obtuse (right angles included) -> the Voronoi part above
//                  T obtuse at P                        -> A_T / 2
//                  T obtuse elsewhere                   -> A_T / 4
// The three parts of a face sum to A_T for barycentric and mixed (and for voronoi up to the
// negative parts), so Σ_V A_mixed(V) = Σ_T A_T up to rounding. Degenerate faces give 0.
#include "baryviz/geometry/face_geometry.hpp"
#include "baryviz/mesh/topology.hpp"

#include <array>
#include <string>
#include <vector>

namespace baryviz {

enum class VertexAreaType { barycentric, voronoi, mixed };

// Parses "barycentric" | "voronoi" | "mixed" (InputError otherwise) and the reverse.
VertexAreaType parse_vertex_area_type(const std::string& name);
const char* to_string(VertexAreaType type);

// `threads` below: how many threads the loop over faces or vertices runs on (0 = as many as OpenMP
// offers); each element is computed on its own, so results do not depend on it.

// Part of face f's area that belongs to its corner i.
std::vector<std::array<double, 3>> compute_corner_areas(const Mesh& mesh, const FaceGeometry& faces,
                                                        VertexAreaType type, int threads = 0);

// Per vertex, the sum of its corners' parts (in increasing face order). Isolated vertices get 0.
std::vector<double> compute_vertex_areas(const Mesh& mesh, const MeshTopology& topology, const FaceGeometry& faces,
                                         VertexAreaType type, int threads = 0);

// Per-vertex sum of per-corner values, in increasing face order (deterministic). Used for areas
// and angle sums alike.
std::vector<double> gather_corner_values(const Mesh& mesh, const MeshTopology& topology,
                                         const std::vector<std::array<double, 3>>& corner_values, int threads = 0);

}  // namespace baryviz
