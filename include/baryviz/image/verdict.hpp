#pragma once
// A pass/fail verdict for an image against a reference, with an outlier budget: the one
// tolerance model for CPU-vs-golden and GPU-vs-reference comparisons.
//
// A comparison (compare.hpp) with threshold T and position tolerance P leaves some pixels
// unexplained. The image is within tolerance when there are at most
//     allowed = floor(outliers_per_100px · (width + height) / 100)
// of them. The allowance grows with the image's side, not its area, because the pixels that
// legitimately differ by more than rounding lie along curves: silhouettes, and the steps of a
// shader (floor(), thresholds, region borders) where two float evaluations fall on either side.
// With outliers_per_100px = 0 every unexplained pixel fails, as compare_images' own
// within_tolerance() does.
#include "baryviz/image/compare.hpp"

#include <cstdint>
#include <string_view>

namespace baryviz {

struct Tolerance {
    int threshold = 0;                // T: per-channel difference counted as equal (compare.hpp)
    int position_tolerance = 0;       // P: pixels an edge may move (compare.hpp)
    double outliers_per_100px = 0.0;  // unexplained pixels allowed per 100 pixels of width + height
    std::string_view reason{};        // one line: what the differences come from
};

// floor(outliers_per_100px · (width + height) / 100).
std::uint64_t allowed_outliers(const Tolerance& tolerance, int width, int height);

struct Verdict {
    CompareResult comparison;    // with the tolerance's T and P
    std::uint64_t allowed = 0;   // allowed_outliers for the image's size
    bool within() const { return comparison.unexplained_pixels <= allowed; }
};

// Compares `reference` with `image`. Throws InputError when the sizes differ or T or P is out
// of compare_images' range.
Verdict judge(const ImageRGBA8& reference, const ImageRGBA8& image, const Tolerance& tolerance);

}  // namespace baryviz
