#include "baryviz/pipeline/color_target.hpp"

#include <algorithm>
#include <bit>

namespace baryviz {

std::string_view color_format_name(ColorFormat f) {
    switch (f) {
        case ColorFormat::rgba8: return "rgba8";
        case ColorFormat::rgba32f: return "rgba32f";
        case ColorFormat::r8: return "r8";
        case ColorFormat::rg8: return "rg8";
        case ColorFormat::r32f: return "r32f";
        case ColorFormat::rg32f: return "rg32f";
        case ColorFormat::rgba16f: return "rgba16f";
        case ColorFormat::r32ui: return "r32ui";
        case ColorFormat::rgba32ui: return "rgba32ui";
    }
    return "?";
}

std::uint16_t half_from_float(float f) {
    const std::uint32_t x = std::bit_cast<std::uint32_t>(f);
    const std::uint32_t sign = (x >> 16) & 0x8000u;
    const std::uint32_t ax = x & 0x7FFFFFFFu;
    if (ax >= 0x7F800000u) {  // infinity, or NaN: quiet, with the payload's top bits
        if (ax == 0x7F800000u) return static_cast<std::uint16_t>(sign | 0x7C00u);
        return static_cast<std::uint16_t>(sign | 0x7E00u | ((ax >> 13) & 0x03FFu));
    }
    if (ax >= 0x477FF000u) return static_cast<std::uint16_t>(sign | 0x7C00u);  // >= 65520: infinity
    // Rounds q (the kept bits) by the dropped bits r of `shift` bits: to nearest, ties to even.
    const auto round = [](std::uint32_t q, std::uint32_t r, int shift) {
        const std::uint32_t half = 1u << (shift - 1);
        return (r > half || (r == half && (q & 1u))) ? q + 1u : q;
    };
    if (ax >= 0x38800000u) {  // a normal half, 2^-14 and above: rebias the exponent (127 - 15)
        const std::uint32_t t = ax - (112u << 23);
        return static_cast<std::uint16_t>(sign | round(t >> 13, t & 0x1FFFu, 13));  // a carry lands in the exponent
    }
    if (ax < 0x00800000u) return static_cast<std::uint16_t>(sign);  // a float denormal or zero: below 2^-25
    // A half denormal, k · 2^-24: f = m · 2^(e - 23) with m the 24-bit significand, so k = m · 2^(e + 1)
    // with e from -25 to -15, a right shift by 14 to 24 (2^-25 exactly is the tie 0 / 2^-24: 0).
    const int e = static_cast<int>(ax >> 23) - 127;
    const std::uint32_t m = (ax & 0x007FFFFFu) | 0x00800000u;
    const int shift = -(e + 1);
    if (shift > 24) return static_cast<std::uint16_t>(sign);  // below 2^-25
    const std::uint32_t q = shift == 24 ? 0u : m >> shift;
    const std::uint32_t r = m & ((1u << shift) - 1u);
    return static_cast<std::uint16_t>(sign | round(q, r, shift));  // 1024 is the smallest normal: right
}

float float_from_half(std::uint16_t h) {
    const std::uint32_t sign = static_cast<std::uint32_t>(h & 0x8000u) << 16;
    const std::uint32_t e = (h >> 10) & 0x1Fu, m = h & 0x03FFu;
    if (e == 0x1Fu) return std::bit_cast<float>(sign | 0x7F800000u | (m << 13));  // infinity, NaN
    if (e != 0) return std::bit_cast<float>(sign | ((e + 112u) << 23) | (m << 13));
    // Zero or a denormal, m · 2^-24: exact in float.
    const float v = static_cast<float>(m) * 0x1p-24f;
    return sign ? -v : v;
}

void ColorTarget::allocate(ColorFormat format, std::size_t elements) {
    release();
    format_ = format;
    size_ = elements;
    const std::size_t n = elements * static_cast<std::size_t>(channel_count(format));
    switch (format) {
        case ColorFormat::rgba8:
        case ColorFormat::rg8:
        case ColorFormat::r8: u8_.resize(n); break;
        case ColorFormat::rgba32f: v4_.resize(elements); break;
        case ColorFormat::rg32f:
        case ColorFormat::r32f: f32_.resize(n); break;
        case ColorFormat::rgba16f: f16_.resize(n); break;
        case ColorFormat::rgba32ui:
        case ColorFormat::r32ui: u32_.resize(n); break;
    }
}

void ColorTarget::release() {
    u8_ = {};
    v4_ = {};
    f32_ = {};
    f16_ = {};
    u32_ = {};
    size_ = 0;
}

std::vector<std::uint8_t, DefaultInitAllocator<std::uint8_t>> ColorTarget::take_bytes() {
    auto bytes = std::move(u8_);
    release();
    return bytes;
}

glm::vec4 ColorTarget::load(std::size_t i) const {
    const int n = channel_count(format_);
    glm::vec4 v(0.0f, 0.0f, 0.0f, 1.0f);
    switch (format_) {
        case ColorFormat::rgba32f: return v4_[i];
        case ColorFormat::rgba8:
        case ColorFormat::rg8:
        case ColorFormat::r8:
            for (int c = 0; c < n; ++c) v[c] = static_cast<float>(u8_[i * n + c]) / 255.0f;
            return v;
        case ColorFormat::rg32f:
        case ColorFormat::r32f:
            for (int c = 0; c < n; ++c) v[c] = f32_[i * n + c];
            return v;
        case ColorFormat::rgba16f:
            for (int c = 0; c < 4; ++c) v[c] = float_from_half(f16_[i * 4 + c]);
            return v;
        case ColorFormat::rgba32ui:
        case ColorFormat::r32ui: {
            const glm::uvec4 u = load_uint(i);
            return glm::vec4(static_cast<float>(u.r), static_cast<float>(u.g), static_cast<float>(u.b), static_cast<float>(u.a));
        }
    }
    return v;
}

void ColorTarget::store(std::size_t i, const glm::vec4& v, const ColorMask& mask) {
    const bool on[4] = {mask.r, mask.g, mask.b, mask.a};
    const int n = channel_count(format_);
    switch (format_) {
        case ColorFormat::rgba32f:
            for (int c = 0; c < 4; ++c) {
                if (on[c]) v4_[i][c] = v[c];
            }
            return;
        case ColorFormat::rgba8:
        case ColorFormat::rg8:
        case ColorFormat::r8:
            for (int c = 0; c < n; ++c) {
                if (on[c]) u8_[i * n + c] = unorm8_from_float(v[c]);
            }
            return;
        case ColorFormat::rg32f:
        case ColorFormat::r32f:
            for (int c = 0; c < n; ++c) {
                if (on[c]) f32_[i * n + c] = v[c];
            }
            return;
        case ColorFormat::rgba16f:
            for (int c = 0; c < 4; ++c) {
                if (on[c]) f16_[i * 4 + c] = half_from_float(v[c]);
            }
            return;
        case ColorFormat::rgba32ui:
        case ColorFormat::r32ui: return;  // not a float target: the caller checks the output type
    }
}

glm::uvec4 ColorTarget::load_uint(std::size_t i) const {
    if (format_ == ColorFormat::rgba32ui) return glm::uvec4(u32_[i * 4], u32_[i * 4 + 1], u32_[i * 4 + 2], u32_[i * 4 + 3]);
    if (format_ == ColorFormat::r32ui) return glm::uvec4(u32_[i], 0u, 0u, 1u);
    return glm::uvec4(0u, 0u, 0u, 1u);
}

void ColorTarget::store_uint(std::size_t i, const glm::uvec4& v, const ColorMask& mask) {
    if (format_ == ColorFormat::rgba32ui) {
        const bool on[4] = {mask.r, mask.g, mask.b, mask.a};
        for (int c = 0; c < 4; ++c) {
            if (on[c]) u32_[i * 4 + c] = v[c];
        }
    } else if (format_ == ColorFormat::r32ui) {
        if (mask.r) u32_[i] = v.r;
    }
}

void ColorTarget::fill(std::size_t begin, std::size_t end, const glm::vec4& v, const glm::uvec4& u) {
    const int n = channel_count(format_);
    switch (format_) {
        case ColorFormat::rgba8:
        case ColorFormat::rg8:
        case ColorFormat::r8: {
            // A local copy: byte stores may alias anything, so a member array would be reloaded
            // for every element.
            std::uint8_t pixel[4] = {unorm8_from_float(v.r), unorm8_from_float(v.g), unorm8_from_float(v.b),
                                     unorm8_from_float(v.a)};
            std::uint8_t* p = u8_.data() + begin * n;
            if (n == 4) {
                for (std::size_t i = begin; i < end; ++i, p += 4) std::memcpy(p, pixel, 4);
            } else {
                for (std::size_t i = begin; i < end; ++i, p += n) std::memcpy(p, pixel, static_cast<std::size_t>(n));
            }
            return;
        }
        case ColorFormat::rgba32f: std::fill(v4_.begin() + begin, v4_.begin() + end, v); return;
        case ColorFormat::rg32f:
        case ColorFormat::r32f:
            for (std::size_t i = begin; i < end; ++i) {
                for (int c = 0; c < n; ++c) f32_[i * n + c] = v[c];
            }
            return;
        case ColorFormat::rgba16f: {
            const std::uint16_t h[4] = {half_from_float(v.r), half_from_float(v.g), half_from_float(v.b), half_from_float(v.a)};
            for (std::size_t i = begin; i < end; ++i) std::memcpy(&f16_[i * 4], h, sizeof h);
            return;
        }
        case ColorFormat::rgba32ui:
        case ColorFormat::r32ui:
            for (std::size_t i = begin; i < end; ++i) {
                for (int c = 0; c < n; ++c) u32_[i * n + c] = u[c];
            }
            return;
    }
}

}  // namespace baryviz
