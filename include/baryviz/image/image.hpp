#pragma once
// In-memory images, in PNG layout: row 0 is the TOP row, pixels are RGBA, 8 bits a channel.
//
// The rasterizer's framebuffer uses OpenGL's window convention (row 0 at the bottom); it is
// converted to this layout once, when an image is read back (see pipeline/framebuffer.hpp).
#include "baryviz/util/default_init_allocator.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace baryviz {

struct ImageRGBA8 {
    int width = 0;
    int height = 0;
    using Pixels = std::vector<std::uint8_t, DefaultInitAllocator<std::uint8_t>>;
    Pixels pixels;  // width * height * 4 bytes, row-major, top row first

    ImageRGBA8() = default;
    ImageRGBA8(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 4, 0) {}  // all zero
    // Contents unspecified: for a caller that writes every pixel next (a read-back).
    static ImageRGBA8 uninitialized(int w, int h) {
        ImageRGBA8 image;
        image.width = w;
        image.height = h;
        image.pixels.resize(static_cast<std::size_t>(w) * h * 4);
        return image;
    }

    std::uint8_t* at(int x, int row) { return pixels.data() + (static_cast<std::size_t>(row) * width + x) * 4; }
    const std::uint8_t* at(int x, int row) const {
        return pixels.data() + (static_cast<std::size_t>(row) * width + x) * 4;
    }
};

}  // namespace baryviz
