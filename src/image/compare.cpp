// Image comparison: one pass for the statistics and the per-pixel verdict, then a window search
// for the differing pixels only (see compare.hpp for the definitions).
#include "baryviz/image/compare.hpp"

#include "baryviz/util/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

namespace baryviz {
namespace {

std::string size_text(const ImageRGBA8& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

int max_channel_difference(const std::uint8_t* p, const std::uint8_t* q) {
    int m = 0;
    for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(int{p[c]} - int{q[c]}));
    return m;
}

// True when some pixel of `image` in the window of radius `radius` around (x, row) is within
// `threshold` of `value` in every channel.
bool matches_in_window(const std::uint8_t* value, const ImageRGBA8& image, int x, int row, int radius,
                       int threshold) {
    const int row_begin = std::max(0, row - radius), row_end = std::min(image.height - 1, row + radius);
    const int x_begin = std::max(0, x - radius), x_end = std::min(image.width - 1, x + radius);
    for (int r = row_begin; r <= row_end; ++r) {
        for (int sx = x_begin; sx <= x_end; ++sx) {
            if (max_channel_difference(value, image.at(sx, r)) <= threshold) return true;
        }
    }
    return false;
}

void set_pixel(ImageRGBA8& image, int x, int row, const std::array<std::uint8_t, 4>& color) {
    std::memcpy(image.at(x, row), color.data(), 4);
}

void check_inputs(const ImageRGBA8& a, const ImageRGBA8& b, const CompareOptions& options) {
    if (a.width != b.width || a.height != b.height) {
        throw InputError("images differ in size: " + size_text(a) + " vs " + size_text(b));
    }
    for (const ImageRGBA8* image : {&a, &b}) {
        if (image->width < 0 || image->height < 0 ||
            image->pixels.size() != static_cast<std::size_t>(image->width) * image->height * 4) {
            throw InputError("compare: malformed " + size_text(*image) + " image (pixel buffer of " +
                             std::to_string(image->pixels.size()) + " bytes)");
        }
    }
    if (options.threshold < 0 || options.threshold > 255) {
        throw InputError("compare: threshold must be between 0 and 255, got " + std::to_string(options.threshold));
    }
    if (options.position_tolerance < 0 || options.position_tolerance > kMaxPositionTolerance) {
        throw InputError("compare: position tolerance must be between 0 and " + std::to_string(kMaxPositionTolerance) +
                         ", got " + std::to_string(options.position_tolerance));
    }
    if (options.max_listed_pixels < 0) {
        throw InputError("compare: max_listed_pixels must not be negative");
    }
}

}  // namespace

int difference_bucket(int difference) {
    for (std::size_t i = 0; i < kDifferenceBuckets.size(); ++i) {
        if (difference <= kDifferenceBuckets[i].high) return static_cast<int>(i);
    }
    return static_cast<int>(kDifferenceBuckets.size()) - 1;
}

CompareResult compare_images(const ImageRGBA8& a, const ImageRGBA8& b, const CompareOptions& options) {
    check_inputs(a, b, options);

    CompareResult result;
    result.width = a.width;
    result.height = a.height;
    result.pixel_count = static_cast<std::uint64_t>(a.width) * static_cast<std::uint64_t>(a.height);
    result.bitwise_equal = a.pixels == b.pixels;
    result.error_mask = ImageRGBA8(a.width, a.height);

    std::array<std::uint64_t, 4> sum_abs{};
    std::uint64_t sum_squared_rgb = 0;
    const int radius = options.position_tolerance;
    for (int row = 0; row < a.height; ++row) {
        for (int x = 0; x < a.width; ++x) {
            const std::uint8_t* pa = a.at(x, row);
            const std::uint8_t* pb = b.at(x, row);
            int max_difference = 0;
            for (int c = 0; c < 4; ++c) {
                const int d = std::abs(int{pa[c]} - int{pb[c]});
                sum_abs[c] += static_cast<std::uint64_t>(d);
                if (c < 3) sum_squared_rgb += static_cast<std::uint64_t>(d * d);
                result.max_abs_difference[c] = std::max(result.max_abs_difference[c], d);
                max_difference = std::max(max_difference, d);
            }
            if (max_difference > 0) ++result.histogram[difference_bucket(max_difference)];
            if (max_difference <= options.threshold) {
                set_pixel(result.error_mask, x, row, kMaskEqual);
                continue;
            }
            ++result.differing_pixels;
            PixelBox& box = result.difference_box ? *result.difference_box
                                                  : result.difference_box.emplace(PixelBox{x, row, x, row});
            box.x_min = std::min(box.x_min, x);
            box.x_max = std::max(box.x_max, x);
            box.row_max = row;  // rows are visited in increasing order; row_min is the first one

            const bool explained = radius > 0 && matches_in_window(pa, b, x, row, radius, options.threshold) &&
                                   matches_in_window(pb, a, x, row, radius, options.threshold);
            set_pixel(result.error_mask, x, row, explained ? kMaskPositionDeviation : kMaskDifferent);
            if (!explained) ++result.unexplained_pixels;
            if (result.first_differing_pixels.size() < static_cast<std::size_t>(options.max_listed_pixels)) {
                DifferingPixel p;
                p.x = x;
                p.row = row;
                std::memcpy(p.a.data(), pa, 4);
                std::memcpy(p.b.data(), pb, 4);
                p.max_difference = max_difference;
                p.explained_by_position = explained;
                result.first_differing_pixels.push_back(p);
            }
        }
    }

    if (result.pixel_count > 0) {
        for (int c = 0; c < 4; ++c) {
            result.mean_abs_difference[c] = static_cast<double>(sum_abs[c]) / static_cast<double>(result.pixel_count);
        }
    }
    if (sum_squared_rgb == 0) {
        result.psnr_rgb_db = std::numeric_limits<double>::infinity();
    } else {
        const double mse = static_cast<double>(sum_squared_rgb) / (3.0 * static_cast<double>(result.pixel_count));
        result.psnr_rgb_db = 10.0 * std::log10(255.0 * 255.0 / mse);
    }

    return result;
}

}  // namespace baryviz
