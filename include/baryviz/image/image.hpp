#pragma once
// In-memory images, in PNG layout: row 0 is the TOP row, pixels are RGBA, four channels a pixel.
//
// Three channel types, one layout:
//  - ImageRGBA8   8-bit channels, 0..255: what PNGs hold and what an RGBA8 target reads back;
//  - ImageRGBA16  16-bit channels, 0..65535: 16-bit PNGs (GPU capture tools write them);
//  - ImageRGBA32F 32-bit float channels: an RGBA32F target, a depth buffer (depth in every
//                 colour channel, alpha 1), PFM files.
// The rasterizer's framebuffer uses OpenGL's window convention (row 0 at the bottom); it is
// converted to this layout once, when an image is read back (see pipeline/framebuffer.hpp).
#include "baryviz/util/default_init_allocator.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace baryviz {

// Largest image a file reader accepts or a writer writes (png.hpp, pfm.hpp): each side at most
// kMaxImageSide pixels and at most kMaxImagePixels pixels in all (1 GiB of RGBA8, 4 GiB of
// RGBA32F). Anything bigger is refused as absurd, before any pixel memory is allocated.
inline constexpr int kMaxImageSide = 32768;
inline constexpr long long kMaxImagePixels = 1LL << 28;

template <class Channel>
struct RgbaImage {
    using channel_type = Channel;
    static constexpr int kChannels = 4;

    int width = 0;
    int height = 0;
    using Pixels = std::vector<Channel, DefaultInitAllocator<Channel>>;
    Pixels pixels;  // width * height * 4 channels, row-major, top row first

    RgbaImage() = default;
    RgbaImage(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 4, Channel{}) {}  // all zero
    // Contents unspecified: for a caller that writes every pixel next (a read-back).
    static RgbaImage uninitialized(int w, int h) {
        RgbaImage image;
        image.width = w;
        image.height = h;
        image.pixels.resize(static_cast<std::size_t>(w) * h * 4);
        return image;
    }

    Channel* at(int x, int row) { return pixels.data() + (static_cast<std::size_t>(row) * width + x) * 4; }
    const Channel* at(int x, int row) const {
        return pixels.data() + (static_cast<std::size_t>(row) * width + x) * 4;
    }
};

using ImageRGBA8 = RgbaImage<std::uint8_t>;
using ImageRGBA16 = RgbaImage<std::uint16_t>;
using ImageRGBA32F = RgbaImage<float>;

}  // namespace baryviz
