#pragma once
// Colour target formats and the storage of one colour target (one `layout(location = i)` draw
// buffer of a Framebuffer, framebuffer.hpp), with the conversions GL applies when a fragment's
// colour is written to it and when it is read back.
//
// Formats (GL 4.6 table 8.12's sized internal formats; the names are GL's without GL_):
//   rgba8, rg8, r8   unsigned normalized, 8 bits a channel: written with the unorm rule
//                    (GL 4.6 §2.3.5.2, unorm8_from_float: clamp to [0, 1], ×255, round half up),
//                    read as k / 255;
//   rgba32f, rg32f, r32f   32-bit float: stored as written, NaN, infinities and values outside
//                    [0, 1] included;
//   rgba16f          16-bit float (GL 4.6 §2.3.4.2's format: 1 sign, 5 exponent, 10 mantissa
//                    bits, with denormals): written rounded to the NEAREST half, ties to the one
//                    with an even mantissa (IEEE 754's default rounding, what F16C's VCVTPS2PH
//                    does with rounding mode 0) -- half_from_float; above the largest half, 65504,
//                    values round to infinity from 65520 on (the tie between 65504 and 2^16
//                    goes to the even 2^16, which is infinity), NaN stays a quiet NaN; read exactly;
//   rgba32ui, r32ui  unsigned integer: a shader writes them through a glm::uvec4 output
//                    (shader.hpp, FragmentOutputs); stored as written, never blended or converted.
// A format with fewer than four channels keeps the ones it has; reading it as RGBA gives the
// missing ones as GL does (GL 4.6 §8.4.4.2's conversion to RGBA): red, green and blue 0, alpha 1.
//
// Does NOT: blend (fragment_ops.hpp), resolve or lay out images (framebuffer.hpp), nor store
// signed integer, sRGB, packed (RGB10_A2, R11F_G11F_B10F) or compressed formats.
#include "baryviz/pipeline/render_state.hpp"
#include "baryviz/util/default_init_allocator.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include <glm/vec4.hpp>

namespace baryviz {

// The first two keep their values (rgba8 = 0, rgba32f = 1) from when they were the only ones.
enum class ColorFormat : std::uint8_t { rgba8, rgba32f, r8, rg8, r32f, rg32f, rgba16f, r32ui, rgba32ui };

// The number of channels a format stores (1, 2 or 4).
constexpr int channel_count(ColorFormat f) {
    switch (f) {
        case ColorFormat::r8:
        case ColorFormat::r32f:
        case ColorFormat::r32ui: return 1;
        case ColorFormat::rg8:
        case ColorFormat::rg32f: return 2;
        default: return 4;
    }
}
// Unsigned integer formats (written through uvec4 outputs, never blended).
constexpr bool is_integer_format(ColorFormat f) { return f == ColorFormat::r32ui || f == ColorFormat::rgba32ui; }
// Unsigned normalized 8-bit formats (blended with clamped operands, resolved in integers).
constexpr bool is_unorm8_format(ColorFormat f) {
    return f == ColorFormat::rgba8 || f == ColorFormat::rg8 || f == ColorFormat::r8;
}
// "rgba8", "r32ui", ...: GL's name without GL_, lower case.
std::string_view color_format_name(ColorFormat f);

// OpenGL's float -> unorm8 conversion for one channel: clamp, ×255, round half up (the
// truncation of c·255 + 0.5 for positive values is its floor).
inline std::uint8_t unorm8_from_float(float c) {
    if (!(c > 0.0f)) return 0;  // also NaN
    if (c >= 1.0f) return 255;
    return static_cast<std::uint8_t>(static_cast<int>(c * 255.0f + 0.5f));
}

// The nearest 16-bit float to f, ties to even (the header comment); exact on every platform
// (integer arithmetic on f's bits). GLM's packHalf1x16 is not used: it rounds ties away from zero.
std::uint16_t half_from_float(float f);
// The value of half h, exactly (every half is a float).
float float_from_half(std::uint16_t h);

// The storage of one colour target: width × height × samples elements of one format, in the
// Framebuffer's layout (sample planes of rows, row 0 at the bottom); element i is the pixel or
// sample the Framebuffer's index gives.
class ColorTarget {
public:
    ColorTarget() = default;
    // Allocates `elements` elements (not written: fill() them).
    void allocate(ColorFormat format, std::size_t elements);
    void release();  // frees the memory (a framebuffer whose colour buffer was taken)

    ColorFormat format() const { return format_; }
    std::size_t size() const { return size_; }
    bool allocated() const { return size_ != 0; }

    // The fast paths' direct access (an rgba8 / rgba32f target only).
    std::uint8_t* rgba8(std::size_t i) { return &u8_[i * 4]; }
    const std::uint8_t* rgba8(std::size_t i) const { return &u8_[i * 4]; }
    glm::vec4& rgba32f(std::size_t i) { return v4_[i]; }
    const glm::vec4& rgba32f(std::size_t i) const { return v4_[i]; }

    // A float or unorm target's element as RGBA floats (unorm: k / 255.0f; half: exactly;
    // missing channels 0, 0, 0, 1). An integer target's as its values converted to float.
    glm::vec4 load(std::size_t i) const;
    // Writes the channels of `v` that the format has and `mask` enables, converted (a float or
    // unorm target only).
    void store(std::size_t i, const glm::vec4& v, const ColorMask& mask);
    // An integer target's element (missing channels 0, 0, 0, 1) and its masked write.
    glm::uvec4 load_uint(std::size_t i) const;
    void store_uint(std::size_t i, const glm::uvec4& v, const ColorMask& mask);

    // Elements [begin, end) set to `v` (float and unorm targets; integer targets get `u`).
    void fill(std::size_t begin, std::size_t end, const glm::vec4& v, const glm::uvec4& u);

    // The rgba8 bytes, moved out (Framebuffer::take_rgba8).
    std::vector<std::uint8_t, DefaultInitAllocator<std::uint8_t>> take_bytes();

private:
    template <class T>
    using Buffer = std::vector<T, DefaultInitAllocator<T>>;
    ColorFormat format_ = ColorFormat::rgba8;
    std::size_t size_ = 0;
    Buffer<std::uint8_t> u8_;     // rgba8, rg8, r8: channel_count bytes an element
    Buffer<glm::vec4> v4_;        // rgba32f
    Buffer<float> f32_;           // rg32f, r32f
    Buffer<std::uint16_t> f16_;   // rgba16f: 4 halves an element
    Buffer<std::uint32_t> u32_;   // rgba32ui, r32ui
};

}  // namespace baryviz
