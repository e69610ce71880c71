#pragma once
// Comparing two images the way graphics conformance suites do (Khronos VK-GL-CTS,
// framework/common/tcuImageCompare.cpp): bitwise first, then a per-channel integer threshold,
// then the "threshold with position deviation" compare that forgives edges moved by a pixel.
//
// Conventions: coordinates are (x, row) with row 0 the TOP row (see image.hpp); channels are
// indexed 0..3 = R, G, B, A.
//
// Definitions, with d_c = |a_c - b_c| for channel c of the pixels at the same position:
//  - a pixel DIFFERS when max_c d_c > threshold (so threshold N accepts a difference of exactly N);
//  - a differing pixel is EXPLAINED BY POSITION DEVIATION when A's pixel matches (within the
//    threshold) some pixel of B inside the (2P+1)x(2P+1) window centred on it, clipped to the
//    image, AND B's pixel likewise matches some pixel of A in that window (the CTS rule: both
//    directions, so a missing or extra feature is never forgiven);
//  - a differing pixel that is not explained is UNEXPLAINED; the images are within tolerance
//    exactly when no pixel is unexplained. With P = 0 every differing pixel is unexplained.
// The window search runs only for differing pixels: the cost is O(W*H + differing*(2P+1)^2).
#include "baryviz/image/image.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

namespace baryviz {

// The largest position tolerance accepted (a larger one would explain almost anything).
inline constexpr int kMaxPositionTolerance = 64;

struct CompareOptions {
    int threshold = 0;           // per-channel difference still counted as equal, 0..255
    int position_tolerance = 0;  // P, in pixels, 0..kMaxPositionTolerance
    int max_listed_pixels = 10;  // how many differing pixels CompareResult lists, >= 0
};

// A differing pixel, with both values.
struct DifferingPixel {
    int x = 0;
    int row = 0;  // from the top
    std::array<std::uint8_t, 4> a{};
    std::array<std::uint8_t, 4> b{};
    int max_difference = 0;              // max over R, G, B, A of |a - b|
    bool explained_by_position = false;  // see the definitions above
};

// Inclusive bounds of a set of pixels.
struct PixelBox {
    int x_min = 0, row_min = 0, x_max = 0, row_max = 0;
    int width() const { return x_max - x_min + 1; }
    int height() const { return row_max - row_min + 1; }
};

// Buckets of the histogram of per-pixel maximum channel difference: [low, high], inclusive.
struct HistogramBucket {
    int low, high;
};
inline constexpr std::array<HistogramBucket, 9> kDifferenceBuckets = {
    {{1, 1}, {2, 2}, {3, 4}, {5, 8}, {9, 16}, {17, 32}, {33, 64}, {65, 128}, {129, 255}}};
// Index into kDifferenceBuckets of a difference in 1..255.
int difference_bucket(int difference);

// Colours of the error mask.
inline constexpr std::array<std::uint8_t, 4> kMaskEqual = {0, 255, 0, 255};               // green: within threshold
inline constexpr std::array<std::uint8_t, 4> kMaskDifferent = {255, 0, 0, 255};           // red: unexplained
inline constexpr std::array<std::uint8_t, 4> kMaskPositionDeviation = {255, 255, 0, 255};  // yellow: explained by P

struct CompareResult {
    int width = 0;
    int height = 0;
    std::uint64_t pixel_count = 0;
    bool bitwise_equal = false;

    // Pixels differing beyond the threshold (the box and the list below use the same definition).
    std::uint64_t differing_pixels = 0;
    double differing_share() const {
        return pixel_count == 0 ? 0.0 : static_cast<double>(differing_pixels) / static_cast<double>(pixel_count);
    }

    // Over ALL pixels, whatever the threshold, per channel R, G, B, A.
    std::array<int, 4> max_abs_difference{};
    std::array<double, 4> mean_abs_difference{};
    // Pixels counted by their maximum channel difference, one count per kDifferenceBuckets entry;
    // pixels with no difference at all are not counted. Independent of the threshold.
    std::array<std::uint64_t, kDifferenceBuckets.size()> histogram{};

    // Peak signal-to-noise ratio over R, G, B (alpha ignored), in dB:
    // 10 log10(255^2 / MSE), MSE = sum of squared differences / (3 * pixel_count).
    // +infinity (std::isinf) when the RGB channels are identical.
    double psnr_rgb_db = 0.0;

    // Bounding box of the differing pixels; empty when none differs.
    std::optional<PixelBox> difference_box;
    // The first differing pixels in reading order (row by row from the top, left to right),
    // at most CompareOptions::max_listed_pixels of them.
    std::vector<DifferingPixel> first_differing_pixels;

    // Differing pixels not explained by a position deviation within P (all of them when P = 0).
    std::uint64_t unexplained_pixels = 0;
    std::uint64_t explained_by_position() const { return differing_pixels - unexplained_pixels; }
    bool within_tolerance() const { return unexplained_pixels == 0; }

    // Same size as the inputs: kMaskEqual, kMaskPositionDeviation or kMaskDifferent per pixel.
    ImageRGBA8 error_mask;
};

// Compares a with b (the order only matters for which value is called "a" in the report).
// Throws InputError when the sizes differ or an option is out of range.
CompareResult compare_images(const ImageRGBA8& a, const ImageRGBA8& b, const CompareOptions& options = {});

}  // namespace baryviz
