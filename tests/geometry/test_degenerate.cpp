// Degenerate faces, isolated vertices, non-manifold and inconsistent input: every output finite,
// the affected values flagged and counted.
#include <doctest/doctest.h>

#include "baryviz/geometry/curvature.hpp"
#include "baryviz/geometry/vertex_normals.hpp"
#include "baryviz/mesh/shapes.hpp"

#include <cmath>
#include <numbers>

using namespace baryviz;

namespace {

bool all_finite(const std::vector<double>& v) {
    for (double x : v) if (!std::isfinite(x)) return false;
    return true;
}
bool all_finite(const std::vector<glm::dvec3>& v) {
    for (const auto& x : v) if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z)) return false;
    return true;
}
template <std::size_t N>
bool all_finite(const std::vector<std::array<double, N>>& v) {
    for (const auto& a : v) for (double x : a) if (!std::isfinite(x)) return false;
    return true;
}

void check_all_finite(const Curvature& c) {
    CHECK(all_finite(c.faces.area));
    CHECK(all_finite(c.faces.normal));
    CHECK(all_finite(c.faces.corner_angle));
    CHECK(all_finite(c.faces.corner_cot));
    CHECK(all_finite(c.corner_area));
    CHECK(all_finite(c.edges.length));
    CHECK(all_finite(c.edges.dihedral_angle));
    CHECK(all_finite(c.edges.mean_curvature));
    CHECK(all_finite(c.vertex_normal));
    CHECK(all_finite(c.vertex_area));
    CHECK(all_finite(c.gaussian_integrated));
    CHECK(all_finite(c.gaussian));
    CHECK(all_finite(c.mean_integrated));
    CHECK(all_finite(c.mean));
    CHECK(all_finite(c.k1));
    CHECK(all_finite(c.k2));
    CHECK(std::isfinite(c.total_gaussian));
    CHECK(std::isfinite(c.total_mean));
}

// A tetrahedron-like fan plus trouble: a collinear face, a face with two coincident vertices (at
// different indices), and an isolated vertex.
Mesh troubled_mesh() {
    Mesh m;
    m.positions = {
        {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},  // 0..3 a tetrahedron
        {2, 0, 0},                                   // 4: collinear with 0 and 1
        {0, 1, 0},                                   // 5: same position as 2
        {9, 9, 9},                                   // 6: isolated
    };
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3},
                   {0, 1, 4},   // zero area, collinear
                   {2, 5, 3}};  // zero area, coincident vertices
    validate_mesh(m);
    return m;
}

}  // namespace

TEST_CASE("degenerate faces and isolated vertices give no NaN or infinity") {
    const Mesh m = troubled_mesh();
    const auto t = build_topology(m);
    for (auto area : {VertexAreaType::mixed, VertexAreaType::voronoi, VertexAreaType::barycentric}) {
        for (auto method : {MeanCurvatureMethod::edge, MeanCurvatureMethod::cotan}) {
            const std::string names = std::string(to_string(area)) + "/" + to_string(method);
            CAPTURE(names);
            const auto c = compute_curvature(m, t, {area, method});
            check_all_finite(c);
            CHECK(c.faces.degenerate_count == 2);
            CHECK(c.faces.degenerate[4] == 1);
            CHECK(c.faces.degenerate[5] == 1);
            CHECK(c.faces.area[4] == 0.0);
            CHECK(c.faces.normal[5] == glm::dvec3(0.0));
            // The isolated vertex and every vertex of a degenerate face are flagged and zero.
            for (std::uint32_t v : {0u, 1u, 2u, 3u, 4u, 5u, 6u}) {
                CHECK(c.vertex_valid[v] == 0);
                CHECK(c.gaussian[v] == 0.0);
                CHECK(c.mean[v] == 0.0);
            }
            CHECK(c.invalid_vertex_count == 7);
            CHECK(c.vertex_area[6] == 0.0);
            CHECK(c.gaussian_integrated[6] == 0.0);
            CHECK(c.vertex_normal[6] == glm::dvec3(0.0));
            // Edges of degenerate faces are not valid; their values are 0.
            const auto e = t.find_edge(1, 4);
            REQUIRE(e.has_value());
            CHECK(c.edges.valid[*e] == 0);
            CHECK(c.edges.mean_curvature[*e] == 0.0);
        }
    }
}

TEST_CASE("degenerate faces elsewhere do not disturb valid vertices") {
    // An icosphere with one sliver appended away from it: the sphere's vertices stay valid.
    Mesh m = make_icosphere(2);
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    m.positions.push_back({5, 0, 0});
    m.positions.push_back({6, 0, 0});
    m.positions.push_back({7, 0, 0});
    m.triangles.push_back({base, base + 1, base + 2});
    const auto t = build_topology(m);
    const auto c = compute_curvature(m, t);
    check_all_finite(c);
    CHECK(c.invalid_vertex_count == 3);
    for (std::uint32_t v = 0; v < base; ++v) CHECK(c.vertex_valid[v] == 1);
    // The sliver's angles are 0, 0 and π, so Gauss–Bonnet still holds for χ = 2 + 1.
    CHECK(c.total_gaussian == doctest::Approx(2.0 * std::numbers::pi * 3.0).epsilon(1e-12));
}

TEST_CASE("non-manifold and inconsistently oriented input is handled and flagged") {
    Mesh m;
    m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {1, 1, 1}};
    m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4},  // three faces on edge 0-1
                   {2, 5, 4}, {2, 4, 5}};            // the same triangle twice, opposite windings
    validate_mesh(m);
    const auto t = build_topology(m);
    const auto c = compute_curvature(m, t);
    check_all_finite(c);
    CHECK(c.vertex_valid[0] == 0);
    CHECK(c.vertex_valid[1] == 0);
    CHECK(c.edges.valid[*t.find_edge(0, 1)] == 0);
}

