#pragma once
// How far an OpenGL image may be from the reference image of the same scene, per mode: the
// defaults of `baryviz verify` and of the gl tests, measured on Mesa's llvmpipe against the CPU
// reference over every built-in shape, 128² to 512², and the overlay and data variants
// (the numbers and their reasons: README.md, "Measured differences and tolerances").
//
// A comparison (image/compare.hpp) with threshold T and position tolerance P leaves some
// pixels unexplained. The GL image is within tolerance when there are at most
//     allowed = floor(outliers_per_100px · (width + height) / 100)
// of them. The allowance grows with the image's side, not its area, because the pixels that
// legitimately differ by more than rounding lie along curves: silhouettes (where a front and a
// back face meet at equal depth, where slivers stress the GPU's float interpolation, and where
// two-sided lighting flips the normal) and the discontinuities of the modes themselves (region
// borders and triple points, listing 1's ties, the no-data threshold).
#include "baryviz/image/compare.hpp"

#include <cstdint>
#include <string_view>

namespace baryviz::gl {

struct Tolerance {
    int threshold = 0;                // T: per-channel difference counted as equal (compare.hpp)
    int position_tolerance = 0;       // P: pixels an edge may move (compare.hpp)
    double outliers_per_100px = 0.0;  // unexplained pixels allowed per 100 pixels of width + height
    std::string_view reason;          // one line: what the differences come from
};

// The measured default of a mode (vis::RenderMode::name); a strict one (T 0, P 0, no outliers)
// for a name it does not know.
Tolerance default_tolerance(std::string_view mode);

// floor(outliers_per_100px · (width + height) / 100).
std::uint64_t allowed_outliers(const Tolerance& tolerance, int width, int height);

struct Verdict {
    CompareResult comparison;    // with the tolerance's T and P
    std::uint64_t allowed = 0;   // allowed_outliers for the image's size
    bool within() const { return comparison.unexplained_pixels <= allowed; }
};

// Compares `reference` (the CPU image) with `gl`. Throws InputError when the sizes differ.
Verdict judge(const ImageRGBA8& reference, const ImageRGBA8& gl, const Tolerance& tolerance);

}  // namespace baryviz::gl
