// Interpolated modes: interpolate reproduces a linear function (thesis §1.4), edge-linear equals
// the edge value at every edge midpoint (Crouzeix–Raviart), and missing values stay missing.
#include "mode_test_support.hpp"

#include "baryviz/mesh/topology.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <set>

using namespace baryviz;
using baryviz::test::Rgb8;

namespace {

constexpr int kSize = 256;

double linear(double x, double y) { return 0.0021 * x + 0.0013 * y + 0.1; }

int max_channel_difference(const Rgb8& a, const Rgb8& b) {
    int d = 0;
    for (int i = 0; i < 3; ++i) d = std::max(d, std::abs(int(a[i]) - int(b[i])));
    return d;
}

// A 3×3 grid of vertices whose coordinates have an even integer part plus 0.5: every edge's
// midpoint is then a pixel centre, exactly.
Mesh grid_mesh() {
    const double xs[3] = {16.5, 120.5, 238.5};
    const double ys[3] = {10.5, 132.5, 244.5};
    std::vector<glm::dvec3> p;
    for (int j = 0; j < 3; ++j) {
        for (int i = 0; i < 3; ++i) p.push_back({xs[i] + (j == 1 ? 6.0 : 0.0), ys[j] + (i == 1 ? -8.0 : 0.0), 0.5});
    }
    std::vector<Triangle> t;
    for (std::uint32_t j = 0; j < 2; ++j) {
        for (std::uint32_t i = 0; i < 2; ++i) {
            const std::uint32_t a = 3 * j + i, b = a + 1, c = a + 3, d = a + 4;
            if ((i + j) % 2 == 0) {
                t.push_back({a, b, d});
                t.push_back({a, d, c});
            } else {
                t.push_back({a, b, c});
                t.push_back({b, d, c});
            }
        }
    }
    return test::window_mesh(p, t);
}

}  // namespace

TEST_CASE("interpolate: a linear function of the vertex positions is reproduced at every pixel") {
    const Mesh mesh = grid_mesh();
    vis::Scene scene = test::window_scene(mesh, kSize);
    vis::ElementData data{vis::Element::vertex, {}, "linear"};
    for (const glm::dvec3& p : mesh.positions) data.values.push_back(static_cast<float>(linear(p.x, p.y)));
    scene.data = data;
    scene.colormap = "viridis";
    scene.range = vis::parse_range_spec("0:1");
    const test::WindowImage image = test::render_window(scene, "interpolate");
    const vis::ColorMap& map = vis::colormap_by_name("viridis");
    long covered = 0, off = 0;
    int worst = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const Rgb8 c = image.at(x, y);
            if (c == Rgb8{0, 0, 0}) continue;
            ++covered;
            const Rgb8 expected = test::quantise(map.map(static_cast<float>(linear(x + 0.5, y + 0.5)), {0.0f, 1.0f}));
            const int d = max_channel_difference(c, expected);
            worst = std::max(worst, d);
            off += d > 1 ? 1 : 0;
        }
    }
    CAPTURE(worst);
    CHECK(covered > 40000);
    CHECK(off == 0);  // float rounding of the value moves a channel by at most one level
}

TEST_CASE("interpolate --interpolate colour: the vertex colours are mixed, not the values") {
    // One triangle whose corner values sit on both sides of a map's middle: mixing the colours of
    // coolwarm's blue and red ends gives a purple that is not on the map, whereas the value route
    // gives the map's light grey middle. The two routes must differ there.
    const Mesh mesh = test::window_mesh({{10.5, 10.5, 0.5}, {246.5, 10.5, 0.5}, {128.5, 246.5, 0.5}}, {{0, 1, 2}});
    vis::Scene scene = test::window_scene(mesh, kSize);
    scene.data = vis::ElementData{vis::Element::vertex, {-1.0f, 1.0f, 0.0f}, "signed"};
    scene.colormap = "coolwarm";
    scene.range = vis::parse_range_spec("-1:1");
    const test::WindowImage by_value = test::render_window(scene, "interpolate");
    scene.interpolation = vis::InterpolationRoute::color;
    const test::WindowImage by_color = test::render_window(scene, "interpolate");
    const int x = 128, y = 11;  // the middle of the bottom edge, value 0
    const vis::ColorMap& map = vis::colormap_by_name("coolwarm");
    CHECK(max_channel_difference(by_value.at(x, y), test::quantise(map.map(0.0f, {-1.0f, 1.0f}))) <= 2);
    const glm::vec3 mixed = 0.5f * (map.map(-1.0f, {-1.0f, 1.0f}) + map.map(1.0f, {-1.0f, 1.0f}));
    CHECK(max_channel_difference(by_color.at(x, y), test::quantise(mixed)) <= 3);
    CHECK(max_channel_difference(by_value.at(x, y), by_color.at(x, y)) > 20);
}

TEST_CASE("interpolate: a missing vertex value gives no data near that vertex, the known values elsewhere") {
    const Mesh mesh = test::window_mesh({{10.5, 10.5, 0.5}, {246.5, 10.5, 0.5}, {128.5, 246.5, 0.5}}, {{0, 1, 2}});
    vis::Scene scene = test::window_scene(mesh, kSize);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    scene.data = vis::ElementData{vis::Element::vertex, {0.2f, 0.8f, nan}, "with a hole"};
    scene.colormap = "viridis";
    scene.range = vis::parse_range_spec("0:1");
    const test::WindowImage image = test::render_window(scene, "interpolate");
    const Rgb8 grey = test::quantise(vis::no_data_color);
    CHECK(image.at(128, 236) == grey);                  // next to the vertex without a value
    CHECK(image.at(128, 20) != grey);                   // the bottom edge has two known corners
    const vis::ColorMap& map = vis::colormap_by_name("viridis");
    CHECK(max_channel_difference(image.at(128, 11), test::quantise(map.map(0.5f, {0.0f, 1.0f}))) <= 2);
}

TEST_CASE("edge-linear: the interpolant equals the edge value at every edge midpoint") {
    const Mesh mesh = grid_mesh();
    const MeshTopology topology = build_topology(mesh);
    vis::Scene scene = test::window_scene(mesh, kSize);
    vis::ElementData data{vis::Element::edge, {}, "edge values"};
    for (std::size_t e = 0; e < topology.edges.size(); ++e) {
        data.values.push_back(static_cast<float>((e * 7 % 16) / 15.0));  // distinct-ish values in [0, 1]
    }
    scene.data = data;
    scene.colormap = "turbo";
    scene.range = vis::parse_range_spec("0:1");
    const test::WindowImage image = test::render_window(scene, "edge-linear");
    const vis::ColorMap& map = vis::colormap_by_name("turbo");
    int interior_checked = 0, checked = 0;
    for (std::size_t e = 0; e < topology.edges.size(); ++e) {
        const glm::dvec3 mid = 0.5 * (mesh.positions[topology.edges[e][0]] + mesh.positions[topology.edges[e][1]]);
        REQUIRE(mid.x - std::floor(mid.x) == 0.5);  // a pixel centre
        const int x = static_cast<int>(mid.x), y = static_cast<int>(mid.y);
        const Rgb8 c = image.at(x, y);
        const bool interior = !topology.edge_is_boundary[e];
        if (!interior && c == Rgb8{0, 0, 0}) continue;  // a boundary midpoint the fill rule leaves out
        CAPTURE(e);
        CHECK(c == test::quantise(map.map(data.values[e], {0.0f, 1.0f})));
        ++checked;
        interior_checked += interior ? 1 : 0;
    }
    CHECK(interior_checked == 8);  // every interior edge of the 2×2 grid of quads
    CHECK(checked >= 8);
    // Away from the midpoints the interpolant is not the edge-regions picture: it varies.
    std::set<Rgb8> distinct;
    for (int x = 20; x < 230; x += 3) distinct.insert(image.at(x, 60));
    CHECK(distinct.size() > 10);
}

TEST_CASE("interpolate under perspective: the value of the surface point each pixel sees (smooth, not noperspective)") {
    // A triangle steeply inclined to the view, so that screen-linear interpolation would be far off.
    const Mesh mesh = test::window_mesh({{-1.0, -1.0, -3.0}, {1.0, -1.0, 1.0}, {0.0, 1.0, -1.0}}, {{0, 1, 2}});
    auto f = [](const glm::dvec3& p) { return 0.5 + 0.1 * p.x + 0.1 * p.y + 0.1 * p.z; };
    vis::Scene scene = test::window_scene(mesh, kSize);
    scene.camera_mode = vis::CameraMode::automatic;
    vis::ElementData data{vis::Element::vertex, {}, "linear"};
    for (const glm::dvec3& p : mesh.positions) data.values.push_back(static_cast<float>(f(p)));
    scene.data = data;
    scene.colormap = "viridis";
    scene.range = vis::parse_range_spec("0:1");
    const test::WindowImage image = test::render_window(scene, "interpolate");
    const vis::Camera camera = vis::scene_camera(scene);
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(camera.view_projection));
    const glm::dvec3 a = mesh.positions[0], b = mesh.positions[1], c = mesh.positions[2];
    const glm::dvec3 normal = glm::cross(b - a, c - a);
    const vis::ColorMap& map = vis::colormap_by_name("viridis");
    long tested = 0, off = 0;
    double perspective_matters = 0.0;  // largest |f(P) − f at the screen-linear point|, in map units
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const glm::dvec2 ndc(2.0 * (x + 0.5) / kSize - 1.0, 2.0 * (y + 0.5) / kSize - 1.0);
            const glm::dvec4 n4 = inverse * glm::dvec4(ndc, -1.0, 1.0), f4 = inverse * glm::dvec4(ndc, 1.0, 1.0);
            const glm::dvec3 near = glm::dvec3(n4) / n4.w, far = glm::dvec3(f4) / f4.w;
            const double t = glm::dot(a - near, normal) / glm::dot(far - near, normal);
            const glm::dvec3 p = near + t * (far - near);
            // Barycentrics of p in 3D, and of the pixel centre in window space.
            const glm::dvec3 n = normal / glm::dot(normal, normal);
            const glm::dvec3 l(glm::dot(glm::cross(c - b, p - b), n), glm::dot(glm::cross(a - c, p - c), n),
                               glm::dot(glm::cross(b - a, p - a), n));
            if (std::min({l.x, l.y, l.z}) < 0.03) continue;
            auto window = [&](const glm::dvec3& q) {
                const glm::dvec4 clip = glm::dmat4(camera.view_projection) * glm::dvec4(q, 1.0);
                return glm::dvec2((clip.x / clip.w + 1.0) * kSize / 2.0, (clip.y / clip.w + 1.0) * kSize / 2.0);
            };
            const glm::dvec3 s = test::barycentric(window(a), window(b), window(c), {x + 0.5, y + 0.5});
            perspective_matters = std::max(perspective_matters, std::fabs(f(p) - (s.x * f(a) + s.y * f(b) + s.z * f(c))));
            ++tested;
            const Rgb8 expected = test::quantise(map.map(static_cast<float>(f(p)), {0.0f, 1.0f}));
            off += max_channel_difference(image.at(x, y), expected) > 2 ? 1 : 0;
        }
    }
    CHECK(tested > 3000);
    CHECK(perspective_matters > 0.05);  // noperspective interpolation would be visibly wrong
    CHECK(off == 0);
}
