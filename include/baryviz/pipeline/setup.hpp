#pragma once
// Triangle setup: integer edge functions over snapped vertices, and the fill rule.
//
// Coordinates. Vertices arrive snapped to the sub-pixel grid (fixed_point.hpp), in GL window
// coordinates (y up). Setup shifts them by half a pixel so that the centre of pixel (X, Y)
// is the grid point (X·2^bits, Y·2^bits): every sample is an integer point.
//
// Edge functions. For the edge from vertex a to vertex b,
//     E_ab(p) = (x_b − x_a)(p_y − y_a) − (y_b − y_a)(p_x − x_a) = A·p_x + B·p_y + C,
// twice the signed area of (a, b, p), exact in 64-bit integers. Edge i is the edge OPPOSITE
// vertex i (E_0 = E_12, E_1 = E_20, E_2 = E_01), so E_0 + E_1 + E_2 = 2·area and
// λ_i = E_i / (2·area) are the screen-space barycentric coordinates (Giesen, "Triangle
// rasterization in practice", 2013). Clockwise triangles are negated so that the inside is
// always E_i > 0.
//
// Fill rule (which triangle owns a pixel centre lying exactly on a shared edge): after the
// negation above, an edge with A > 0 ("left" edge: the inside lies towards +x), or with
// A == 0 and B > 0 ("bottom" edge in GL window coordinates: the inside lies towards +y), is
// INCLUSIVE: a sample with E == 0 on it is covered; every other edge is exclusive. This is
// Mesa llvmpipe's rule for a framebuffer object (its "top-left" rule in its own y-down memory
// rows, which are GL's rows from the bottom) -- see README, "Fill rule". Two triangles that
// share an edge see it with opposite (A, B), so exactly one of them owns each sample on it.
// Implemented as a bias: a sample is covered iff E_i + bias_i >= 0 for all i, with
// bias = 0 on inclusive and −1 on exclusive edges.
#include <algorithm>
#include <array>
#include <cstdint>
#include <optional>

namespace baryviz {

struct SnappedVertex {
    std::int64_t x, y;  // sub-pixel units, GL window coordinates
};

struct EdgeFunction {
    std::int64_t a, b, c;  // E(p) = a·p_x + b·p_y + c, p in sub-pixel units (shifted grid)
    std::int64_t bias;     // 0 (inclusive) or −1 (exclusive)

    std::int64_t at(std::int64_t px, std::int64_t py) const { return a * px + b * py + c; }
};

struct PixelRect {
    int x0, y0, x1, y1;  // half-open: x0 <= x < x1, y0 <= y < y1
    bool empty() const { return x0 >= x1 || y0 >= y1; }
};

struct TriangleEdges {
    std::array<EdgeFunction, 3> edge;  // edge[i] is opposite vertex i
    std::int64_t twice_area;           // E_0 + E_1 + E_2 > 0
    bool counter_clockwise;            // orientation before the negation (front-facing for GL_CCW)
    PixelRect bounds;                  // pixels whose centre may be covered (not yet clipped to a viewport)
    int subpixel_bits;
};

// Builds the edge functions. Returns nullopt for a zero-area triangle (it covers nothing).
// The steps below, in this order (the primitive stage calls them one by one, so that it can
// reject a triangle by its orientation or its bounds before it computes any edge function).
std::optional<TriangleEdges> setup_triangle(const std::array<SnappedVertex, 3>& v, int subpixel_bits);

// 1. Snapped vertices shifted by half a pixel, −2^(bits−1): pixel centres become multiples of 2^bits.
inline std::array<SnappedVertex, 3> to_centre_grid(const std::array<SnappedVertex, 3>& v, int subpixel_bits) {
    const std::int64_t half = std::int64_t{1} << (subpixel_bits - 1);
    return {{{v[0].x - half, v[0].y - half}, {v[1].x - half, v[1].y - half}, {v[2].x - half, v[2].y - half}}};
}

// 2. Twice the signed area, (v1 − v0) × (v2 − v0): > 0 counter-clockwise, 0 degenerate.
inline std::int64_t twice_signed_area(const std::array<SnappedVertex, 3>& v) {
    return (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
}

// 3. The pixels X, Y whose centre X·2^bits, Y·2^bits lies within [min, max] of the shifted
//    coordinates `v` (arithmetic shifts: floor for negative values too).
inline PixelRect centre_bounds(const std::array<SnappedVertex, 3>& v, int subpixel_bits) {
    const std::int64_t one = std::int64_t{1} << subpixel_bits;
    const std::int64_t min_x = std::min({v[0].x, v[1].x, v[2].x}), max_x = std::max({v[0].x, v[1].x, v[2].x});
    const std::int64_t min_y = std::min({v[0].y, v[1].y, v[2].y}), max_y = std::max({v[0].y, v[1].y, v[2].y});
    return {static_cast<int>((min_x + one - 1) >> subpixel_bits), static_cast<int>((min_y + one - 1) >> subpixel_bits),
            static_cast<int>(max_x >> subpixel_bits) + 1, static_cast<int>(max_y >> subpixel_bits) + 1};
}

// 4. The three edge functions of the shifted vertices `v`, negated when the triangle is
//    clockwise (twice_signed_area < 0), with the fill rule's bias; the other members of `t`
//    are the caller's.
inline void set_edge_functions(const std::array<SnappedVertex, 3>& v, bool counter_clockwise, TriangleEdges& t) {
    for (int i = 0; i < 3; ++i) {
        const SnappedVertex& a = v[i == 2 ? 0 : i + 1];
        const SnappedVertex& b = v[i == 0 ? 2 : i - 1];
        std::int64_t ea = a.y - b.y, eb = b.x - a.x, ec = a.x * b.y - b.x * a.y;
        if (!counter_clockwise) {
            ea = -ea;
            eb = -eb;
            ec = -ec;
        }
        EdgeFunction& e = t.edge[i];
        e.a = ea;
        e.b = eb;
        e.c = ec;
        e.bias = (ea > 0 || (ea == 0 && eb > 0)) ? 0 : -1;
    }
}

// True when the sample at the centre of pixel (x, y) is covered (fill rule included).
bool covers_pixel(const TriangleEdges& t, int x, int y);

// The three unbiased edge values at the centre of pixel (x, y).
inline std::array<std::int64_t, 3> edge_values_at_pixel(const TriangleEdges& t, int x, int y) {
    const std::int64_t px = std::int64_t{x} << t.subpixel_bits;
    const std::int64_t py = std::int64_t{y} << t.subpixel_bits;
    return {t.edge[0].at(px, py), t.edge[1].at(px, py), t.edge[2].at(px, py)};
}

}  // namespace baryviz
