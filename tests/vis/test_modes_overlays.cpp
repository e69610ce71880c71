// Overlays drawn from barycentrics and their derivatives: the wireframe is as wide in pixels on
// a small triangle as on a large one, and isolines appear at the levels they promise.
#include "mode_test_support.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace baryviz;

namespace {

constexpr int kSize = 256;

// Mean "ink" (0 = the surface colour, 1 = the line colour) summed down the columns that cross
// the diagonal of a square of side `side` split along that diagonal, away from its ends.
double ink_across_diagonal(double side, float width) {
    const double x0 = 20.5, y0 = 20.5;
    const Mesh mesh = test::window_mesh({{x0, y0, 0.5}, {x0 + side, y0, 0.5}, {x0 + side, y0 + side, 0.5}, {x0, y0 + side, 0.5}},
                                        {{0, 1, 2}, {0, 2, 3}});
    vis::Scene scene = test::window_scene(mesh, kSize);
    scene.wireframe = true;
    scene.wireframe_width = width;
    const test::WindowImage image = test::render_window(scene, "interpolate");  // vertex colours, unlit
    const double surface = image.at(static_cast<int>(x0 + side / 2), static_cast<int>(y0 + side / 4))[2];
    const double line = 255.0 * 0.08;  // the wireframe colour's blue channel
    double total = 0.0;
    int columns = 0;
    for (int x = static_cast<int>(x0 + side / 3); x < static_cast<int>(x0 + 2 * side / 3); ++x) {
        const int y_cross = static_cast<int>(y0 + (x + 0.5 - x0));
        double ink = 0.0;
        for (int y = y_cross - 6; y <= y_cross + 6; ++y) ink += (surface - image.at(x, y)[2]) / (surface - line);
        total += ink;
        ++columns;
    }
    return total / columns;
}

}  // namespace

TEST_CASE("wireframe: the same width in pixels on triangles of any size") {
    for (float width : {1.0f, 2.5f}) {
        CAPTURE(width);
        const double big = ink_across_diagonal(200.0, width), small = ink_across_diagonal(40.0, width);
        CAPTURE(big);
        CAPTURE(small);
        // A line w pixels wide at 45° covers w·√2 pixels of each column it crosses.
        CHECK(big == doctest::Approx(width * std::sqrt(2.0)).epsilon(0.25));
        CHECK(std::fabs(big - small) < 0.1 * width);
    }
}

TEST_CASE("isolines: N lines at lo + k(hi - lo)/(N + 1), k = 1..N, of the interpolated value") {
    // f = x over a wide triangle; with range [0, 256] and N = 3 the lines sit at x = 64, 128, 192.
    const Mesh mesh = test::window_mesh({{0.0, 8.0, 0.5}, {256.0, 8.0, 0.5}, {128.0, 250.0, 0.5}}, {{0, 1, 2}});
    vis::Scene scene = test::window_scene(mesh, kSize);
    scene.data = vis::ElementData{vis::Element::vertex, {0.0f, 256.0f, 128.0f}, "x"};
    scene.colormap = "viridis";
    scene.range = vis::parse_range_spec("0:256");
    const test::WindowImage plain = test::render_window(scene, "interpolate");
    scene.isolines = 3;
    const test::WindowImage lined = test::render_window(scene, "interpolate");
    const int row = 20;
    std::vector<int> changed;
    for (int x = 0; x < kSize; ++x) {
        if (plain.at(x, row) != lined.at(x, row)) changed.push_back(x);
    }
    // Each line touches the one or two pixel columns next to its level, nothing else.
    REQUIRE(!changed.empty());
    for (int x : changed) {
        CAPTURE(x);
        const double nearest = std::min({std::fabs(x + 0.5 - 64), std::fabs(x + 0.5 - 128), std::fabs(x + 0.5 - 192)});
        CHECK(nearest <= 1.0);
    }
    for (double level : {64.0, 128.0, 192.0}) {
        CAPTURE(level);
        CHECK(plain.at(static_cast<int>(level), row) != lined.at(static_cast<int>(level), row));
    }
}
