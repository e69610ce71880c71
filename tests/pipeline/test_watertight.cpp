// Watertightness: triangles that share edges cover every pixel of their union exactly once.
//
// For each mesh the expectation is computed independently of the rasterizer, from the exact
// integer edge values: a pixel whose centre lies in the closed union and on no boundary edge
// must be covered exactly once; a pixel on a boundary edge at most once; any other, never.
#include "window_triangles.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <map>
#include <random>

using namespace baryviz;

namespace {

struct WindowMesh {
    std::vector<glm::vec3> vertices;  // on the 1/256 grid
    std::vector<std::uint32_t> indices;
};

std::int64_t snapped(float v) { return static_cast<std::int64_t>(std::llround(static_cast<double>(v) * 256.0)); }

void check_watertight(const WindowMesh& mesh, int size, int tile_size) {
    // Boundary edges: undirected edges used by exactly one triangle.
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
    const std::size_t n = mesh.indices.size() / 3;
    for (std::size_t t = 0; t < n; ++t) {
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = mesh.indices[3 * t + k], b = mesh.indices[3 * t + (k + 1) % 3];
            uses[{std::min(a, b), std::max(a, b)}] += 1;
        }
    }
    std::vector<std::uint8_t> in_closure(static_cast<std::size_t>(size) * size, 0), on_boundary(in_closure);
    for (std::size_t t = 0; t < n; ++t) {
        std::array<SnappedVertex, 3> s;
        std::array<std::uint32_t, 3> id;
        for (int k = 0; k < 3; ++k) {
            id[k] = mesh.indices[3 * t + k];
            s[k] = {snapped(mesh.vertices[id[k]].x), snapped(mesh.vertices[id[k]].y)};
        }
        const auto tri = setup_triangle(s, 8);
        REQUIRE(tri);  // the generators make no degenerate triangles
        for (int y = 0; y < size; ++y) {
            for (int x = 0; x < size; ++x) {
                const auto e = edge_values_at_pixel(*tri, x, y);
                if (e[0] < 0 || e[1] < 0 || e[2] < 0) continue;
                in_closure[y * size + x] = 1;
                for (int k = 0; k < 3; ++k) {  // edge k is opposite vertex k
                    const std::uint32_t a = id[(k + 1) % 3], b = id[(k + 2) % 3];
                    if (e[k] == 0 && uses[{std::min(a, b), std::max(a, b)}] == 1) on_boundary[y * size + x] = 1;
                }
            }
        }
    }
    RenderState state;
    state.tile_size = tile_size;
    const auto r = test::draw_window_triangles(size, size, mesh.vertices, mesh.indices, state);
    int interior = 0;
    for (int p = 0; p < size * size; ++p) {
        if (!in_closure[p]) {
            REQUIRE(r.counts[p] == 0);
        } else if (on_boundary[p]) {
            REQUIRE(r.counts[p] <= 1);
        } else {
            REQUIRE(r.counts[p] == 1);
            ++interior;
        }
    }
    CHECK(interior > 100);  // the meshes are not trivially small
}

// A grid of cells over [x0, x1]², vertices jittered by up to `jitter` pixels (interior only),
// each cell split along a random diagonal.
WindowMesh jittered_grid(std::mt19937_64& rng, int cells, float x0, float x1, float jitter) {
    WindowMesh m;
    std::uniform_real_distribution<float> j(-jitter, jitter);
    const float step = (x1 - x0) / cells;
    for (int r = 0; r <= cells; ++r) {
        for (int c = 0; c <= cells; ++c) {
            float x = x0 + c * step, y = x0 + r * step;
            if (r > 0 && r < cells && c > 0 && c < cells) {
                x += j(rng);
                y += j(rng);
            }
            m.vertices.push_back({std::round(x * 256.0f) / 256.0f, std::round(y * 256.0f) / 256.0f, 0.5f});
        }
    }
    std::bernoulli_distribution flip(0.5);
    for (int r = 0; r < cells; ++r) {
        for (int c = 0; c < cells; ++c) {
            const std::uint32_t a = r * (cells + 1) + c, b = a + 1, d = a + (cells + 1), e = d + 1;
            if (flip(rng)) {
                m.indices.insert(m.indices.end(), {a, b, e, a, e, d});
            } else {
                m.indices.insert(m.indices.end(), {a, b, d, b, e, d});
            }
        }
    }
    return m;
}

// A fan of `count` triangles around a centre, ring vertices at random radii and sorted angles.
WindowMesh random_fan(std::mt19937_64& rng, glm::vec2 centre, int count, bool clockwise) {
    WindowMesh m;
    m.vertices.push_back({centre.x, centre.y, 0.5f});
    std::uniform_real_distribution<float> radius(6.0f, 28.0f), wobble(-0.3f, 0.3f);
    for (int i = 0; i < count; ++i) {
        const float a = (static_cast<float>(i) + 0.5f + wobble(rng)) * 6.2831853f / count;
        const float r = radius(rng);
        m.vertices.push_back({std::round((centre.x + r * std::cos(a)) * 256.0f) / 256.0f,
                              std::round((centre.y + r * std::sin(a)) * 256.0f) / 256.0f, 0.5f});
    }
    for (int i = 0; i < count; ++i) {
        const std::uint32_t b = 1 + i, c = 1 + (i + 1) % count;
        if (clockwise) {
            m.indices.insert(m.indices.end(), {0u, c, b});
        } else {
            m.indices.insert(m.indices.end(), {0u, b, c});
        }
    }
    return m;
}

}  // namespace

TEST_CASE("jittered grids with random diagonals are watertight") {
    std::mt19937_64 rng(1);
    for (int i = 0; i < 12; ++i) check_watertight(jittered_grid(rng, 6 + i, 3.3f, 60.7f, 57.4f / (6 + i) / 4.5f), 64, i % 2 ? 8 : 64);
}

TEST_CASE("grids whose vertices and edges lie exactly on pixel centres are watertight") {
    std::mt19937_64 rng(2);
    // Spacing of whole pixels from a pixel centre: every grid line and diagonal passes
    // through pixel centres, and so does the outer boundary.
    for (int cells : {4, 7, 12, 19}) check_watertight(jittered_grid(rng, cells, 2.5f, 2.5f + 3.0f * cells, 0.0f), 64, 16);
}

TEST_CASE("fans around a vertex, on and off a pixel centre, either winding, are watertight") {
    std::mt19937_64 rng(3);
    for (int i = 0; i < 16; ++i) {
        const glm::vec2 centre = (i % 2 == 0) ? glm::vec2(32.5f, 32.5f) : glm::vec2(31.8125f, 32.2890625f);
        check_watertight(random_fan(rng, centre, 5 + i, i % 4 >= 2), 64, 32);
    }
}

TEST_CASE("random sub-pixel meshes are watertight at every tile size") {
    std::mt19937_64 rng(4);
    const WindowMesh m = jittered_grid(rng, 23, 0.2f, 63.9f, 0.6f);
    for (int tile : {2, 8, 64, 128}) check_watertight(m, 64, tile);
}
