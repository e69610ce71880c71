// Region modes on one large triangle under the window camera: the max diagram (thesis §3.1,
// listing 1) and the edge regions, checked pixel by pixel against barycentric coordinates
// computed analytically at the pixel centres, and by the share of pixels each region holds.
#include "mode_test_support.hpp"

#include "baryviz/mesh/topology.hpp"
#include "baryviz/vis/colormap.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>

using namespace baryviz;
using baryviz::test::Rgb8;

namespace {

// On the 1/256 grid, so the window camera and snapping keep them exact; counter-clockwise.
const glm::dvec2 kA(8.5, 10.25), kB(500.75, 40.5), kC(180.25, 502.5);
constexpr int kSize = 512;

Mesh big_triangle() { return test::window_mesh({{kA, 0.5}, {kB, 0.5}, {kC, 0.5}}, {{0, 1, 2}}); }

glm::dvec3 lambda_at(int x, int y) { return test::barycentric(kA, kB, kC, {x + 0.5, y + 0.5}); }

// Gradient of λ_k in pixels (λ is affine).
glm::dvec2 gradient(int k) {
    const glm::dvec3 o = test::barycentric(kA, kB, kC, {0, 0});
    const glm::dvec3 dx = test::barycentric(kA, kB, kC, {1, 0});
    const glm::dvec3 dy = test::barycentric(kA, kB, kC, {0, 1});
    return {dx[k] - o[k], dy[k] - o[k]};
}

// Euclidean distance in pixels from the pixel centre to the border λ_i = λ_j.
double border_distance(const glm::dvec3& l, int i, int j) {
    const glm::dvec2 g = gradient(i) - gradient(j);
    return std::fabs(l[i] - l[j]) / std::sqrt(g.x * g.x + g.y * g.y);
}

int argmax(const glm::dvec3& l) { return l[0] > l[1] ? (l[0] > l[2] ? 0 : 2) : (l[1] > l[2] ? 1 : 2); }
int argmin(const glm::dvec3& l) { return l[0] <= l[1] ? (l[0] <= l[2] ? 0 : 2) : (l[1] <= l[2] ? 1 : 2); }

// Distance to the nearest border between the winning region and another.
double nearest_border(const glm::dvec3& l, int winner) {
    double d = 1e30;
    for (int j = 0; j < 3; ++j) {
        if (j != winner) d = std::min(d, border_distance(l, winner, j));
    }
    return d;
}

bool inside(const glm::dvec3& l) { return l[0] > 0.0 && l[1] > 0.0 && l[2] > 0.0; }

double perimeter() { return glm::length(kB - kA) + glm::length(kC - kB) + glm::length(kA - kC); }

struct RegionCounts {
    std::array<long, 3> count{};
    long covered = 0;
    long border_pixels = 0;  // covered pixels within one pixel of an inner region border
    long wrong = 0;          // pixels away from the borders with the wrong colour
    long unexpected = 0;     // covered pixels of none of the three colours
};

// Classifies every pixel of `image`: `winner_of(λ)` is the analytic region, `colours` the
// expected colour of each region.
template <class Winner>
RegionCounts classify(const test::WindowImage& image, const std::array<Rgb8, 3>& colors, Winner winner_of) {
    RegionCounts r;
    const Rgb8 background{0, 0, 0};
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const Rgb8 c = image.at(x, y);
            if (c == background) continue;
            ++r.covered;
            const glm::dvec3 l = lambda_at(x, y);
            const int expected = winner_of(l);
            const bool near_border = nearest_border(l, expected) < 1.0;
            r.border_pixels += near_border ? 1 : 0;
            const auto found = std::find(colors.begin(), colors.end(), c);
            if (found == colors.end()) {
                ++r.unexpected;
                continue;
            }
            const int region = static_cast<int>(found - colors.begin());
            ++r.count[region];
            if (region != expected && !near_border && inside(l)) ++r.wrong;
        }
    }
    return r;
}

void check_thirds(const RegionCounts& r) {
    // "One third of the pixels each, to within the border pixels": the pixels next to an inner
    // border may go either way, and the triangle's own edge pixels (about half the perimeter)
    // are shared out by the fill rule rather than by area.
    const double tolerance = static_cast<double>(r.border_pixels) + perimeter() / 2.0;
    CAPTURE(r.covered);
    CAPTURE(r.border_pixels);
    CAPTURE(tolerance);
    for (int i = 0; i < 3; ++i) {
        CAPTURE(i);
        CAPTURE(r.count[i]);
        CHECK(std::fabs(static_cast<double>(r.count[i]) - r.covered / 3.0) <= tolerance);
    }
    // The tolerance stays well below what a wrong rule misses by: regions λ_i > 1/2, say, hold
    // a quarter of the pixels each, N/12 away from a third.
    CHECK(tolerance < r.covered / 24.0);
}

}  // namespace

TEST_CASE("max-diagram: listing 1's colours, each region a third of the triangle, every pixel in its region") {
    const Mesh mesh = big_triangle();
    vis::Scene scene = test::window_scene(mesh, kSize);
    const test::WindowImage image = test::render_window(scene, "max-diagram");
    // Listing 1: the largest coordinate x -> blue, y -> green, else red.
    const std::array<Rgb8, 3> colors = {Rgb8{0, 0, 255}, Rgb8{0, 255, 0}, Rgb8{255, 0, 0}};
    const RegionCounts r = classify(image, colors, argmax);
    CHECK(r.covered > 100000);
    CHECK(r.unexpected == 0);
    CHECK(r.wrong == 0);
    check_thirds(r);

    // Each corner's pixel is in its own region.
    const glm::dvec2 centroid = (kA + kB + kC) / 3.0;
    const std::array<glm::dvec2, 3> corners = {kA, kB, kC};
    for (int i = 0; i < 3; ++i) {
        const glm::dvec2 p = corners[i] + 0.02 * (centroid - corners[i]);
        CAPTURE(i);
        CHECK(image.at(static_cast<int>(p.x), static_cast<int>(p.y)) == colors[i]);
    }
}

TEST_CASE("max-diagram with antialiasing: blended colours only within a pixel of a region border") {
    const Mesh mesh = big_triangle();
    vis::Scene scene = test::window_scene(mesh, kSize);
    scene.antialias = true;
    const test::WindowImage image = test::render_window(scene, "max-diagram");
    const std::array<Rgb8, 3> colors = {Rgb8{0, 0, 255}, Rgb8{0, 255, 0}, Rgb8{255, 0, 0}};
    long blended = 0, blended_far = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const Rgb8 c = image.at(x, y);
            if (c == Rgb8{0, 0, 0} || std::find(colors.begin(), colors.end(), c) != colors.end()) continue;
            ++blended;
            const glm::dvec3 l = lambda_at(x, y);
            if (nearest_border(l, argmax(l)) >= 1.0) ++blended_far;
        }
    }
    CHECK(blended > 300);  // the three inner borders, about 420 pixels long, are smoothed
    CHECK(blended_far == 0);
}

TEST_CASE("edge-regions: the edge opposite the smallest coordinate, a third of the triangle each") {
    const Mesh mesh = big_triangle();
    const MeshTopology topology = build_topology(mesh);
    REQUIRE(topology.edges.size() == 3);
    vis::Scene scene = test::window_scene(mesh, kSize);
    scene.data = vis::ElementData{vis::Element::edge, {0.0f, 0.5f, 1.0f}, "edge index / 2"};
    scene.colormap = "viridis";
    scene.range = vis::parse_range_spec("0:1");
    const test::WindowImage image = test::render_window(scene, "edge-regions");

    const vis::ColorMap& map = vis::colormap_by_name("viridis");
    std::array<Rgb8, 3> colors;  // by corner: the colour of the edge opposite it
    for (int i = 0; i < 3; ++i) {
        colors[i] = test::quantise(map.map(scene.data->values[topology.face_edges[0][i]], {0.0f, 1.0f}));
    }
    REQUIRE(colors[0] != colors[1]);
    REQUIRE(colors[1] != colors[2]);
    REQUIRE(colors[0] != colors[2]);
    // The border between edge regions i and j is where λ_i = λ_j, as for the max diagram.
    const RegionCounts r = classify(image, colors, argmin);
    CHECK(r.covered > 100000);
    CHECK(r.unexpected == 0);
    CHECK(r.wrong == 0);
    check_thirds(r);

    // The midpoint of each edge (moved a little inside) shows that edge's value.
    const std::array<glm::dvec2, 3> corners = {kA, kB, kC};
    const glm::dvec2 centroid = (kA + kB + kC) / 3.0;
    for (int i = 0; i < 3; ++i) {
        const glm::dvec2 mid = 0.5 * (corners[(i + 1) % 3] + corners[(i + 2) % 3]);
        const glm::dvec2 p = mid + 0.03 * (centroid - mid);
        CAPTURE(i);
        CHECK(image.at(static_cast<int>(p.x), static_cast<int>(p.y)) == colors[i]);
    }
}

TEST_CASE("curvature-constant with corner data: each corner's max-diagram region shows its own value") {
    const Mesh mesh = big_triangle();
    vis::Scene scene = test::window_scene(mesh, kSize);
    scene.data = vis::ElementData{vis::Element::corner, {0.1f, 0.9f, 0.5f}, "corner values"};
    scene.colormap = "turbo";
    scene.range = vis::parse_range_spec("0:1");
    const test::WindowImage image = test::render_window(scene, "curvature-constant");
    const vis::ColorMap& map = vis::colormap_by_name("turbo");
    std::array<Rgb8, 3> colors;
    for (int i = 0; i < 3; ++i) colors[i] = test::quantise(map.map(scene.data->values[i], {0.0f, 1.0f}));
    const RegionCounts r = classify(image, colors, argmax);
    CHECK(r.unexpected == 0);
    CHECK(r.wrong == 0);
    check_thirds(r);
}
