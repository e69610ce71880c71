// Pointwise accuracy against smooth surfaces: spheres, tori, cylinders, planes, saddles.
#include <doctest/doctest.h>

#include "baryviz/geometry/curvature.hpp"
#include "baryviz/mesh/shapes.hpp"

#include <cmath>
#include <numbers>
#include <vector>

using namespace baryviz;

namespace {

struct Errors {
    double gaussian = 0.0, mean = 0.0;  // max |relative error| over the vertices
};

Errors sphere_errors(int level, double radius, const CurvatureOptions& options) {
    Mesh m = make_icosphere(level);
    for (auto& p : m.positions) p *= radius;
    const auto t = build_topology(m);
    const auto c = compute_curvature(m, t, options);
    REQUIRE(c.invalid_vertex_count == 0);
    Errors e;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        e.gaussian = std::max(e.gaussian, std::abs(c.gaussian[v] * radius * radius - 1.0));
        e.mean = std::max(e.mean, std::abs(c.mean[v] * radius - 1.0));
        // Principal curvatures: both 1/r, up to the same discretization error.
        CHECK(c.k1[v] >= c.k2[v]);
    }
    return e;
}

}  // namespace

TEST_CASE("sphere r = 2.5: K -> 1/r², H -> 1/r, the error shrinking 4x per icosphere level") {
    const double radius = 2.5;
    for (auto method : {MeanCurvatureMethod::edge, MeanCurvatureMethod::cotan}) {
        const std::string name = to_string(method);
        CAPTURE(name);
        std::vector<Errors> errors;
        for (int level = 1; level <= 6; ++level) {
            errors.push_back(sphere_errors(level, radius, {VertexAreaType::mixed, method}));
            MESSAGE("icosphere:" << level << " mean=" << name << "  max rel. error K "
                                 << errors.back().gaussian << "  H " << errors.back().mean);
        }
        // Each level halves the edge length h; the measured errors fall by 3.9–4.0 per level
        // (order h²). Assert at least 3.5 (order ≥ 1.8) at every step, where the error is above
        // the rounding floor; the cotangent H is exact on the icosahedron's level 1 by symmetry,
        // so its rate is measured from level 2 on.
        for (std::size_t i = 1; i < errors.size(); ++i) {
            const double rate_k = errors[i - 1].gaussian / errors[i].gaussian;
            CHECK_MESSAGE(rate_k >= 3.5, "K rate level " << i << "->" << i + 1 << ": " << rate_k);
            if (method == MeanCurvatureMethod::edge || i >= 2) {
                const double rate_h = errors[i - 1].mean / errors[i].mean;
                CHECK_MESSAGE(rate_h >= 3.5, "H rate level " << i << "->" << i + 1 << ": " << rate_h);
                MESSAGE("rates level " << i << "->" << i + 1 << ": K " << rate_k << ", H " << rate_h);
            }
        }
        CHECK(errors.back().gaussian < 2e-4);
        CHECK(errors.back().mean < 2e-4);
    }
}

TEST_CASE("sphere: barycentric areas do not converge pointwise on the icosphere (a known limitation)") {
    // The icosphere's triangles differ in size, so A/3 per corner is not the vertex's share of the
    // sphere; the error stays near 15 %. Shown so that nobody mistakes it for a bug.
    const auto coarse = sphere_errors(3, 1.0, {VertexAreaType::barycentric, MeanCurvatureMethod::edge});
    const auto fine = sphere_errors(6, 1.0, {VertexAreaType::barycentric, MeanCurvatureMethod::edge});
    CHECK(fine.gaussian > 0.05);
    CHECK(fine.gaussian > 0.5 * coarse.gaussian);
    // Voronoi equals mixed there: no icosphere triangle is obtuse.
    const auto voronoi = sphere_errors(4, 1.0, {VertexAreaType::voronoi, MeanCurvatureMethod::edge});
    const auto mixed = sphere_errors(4, 1.0, {VertexAreaType::mixed, MeanCurvatureMethod::edge});
    CHECK(voronoi.gaussian == mixed.gaussian);
}

TEST_CASE("torus: K and H at every vertex against the analytic values") {
    // K = cos v / (r (R + r cos v)), H = (R + 2r cos v) / (2r (R + r cos v)), v the angle around
    // the tube. Both sign changes of K (outer side K > 0, inner side K < 0) are covered.
    const double R = 1.0, r = 0.4;
    struct Run {
        int n;
        double max_k = 0.0, max_h_edge = 0.0, max_h_cotan = 0.0;
    };
    std::vector<Run> runs = {{48}, {96}};
    for (auto& run : runs) {
        const Mesh m = make_torus(R, r, 2 * run.n, run.n);
        const auto t = build_topology(m);
        const auto edge = compute_curvature(m, t, {VertexAreaType::mixed, MeanCurvatureMethod::edge});
        const auto cotan = compute_curvature(m, t, {VertexAreaType::mixed, MeanCurvatureMethod::cotan});
        int negative = 0;
        for (std::size_t i = 0; i < m.positions.size(); ++i) {
            const auto& p = m.positions[i];
            const double v = std::atan2(p.z, std::hypot(p.x, p.y) - R);
            const double K = std::cos(v) / (r * (R + r * std::cos(v)));
            const double H = (R + 2.0 * r * std::cos(v)) / (2.0 * r * (R + r * std::cos(v)));
            run.max_k = std::max(run.max_k, std::abs(edge.gaussian[i] - K));
            run.max_h_edge = std::max(run.max_h_edge, std::abs(edge.mean[i] - H));
            run.max_h_cotan = std::max(run.max_h_cotan, std::abs(cotan.mean[i] - H));
            negative += edge.gaussian[i] < 0.0;
        }
        CHECK(negative > 0);
        MESSAGE("torus R=1 r=0.4 " << 2 * run.n << "x" << run.n << ": max |ΔK| " << run.max_k << ", max |ΔH| edge "
                                   << run.max_h_edge << ", cotan " << run.max_h_cotan);
    }
    // |K| reaches 1/(r(R−r)) = 4.2 and H reaches 2.3; the measured errors at 192×96 are
    // 1.9e-3 (K), 5.2e-4 (H, edge) and 3.7e-4 (H, cotan).
    CHECK(runs[1].max_k < 3e-3);
    CHECK(runs[1].max_h_edge < 1e-3);
    CHECK(runs[1].max_h_cotan < 1e-3);
    // And second order: halving the grid spacing quarters the error (measured 4.0).
    CHECK(runs[0].max_k / runs[1].max_k > 3.5);
    CHECK(runs[0].max_h_edge / runs[1].max_h_edge > 3.5);
    CHECK(runs[0].max_h_cotan / runs[1].max_h_cotan > 3.5);
}

TEST_CASE("cylinder: K = 0 and H = 1/(2r) at interior vertices") {
    const double radius = 0.75;
    for (int segments : {32, 128}) {
        const Mesh m = make_cylinder(radius, 2.0, segments, 12);
        const auto t = build_topology(m);
        const auto edge = compute_curvature(m, t, {VertexAreaType::mixed, MeanCurvatureMethod::edge});
        const auto cotan = compute_curvature(m, t, {VertexAreaType::mixed, MeanCurvatureMethod::cotan});
        // On this grid the axial edges bend by 2π/n and every other edge is flat, and each vertex
        // owns one chord-by-spacing rectangle, so the edge formula gives exactly
        // H = (π/n) / (2r sin(π/n)), which tends to 1/(2r) as O(1/n²).
        const double theory = (std::numbers::pi / segments) / (2.0 * radius * std::sin(std::numbers::pi / segments));
        int interior = 0;
        for (std::size_t v = 0; v < m.positions.size(); ++v) {
            if (t.vertex_is_boundary[v]) continue;
            ++interior;
            CHECK(std::abs(edge.gaussian[v]) < 1e-9);
            CHECK(edge.mean[v] == doctest::Approx(theory).epsilon(1e-12));
            CHECK(edge.mean[v] == doctest::Approx(1.0 / (2.0 * radius)).epsilon(segments == 32 ? 2e-3 : 1.1e-4));
            CHECK(cotan.mean[v] == doctest::Approx(1.0 / (2.0 * radius)).epsilon(segments == 32 ? 2e-3 : 1.1e-4));
            CHECK(edge.k2[v] == doctest::Approx(0.0).epsilon(1e-6));
        }
        CHECK(interior == segments * 11);
    }
}

TEST_CASE("plane: K = 0 and H = 0 at interior vertices, both methods") {
    const Mesh m = make_saddle(10, 0.0);
    const auto t = build_topology(m);
    for (auto method : {MeanCurvatureMethod::edge, MeanCurvatureMethod::cotan}) {
        const auto c = compute_curvature(m, t, {VertexAreaType::mixed, method});
        for (std::size_t v = 0; v < m.positions.size(); ++v) {
            if (t.vertex_is_boundary[v]) continue;
            CHECK(std::abs(c.gaussian[v]) < 1e-12);
            CHECK(std::abs(c.mean[v]) < 1e-12);
        }
        for (std::size_t e = 0; e < t.edges.size(); ++e) CHECK(c.edges.dihedral_angle[e] == 0.0);
    }
}

TEST_CASE("saddle z = (x² − y²)/2: K ≈ −1 and H ≈ 0 at the origin") {
    const Mesh m = make_saddle(64, 1.0);
    const auto t = build_topology(m);
    std::size_t origin = 0;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        if (m.positions[v] == glm::dvec3(0.0)) origin = v;
    }
    REQUIRE(m.positions[origin] == glm::dvec3(0.0));
    for (auto method : {MeanCurvatureMethod::edge, MeanCurvatureMethod::cotan}) {
        const auto c = compute_curvature(m, t, {VertexAreaType::mixed, method});
        CHECK(c.gaussian[origin] == doctest::Approx(-1.0).epsilon(5e-3));
        CHECK(std::abs(c.mean[origin]) < 1e-3);
        CHECK(c.k1[origin] == doctest::Approx(1.0).epsilon(5e-3));
        CHECK(c.k2[origin] == doctest::Approx(-1.0).epsilon(5e-3));
    }
}

TEST_CASE("bumpy-sphere has both signs of Gaussian curvature") {
    const Mesh m = make_shape("bumpy-sphere");
    const auto t = build_topology(m);
    const auto c = compute_curvature(m, t);
    int positive = 0, negative = 0;
    for (std::size_t v = 0; v < m.positions.size(); ++v) {
        positive += c.gaussian[v] > 0.1;
        negative += c.gaussian[v] < -0.1;
    }
    CHECK(positive > 100);
    CHECK(negative > 100);
}
