#pragma once
// Render targets: one colour buffer (RGBA8 or RGBA32F) and a 32-bit float depth buffer.
//
// Storage follows OpenGL: row 0 is the BOTTOM row (window y = 0). `read_rgba8` returns the
// image in PNG layout (row 0 at the top), as glReadPixels followed by a vertical flip would.
//
// RGBA8 conversion is OpenGL's unsigned-normalized rule (GL 4.6 §2.3.5.2): each channel is
// clamped to [0, 1], multiplied by 255 and rounded to the nearest integer (NaN becomes 0).
#include "baryviz/image/image.hpp"

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

namespace baryviz {

enum class ColorFormat : std::uint8_t { rgba8, rgba32f };

// Largest accepted side and pixel count (a 16384² float target is 4 GiB).
inline constexpr int kMaxFramebufferSide = 16384;
inline constexpr long long kMaxFramebufferPixels = 16384LL * 16384LL;

class Framebuffer {
public:
    // Throws InputError for a side outside [1, kMaxFramebufferSide].
    Framebuffer(int width, int height, ColorFormat format = ColorFormat::rgba8);

    int width() const { return width_; }
    int height() const { return height_; }
    ColorFormat format() const { return format_; }

    void clear(const glm::vec4& color, float depth = 1.0f);

    float depth(int x, int y) const { return depth_[index(x, y)]; }
    void set_depth(int x, int y, float d) { depth_[index(x, y)] = d; }

    void write_color(int x, int y, const glm::vec4& color);
    glm::vec4 color(int x, int y) const;  // the stored value (RGBA8 as value / 255)

    ImageRGBA8 read_rgba8() const;            // PNG layout: row 0 at the top
    std::vector<glm::vec4> read_float() const;  // PNG layout; raw values of an RGBA32F target

private:
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }

    int width_, height_;
    ColorFormat format_;
    std::vector<std::uint8_t> color8_;   // rgba8: 4 bytes a pixel
    std::vector<glm::vec4> color32f_;    // rgba32f
    std::vector<float> depth_;
};

// OpenGL's float -> unorm8 conversion for one channel.
std::uint8_t unorm8_from_float(float c);

}  // namespace baryviz
