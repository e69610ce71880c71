#pragma once
// Fragment operations: the fixed-function tests and writes around the fragment shader (GL 4.6
// §14.9 early per-fragment tests, §17.3 per-fragment operations; the Khronos CTS reference
// renderer's rrFragmentOperations), one fragment at a time.
//
// Does:
//   * the early fragment tests, before the shader: today the depth test alone (glDepthFunc's
//     eight functions; the scissor test is not here: it is folded into the tile grid, bin.hpp);
//   * the writes of a fragment the shader kept: depth (when the test and depth writes are on),
//     then colour -- blended with the destination when blending is on, masked per channel --
//     converted to the target's format (framebuffer.hpp).
// Does NOT:
//   * compute coverage or a fragment's depth (tile_raster.hpp: it passes the window depth in);
//   * run the shader, or know about quads and helper lanes: a helper lane never gets here;
//   * stencil or multisampling: not implemented. They belong here, in GL's order: the stencil
//     test before the depth test in early_tests; a sample mask and a depth per sample would join
//     FragmentSite, the facing (for two-sided stencil) too. A caution for whoever adds them:
//     stencil operations WRITE, also for fragments that fail (sfail, zfail), but
//     under GL's default late-test rules a fragment the shader discards writes nothing -- so
//     stencil updates must wait for the shader's verdict (in write, or a new step for failed
//     fragments), and a failed fragment whose update is not KEEP must still be shaded when the
//     shader may discard. early_tests is not const for that reason.
//
// Why the depth test is always early: the fragment shaders of this pipeline cannot write depth,
// so testing before the shader gives the same pixels as GL's late test (nothing is written in
// between), and an occluded fragment is never shaded.
//
// The colour write is chosen once per draw (ColorWrite): the plain store of the shader's colour
// at the defaults -- the same single test per fragment as the format test it replaces, so the
// default state pays nothing for blending -- or, for any other BlendState, a read-modify-write
// that reads the destination's bytes directly (Framebuffer::rgba8_at, a 256-entry k/255 table),
// blends when blending is on and merges by the write mask.
//
// Blending, what GL specifies (GL 4.6 §17.3.6): for a fixed-point (unorm) target the source
// colour, the destination, the constant and the factors are clamped to [0, 1] before the
// equation, and the result is converted with the unorm rule; for a floating-point target nothing
// is clamped. GL leaves the precision to the implementation ("as if" in float, but a unorm8 target
// may blend in fixed point), so GPUs differ in the last bit.
//
// Blending, what the reference does (blend_rgba, the same for every fragment and thread):
//   * S = the shader's colour (clamped to [0, 1] for RGBA8), D = the stored colour (RGBA8: the
//     stored byte k as k / 255.0f, the same value Framebuffer::color returns, read from a table;
//     RGBA32F: as stored), C = blend_constant (clamped for RGBA8);
//   * per channel, in float: the factors s, d (table 17.2; "1 − x" is 1.0f − x), then the two
//     products S·s and D·d, each rounded, then the equation: S·s + D·d, S·s − D·d, D·d − S·s, or
//     min/max of S and D (min: S < D ? S : D; max: S > D ? S : D) -- no fused multiply-add (the
//     project builds with -ffp-contract=off);
//   * RGBA8: the result clamped to [0, 1] and converted with unorm8x4_from_float, the colour
//     write's own rule; RGBA32F: stored unclamped;
//   * then the write mask: channels it leaves out keep their stored value, bit for bit.
//
// Blending, what llvmpipe does (Mesa 22.3.6, LLVM 15; measured by
// tests/gl/test_state_vs_reference.cpp over every equation, all 15 × 15 factor pairs for ADD,
// SUBTRACT and REVERSE_SUBTRACT, separate RGB/alpha state and write masks, random sources in and
// outside [0, 1]): for an RGBA8 target it converts the source to unorm8 first and blends in 8-bit
// fixed point (each product x·y/255 rounded to an integer, saturating sums). The two differ by
// rounding only: MIN and MAX 0; factor groups ONE, ZERO and ONE_MINUS_DST_ALPHA at most 1; every
// other factor, and so ADD, SUBTRACT and REVERSE_SUBTRACT, at most 2 of 255 per channel (both
// products rounded the other way); about 40% of blended pixels differ by 1 somewhere. So the GL
// tests allow 2 on blended pixels. Scissor, the eight depth functions, the depth mask, the write
// masks with blending off and polygon offset of coplanar triangles are exact (0).
//
// Cost at the defaults (callgrind, 1 thread, phong icosphere:2 at 1024²): +0.3% instructions. The
// colour write choice replaces the format test the plain write made; the depth test checks LESS
// first, then the switch.
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/pipeline/render_state.hpp"

#include <array>
#include <cstdint>
#include <cstring>

#include <glm/vec4.hpp>

namespace baryviz::detail {

// z OP stored for glDepthFunc's function `test` (`off`: passes).
inline bool depth_passes(DepthTest test, float z, float stored) {
    switch (test) {
        case DepthTest::less: return z < stored;
        case DepthTest::less_equal: return z <= stored;
        case DepthTest::always:
        case DepthTest::off: return true;
        case DepthTest::never: return false;
        case DepthTest::equal: return z == stored;
        case DepthTest::greater: return z > stored;
        case DepthTest::not_equal: return z != stored;
        case DepthTest::greater_equal: return z >= stored;
    }
    return false;
}

// The stored unorm8 value k as a float, k / 255.0f (exactly Framebuffer::color's value).
inline constexpr std::array<float, 256> kUnorm8ToFloat = [] {
    std::array<float, 256> t{};
    for (int k = 0; k < 256; ++k) t[k] = static_cast<float>(k) / 255.0f;
    return t;
}();

inline float clamp01(float v) {
    // NaN becomes 0, as in the unorm conversion.
    return v > 0.0f ? (v < 1.0f ? v : 1.0f) : 0.0f;
}

// One blend factor for channel `c` (0-2: RGB, 3: alpha) of source s, destination d, constant k.
inline float blend_factor(BlendFactor f, int c, const glm::vec4& s, const glm::vec4& d, const glm::vec4& k) {
    const bool alpha = c == 3;
    switch (f) {
        case BlendFactor::zero: return 0.0f;
        case BlendFactor::one: return 1.0f;
        case BlendFactor::src_color: return s[c];
        case BlendFactor::one_minus_src_color: return 1.0f - s[c];
        case BlendFactor::dst_color: return d[c];
        case BlendFactor::one_minus_dst_color: return 1.0f - d[c];
        case BlendFactor::src_alpha: return s.a;
        case BlendFactor::one_minus_src_alpha: return 1.0f - s.a;
        case BlendFactor::dst_alpha: return d.a;
        case BlendFactor::one_minus_dst_alpha: return 1.0f - d.a;
        case BlendFactor::constant_color: return k[c];
        case BlendFactor::one_minus_constant_color: return 1.0f - k[c];
        case BlendFactor::constant_alpha: return k.a;
        case BlendFactor::one_minus_constant_alpha: return 1.0f - k.a;
        case BlendFactor::src_alpha_saturate: {
            if (alpha) return 1.0f;
            const float one_minus_da = 1.0f - d.a;
            return s.a < one_minus_da ? s.a : one_minus_da;
        }
    }
    return 0.0f;
}

inline float blend_equation(BlendEquation e, float s, float sf, float d, float df) {
    switch (e) {
        case BlendEquation::add: {
            const float a = s * sf, b = d * df;
            return a + b;
        }
        case BlendEquation::subtract: {
            const float a = s * sf, b = d * df;
            return a - b;
        }
        case BlendEquation::reverse_subtract: {
            const float a = s * sf, b = d * df;
            return b - a;
        }
        case BlendEquation::min: return s < d ? s : d;
        case BlendEquation::max: return s > d ? s : d;
    }
    return 0.0f;
}

// The blended colour of source s over destination d with constant k (see the notes above). For
// a unorm target (`unorm`) s and k are clamped here, d is in [0, 1] already, and the caller
// clamps the result in its conversion; for a float target nothing is clamped.
inline glm::vec4 blend_rgba(const BlendState& b, glm::vec4 s, const glm::vec4& d, glm::vec4 k, bool unorm) {
    if (unorm) {
        for (int c = 0; c < 4; ++c) {
            s[c] = clamp01(s[c]);
            k[c] = clamp01(k[c]);
        }
    }
    glm::vec4 out;
    for (int c = 0; c < 4; ++c) {
        const bool alpha = c == 3;
        const BlendFactor sf = alpha ? b.src_alpha : b.src_rgb, df = alpha ? b.dst_alpha : b.dst_rgb;
        out[c] = blend_equation(alpha ? b.equation_alpha : b.equation_rgb, s[c], blend_factor(sf, c, s, d, k), d[c],
                                blend_factor(df, c, s, d, k));
    }
    return out;
}

// What the fragment operations see of a fragment: its pixel and its window depth, in [0, 1].
struct FragmentSite {
    int x, y;
    float z;
};

// How a kept fragment's colour is written, decided once per draw (FragmentOps' constructor):
// rgba8 / rgba32f: the shader's colour replaces the stored one in every channel (blending off,
// every channel written: the default); blend: read-modify-write -- blending when it is on, then
// the write mask. The choice replaces the format test the plain write always made, so the
// default state pays no extra branch per fragment, and there is one instantiation of the raster
// stage per shader (a second one, a template parameter per colour path, made GCC stop inlining
// the phong shader into shade_quad: +2.1% instructions at the defaults, measured).
enum class ColorWrite : std::uint8_t { rgba8, rgba32f, blend };

inline ColorWrite color_write(const RenderState& state, ColorFormat format) {
    if (state.blend.enabled || !state.blend.write_mask.all()) return ColorWrite::blend;
    return format == ColorFormat::rgba8 ? ColorWrite::rgba8 : ColorWrite::rgba32f;
}

// The fragment operations of one draw on one framebuffer. One per raster task (a tile): it
// keeps the state it needs by value (one load, not two, after each colour store, which the
// compiler must assume can alias anything).
class FragmentOps {
public:
    FragmentOps(Framebuffer& fb, const RenderState& state)
        : fb_(fb),
          depth_test_(state.depth_test),
          depth_write_(state.depth_test != DepthTest::off && state.depth_write),
          color_write_(color_write(state, fb.format())),
          blend_(state.blend),
          constant_(state.blend_constant) {
        const ColorMask& m = state.blend.write_mask;
        const std::uint8_t bytes[4] = {static_cast<std::uint8_t>(m.r ? 0xFF : 0), static_cast<std::uint8_t>(m.g ? 0xFF : 0),
                                       static_cast<std::uint8_t>(m.b ? 0xFF : 0), static_cast<std::uint8_t>(m.a ? 0xFF : 0)};
        std::memcpy(&mask8_, bytes, 4);
    }

    // Whether any test runs before the shader; when not, every covered fragment passes and
    // tile_raster need not compute depth before interpolating.
    bool early_tests_enabled() const { return depth_test_ != DepthTest::off; }

    // The early tests of one covered fragment (only called when early_tests_enabled()).
    bool early_tests(const FragmentSite& s) {
        const float stored = fb_.depth(s.x, s.y);
        if (depth_test_ == DepthTest::less) [[likely]] return s.z < stored;  // the default, first
        return depth_passes(depth_test_, s.z, stored);
    }

    // The writes of a fragment that passed the early tests and that the shader kept.
    void write(const FragmentSite& s, const glm::vec4& color) {
        if (depth_write_) fb_.set_depth(s.x, s.y, s.z);
        if (color_write_ == ColorWrite::rgba8) {
            unorm8x4_from_float(color, fb_.rgba8_at(s.x, s.y));
        } else if (color_write_ == ColorWrite::rgba32f) {
            fb_.rgba32f_at(s.x, s.y) = color;
        } else {
            write_blended(s, color);
        }
    }

private:
    // Inlined: an out-of-line call in shade_quad's loop made GCC keep fewer values in registers
    // (+1.6% instructions at the defaults, measured); inlined, the cold branch costs +0.3%.
    [[gnu::always_inline]] inline void write_blended(const FragmentSite& s, const glm::vec4& color) {
        if (fb_.format() == ColorFormat::rgba8) {
            std::uint8_t* const p = fb_.rgba8_at(s.x, s.y);
            std::uint8_t bytes[4];
            if (blend_.enabled) {
                const glm::vec4 d(kUnorm8ToFloat[p[0]], kUnorm8ToFloat[p[1]], kUnorm8ToFloat[p[2]], kUnorm8ToFloat[p[3]]);
                unorm8x4_from_float(blend_rgba(blend_, color, d, constant_, true), bytes);
            } else {
                unorm8x4_from_float(color, bytes);
            }
            std::uint32_t stored, fresh;
            std::memcpy(&stored, p, 4);
            std::memcpy(&fresh, bytes, 4);
            const std::uint32_t merged = (fresh & mask8_) | (stored & ~mask8_);
            std::memcpy(p, &merged, 4);
        } else {
            glm::vec4& p = fb_.rgba32f_at(s.x, s.y);
            const glm::vec4 out = blend_.enabled ? blend_rgba(blend_, color, p, constant_, false) : color;
            const ColorMask& m = blend_.write_mask;
            if (m.r) p.r = out.r;
            if (m.g) p.g = out.g;
            if (m.b) p.b = out.b;
            if (m.a) p.a = out.a;
        }
    }

    Framebuffer& fb_;
    DepthTest depth_test_;
    bool depth_write_;  // the depth test is on and depth writes are enabled
    ColorWrite color_write_;
    // For ColorWrite::blend.
    BlendState blend_;
    glm::vec4 constant_;
    std::uint32_t mask8_ = 0;  // the write mask as bytes 0xFF / 0x00 in r, g, b, a order
};

}  // namespace baryviz::detail
