// Topology and curvature are bit-identical for every thread count: each parallel loop writes only
// its own elements and every sum runs in a fixed order (README, "Determinism").
#include <doctest/doctest.h>

#include "baryviz/geometry/curvature.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/mesh/topology.hpp"

#include <cstring>
#include <vector>

using namespace baryviz;

namespace {

// Byte for byte (so that -0.0 and 0.0, or two NaNs, are told apart the way a file would).
template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
bool same_bytes(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void check_same(const MeshTopology& a, const MeshTopology& b) {
    CHECK(same_bytes(a.edges, b.edges));
    CHECK(same_bytes(a.face_edges, b.face_edges));
    CHECK(same_bytes(a.edge_face_list, b.edge_face_list));
    CHECK(same_bytes(a.vertex_face_list, b.vertex_face_list));
    CHECK(same_bytes(a.vertex_edge_list, b.vertex_edge_list));
    CHECK(same_bytes(a.vertex_is_boundary, b.vertex_is_boundary));
    CHECK(same_bytes(a.vertex_is_nonmanifold, b.vertex_is_nonmanifold));
    CHECK(same_bytes(a.vertex_is_isolated, b.vertex_is_isolated));
}

void check_same(const Curvature& a, const Curvature& b) {
    CHECK(same_bytes(a.faces.area, b.faces.area));
    CHECK(same_bytes(a.faces.normal, b.faces.normal));
    CHECK(same_bytes(a.faces.corner_angle, b.faces.corner_angle));
    CHECK(same_bytes(a.faces.corner_cot, b.faces.corner_cot));
    CHECK(same_bytes(a.faces.degenerate, b.faces.degenerate));
    CHECK(same_bytes(a.corner_area, b.corner_area));
    CHECK(same_bytes(a.edges.length, b.edges.length));
    CHECK(same_bytes(a.edges.dihedral_angle, b.edges.dihedral_angle));
    CHECK(same_bytes(a.edges.mean_curvature, b.edges.mean_curvature));
    CHECK(same_bytes(a.edges.valid, b.edges.valid));
    CHECK(same_bytes(a.vertex_normal, b.vertex_normal));
    CHECK(same_bytes(a.vertex_area, b.vertex_area));
    CHECK(same_bytes(a.gaussian_integrated, b.gaussian_integrated));
    CHECK(same_bytes(a.gaussian, b.gaussian));
    CHECK(same_bytes(a.mean_integrated, b.mean_integrated));
    CHECK(same_bytes(a.mean, b.mean));
    CHECK(same_bytes(a.k1, b.k1));
    CHECK(same_bytes(a.k2, b.k2));
    CHECK(same_bytes(a.vertex_valid, b.vertex_valid));
    CHECK(same_bytes(a.total_gaussian, b.total_gaussian));
    CHECK(same_bytes(a.total_mean, b.total_mean));
}

}  // namespace

TEST_CASE("topology and curvature: threads = 1, 2 and 7 give byte-identical arrays") {
    // Big enough that every loop is split (the topology's dynamic chunks are 1024 vertices).
    const Mesh m = make_shape("bumpy-sphere:5");
    const MeshTopology t1 = build_topology(m, 1);
    for (const int threads : {2, 7}) {
        CAPTURE(threads);
        check_same(t1, build_topology(m, threads));
    }
    for (const auto method : {MeanCurvatureMethod::edge, MeanCurvatureMethod::cotan}) {
        for (const auto area : {VertexAreaType::mixed, VertexAreaType::voronoi}) {
            CAPTURE(to_string(method));
            CAPTURE(to_string(area));
            const Curvature c1 = compute_curvature(m, t1, {area, method, 1});
            for (const int threads : {2, 7}) {
                CAPTURE(threads);
                check_same(c1, compute_curvature(m, t1, {area, method, threads}));
            }
        }
    }
}
