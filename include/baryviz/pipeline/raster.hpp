#pragma once
// Coverage: the exact span of a triangle on one pixel row, and the brute-force oracle.
//
// `row_span` is what the tiled rasterizer walks: for a row of pixel centres it solves
// E_i(x) + bias_i >= 0 for x in exact integer arithmetic (one floor division per edge), so
// the span is exact by construction, with no stepping error. `coverage_oracle` evaluates
// every pixel of the bounding box directly with `covers_pixel` -- no stepping, no hierarchy
// -- and exists only to check the fast path against (tests/pipeline/test_coverage_fuzz.cpp).
#include "baryviz/pipeline/setup.hpp"

#include <cstdint>
#include <vector>

namespace baryviz {

struct Span {
    int x0, x1;  // half-open; empty when x0 >= x1
};

// Pixels x in [clip_x0, clip_x1) of row y whose centre is covered.
Span row_span(const TriangleEdges& t, int y, int clip_x0, int clip_x1);

// The covered pixels of `rect`, as a row-major mask (1 = covered) of rect's size.
std::vector<std::uint8_t> coverage_oracle(const TriangleEdges& t, const PixelRect& rect);

}  // namespace baryviz
