// Draws longer than one batch (draw.hpp) and the reused working memory (draw_scratch.hpp).
#include "window_triangles.hpp"

#include "baryviz/pipeline/draw_scratch.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <random>

using namespace baryviz;

namespace {

constexpr long long kBatchTriangles = detail::kChunkTriangles * detail::kBatchChunks;

struct Triangles {
    std::vector<glm::vec3> vertices;
    std::vector<std::uint32_t> indices;
};

// `count` small random triangles on the 1/256 grid inside a width × height window.
Triangles random_small_triangles(long long count, int width, int height, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<int> px(0, width * 256), py(0, height * 256), d(-6 * 256, 6 * 256);
    Triangles t;
    for (long long i = 0; i < count; ++i) {
        const int x = px(rng), y = py(rng);
        for (int k = 0; k < 3; ++k) {
            const float vx = std::clamp(x + d(rng), 0, width * 256) / 256.0f;
            const float vy = std::clamp(y + d(rng), 0, height * 256) / 256.0f;
            t.vertices.emplace_back(vx, vy, 0.5f);
            t.indices.push_back(static_cast<std::uint32_t>(t.indices.size()));
        }
    }
    return t;
}

// The expected result by brute force: per pixel, the number of covering triangles and the
// last (highest-numbered) one, from the exact coverage test of every triangle on its own.
test::CoverageResult oracle(const Triangles& t, int width, int height) {
    test::CoverageResult r;
    r.counts.assign(static_cast<std::size_t>(width) * height, 0);
    r.last_id.assign(static_cast<std::size_t>(width) * height, -1);
    const Viewport viewport{0, 0, width, height};
    for (std::size_t p = 0; p < t.indices.size() / 3; ++p) {
        std::array<SnappedVertex, 3> s;
        for (int k = 0; k < 3; ++k) {
            const glm::vec3 v = t.vertices[t.indices[3 * p + k]];
            const glm::vec4 clip(v.x * (2.0f / width) - 1.0f, v.y * (2.0f / height) - 1.0f, 0.0f, 1.0f);
            const WindowVertex w = window_from_clip(clip, viewport);
            s[k] = {snap_to_subpixel(w.x, 8), snap_to_subpixel(w.y, 8)};
        }
        const auto edges = setup_triangle(s, 8);
        if (!edges) continue;
        const PixelRect b = edges->bounds;
        for (int y = std::max(0, b.y0); y < std::min(height, b.y1); ++y) {
            for (int x = std::max(0, b.x0); x < std::min(width, b.x1); ++x) {
                if (!covers_pixel(*edges, x, y)) continue;
                const std::size_t i = static_cast<std::size_t>(y) * width + x;
                ++r.counts[i];
                r.last_id[i] = static_cast<int>(p);
            }
        }
    }
    return r;
}

}  // namespace

TEST_CASE("a draw of several batches covers every pixel exactly as triangle-by-triangle coverage, last triangle last") {
    const int width = 96, height = 64;
    // Two and a half batches, so that batch boundaries fall inside the draw.
    const Triangles t = random_small_triangles(kBatchTriangles * 5 / 2, width, height, 11);
    const test::CoverageResult expected = oracle(t, width, height);
    long long covered = 0;
    for (int c : expected.counts) covered += c;
    REQUIRE(covered > kBatchTriangles);  // the scene really draws fragments in every batch

    for (int threads : {1, 2, 5}) {
        CAPTURE(threads);
        RenderState state;
        state.threads = threads;
        state.tile_size = 16;
        const test::CoverageResult got = test::draw_window_triangles(width, height, t.vertices, t.indices, state);
        CHECK(got.counts == expected.counts);
        CHECK(got.last_id == expected.last_id);
    }
}

TEST_CASE("the reused working memory never changes a pixel: big draw, small draw, released, small draw again") {
    const int width = 64, height = 64;
    const Triangles big = random_small_triangles(kBatchTriangles + 100, width, height, 3);
    const Triangles small = random_small_triangles(40, width, height, 4);
    RenderState state;
    state.threads = 2;

    release_draw_scratch();
    const test::CoverageResult small_fresh = test::draw_window_triangles(width, height, small.vertices, small.indices, state);
    const test::CoverageResult big_first = test::draw_window_triangles(width, height, big.vertices, big.indices, state);
    const test::CoverageResult small_after_big = test::draw_window_triangles(width, height, small.vertices, small.indices, state);
    release_draw_scratch();
    const test::CoverageResult big_again = test::draw_window_triangles(width, height, big.vertices, big.indices, state);

    CHECK(small_after_big.counts == small_fresh.counts);
    CHECK(small_after_big.last_id == small_fresh.last_id);
    CHECK(big_again.counts == big_first.counts);
    CHECK(big_again.last_id == big_first.last_id);
    CHECK(small_fresh.counts != big_first.counts);  // the two scenes differ, so the comparison means something
}

TEST_CASE("chunk bins: a stable counting sort by tile") {
    std::mt19937 rng(5);
    for (int tiles : {1, 7, 300}) {
        ChunkBins bins;
        std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;  // (tile, triangle)
        std::uniform_int_distribution<int> tile(0, tiles - 1);
        for (std::uint32_t tri = 0; tri < 2000; ++tri) {
            for (int k = 0; k < 1 + static_cast<int>(tri % 3); ++k) {
                const auto t = static_cast<std::uint32_t>(tile(rng));
                bins.add(t, tri);
                pairs.emplace_back(t, tri);
            }
        }
        bins.sort(tiles);
        std::stable_sort(pairs.begin(), pairs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        REQUIRE(bins.offsets.size() == static_cast<std::size_t>(tiles) + 1);
        CHECK(bins.offsets.front() == 0);
        CHECK(bins.offsets.back() == pairs.size());
        for (int t = 0; t < tiles; ++t) {
            for (std::uint32_t i = bins.offsets[t]; i < bins.offsets[t + 1]; ++i) {
                REQUIRE(pairs[i].first == static_cast<std::uint32_t>(t));
                REQUIRE(bins.triangles[i] == pairs[i].second);
            }
        }
    }
}
