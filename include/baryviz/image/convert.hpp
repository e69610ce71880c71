#pragma once
// Conversions between the channel types of image.hpp, for display and for writing a float image
// to a PNG. Every conversion is integer or single-precision arithmetic with no libm call, so it
// gives the same bytes on every machine.
#include "baryviz/image/image.hpp"

#include <variant>

namespace baryviz {

// Any image a file can hold (image_file.hpp).
using AnyImage = std::variant<ImageRGBA8, ImageRGBA16, ImageRGBA32F>;

// The image at 8 bits a channel:
//   ImageRGBA8    copied;
//   ImageRGBA16   (v * 255 + 32767) / 65535 in integers: the nearest 8-bit value (there are no ties)
//                 (v * 257 goes back to v exactly);
//   ImageRGBA32F  clamped to [0, 1] (NaN becomes 0), then static_cast<int>(v * 255.0f + 0.5f):
//                 OpenGL's unorm8 rule, the same as an RGBA8 target stores
//                 (pipeline/framebuffer.hpp's unorm8_from_float).
// Limits: float channels keep only 256 levels; values outside [0, 1] (HDR colour, depth beyond
// the far plane) are clipped, not tone-mapped.
ImageRGBA8 to_rgba8(const AnyImage& image);

// A float image at 16 bits a channel: clamped to [0, 1] (NaN becomes 0), then
// static_cast<int>(v * 65535.0f + 0.5f).
// Limits: 65536 levels, so floats closer than 1/65535 merge (a depth buffer's 24-bit precision is
// not kept; write a PFM for that); values outside [0, 1] are clipped.
ImageRGBA16 to_rgba16(const ImageRGBA32F& image);

// An 8-bit image as floats, v / 255 (exact inverse of to_rgba8 for these values).
ImageRGBA32F to_rgba32f(const ImageRGBA8& image);

// The channel of one conversion, for callers converting a pixel at a time.
inline std::uint8_t unorm8_from_unorm16(std::uint16_t v) {
    return static_cast<std::uint8_t>((static_cast<unsigned>(v) * 255u + 32767u) / 65535u);
}
inline std::uint8_t unorm8_from_float_channel(float v) {
    if (!(v > 0.0f)) return 0;  // also NaN
    if (v >= 1.0f) return 255;
    return static_cast<std::uint8_t>(static_cast<int>(v * 255.0f + 0.5f));
}
inline std::uint16_t unorm16_from_float_channel(float v) {
    if (!(v > 0.0f)) return 0;  // also NaN
    if (v >= 1.0f) return 65535;
    return static_cast<std::uint16_t>(static_cast<int>(v * 65535.0f + 0.5f));
}

}  // namespace baryviz
