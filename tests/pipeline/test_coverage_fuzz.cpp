// The tiled path's exact row spans against the brute-force oracle, on random, sliver and huge
// triangles, and the full pipeline's coverage against the oracle.
#include "window_triangles.hpp"

#include <doctest/doctest.h>

#include <random>

using namespace baryviz;

namespace {

// Coverage of `rect` from row spans, in the oracle's mask layout.
std::vector<std::uint8_t> coverage_from_spans(const TriangleEdges& t, const PixelRect& rect) {
    const int w = rect.x1 - rect.x0;
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * (rect.y1 - rect.y0), 0);
    for (int y = rect.y0; y < rect.y1; ++y) {
        const Span s = row_span(t, y, rect.x0, rect.x1);
        for (int x = s.x0; x < s.x1; ++x) mask[static_cast<std::size_t>(y - rect.y0) * w + (x - rect.x0)] = 1;
    }
    return mask;
}

std::array<SnappedVertex, 3> random_triangle(std::mt19937_64& rng, std::int64_t range) {
    std::uniform_int_distribution<std::int64_t> d(-range, range);
    return {SnappedVertex{d(rng), d(rng)}, SnappedVertex{d(rng), d(rng)}, SnappedVertex{d(rng), d(rng)}};
}

void check_spans_match_oracle(const std::array<SnappedVertex, 3>& v, int bits, const PixelRect& window) {
    const auto t = setup_triangle(v, bits);
    if (!t) return;
    const PixelRect rect = {std::max(window.x0, t->bounds.x0) - 1, std::max(window.y0, t->bounds.y0) - 1,
                            std::min(window.x1, t->bounds.x1) + 1, std::min(window.y1, t->bounds.y1) + 1};
    if (rect.empty()) return;
    REQUIRE(coverage_from_spans(*t, rect) == coverage_oracle(*t, rect));
}

}  // namespace

TEST_CASE("row spans equal the oracle on random small and medium triangles") {
    std::mt19937_64 rng(12345);
    for (int i = 0; i < 4000; ++i) {
        const std::int64_t range = (i % 2 == 0) ? 8 * 256 : 64 * 256;
        check_spans_match_oracle(random_triangle(rng, range), 8, {-100, -100, 100, 100});
    }
}

TEST_CASE("row spans equal the oracle at every sub-pixel precision from 4 to 8 bits") {
    std::mt19937_64 rng(777);
    for (int bits = 4; bits <= 8; ++bits) {
        for (int i = 0; i < 500; ++i) check_spans_match_oracle(random_triangle(rng, 20 << bits), bits, {-30, -30, 30, 30});
    }
}

TEST_CASE("row spans equal the oracle on slivers and on vertices exactly on pixel centres") {
    std::mt19937_64 rng(99);
    std::uniform_int_distribution<std::int64_t> d(-40 * 256, 40 * 256);
    std::uniform_int_distribution<std::int64_t> tiny(-3, 3);
    std::uniform_int_distribution<std::int64_t> centre(-40, 40);
    for (int i = 0; i < 3000; ++i) {
        // A long thin sliver: the third vertex a few sub-pixels off the line through the others.
        const SnappedVertex a{d(rng), d(rng)}, b{d(rng), d(rng)};
        const SnappedVertex c{(a.x + b.x) / 2 + tiny(rng), (a.y + b.y) / 2 + tiny(rng)};
        check_spans_match_oracle({a, b, c}, 8, {-50, -50, 50, 50});
        // All three vertices on pixel centres: every edge passes through centres.
        auto on_centre = [&] { return SnappedVertex{centre(rng) * 256 + 128, centre(rng) * 256 + 128}; };
        check_spans_match_oracle({on_centre(), on_centre(), on_centre()}, 8, {-50, -50, 50, 50});
    }
}

TEST_CASE("row spans equal the oracle on huge triangles reaching the guard band") {
    std::mt19937_64 rng(4242);
    const std::int64_t limit = kSnappedLimit / 2;
    for (int i = 0; i < 300; ++i) check_spans_match_oracle(random_triangle(rng, limit), 8, {-64, -64, 64, 64});
}

TEST_CASE("the full pipeline's coverage equals the oracle for random window-space triangles") {
    std::mt19937_64 rng(2024);
    std::uniform_int_distribution<int> d(-20 * 256, 84 * 256);
    const int size = 64;
    for (int i = 0; i < 200; ++i) {
        std::vector<glm::vec3> v;
        std::array<SnappedVertex, 3> s;
        for (int k = 0; k < 3; ++k) {
            const int x = d(rng), y = d(rng);
            s[k] = {x, y};
            v.push_back({x / 256.0f, y / 256.0f, 0.5f});
        }
        RenderState state;
        state.tile_size = 16;
        const auto r = test::draw_window_triangles(size, size, v, {0, 1, 2}, state);
        const auto t = setup_triangle(s, 8);
        const auto expected = t ? coverage_oracle(*t, {0, 0, size, size}) : std::vector<std::uint8_t>(size * size, 0);
        for (int p = 0; p < size * size; ++p) REQUIRE(r.counts[p] == expected[p]);
    }
}
