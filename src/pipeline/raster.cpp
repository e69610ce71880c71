#include "baryviz/pipeline/raster.hpp"

#include <algorithm>

namespace baryviz {

namespace {

std::int64_t floor_div(std::int64_t n, std::int64_t d) {  // d > 0
    const std::int64_t q = n / d;
    return (n % d != 0 && n < 0) ? q - 1 : q;
}

std::int64_t ceil_div(std::int64_t n, std::int64_t d) {  // d > 0
    const std::int64_t q = n / d;
    return (n % d != 0 && n > 0) ? q + 1 : q;
}

}  // namespace

Span row_span(const TriangleEdges& t, int y, int clip_x0, int clip_x1) {
    std::int64_t lo = std::max(clip_x0, t.bounds.x0);
    std::int64_t hi = std::min(clip_x1, t.bounds.x1) - 1;  // inclusive
    const std::int64_t py = std::int64_t{y} << t.subpixel_bits;
    for (const EdgeFunction& e : t.edge) {
        // Covered iff a·2^bits·x + k >= 0, with k the row's constant part.
        const std::int64_t k = e.b * py + e.c + e.bias;
        const std::int64_t step = e.a << t.subpixel_bits;
        if (step > 0) {
            lo = std::max(lo, ceil_div(-k, step));
        } else if (step < 0) {
            hi = std::min(hi, floor_div(k, -step));
        } else if (k < 0) {
            return {0, 0};
        }
        if (lo > hi) return {0, 0};
    }
    return {static_cast<int>(lo), static_cast<int>(hi + 1)};
}

std::vector<std::uint8_t> coverage_oracle(const TriangleEdges& t, const PixelRect& rect) {
    const int w = std::max(0, rect.x1 - rect.x0), h = std::max(0, rect.y1 - rect.y0);
    std::vector<std::uint8_t> mask(static_cast<std::size_t>(w) * h, 0);
    for (int y = rect.y0; y < rect.y1; ++y) {
        for (int x = rect.x0; x < rect.x1; ++x) {
            mask[static_cast<std::size_t>(y - rect.y0) * w + (x - rect.x0)] = covers_pixel(t, x, y) ? 1 : 0;
        }
    }
    return mask;
}

}  // namespace baryviz
