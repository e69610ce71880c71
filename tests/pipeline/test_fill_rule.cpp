// The fill rule, case by case, on triangles whose edges pass exactly through pixel centres.
// Coordinates are GL window coordinates (y up); pixel (x, y) has its centre at (x+.5, y+.5).
#include "window_triangles.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace baryviz;

namespace {

constexpr int kBits = 8;

// Vertices in pixels (multiples of 1/256), snapped exactly.
std::optional<TriangleEdges> tri(double x0, double y0, double x1, double y1, double x2, double y2) {
    auto s = [](double v) { return static_cast<std::int64_t>(v * 256.0); };
    return setup_triangle({SnappedVertex{s(x0), s(y0)}, SnappedVertex{s(x1), s(y1)}, SnappedVertex{s(x2), s(y2)}},
                          kBits);
}

}  // namespace

TEST_CASE("a pixel centre strictly inside is covered, strictly outside is not") {
    const auto t = tri(0, 0, 8, 0, 0, 8);
    REQUIRE(t);
    CHECK(covers_pixel(*t, 1, 1));
    CHECK_FALSE(covers_pixel(*t, 5, 5));  // centre (5.5, 5.5): x + y = 11 > 8
}

TEST_CASE("left edges are inclusive, right edges exclusive (vertical edges through centres)") {
    // Vertical edge x = 2.5 through the centres of column 2.
    // Left edge of this CCW triangle: inside lies at +x.
    const auto right_of = tri(2.5, 0, 9, 4, 2.5, 8);
    REQUIRE(right_of);
    CHECK(right_of->counter_clockwise);
    CHECK(covers_pixel(*right_of, 2, 4));
    // Right edge of this CCW triangle: inside lies at −x.
    const auto left_of = tri(2.5, 8, -4, 4, 2.5, 0);
    REQUIRE(left_of);
    CHECK(left_of->counter_clockwise);
    CHECK_FALSE(covers_pixel(*left_of, 2, 4));
}

TEST_CASE("bottom edges are inclusive, top edges exclusive (horizontal edges through centres)") {
    // Horizontal edge y = 3.5 through the centres of row 3.
    const auto above = tri(0, 3.5, 8, 3.5, 4, 9);  // the edge is this triangle's bottom edge
    REQUIRE(above);
    CHECK(covers_pixel(*above, 4, 3));
    const auto below = tri(8, 3.5, 0, 3.5, 4, -2);  // the edge is this triangle's top edge
    REQUIRE(below);
    CHECK_FALSE(covers_pixel(*below, 4, 3));
}

TEST_CASE("sloped edges: the triangle to the right of an edge owns its centres") {
    // Diagonal x = y + 0 shifted so it passes through centres (k+.5, k+.5).
    const auto right = tri(0, 0, 8, 0, 8, 8);  // inside at +x of the diagonal
    const auto left = tri(0, 0, 8, 8, 0, 8);   // inside at −x
    REQUIRE(right);
    REQUIRE(left);
    for (int k = 0; k < 8; ++k) {
        CHECK(covers_pixel(*right, k, k));
        CHECK_FALSE(covers_pixel(*left, k, k));
    }
}

TEST_CASE("clockwise triangles obey the same rule as counter-clockwise ones") {
    const auto ccw = tri(2.5, 0, 9, 4, 2.5, 8);
    const auto cw = tri(2.5, 0, 2.5, 8, 9, 4);
    REQUIRE(ccw);
    REQUIRE(cw);
    CHECK_FALSE(cw->counter_clockwise);
    for (int y = -1; y < 10; ++y) {
        for (int x = -1; x < 10; ++x) CHECK(covers_pixel(*ccw, x, y) == covers_pixel(*cw, x, y));
    }
}

TEST_CASE("a vertex exactly on a pixel centre belongs to exactly one of the triangles around it") {
    // Eight triangles fanned around the centre (4.5, 4.5): exactly one covers pixel (4, 4).
    const double c = 4.5;
    const double ring[8][2] = {{8.5, 4.5}, {8.5, 8.5}, {4.5, 8.5}, {0.5, 8.5}, {0.5, 4.5}, {0.5, 0.5}, {4.5, 0.5}, {8.5, 0.5}};
    int owners = 0;
    for (int i = 0; i < 8; ++i) {
        const auto t = tri(c, c, ring[i][0], ring[i][1], ring[(i + 1) % 8][0], ring[(i + 1) % 8][1]);
        REQUIRE(t);
        owners += covers_pixel(*t, 4, 4) ? 1 : 0;
    }
    CHECK(owners == 1);
}

TEST_CASE("zero-area triangles are rejected at setup") {
    CHECK_FALSE(tri(0, 0, 4, 4, 8, 8).has_value());
    CHECK_FALSE(tri(1, 1, 1, 1, 5, 2).has_value());
}

TEST_CASE("snapping rounds to the nearest 1/256 pixel, ties to even") {
    CHECK(snap_to_subpixel(1.0f, 8) == 256);
    CHECK(snap_to_subpixel(1.0f + 1.0f / 512.0f, 8) == 256);   // 256.5 -> 256 (even)
    CHECK(snap_to_subpixel(1.0f + 3.0f / 512.0f, 8) == 258);   // 257.5 -> 258 (even)
    CHECK(snap_to_subpixel(-1.0f - 1.0f / 512.0f, 8) == -256); // -256.5 -> -256
    CHECK(snap_to_subpixel(-1.0f - 3.0f / 512.0f, 8) == -258);
    CHECK(snap_to_subpixel(1.0f + 1.0f / 1024.0f, 8) == 256);  // 256.25
    CHECK(snap_to_subpixel(1.0f + 3.0f / 1024.0f, 8) == 257);  // 256.75
    CHECK(snap_to_subpixel(0.0009f, 8) == 0);
    CHECK(snap_to_subpixel(3.0f / 16.0f, 4) == 3);
    CHECK(snap_to_subpixel(5.0f / 32.0f, 4) == 2);  // 2.5 -> 2
}

TEST_CASE("the viewport transform is one fused multiply-add per coordinate") {
    // x · 50 + 50 rounds differently fused (fma) and unfused for this x: the fused one is kept.
    const Viewport vp{0, 0, 100, 100};
    const float x = -0x1.ffe204p-1f;
    volatile float product = x * 50.0f;
    const float unfused = product + 50.0f;
    REQUIRE(unfused != std::fma(x, 50.0f, 50.0f));
    const WindowVertex w = window_from_clip({x, x, x, 1.0f}, vp);
    CHECK(w.x == std::fma(x, 50.0f, 50.0f));
    CHECK(w.z == std::fma(x, 0.5f, 0.5f));
    CHECK(w.inv_w == 1.0f);
    // With w != 1 the NDC value is x · (1/w), rounded, before the fma.
    const WindowVertex p = window_from_clip({1.0f, 2.0f, 0.0f, 3.0f}, vp);
    CHECK(p.x == std::fma(1.0f * (1.0f / 3.0f), 50.0f, 50.0f));
}
