#pragma once
// Combinatorial structure of a triangle mesh, built once in linear time.
//
// Edge numbering (stable, documented because visualizations index data by it):
//   edges are the unique undirected vertex pairs {a, b} of the triangles, stored as (min, max)
//   and numbered in lexicographic order of (min, max). face_edges[f][i] is the edge *opposite
//   corner i* of face f, i.e. the edge between triangles[f][(i+1)%3] and triangles[f][(i+2)%3].
//   A fragment shader that shows edge data at the smallest barycentric coordinate λ_i reads
//   edge face_edges[f][i].
//
// Adjacency lists are in compressed form (CSR): the faces at edge e are
//   edge_face_list[edge_face_offsets[e] .. edge_face_offsets[e+1]), in increasing face order,
// and likewise vertex -> faces and vertex -> edges (increasing index order). Everything counts
// vertices by position index (mesh/mesh.hpp), so OBJ seams are not boundaries.
//
// Classification:
//   boundary edge      exactly 1 incident face;     interior edge: exactly 2;
//   non-manifold edge  3 or more incident faces;
//   boundary vertex    on at least one boundary edge;
//   non-manifold vertex  its incident faces form more than one fan (two faces belong to the same
//                      fan when they are linked through edges at the vertex that have at most two
//                      faces) — the "bowtie" — or it lies on a non-manifold edge;
//   isolated vertex    referenced by no face ("unreferenced");
//   inconsistent edge  an interior edge that both faces traverse in the same direction
//                      (their orientations disagree; signed quantities are meaningless there).
//
// Euler characteristic χ = V − E + F over the *referenced* vertices; χ over all vertices of the
// file is reported too. Genus, for a manifold, consistently oriented mesh, from
// χ = Σ_components (2 − 2g_c − b_c):  g = (2·C − b − χ) / 2.
#include "baryviz/mesh/mesh.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace baryviz {

using Edge = std::array<std::uint32_t, 2>;  // (min, max)

struct MeshTopology {
    std::size_t vertex_count = 0, face_count = 0;

    std::vector<Edge> edges;                              // sorted by (min, max)
    std::vector<std::array<std::uint32_t, 3>> face_edges; // edge opposite corner i

    std::vector<std::uint32_t> edge_face_offsets, edge_face_list;      // size E+1, 2E-ish
    std::vector<std::uint32_t> vertex_face_offsets, vertex_face_list;  // size V+1, 3F
    std::vector<std::uint32_t> vertex_edge_offsets, vertex_edge_list;  // size V+1, 2E

    // Per-element flags (1 = yes).
    std::vector<std::uint8_t> edge_is_boundary, edge_is_nonmanifold, edge_is_inconsistent;
    std::vector<std::uint8_t> vertex_is_boundary, vertex_is_nonmanifold, vertex_is_isolated;

    // Each boundary loop as the sequence of its vertices (following the faces' orientation where
    // it is consistent). A boundary vertex with more than two boundary edges starts/joins several.
    std::vector<std::vector<std::uint32_t>> boundary_loops;

    // Connected components (two faces are connected when they share a vertex).
    std::vector<std::uint32_t> face_component;  // component id per face, numbered by first face
    std::size_t component_count = 0;

    // Summary counts.
    std::size_t referenced_vertex_count = 0, isolated_vertex_count = 0;
    std::size_t boundary_edge_count = 0, boundary_vertex_count = 0;
    std::size_t nonmanifold_edge_count = 0, nonmanifold_vertex_count = 0;
    std::size_t inconsistent_edge_count = 0;

    long long euler_characteristic = 0;        // V_referenced − E + F
    long long euler_characteristic_file = 0;   // V_all − E + F

    bool is_closed() const { return boundary_edge_count == 0 && nonmanifold_edge_count == 0; }
    bool is_manifold() const { return nonmanifold_edge_count == 0 && nonmanifold_vertex_count == 0; }
    // Genus when the mesh is manifold and consistently oriented and the formula gives a
    // non-negative integer; nullopt otherwise.
    std::optional<long long> genus() const;

    // Range helpers over the CSR lists.
    struct Range {
        const std::uint32_t* first;
        const std::uint32_t* last;
        const std::uint32_t* begin() const { return first; }
        const std::uint32_t* end() const { return last; }
        std::size_t size() const { return static_cast<std::size_t>(last - first); }
    };
    Range faces_of_edge(std::uint32_t e) const {
        return {edge_face_list.data() + edge_face_offsets[e], edge_face_list.data() + edge_face_offsets[e + 1]};
    }
    Range faces_of_vertex(std::uint32_t v) const {
        return {vertex_face_list.data() + vertex_face_offsets[v], vertex_face_list.data() + vertex_face_offsets[v + 1]};
    }
    Range edges_of_vertex(std::uint32_t v) const {
        return {vertex_edge_list.data() + vertex_edge_offsets[v], vertex_edge_list.data() + vertex_edge_offsets[v + 1]};
    }
    // The edge with endpoints a and b, or nullopt (a search in a's edge list).
    std::optional<std::uint32_t> find_edge(std::uint32_t a, std::uint32_t b) const;
};

// Builds everything above. The mesh must satisfy validate_mesh (indices in range, no repeated
// vertex in a face). Linear in the mesh size (bucket sorts, no comparison sort of all edges).
// The per-vertex passes run on `threads` threads (0 = as many as OpenMP offers; util/threads.hpp);
// each vertex writes only its own entries, so the result does not depend on the thread count.
MeshTopology build_topology(const Mesh& mesh, int threads = 0);

}  // namespace baryviz
