#include "baryviz/pipeline/framebuffer.hpp"

#include "baryviz/util/error.hpp"

#include <cmath>
#include <string>

namespace baryviz {

std::uint8_t unorm8_from_float(float c) {
    if (!(c > 0.0f)) return 0;  // also NaN
    if (c >= 1.0f) return 255;
    return static_cast<std::uint8_t>(std::floor(c * 255.0f + 0.5f));
}

Framebuffer::Framebuffer(int width, int height, ColorFormat format)
    : width_(width), height_(height), format_(format) {
    if (width < 1 || height < 1 || width > kMaxFramebufferSide || height > kMaxFramebufferSide ||
        static_cast<long long>(width) * height > kMaxFramebufferPixels) {
        throw InputError("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                         " is out of range (each side 1.." + std::to_string(kMaxFramebufferSide) + ")");
    }
    const std::size_t n = static_cast<std::size_t>(width) * height;
    if (format == ColorFormat::rgba8) {
        color8_.assign(n * 4, 0);
    } else {
        color32f_.assign(n, glm::vec4(0.0f));
    }
    depth_.assign(n, 1.0f);
}

void Framebuffer::clear(const glm::vec4& color, float depth) {
    if (format_ == ColorFormat::rgba8) {
        const std::uint8_t c[4] = {unorm8_from_float(color.r), unorm8_from_float(color.g), unorm8_from_float(color.b),
                                   unorm8_from_float(color.a)};
        for (std::size_t i = 0; i < color8_.size(); i += 4) {
            for (int k = 0; k < 4; ++k) color8_[i + k] = c[k];
        }
    } else {
        std::fill(color32f_.begin(), color32f_.end(), color);
    }
    std::fill(depth_.begin(), depth_.end(), depth);
}

void Framebuffer::write_color(int x, int y, const glm::vec4& color) {
    const std::size_t i = index(x, y);
    if (format_ == ColorFormat::rgba8) {
        std::uint8_t* p = &color8_[i * 4];
        p[0] = unorm8_from_float(color.r);
        p[1] = unorm8_from_float(color.g);
        p[2] = unorm8_from_float(color.b);
        p[3] = unorm8_from_float(color.a);
    } else {
        color32f_[i] = color;
    }
}

glm::vec4 Framebuffer::color(int x, int y) const {
    const std::size_t i = index(x, y);
    if (format_ == ColorFormat::rgba32f) return color32f_[i];
    const std::uint8_t* p = &color8_[i * 4];
    return glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
}

ImageRGBA8 Framebuffer::read_rgba8() const {
    ImageRGBA8 image(width_, height_);
    for (int y = 0; y < height_; ++y) {
        const int row = height_ - 1 - y;
        for (int x = 0; x < width_; ++x) {
            std::uint8_t* out = image.at(x, row);
            if (format_ == ColorFormat::rgba8) {
                const std::uint8_t* p = &color8_[index(x, y) * 4];
                for (int k = 0; k < 4; ++k) out[k] = p[k];
            } else {
                const glm::vec4& c = color32f_[index(x, y)];
                out[0] = unorm8_from_float(c.r);
                out[1] = unorm8_from_float(c.g);
                out[2] = unorm8_from_float(c.b);
                out[3] = unorm8_from_float(c.a);
            }
        }
    }
    return image;
}

std::vector<glm::vec4> Framebuffer::read_float() const {
    std::vector<glm::vec4> out(static_cast<std::size_t>(width_) * height_);
    for (int y = 0; y < height_; ++y) {
        const int row = height_ - 1 - y;
        for (int x = 0; x < width_; ++x) out[static_cast<std::size_t>(row) * width_ + x] = color(x, y);
    }
    return out;
}

}  // namespace baryviz
