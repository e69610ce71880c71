#pragma once
// In-memory images, in PNG layout: row 0 is the TOP row, pixels are RGBA, 8 bits a channel.
//
// The rasterizer's framebuffer uses OpenGL's window convention (row 0 at the bottom); it is
// converted to this layout once, when an image is read back (see pipeline/framebuffer.hpp).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace baryviz {

struct ImageRGBA8 {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;  // width * height * 4 bytes, row-major, top row first

    ImageRGBA8() = default;
    ImageRGBA8(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * h * 4, 0) {}

    std::uint8_t* at(int x, int row) { return pixels.data() + (static_cast<std::size_t>(row) * width + x) * 4; }
    const std::uint8_t* at(int x, int row) const {
        return pixels.data() + (static_cast<std::size_t>(row) * width + x) * 4;
    }
};

}  // namespace baryviz
