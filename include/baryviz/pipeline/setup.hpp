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
std::optional<TriangleEdges> setup_triangle(const std::array<SnappedVertex, 3>& v, int subpixel_bits);

// True when the sample at the centre of pixel (x, y) is covered (fill rule included).
bool covers_pixel(const TriangleEdges& t, int x, int y);

// The three unbiased edge values at the centre of pixel (x, y).
inline std::array<std::int64_t, 3> edge_values_at_pixel(const TriangleEdges& t, int x, int y) {
    const std::int64_t px = std::int64_t{x} << t.subpixel_bits;
    const std::int64_t py = std::int64_t{y} << t.subpixel_bits;
    return {t.edge[0].at(px, py), t.edge[1].at(px, py), t.edge[2].at(px, py)};
}

}  // namespace baryviz
