#include "baryviz/pipeline/setup.hpp"

#include <algorithm>

namespace baryviz {

std::optional<TriangleEdges> setup_triangle(const std::array<SnappedVertex, 3>& v_in, int subpixel_bits) {
    const std::array<SnappedVertex, 3> v = to_centre_grid(v_in, subpixel_bits);
    const std::int64_t twice_area = twice_signed_area(v);
    if (twice_area == 0) return std::nullopt;
    TriangleEdges t;
    t.counter_clockwise = twice_area > 0;
    t.twice_area = twice_area > 0 ? twice_area : -twice_area;
    t.subpixel_bits = subpixel_bits;
    set_edge_functions(v, t.counter_clockwise, t);
    t.bounds = centre_bounds(v, subpixel_bits);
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
