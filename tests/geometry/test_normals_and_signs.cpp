// Face and vertex normals and the sign conventions of the dihedral angle and mean curvature
// (independence from the thread count: test_thread_count.cpp).
#include <doctest/doctest.h>

#include "baryviz/geometry/curvature.hpp"
#include "baryviz/geometry/statistics.hpp"
#include "baryviz/geometry/vertex_normals.hpp"
#include "baryviz/mesh/shapes.hpp"

#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

using namespace baryviz;

TEST_CASE("vertex normals: angle weighting does not depend on the triangulation") {
    // The cube's corner vertices touch one or two triangles per side depending on the diagonal;
    // angle weights still add up to π/2 per side, so the normal is exactly the diagonal direction.
    const Mesh cube = make_cube(1);
    const auto angle = compute_vertex_normals(cube, NormalWeighting::angle);
    const auto area = compute_vertex_normals(cube, NormalWeighting::area);
    int skewed = 0;
    for (std::size_t v = 0; v < cube.positions.size(); ++v) {
        const glm::dvec3 diagonal = glm::normalize(cube.positions[v]);
        CHECK(glm::dot(angle[v], diagonal) == doctest::Approx(1.0).epsilon(1e-14));
        CHECK(glm::length(area[v]) == doctest::Approx(1.0));
        skewed += glm::dot(area[v], diagonal) < 1.0 - 1e-6;
    }
    CHECK(skewed > 0);  // the area-weighted average is pulled towards the sides with two triangles
}

TEST_CASE("vertex normals approximate the sphere's normal") {
    const Mesh m = make_icosphere(4);
    for (auto w : {NormalWeighting::angle, NormalWeighting::area}) {
        const auto n = compute_vertex_normals(m, w);
        for (std::size_t v = 0; v < m.positions.size(); ++v) CHECK(glm::dot(n[v], m.positions[v]) > 0.9999);
    }
}

TEST_CASE("dihedral angle: sign and magnitude on a hinge") {
    // Two triangles sharing the x axis, one in the z = 0 plane, the other tilted by φ below or
    // above it. Folding down (a roof seen from +z) is convex: positive.
    for (double phi : {0.3, -0.3, 1.2, -2.5}) {
        CAPTURE(phi);
        Mesh m;
        m.positions = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -std::cos(phi), -std::sin(phi)}};
        m.triangles = {{0, 1, 2}, {1, 0, 3}};
        const auto t = build_topology(m);
        const auto c = compute_curvature(m, t);
        const auto e = *t.find_edge(0, 1);
        REQUIRE(c.edges.valid[e] == 1);
        CHECK(c.edges.dihedral_angle[e] == doctest::Approx(phi).epsilon(1e-12));
        CHECK(c.edges.mean_curvature[e] == doctest::Approx(phi * 1.0 / 2.0).epsilon(1e-12));
        CHECK(c.edges.length[e] == 1.0);
        // H(V) = ½ Σ H(E): vertices 0 and 1 each get half of the only bent edge.
        CHECK(c.mean_integrated[0] == doctest::Approx(phi / 4.0).epsilon(1e-12));
        CHECK(c.mean_integrated[2] == 0.0);
    }
}

TEST_CASE("mean curvature is positive on outward spheres and flips with the orientation") {
    Mesh m = make_icosphere(3);
    const auto t = build_topology(m);
    Mesh flipped = m;
    flip_orientation(flipped);
    const auto tf = build_topology(flipped);
    for (auto method : {MeanCurvatureMethod::edge, MeanCurvatureMethod::cotan}) {
        const auto out = compute_curvature(m, t, {VertexAreaType::mixed, method});
        const auto in = compute_curvature(flipped, tf, {VertexAreaType::mixed, method});
        for (std::size_t v = 0; v < m.positions.size(); ++v) {
            CHECK(out.mean[v] > 0.0);
            CHECK(in.mean[v] == doctest::Approx(-out.mean[v]).epsilon(1e-12));
            CHECK(in.gaussian[v] == doctest::Approx(out.gaussian[v]).epsilon(1e-12));  // intrinsic
        }
        // Σ_V H(V) = Σ_E H(E) ≈ ∫H dA = 4π for the unit sphere.
        double edge_total = 0.0;
        for (double h : out.edges.mean_curvature) edge_total += h;
        if (method == MeanCurvatureMethod::edge) CHECK(out.total_mean == doctest::Approx(edge_total).epsilon(1e-12));
        CHECK(out.total_mean == doctest::Approx(4.0 * std::numbers::pi).epsilon(2e-2));
    }
}

TEST_CASE("principal curvatures: k1 + k2 = 2H, k1 k2 = K where H² ≥ K") {
    double k1 = 0, k2 = 0;
    principal_curvatures(1.5, 2.0, k1, k2);
    CHECK(k1 == doctest::Approx(2.0));
    CHECK(k2 == doctest::Approx(1.0));
    principal_curvatures(1.0, 1.2, k1, k2);  // H² < K by discretization error: clamp to umbilic
    CHECK(k1 == 1.0);
    CHECK(k2 == 1.0);
    principal_curvatures(0.0, -4.0, k1, k2);
    CHECK(k1 == 2.0);
    CHECK(k2 == -2.0);
}

TEST_CASE("statistics: percentiles and masks") {
    const std::vector<double> values = {5, 1, 4, 2, 3, 100};
    const std::vector<std::uint8_t> mask = {1, 1, 1, 1, 1, 0};
    const auto s = summarize(values, mask);
    CHECK(s.count == 5);
    CHECK(s.min == 1.0);
    CHECK(s.max == 5.0);
    CHECK(s.mean == 3.0);
    CHECK(s.percentile[4] == 3.0);               // median
    CHECK(s.percentile[3] == doctest::Approx(2.0));  // 25th: position 1.0
    CHECK(s.percentile[0] == doctest::Approx(1.04));  // 1st: position 0.04
    CHECK(summarize({}).count == 0);
}
