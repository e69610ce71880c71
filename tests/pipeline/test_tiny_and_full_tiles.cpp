// The two coverage shortcuts of binning (bin.hpp): tiny triangles, whose few pixel centres setup
// tests once (tiny_quad_masks; dropped when none is covered), and full tiles, whose quads the
// raster stage shades without an edge test (kBinFullTile). Both against an independent
// brute-force count of covers_pixel over every pixel, at several tile sizes and thread counts.
#include "window_triangles.hpp"

#include "baryviz/pipeline/bin.hpp"
#include "baryviz/pipeline/draw_scratch.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <random>
#include <utility>

using namespace baryviz;

namespace {

constexpr int kWidth = 256, kHeight = 128;  // powers of two: the 1/256 grid is snapped exactly

struct Triangles {
    std::vector<glm::vec3> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<std::array<SnappedVertex, 3>> snapped;  // the same vertices, in 1/256 pixel units
    void add(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1, std::int64_t x2, std::int64_t y2) {
        const std::array<SnappedVertex, 3> v = {SnappedVertex{x0, y0}, SnappedVertex{x1, y1}, SnappedVertex{x2, y2}};
        for (const SnappedVertex& p : v) {
            vertices.emplace_back(static_cast<float>(p.x) / 256.0f, static_cast<float>(p.y) / 256.0f, 0.5f);
            indices.push_back(static_cast<std::uint32_t>(indices.size()));
        }
        snapped.push_back(v);
    }
};

// What draw_window_triangles must give, from covers_pixel alone: per pixel, how many triangles
// cover its centre and the last of them (depth test off, every fragment counted).
test::CoverageResult brute_force(const Triangles& t) {
    test::CoverageResult r;
    r.counts.assign(static_cast<std::size_t>(kWidth) * kHeight, 0);
    r.last_id.assign(static_cast<std::size_t>(kWidth) * kHeight, -1);
    for (std::size_t i = 0; i < t.snapped.size(); ++i) {
        const auto e = setup_triangle(t.snapped[i], 8);
        if (!e) continue;
        const int x0 = std::max(0, e->bounds.x0), x1 = std::min(kWidth, e->bounds.x1);
        const int y0 = std::max(0, e->bounds.y0), y1 = std::min(kHeight, e->bounds.y1);
        for (int y = y0; y < y1; ++y) {
            for (int x = x0; x < x1; ++x) {
                if (!covers_pixel(*e, x, y)) continue;
                const std::size_t p = static_cast<std::size_t>(y) * kWidth + x;
                r.counts[p] += 1;
                r.last_id[p] = static_cast<int>(i);
            }
        }
    }
    return r;
}

RenderState state_with(int tile_size, int threads) {
    RenderState s;
    s.tile_size = tile_size;
    s.threads = threads;
    return s;
}

// `count` triangles of 0.1 to 3 pixels a side (vertices within `spread` 1/256 units of a random
// point; every fourth one's first vertex on a pixel centre, so that edges pass through centres
// and the fill rule decides).
Triangles tiny_triangles(int count, std::int64_t spread, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_int_distribution<std::int64_t> px(-2 * 256, (kWidth + 2) * 256), py(-2 * 256, (kHeight + 2) * 256);
    std::uniform_int_distribution<std::int64_t> d(-spread, spread);
    Triangles t;
    for (int i = 0; i < count; ++i) {
        std::int64_t x = px(rng), y = py(rng);
        if (i % 4 == 0) {
            x = (x & ~std::int64_t{255}) + 128;
            y = (y & ~std::int64_t{255}) + 128;
        }
        t.add(x, y, x + d(rng), y + d(rng), x + d(rng), y + d(rng));
    }
    return t;
}

// The tiny triangles of `t` (bin.hpp: bounds within 2 × 2 quads of one tile of size `tile`):
// how many cover some pixel centre, and how many none. From setup_triangle and covers_pixel.
std::pair<long long, long long> expected_tiny(const Triangles& t, int tile) {
    long long covered = 0, empty = 0;
    for (const auto& v : t.snapped) {
        const auto e = setup_triangle(v, 8);
        if (!e) continue;
        const PixelRect b = {std::max(0, e->bounds.x0), std::max(0, e->bounds.y0), std::min(kWidth, e->bounds.x1),
                             std::min(kHeight, e->bounds.y1)};
        if (b.empty()) continue;
        if (((b.x1 - 1) / 2 - b.x0 / 2) > 1 || ((b.y1 - 1) / 2 - b.y0 / 2) > 1) continue;
        if (b.x0 / tile != (b.x1 - 1) / tile || b.y0 / tile != (b.y1 - 1) / tile) continue;
        bool any = false;
        for (int y = b.y0; y < b.y1; ++y) {
            for (int x = b.x0; x < b.x1; ++x) any = any || covers_pixel(*e, x, y);
        }
        ++(any ? covered : empty);
    }
    return {covered, empty};
}

}  // namespace

TEST_CASE("full tiles: big triangles cover exactly covers_pixel's pixels at tile sizes 8, 16 and 64, with full tiles taken") {
    Triangles t;
    // Large triangles in every orientation (both windings), some past the window's edges, and two
    // that share an edge through pixel centres (the fill rule gives each centre to one of them).
    t.add(-40 * 256, -30 * 256, 300 * 256, 10 * 256, 20 * 256, 160 * 256);
    t.add(250 * 256 + 17, 5 * 256 + 3, 10 * 256 + 99, 120 * 256 + 1, 240 * 256 + 200, 126 * 256 + 77);
    t.add(128 * 256 + 128, 0 * 256 + 128, 255 * 256 + 128, 127 * 256 + 128, 0 * 256 + 128, 127 * 256 + 128);
    t.add(128 * 256 + 128, 0 * 256 + 128, 0 * 256 + 128, 127 * 256 + 128, 0 * 256 + 128, 0 * 256 + 128);
    t.add(30 * 256 + 5, 100 * 256 + 250, 200 * 256 + 1, 90 * 256 + 3, 120 * 256 + 64, 3 * 256 + 9);
    const test::CoverageResult expected = brute_force(t);
    long long covered = 0;
    for (const int c : expected.counts) covered += c;
    CHECK(covered > 60000);  // most of the window, several times over
    for (const int tile : {8, 16, 64}) {
        CAPTURE(tile);
        reset_bin_counts();
        const test::CoverageResult r = test::draw_window_triangles(kWidth, kHeight, t.vertices, t.indices, state_with(tile, 2));
        const BinCounts counts = this_thread_bin_counts();
        CHECK(r.counts == expected.counts);
        CHECK(r.last_id == expected.last_id);
        // Tiles of 8 pixels: hundreds lie inside one of these triangles.
        CHECK(counts.full > (tile == 8 ? 300u : tile == 16 ? 60u : 0u));
        CHECK(counts.partial > 0);
        CHECK(counts.tiny == 0);
    }
}

TEST_CASE("full tiles: a triangle over the whole window makes every tile full, and covers every pixel once") {
    Triangles t;
    t.add(-10 * 256, -10 * 256, 700 * 256, -10 * 256, -10 * 256, 700 * 256);
    for (const int tile : {8, 16, 64, 6}) {
        CAPTURE(tile);
        reset_bin_counts();
        const test::CoverageResult r = test::draw_window_triangles(kWidth, kHeight, t.vertices, t.indices, state_with(tile, 1));
        const std::uint64_t tiles = static_cast<std::uint64_t>((kWidth + tile - 1) / tile) * ((kHeight + tile - 1) / tile);
        CHECK(this_thread_bin_counts() == BinCounts{0, 0, 0, tiles, 0, 0});
        CHECK(std::count(r.counts.begin(), r.counts.end(), 1) == kWidth * kHeight);
        CHECK(std::count(r.last_id.begin(), r.last_id.end(), 0) == kWidth * kHeight);
    }
}

TEST_CASE("tiny triangles: 20,000 sub-pixel to 3-pixel triangles cover exactly covers_pixel's pixels, and the tiny counts add up") {
    const Triangles t = tiny_triangles(20000, 3 * 256 / 2, 7);
    const test::CoverageResult expected = brute_force(t);
    long long covered = 0;
    for (const int c : expected.counts) covered += c;
    CHECK(covered > 5000);
    // Tile 2: a 2 × 2-quad block spans tiles, so fewer triangles are tiny; tile 6 is not a power
    // of two (TileGrid::tile_of divides).
    for (const int tile : {2, 6, 16, 64}) {
        CAPTURE(tile);
        reset_bin_counts();
        const test::CoverageResult r = test::draw_window_triangles(kWidth, kHeight, t.vertices, t.indices, state_with(tile, 2));
        const BinCounts counts = this_thread_bin_counts();
        CHECK(r.counts == expected.counts);
        CHECK(r.last_id == expected.last_id);
        const auto [tiny, empty] = expected_tiny(t, tile);
        CHECK(counts.tiny == static_cast<std::uint64_t>(tiny));
        CHECK(counts.tiny_empty == static_cast<std::uint64_t>(empty));
        CHECK(tiny > 3000);  // both outcomes occur often
        CHECK(empty > 1000);
    }
}

TEST_CASE("tiny triangles and full tiles: 1, 2 and 7 threads give the same image and the same bin counts") {
    Triangles t = tiny_triangles(6000, 2 * 256, 11);
    t.add(-40 * 256, -30 * 256, 300 * 256, 10 * 256, 20 * 256, 160 * 256);  // full tiles, drawn over the tiny ones
    const Triangles more = tiny_triangles(3000, 256, 12);
    for (std::size_t i = 0; i < more.snapped.size(); ++i) {
        const auto& v = more.snapped[i];
        t.add(v[0].x, v[0].y, v[1].x, v[1].y, v[2].x, v[2].y);
    }
    reset_bin_counts();
    const test::CoverageResult one = test::draw_window_triangles(kWidth, kHeight, t.vertices, t.indices, state_with(16, 1));
    const BinCounts counts_one = this_thread_bin_counts();
    CHECK(counts_one.tiny > 0);
    CHECK(counts_one.tiny_empty > 0);
    CHECK(counts_one.full > 0);
    const test::CoverageResult expected = brute_force(t);
    CHECK(one.counts == expected.counts);
    CHECK(one.last_id == expected.last_id);
    for (const int threads : {2, 7}) {
        CAPTURE(threads);
        reset_bin_counts();
        const test::CoverageResult r = test::draw_window_triangles(kWidth, kHeight, t.vertices, t.indices, state_with(16, threads));
        CHECK(this_thread_bin_counts() == counts_one);
        CHECK(r.counts == one.counts);
        CHECK(r.last_id == one.last_id);
    }
}
