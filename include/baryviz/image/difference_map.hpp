#pragma once
// What a comparison (compare.hpp) found at each pixel, kept so that a picture of it can be drawn
// (diff_image.hpp) and a tool can look at single pixels without comparing again.
//
// The magnitude of a pixel's difference is its largest channel difference, counted in the
// histogram's buckets: powers of two of the channel's levels for 8- and 16-bit images
// ((0,1], (1,2], (2,4], ..., up to 255 or 65535), decades of the absolute difference for float
// images ((0,1e-7], (1e-7,1e-6], ..., (0.1,1], (1,inf]), NaN against a number in the last one.
#include <cstdint>
#include <string>
#include <vector>

namespace baryviz {

// How a pixel came out of the comparison, from best to worst.
enum class PixelClass : std::uint8_t {
    equal,                  // every channel identical
    within_threshold,       // some channel differs, none by more than the threshold
    explained_by_position,  // beyond the threshold, but explained by the position tolerance
    unexplained,            // beyond the threshold and not explained: what a verdict counts
};

// A half-open range (low, high] of per-pixel difference magnitudes.
struct DifferenceBucket {
    double low = 0.0;
    double high = 0.0;
};

struct DifferenceMap {
    int width = 0;
    int height = 0;
    std::vector<PixelClass> classes;       // width * height, top row first
    std::vector<std::uint8_t> magnitudes;  // per pixel: 0 no difference, k >= 1 in buckets[k - 1]
    std::vector<DifferenceBucket> buckets; // increasing, adjacent
    std::string unit;                      // what the buckets count: "levels of 255", "levels of 65535", "absolute"

    PixelClass pixel_class(int x, int row) const { return classes[static_cast<std::size_t>(row) * width + x]; }
    int magnitude(int x, int row) const { return magnitudes[static_cast<std::size_t>(row) * width + x]; }
};

}  // namespace baryviz
