#include "baryviz/pipeline/setup.hpp"

#include <algorithm>

namespace baryviz {

namespace {

// Floor of a / 2^bits for possibly negative a (arithmetic shift rounds towards −∞).
std::int64_t floor_shift(std::int64_t a, int bits) { return a >> bits; }

}  // namespace

std::optional<TriangleEdges> setup_triangle(const std::array<SnappedVertex, 3>& v_in, int subpixel_bits) {
    // Shift by half a pixel: pixel centres become multiples of 2^bits.
    const std::int64_t half = std::int64_t{1} << (subpixel_bits - 1);
    std::array<SnappedVertex, 3> v;
    for (int i = 0; i < 3; ++i) v[i] = {v_in[i].x - half, v_in[i].y - half};

    const std::int64_t twice_area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
    if (twice_area == 0) return std::nullopt;

    TriangleEdges t{};
    t.counter_clockwise = twice_area > 0;
    t.twice_area = twice_area > 0 ? twice_area : -twice_area;
    t.subpixel_bits = subpixel_bits;
    const std::int64_t sign = twice_area > 0 ? 1 : -1;
    for (int i = 0; i < 3; ++i) {
        const SnappedVertex& a = v[(i + 1) % 3];
        const SnappedVertex& b = v[(i + 2) % 3];
        EdgeFunction& e = t.edge[i];
        e.a = sign * (a.y - b.y);
        e.b = sign * (b.x - a.x);
        e.c = sign * (a.x * b.y - b.x * a.y);
        const bool inclusive = e.a > 0 || (e.a == 0 && e.b > 0);
        e.bias = inclusive ? 0 : -1;
    }

    // Pixels X whose centre X·2^bits lies in [min, max] of the shifted coordinates.
    const std::int64_t one = std::int64_t{1} << subpixel_bits;
    const std::int64_t min_x = std::min({v[0].x, v[1].x, v[2].x}), max_x = std::max({v[0].x, v[1].x, v[2].x});
    const std::int64_t min_y = std::min({v[0].y, v[1].y, v[2].y}), max_y = std::max({v[0].y, v[1].y, v[2].y});
    t.bounds.x0 = static_cast<int>(floor_shift(min_x + one - 1, subpixel_bits));  // ceil
    t.bounds.y0 = static_cast<int>(floor_shift(min_y + one - 1, subpixel_bits));
    t.bounds.x1 = static_cast<int>(floor_shift(max_x, subpixel_bits)) + 1;
    t.bounds.y1 = static_cast<int>(floor_shift(max_y, subpixel_bits)) + 1;
    return t;
}

bool covers_pixel(const TriangleEdges& t, int x, int y) {
    const auto e = edge_values_at_pixel(t, x, y);
    for (int i = 0; i < 3; ++i) {
        if (e[i] + t.edge[i].bias < 0) return false;
    }
    return true;
}

}  // namespace baryviz
