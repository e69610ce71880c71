// vertex-flat (thesis §3.2, listings 2–4), at the level of its functors: lighting per vertex with
// three different normals, painted constant over each vertex's max-diagram region.
#include "mode_test_support.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/vis/lighting.hpp"
#include "baryviz/vis/shaders/vertex_flat.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <set>

using namespace baryviz;
using baryviz::test::Rgb8;

namespace {

constexpr int kSize = 256;
const glm::dvec2 kA(12.5, 20.25), kB(240.75, 36.5), kC(96.25, 244.0);

struct Rendered {
    test::WindowImage image;
    std::array<Rgb8, 3> vertex_colors;
};

Rendered render_vertex_flat(bool antialias) {
    const vis::Camera camera = vis::window_camera(kSize, kSize);
    vis::Lighting lighting;
    const vis::PhongUniforms phong = vis::make_phong_uniforms(
        lighting, vis::world_lights(lighting, camera, glm::dvec3(128.0, 128.0, 0.5)), camera.eye);
    // Three normals tilted different ways, so the three Phong colours differ.
    std::vector<vis::SurfaceVertex> vertices(3);
    const std::array<glm::dvec2, 3> p = {kA, kB, kC};
    const std::array<glm::vec3, 3> normals = {glm::vec3(-0.6f, 0.5f, 0.62f), glm::vec3(0.0f, 0.0f, 1.0f),
                                              glm::vec3(0.7f, -0.4f, 0.59f)};
    for (int i = 0; i < 3; ++i) {
        vertices[i].position = glm::vec3(float(p[i].x), float(p[i].y), 0.5f);
        vertices[i].normal = normals[i];
    }
    const std::vector<std::uint32_t> indices = {0, 1, 2};
    Framebuffer fb(kSize, kSize);
    fb.clear(glm::vec4(0.0f, 0.0f, 0.0f, 1.0f));
    RenderState state;
    state.viewport = {0, 0, kSize, kSize};
    vis::OverlayUniforms overlay;
    overlay.antialias = antialias;
    draw(fb, state, vis::VertexFlatVertexShader{camera.view_projection, phong}, vis::WedgeGeometryShader{},
         vis::VertexFlatFragmentShader{overlay}, std::span<const vis::SurfaceVertex>(vertices),
         std::span<const std::uint32_t>(indices));
    Rendered r{{fb.read_rgba8()}, {}};
    for (int i = 0; i < 3; ++i) {
        r.vertex_colors[i] = test::quantise(vis::phong_intensity(phong, vertices[i].position, vertices[i].normal));
    }
    return r;
}

}  // namespace

TEST_CASE("vertex-flat: only the three vertex colours, each region holding its own vertex") {
    const Rendered r = render_vertex_flat(false);
    const auto& c = r.vertex_colors;
    REQUIRE(c[0] != c[1]);  // otherwise the test could not tell the regions apart
    REQUIRE(c[1] != c[2]);
    REQUIRE(c[0] != c[2]);
    std::array<long, 3> count{};
    long other = 0;
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            const Rgb8 p = r.image.at(x, y);
            if (p == Rgb8{0, 0, 0}) continue;
            const auto it = std::find(c.begin(), c.end(), p);
            if (it == c.end()) {
                ++other;
            } else {
                ++count[it - c.begin()];
            }
        }
    }
    CHECK(other == 0);
    const long total = count[0] + count[1] + count[2];
    CHECK(total > 20000);
    for (int i = 0; i < 3; ++i) {
        CAPTURE(i);
        CHECK(std::labs(count[i] - total / 3) < total / 30);  // max-diagram cells: a third each
    }
    // The pixel at each vertex (just inside the triangle) has that vertex's colour, and the
    // region around the vertex is that colour all the way to the centroid's neighbourhood.
    const std::array<glm::dvec2, 3> corners = {kA, kB, kC};
    const glm::dvec2 centroid = (kA + kB + kC) / 3.0;
    for (int i = 0; i < 3; ++i) {
        for (double t : {0.02, 0.3, 0.6}) {
            const glm::dvec2 q = corners[i] + t * (centroid - corners[i]);
            CAPTURE(i);
            CAPTURE(t);
            CHECK(r.image.at(static_cast<int>(q.x), static_cast<int>(q.y)) == c[i]);
        }
    }
}

TEST_CASE("vertex-flat with antialiasing: mixtures only where two regions meet") {
    const Rendered hard = render_vertex_flat(false);
    const Rendered soft = render_vertex_flat(true);
    long changed = 0, changed_off_border = 0;
    for (int y = 1; y + 1 < kSize; ++y) {
        for (int x = 1; x + 1 < kSize; ++x) {
            if (hard.image.at(x, y) == soft.image.at(x, y)) continue;
            ++changed;
            // A changed pixel must have a hard-image neighbour of another region colour.
            bool border = false;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) border = border || hard.image.at(x + dx, y + dy) != hard.image.at(x, y);
            }
            changed_off_border += border ? 0 : 1;
        }
    }
    CHECK(changed > 100);
    CHECK(changed_off_border == 0);
}
