// Discrete Gauss–Bonnet: Σ_V K(V) = 2πχ, with π − Σθ at boundary vertices (thesis §1.7;
// Meyer et al. 2003 §5). For closed meshes of genus g, χ = 2 − 2g.
#include <doctest/doctest.h>

#include "baryviz/geometry/curvature.hpp"
#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "mesh/shared_meshes.hpp"

#include <cmath>
#include <numbers>

using namespace baryviz;

namespace {
constexpr double kTwoPi = 2.0 * std::numbers::pi;
}

TEST_CASE("Gauss–Bonnet on closed meshes of genus 0, 1 and 2 to 1e-9") {
    struct Case {
        const char* spec;
        long long genus;
    };
    const Case cases[] = {{"icosphere:5", 0}, {"uvsphere", 0},       {"cube:4", 0}, {"bumpy-sphere", 0},
                          {"torus", 1},       {"torus:3,1,40,17", 1}, {"genus2", 2}, {"genus2:3", 2}};
    for (const auto& c : cases) {
        const std::string spec = c.spec;
        CAPTURE(spec);
        const Mesh m = make_shape(spec);
        const auto t = build_topology(m);
        REQUIRE(t.is_closed());
        REQUIRE(t.genus() == c.genus);
        const auto curv = compute_curvature(m, t);
        const double expected = kTwoPi * (2.0 - 2.0 * static_cast<double>(c.genus));
        const double residual = curv.total_gaussian - expected;
        MESSAGE(spec << ": total angle defect " << curv.total_gaussian << ", 2π(2−2g) = " << expected
                       << ", residual " << residual);
        CHECK(std::abs(residual) <= 1e-9);
    }
}

TEST_CASE("Gauss–Bonnet with boundary: the boundary term π − Σθ closes the sum") {
    for (const std::string spec : {"cylinder", "saddle", "saddle:10,0", "cylinder:0.3,5,7,3"}) {
        CAPTURE(spec);
        const Mesh m = make_shape(spec);
        const auto t = build_topology(m);
        const auto curv = compute_curvature(m, t);
        CHECK(std::abs(curv.total_gaussian - kTwoPi * static_cast<double>(t.euler_characteristic)) <= 1e-9);
        // On the patches (χ = 1) the interior alone is not 2πχ: the boundary vertices carry the rest.
        double boundary = 0.0;
        for (std::size_t v = 0; v < m.positions.size(); ++v) {
            if (t.vertex_is_boundary[v]) boundary += curv.gaussian_integrated[v];
        }
        if (spec.rfind("saddle", 0) == 0) CHECK(boundary > 6.0);
        else CHECK(std::abs(boundary) < 1e-9);  // a straight cylinder's rims do not turn
    }
    // The flat square: each of the 4 corners turns by π/2, every other boundary vertex by 0.
    const Mesh square = make_saddle(6, 0.0);
    const auto t = build_topology(square);
    const auto curv = compute_curvature(square, t);
    int corners = 0;
    for (std::size_t v = 0; v < square.positions.size(); ++v) {
        const double k = curv.gaussian_integrated[v];
        if (std::abs(k - std::numbers::pi / 2) < 1e-12) ++corners;
        else CHECK(std::abs(k) < 1e-12);
    }
    CHECK(corners == 4);
}

TEST_CASE("Gauss–Bonnet on the shared scans (where present)") {
    const auto dir = shared_meshes::directory();
    if (!std::filesystem::exists(dir)) {
        MESSAGE("skipping: " << dir.string() << " is absent");
        return;
    }
    for (const std::string name : {"armadillo", "horse", "stanford-bunny"}) {
        const auto path = dir / (name + ".obj");
        if (!std::filesystem::exists(path)) continue;
        CAPTURE(name);
        const Mesh m = load_mesh(path.string());
        const auto t = build_topology(m);
        const auto curv = compute_curvature(m, t);
        const double residual = curv.total_gaussian - kTwoPi * static_cast<double>(t.euler_characteristic);
        MESSAGE(name << ": χ = " << t.euler_characteristic << ", Gauss–Bonnet residual " << residual);
        CHECK(std::abs(residual) <= 1e-9);
    }
}
