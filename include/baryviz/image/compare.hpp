#pragma once
// Comparing two images the way graphics conformance suites do (Khronos VK-GL-CTS,
// framework/common/tcuImageCompare.cpp): bitwise first, then a per-channel threshold, then the
// "threshold with position deviation" compare that forgives edges moved by a pixel. 8-bit,
// 16-bit and float images are compared in their own units: nothing is reduced to 8 bits.
//
// Conventions: coordinates are (x, row) with row 0 the TOP row (see image.hpp); channels are
// indexed 0..3 = R, G, B, A.
//
// Channel equality, for channel values a and b at the same position, d = |a - b|:
//  - 8- and 16-bit images: a and b are EQUAL WITHIN THE THRESHOLD when d <= threshold (levels of
//    255 or 65535; threshold N accepts a difference of exactly N);
//  - float images: when d <= threshold, or d <= relative_threshold · max(|a|, |b|), or a and b
//    are at most ulp_threshold representable floats apart (+0 and -0 are 0 apart). Two NaNs are
//    equal (a NaN where the reference has one is what it should be); a NaN and a number, or
//    infinities of different sign or an infinity and a number, always differ, by +infinity.
// Pixel definitions:
//  - a pixel DIFFERS when some channel is not equal within the threshold;
//  - a differing pixel is EXPLAINED BY POSITION DEVIATION when A's pixel matches (every channel
//    equal within the threshold) some pixel of B inside the (2P+1)x(2P+1) window centred on it,
//    clipped to the image, AND B's pixel likewise matches some pixel of A in that window (the
//    CTS rule: both directions, so a missing or extra feature is never forgiven);
//  - a differing pixel that is not explained is UNEXPLAINED; the images are within tolerance
//    exactly when no pixel is unexplained (verdict.hpp adds an outlier budget). With P = 0 every
//    differing pixel is unexplained.
// The window search runs only for differing pixels: the cost is O(W*H + differing*(2P+1)^2).
//
// Limits: float statistics (mean, PSNR) are summed in double in reading order, so they are
// reproducible but not exact; a comparison with a non-finite difference has an infinite mean
// and a PSNR of 0 for that channel set (JSON writes them as null, report_json.hpp).
#include "baryviz/image/difference_map.hpp"
#include "baryviz/image/image.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace baryviz {

// The largest position tolerance accepted (a larger one would explain almost anything).
inline constexpr int kMaxPositionTolerance = 64;

// What a channel holds; a comparison's images have the same one.
enum class ChannelFormat : std::uint8_t { unorm8, unorm16, float32 };
// "8-bit", "16-bit", "float".
std::string_view channel_format_name(ChannelFormat format);

struct CompareOptions {
    double threshold = 0.0;           // absolute, >= 0; at most 255 (8-bit) or 65535 (16-bit)
    double relative_threshold = 0.0;  // float images only (0 elsewhere), >= 0
    std::uint32_t ulp_threshold = 0;  // float images only (0 elsewhere)
    int position_tolerance = 0;       // P, in pixels, 0..kMaxPositionTolerance
    int max_listed_pixels = 10;       // how many differing pixels CompareResult lists, >= 0
};

// A differing pixel, with both values (levels for 8/16-bit images, values for float ones;
// every value is exact in a double).
struct DifferingPixel {
    int x = 0;
    int row = 0;  // from the top
    std::array<double, 4> a{};
    std::array<double, 4> b{};
    double max_difference = 0.0;         // max over R, G, B, A of |a - b| (+infinity, see above)
    bool explained_by_position = false;  // see the definitions above
};

// Inclusive bounds of a set of pixels.
struct PixelBox {
    int x_min = 0, row_min = 0, x_max = 0, row_max = 0;
    int width() const { return x_max - x_min + 1; }
    int height() const { return row_max - row_min + 1; }
};

// Colours of the flat error mask (`compare --heatmap`).
inline constexpr std::array<std::uint8_t, 4> kMaskEqual = {0, 255, 0, 255};               // green: within threshold
inline constexpr std::array<std::uint8_t, 4> kMaskDifferent = {255, 0, 0, 255};           // red: unexplained
inline constexpr std::array<std::uint8_t, 4> kMaskPositionDeviation = {255, 255, 0, 255};  // yellow: explained by P

struct CompareResult {
    ChannelFormat format = ChannelFormat::unorm8;
    int width = 0;
    int height = 0;
    std::uint64_t pixel_count = 0;
    bool bitwise_equal = false;  // every byte of the pixel buffers equal (float: -0 differs from +0)

    // Pixels differing beyond the threshold (the box and the list below use the same definition).
    std::uint64_t differing_pixels = 0;
    double differing_share() const {
        return pixel_count == 0 ? 0.0 : static_cast<double>(differing_pixels) / static_cast<double>(pixel_count);
    }

    // Over ALL pixels, whatever the threshold, per channel R, G, B, A.
    std::array<double, 4> max_abs_difference{};
    std::array<double, 4> mean_abs_difference{};
    // Float images only (0 elsewhere): the largest |a - b| / max(|a|, |b|) and distance in floats.
    std::array<double, 4> max_relative_difference{};
    std::array<std::uint64_t, 4> max_ulp_difference{};
    // Pixels counted by their largest channel difference, one count per map.buckets entry;
    // pixels with no difference at all are not counted. Independent of the threshold.
    std::vector<std::uint64_t> histogram;

    // Peak signal-to-noise ratio over R, G, B (alpha ignored), in dB:
    // 10 log10(peak^2 / MSE), MSE = sum of squared differences / (3 * pixel_count), peak 255,
    // 65535, or 1 for float images (values taken to be in [0, 1]).
    // +infinity (std::isinf) when the RGB channels are identical, 0 when a difference is not finite.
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

    // Every pixel's class and magnitude (difference_map.hpp), for diff images.
    DifferenceMap map;
    // The flat error mask, drawn from `map`: the inputs' size, kMaskEqual (equal or within the
    // threshold), kMaskPositionDeviation or kMaskDifferent per pixel.
    ImageRGBA8 error_mask() const;
};

// A channel value of a DifferingPixel for messages: levels as integers ("4660"), a float
// image's value as the shortest text that reads back as the same float ("0.43321815"); and a
// pixel's four as "R,G,B,A".
std::string channel_value_text(double value, ChannelFormat format);
std::string pixel_text(const std::array<double, 4>& pixel, ChannelFormat format);

// Why `options` cannot be used to compare images of `format`, in a few words ("threshold 256 is
// not in 0..255 for 8-bit images"), or empty when they can.
std::string compare_options_problem(const CompareOptions& options, ChannelFormat format);

// Compares a with b (the order only matters for which value is called "a" in the report).
// Throws InputError when the sizes differ or an option is out of range for the format.
CompareResult compare_images(const ImageRGBA8& a, const ImageRGBA8& b, const CompareOptions& options = {});
CompareResult compare_images(const ImageRGBA16& a, const ImageRGBA16& b, const CompareOptions& options = {});
CompareResult compare_images(const ImageRGBA32F& a, const ImageRGBA32F& b, const CompareOptions& options = {});

}  // namespace baryviz
