#pragma once
// A pass/fail verdict for an image against a reference, with an outlier budget: the one
// tolerance model for CPU-vs-golden and GPU-vs-reference comparisons, for 8-bit, 16-bit and
// float images alike.
//
// A comparison (compare.hpp) with the tolerance's thresholds and position tolerance P leaves
// some pixels unexplained. The image is within tolerance when there are at most
//     allowed = max_outlier_pixels
//             + floor(max_outlier_percent · width · height / 100)
//             + floor(outliers_per_100px · (width + height) / 100)
// of them: the three parts of the budget add up, and each is 0 unless set.
//  - max_outlier_pixels: a fixed count (`compare --max-diff-pixels N`), for a known handful;
//  - max_outlier_percent: a share of the area (`--max-diff-pixels P%`), for noise spread over
//    the image;
//  - outliers_per_100px: a count that grows with the image's side, not its area, because the
//    pixels that legitimately differ between two correct renderers lie along curves:
//    silhouettes, and the steps of a shader (floor(), thresholds, region borders) where two float
//    evaluations fall on either side. The GPU tolerances of every mode (vis::RenderMode) use it.
// With the default budget of 0 every unexplained pixel fails, as compare_images' own
// within_tolerance() does.
//
// Limits: the budget counts pixels, not where they are: 20 outliers in one clump pass as well as
// 20 along a silhouette. The readable diff image (diff_image.hpp) is how a person tells them apart.
#include "baryviz/image/compare.hpp"

#include <cstdint>
#include <string>
#include <string_view>

namespace baryviz {

struct Tolerance {
    // When two channel values count as equal (compare.hpp, "Channel equality").
    double threshold = 0.0;           // T: absolute difference, in the image's levels (8-bit 0..255, 16-bit 0..65535) or value (float)
    double relative_threshold = 0.0;  // float images only: |a - b| <= r · max(|a|, |b|) is equal too
    std::uint32_t ulp_threshold = 0;  // float images only: values at most this many floats apart are equal too
    int position_tolerance = 0;       // P: pixels an edge may move (compare.hpp)
    // The outlier budget (above).
    std::uint64_t max_outlier_pixels = 0;
    double max_outlier_percent = 0.0;
    double outliers_per_100px = 0.0;
    std::string_view reason{};  // one line: what the differences come from
};

// The compare options of a tolerance: its thresholds and position tolerance.
CompareOptions compare_options(const Tolerance& tolerance);

// Why `tolerance` cannot be used for images of `format` (compare_options_problem, or a budget
// part out of range: a negative or NaN count rate, a share outside 0..100%), or empty.
std::string tolerance_problem(const Tolerance& tolerance, ChannelFormat format);

// The budget above for an image of width × height pixels (saturating, never wraps).
std::uint64_t allowed_outliers(const Tolerance& tolerance, int width, int height);

// For messages: the thresholds as "T=2", or "T=0.001, relative 1e-05, 4 ULP" for a float
// tolerance (numbers in %g), and the budget as its non-zero parts, e.g. "20 pixels + 0.1% of
// the area + 2 per 100 px of width + height", or "none".
std::string describe_thresholds(const Tolerance& tolerance);
std::string describe_budget(const Tolerance& tolerance);

struct Verdict {
    CompareResult comparison;    // with the tolerance's thresholds and P
    std::uint64_t allowed = 0;   // allowed_outliers for the image's size
    bool within() const { return comparison.unexplained_pixels <= allowed; }
};

// Compares `reference` with `image`. Throws InputError when the sizes differ or the tolerance
// has a problem (tolerance_problem).
Verdict judge(const ImageRGBA8& reference, const ImageRGBA8& image, const Tolerance& tolerance);
Verdict judge(const ImageRGBA16& reference, const ImageRGBA16& image, const Tolerance& tolerance);
Verdict judge(const ImageRGBA32F& reference, const ImageRGBA32F& image, const Tolerance& tolerance);

}  // namespace baryviz
