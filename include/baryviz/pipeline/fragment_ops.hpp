#pragma once
// Fragment operations: the fixed-function tests and writes around the fragment shader (GL 4.6
// §14.9 early per-fragment tests, §17.3 per-fragment operations; the Khronos CTS reference
// renderer's rrFragmentOperations), one fragment at a time.
//
// Does, in GL's order (the scissor test comes first but is not here: it is folded into the tile
// grid, bin.hpp):
//   * the stencil test (GL 4.6 §17.3.3): (ref & value_mask) OP (stored & value_mask) with the
//     face of the fragment's triangle (FragmentSite::front_facing), and its updates through the
//     face's write mask -- sfail when it fails, dpfail when it passes and the depth test fails,
//     dppass when both pass (a disabled depth test passes);
//   * the depth test (§17.3.4): glDepthFunc's eight functions;
//   * the writes of a fragment that passed: depth (when the test and depth writes are on), the
//     stencil's dppass update, then colour -- blended with the destination when blending is on,
//     masked per channel -- converted to the target's format (framebuffer.hpp).
// Does NOT:
//   * compute coverage or a fragment's depth (tile_raster.hpp: it passes the window depth in, or
//     the shader's gl_FragDepth clamped by clamp_frag_depth);
//   * run the shader, or know about quads and helper lanes: a helper lane never gets here;
//   * decide which samples a fragment covers (multisample.hpp, tile_raster.hpp).
//
// Multisampling (GL 4.6 §14.3.1, §17.3: "performed separately for each sample"): on a
// multisampled framebuffer the same tests and writes run per SAMPLE, through the members taking a
// SampleSite (sample_tests, sample_write, sample_stencil_pass_update, sample_write_depth_stencil):
// each covered sample has its own depth, is tested against its own stored depth and stencil, and
// gets the fragment's one colour (blended with its own stored colour when blending is on). The
// members taking a FragmentSite address sample 0, which is the pixel of a single-sample
// framebuffer; they are what the single-sample path runs, unchanged.
//
// When the tests run (TestTiming, chosen once per draw by test_timing, from the state and the
// fragment shader's traits, shader.hpp). GL's default is LATE tests: the shader runs first, a
// fragment it discards reaches neither test and writes nothing, stencil included; then the
// tests, their updates and the writes. Testing EARLY, before the shader, is the same whenever
// the outcome cannot depend on the shader's verdict for a fragment that fails: so
//   * early (tests, then the shader on the fragments that passed, then the writes of those it
//     kept; an occluded fragment is never shaded) when the shader does not write gl_FragDepth
//     and no failing fragment writes: the stencil test is off, or on both faces sfail and dpfail
//     are KEEP or the write mask is 0 (dpfail counts only where the depth test can fail, sfail
//     only where the stencil function is not ALWAYS) -- the default state always takes it;
//   * late (the shader on every covered fragment, then the tests on the depth it wrote, the
//     updates and the writes of the fragments it kept) when the shader writes gl_FragDepth or a
//     failing fragment's update writes: an sfail or dpfail update must not happen for a fragment
//     the shader discards, and an early test of a written depth would test the wrong value;
//   * none when neither test is on: every covered fragment is shaded, nothing is tested.
// A fragment shader that declares GLSL's `layout(early_fragment_tests) in;` (the trait
// early_fragment_tests, shader.hpp) always gets early tests: the tests and ALL their updates
// happen before the shader, and a fragment it then discards still leaves its stencil and depth
// updates (GL 4.6 §15.2.4, "Early Fragment Tests"; the depth it writes has no effect); only its
// colour is not written. The two paths give the same pixels where both are valid
// (tests/pipeline/test_stencil_paths.cpp draws the same scenes both ways).
//
// The write is chosen once per draw (FragmentWrite): the plain store of the shader's colour at
// the defaults -- the same single test per fragment as the format test it replaces, so the
// default state pays nothing for blending -- or, for any other BlendState, a read-modify-write
// that reads the destination's bytes directly (Framebuffer::rgba8_at, a 256-entry k/255 table),
// blends when blending is on and merges by the write mask. Stencil and late tests take a raster
// path of their own (FragmentOps::general, tile_raster.hpp), so the default path has none of
// their code.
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
// tests allow 2 on blended pixels (3 in tests/gl/test_render_targets_vs_reference.cpp, whose
// sources on a 1/256 grid with clamped negative channels reach 3; its header lists what llvmpipe
// does with the other formats: rgba16f rounded toward zero, r32f "over" as fma(S − D, a, D)).
// Scissor, the eight depth functions, the depth mask, the write masks with blending off and
// polygon offset of coplanar triangles are exact (0).
//
// Stencil and gl_FragDepth, what llvmpipe does (the same Mesa; measured by
// tests/gl/test_stencil_vs_reference.cpp through a DEPTH32F_STENCIL8 target, reading colour,
// stencil and depth back): every stencil function over every stored value 0..255 with references
// from −7 to 300 (clamped) and value masks 0xFF, 0xF0, 0x0F and 0; every operation as sfail,
// dpfail and dppass through write masks 0xFF and 0x5A, applied twice (INCR/DECR saturating and
// the _WRAP ones wrapping at 0 and 255); 24 random two-sided states (function, ref, masks, the
// three operations per face, the depth function) over 40 overlapping triangles of both facings;
// the discard rule on the late and early paths; gl_FragDepth under all eight depth functions,
// with and without polygon offset, for ordinary, out-of-range, infinite, NaN, −0 and denormal
// values: colour, stencil and depth are bit-identical everywhere (0 pixels differ), once the
// written depth follows llvmpipe for NaN (1) and denormals (0) -- clamp_frag_depth.
//
// Cost at the defaults (callgrind, 1 thread, phong icosphere:2 at 1024²): blending and write
// masks +0.3% instructions (the colour write choice replaces the format test the plain write
// made; the depth test checks LESS first, then the switch); stencil, late tests and gl_FragDepth
// +0.4% (vertex-flat icosphere:7 at 1280×720: 0.0%), although the default path has none of their
// code: measured on c1ac5af's tree, the default path takes 1,785,401,865 Ir (vertex-flat
// 3,482,616,350) against 1,778,554,179 (3,482,985,653) with 212fc6a's pre-stencil raster code in
// its place. They first cost +1.3% (d93b2c0: 1,783,163,690 -> 1,806,389,230; vertex-flat +0.5%);
// what it was and what removed it: tile_raster.hpp, above shade_quad_as.
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/pipeline/render_state.hpp"
#include "baryviz/pipeline/shader.hpp"
#include "baryviz/util/error.hpp"

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <tuple>
#include <utility>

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

// --- The stencil test and its operations (GL 4.6 §17.3.3) ----------------------------------

// (ref & mask) OP (stored & mask) for glStencilFunc's function `f`; `ref` and `stored` are
// already masked.
inline bool stencil_passes(StencilFunction f, unsigned ref, unsigned stored) {
    switch (f) {
        case StencilFunction::never: return false;
        case StencilFunction::less: return ref < stored;
        case StencilFunction::equal: return ref == stored;
        case StencilFunction::less_equal: return ref <= stored;
        case StencilFunction::greater: return ref > stored;
        case StencilFunction::not_equal: return ref != stored;
        case StencilFunction::greater_equal: return ref >= stored;
        case StencilFunction::always: return true;
    }
    return false;
}

// The value glStencilOp's operation `op` makes of the stored value s (table 17.3), before the
// write mask: INCR and DECR saturate at 255 and 0, INCR_WRAP and DECR_WRAP wrap modulo 256.
inline std::uint8_t stencil_op_result(StencilOp op, std::uint8_t s, std::uint8_t ref) {
    switch (op) {
        case StencilOp::keep: return s;
        case StencilOp::zero: return 0;
        case StencilOp::replace: return ref;
        case StencilOp::incr: return s == 255 ? s : static_cast<std::uint8_t>(s + 1);
        case StencilOp::incr_wrap: return static_cast<std::uint8_t>(s + 1);
        case StencilOp::decr: return s == 0 ? s : static_cast<std::uint8_t>(s - 1);
        case StencilOp::decr_wrap: return static_cast<std::uint8_t>(s - 1);
        case StencilOp::invert: return static_cast<std::uint8_t>(~s);
    }
    return s;
}

// glStencilFunc's reference clamped to the 8-bit buffer's range [0, 255] (GL 4.6 §17.3.3).
inline std::uint8_t stencil_reference(int ref) { return static_cast<std::uint8_t>(ref < 0 ? 0 : ref > 255 ? 255 : ref); }

// One face's state, as the operations use it: the reference clamped, and pre-masked.
struct StencilFaceOps {
    StencilFunction function;
    std::uint8_t ref, value_mask, write_mask, masked_ref;
    StencilOp sfail, dpfail, dppass;

    explicit StencilFaceOps(const StencilFace& f)
        : function(f.function),
          ref(stencil_reference(f.ref)),
          value_mask(f.value_mask),
          write_mask(f.write_mask),
          masked_ref(static_cast<std::uint8_t>(ref & f.value_mask)),
          sfail(f.sfail),
          dpfail(f.dpfail),
          dppass(f.dppass) {}

    bool passes(std::uint8_t stored) const { return stencil_passes(function, masked_ref, stored & value_mask); }
    // The stored value after `op`, through the write mask.
    void update(std::uint8_t& stored, StencilOp op) const {
        const std::uint8_t r = stencil_op_result(op, stored, ref);
        stored = static_cast<std::uint8_t>((r & write_mask) | (stored & ~write_mask));
    }
};

// --- When the tests run -------------------------------------------------------------------------

// What the fragment operations need to know of the fragment shader (its traits, shader.hpp).
struct ShaderTestTraits {
    bool writes_depth = false;          // it writes gl_FragDepth
    bool early_fragment_tests = false;  // layout(early_fragment_tests) in;
};

enum class TestTiming : std::uint8_t { none, early, late };

// Whether some fragment that fails a test has an update that changes the stencil buffer (the
// rule of the header comment).
inline bool failing_fragments_write_stencil(const RenderState& state) {
    if (!state.stencil.enabled) return false;
    const bool depth_can_fail = state.depth_test != DepthTest::off && state.depth_test != DepthTest::always;
    for (const StencilFace* f : {&state.stencil.front, &state.stencil.back}) {
        if (f->write_mask == 0) continue;
        if (f->function != StencilFunction::always && f->sfail != StencilOp::keep) return true;
        if (depth_can_fail && f->dpfail != StencilOp::keep) return true;
    }
    return false;
}

inline TestTiming test_timing(const RenderState& state, ShaderTestTraits shader) {
    if (state.depth_test == DepthTest::off && !state.stencil.enabled) return TestTiming::none;
    if (shader.early_fragment_tests) return TestTiming::early;
    if (shader.writes_depth || failing_fragments_write_stencil(state)) return TestTiming::late;
    return TestTiming::early;
}

// gl_FragDepth as the depth tests and writes see it: clamped to [0, 1], the depth range
// [n, f] = [0, 1] (GL 4.6 §15.2.3 gives the written value to the per-fragment operations as the
// fragment's window z; §17.3.4 tests and stores that z; a float buffer stores it unconverted).
// GL leaves two cases to the implementation, and the reference does what llvmpipe does (Mesa
// 22.3.6, measured by tests/gl/test_stencil_vs_reference.cpp, where every depth function then
// agrees bit for bit):
//   * NaN becomes 1 (GL 4.6 §2.3.4.1: a NaN's result is unspecified; llvmpipe tests and stores
//     1.0, so NaN passes GREATER against 0.5 and fails LESS);
//   * a denormal becomes 0 (§2.3.4.1 allows denormals to be flushed to zero; llvmpipe's JIT
//     code runs with flush-to-zero and stores +0 for 2^-149);
// and −0 becomes +0. Every normal value in [2^-126, 1] is kept bit for bit.
inline float clamp_frag_depth(float z) {
    if (!(z >= 0x1p-126f)) return z != z ? 1.0f : 0.0f;  // NaN: 1; below the smallest normal: +0
    return z < 1.0f ? z : 1.0f;
}

// What the fragment operations see of a fragment: its pixel, its depth in [0, 1] (the window
// depth, or the clamped gl_FragDepth), and its triangle's facing (for two-sided stencil).
struct FragmentSite {
    int x, y;
    float z;
    bool front_facing = true;
};

// One sample of a multisampled framebuffer's pixel (x, y), with its own depth.
struct SampleSite {
    int x, y, sample;
    float z;
    bool front_facing = true;
};

// How a fragment that passed the tests is written, decided once per draw (FragmentOps'
// constructor): rgba8 / rgba32f: the shader's colour replaces the stored one in every channel
// (blending off, every channel written: the default); general: a read-modify-write of the colour
// -- blending when it is on, then the write mask. (The stencil's dppass update is a step of its
// own, stencil_pass_update, taken only on the general raster path.) The choice replaces the format test the plain write always made,
// so the default state pays no extra branch per fragment, and there is one instantiation of the
// raster stage per shader (a second one, a template parameter per colour path, made GCC stop
// inlining the phong shader into shade_quad: +2.1% instructions at the defaults, measured).
// other: any other target format, or a depth24_stencil8 buffer (whose depth is converted,
// depth24_value), written by an out-of-line function on the general raster path only
// (FragmentOps::general), so that neither weighs on the default path's code (FragmentOps::
// write_default).
enum class FragmentWrite : std::uint8_t { rgba8, rgba32f, general, other };

inline FragmentWrite fragment_write(const RenderState& state, ColorFormat format, DepthFormat depth = DepthFormat::depth32f_stencil8) {
    if (depth == DepthFormat::depth24_stencil8 || (format != ColorFormat::rgba8 && format != ColorFormat::rgba32f)) {
        return FragmentWrite::other;
    }
    const BlendState& b = blend_state_of(state, 0);
    if (b.enabled || !b.write_mask.all()) return FragmentWrite::general;
    return format == ColorFormat::rgba8 ? FragmentWrite::rgba8 : FragmentWrite::rgba32f;
}

// InputError when fragment shader FS's outputs do not fit `fb`'s targets: output i, when the
// framebuffer has a target i, must be a glm::vec4 for a float or unorm target and a glm::uvec4
// for an integer one (a single-colour shader is a glm::vec4 output 0). Every draw checks it.
template <class FS>
void check_fragment_outputs(const Framebuffer& fb) {
    const auto check = [&](int i, bool integer_output) {
        if (i >= fb.color_targets()) return;
        if (is_integer_format(fb.format(i)) != integer_output) {
            throw InputError("fragment output " + std::to_string(i) + " is " + (integer_output ? "a uvec4" : "a vec4") +
                             " but colour target " + std::to_string(i) + " is " + std::string(color_format_name(fb.format(i))) +
                             (integer_output ? " (uvec4 outputs are for r32ui and rgba32ui)" : " (an integer target takes a uvec4 output)"));
        }
    };
    if constexpr (fragment_shader_has_outputs<FS>()) {
        [&]<std::size_t... I>(std::index_sequence<I...>) {
            (check(static_cast<int>(I), std::is_same_v<std::tuple_element_t<I, fragment_color_t<FS>>, glm::uvec4>), ...);
        }(std::make_index_sequence<std::tuple_size_v<fragment_color_t<FS>>>{});
    } else {
        check(0, false);
    }
}

// The fragment operations of one draw on one framebuffer. One per raster task (a tile): it
// keeps the state it needs by value (one load, not two, after each colour store, which the
// compiler must assume can alias anything). With the stencil test on, the framebuffer's stencil
// buffer must be allocated (Framebuffer::ensure_stencil; draw() does it).
class FragmentOps {
public:
    FragmentOps(Framebuffer& fb, const RenderState& state, ShaderTestTraits shader = {})
        : fb_(fb),
          depth_test_(state.depth_test),
          depth24_(fb.depth_format() == DepthFormat::depth24_stencil8),
          depth_write_(state.depth_test != DepthTest::off && state.depth_write && !depth24_),
          depth24_write_(state.depth_test != DepthTest::off && state.depth_write && depth24_),
          stencil_(state.stencil.enabled && fb.has_stencil_buffer()),
          timing_(test_timing(state, shader)),
          general_(stencil_ || timing_ == TestTiming::late ||
                   fragment_write(state, fb.format(), fb.depth_format()) == FragmentWrite::other),
          write_(fragment_write(state, fb.format(), fb.depth_format())),
          blend_(blend_state_of(state, 0)),
          constant_(state.blend_constant),
          back_(state.stencil.back),
          front_(state.stencil.front),
          targets_(fb.color_targets()) {
        for (int t = 0; t < targets_; ++t) target_blend_[static_cast<std::size_t>(t)] = blend_state_of(state, t);
        const ColorMask& m = blend_.write_mask;
        const std::uint8_t bytes[4] = {static_cast<std::uint8_t>(m.r ? 0xFF : 0), static_cast<std::uint8_t>(m.g ? 0xFF : 0),
                                       static_cast<std::uint8_t>(m.b ? 0xFF : 0), static_cast<std::uint8_t>(m.a ? 0xFF : 0)};
        std::memcpy(&mask8_, bytes, 4);
    }

    // When the tests run for this draw (see the header comment).
    TestTiming timing() const { return timing_; }
    // Whether the draw needs the general raster path (tile_raster.hpp): the stencil test is on,
    // the tests run late, or the formats need FragmentWrite::other. Otherwise only the depth test
    // (or none) runs, early.
    bool general() const { return general_; }
    // Whether the depth test is on. Off the general path, the tests run early exactly when it is.
    bool depth_test_enabled() const { return depth_test_ != DepthTest::off; }

    // The depth test of one covered fragment before the shader, without stencil (!general()).
    bool early_depth_test(const FragmentSite& s) const {
        if (depth_test_ == DepthTest::less) [[likely]] return s.z < fb_.depth(s.x, s.y);  // the default, first
        return depth_passes(depth_test_, s.z, fb_.depth(s.x, s.y));
    }

    // The stencil test, then the depth test, of one fragment, with the failure updates (sfail,
    // dpfail): true when it passed both. Before the shader (early tests: the updates are no-ops
    // unless the shader asked for early fragment tests, since test_timing chooses early only
    // then) or after it (late tests, on its final depth).
    bool tests(const FragmentSite& s) {
        const float z = stored_depth(s.z);
        if (stencil_) {
            const StencilFaceOps& f = face(s);
            std::uint8_t& stored = *fb_.stencil_at(s.x, s.y);
            if (!f.passes(stored)) {
                f.update(stored, f.sfail);
                return false;
            }
            if (!depth_passes(depth_test_, z, fb_.depth(s.x, s.y))) {
                f.update(stored, f.dpfail);
                return false;
            }
            return true;
        }
        return depth_passes(depth_test_, z, fb_.depth(s.x, s.y));
    }

    // The depth a test compares and a write stores for a fragment of depth z: z, or on a
    // depth24_stencil8 buffer its 24-bit value (framebuffer.hpp, depth24_value).
    float stored_depth(float z) const { return depth24_ ? depth24_value(z) : z; }

    // The depth and colour writes of a fragment that passed the tests and that the shader kept.
    void write(const FragmentSite& s, const glm::vec4& color) {
        if (write_ == FragmentWrite::other) [[unlikely]] {
            write_other(s, color);
            return;
        }
        write_default(s, color);
    }
    template <class... T>
    void write_default(const FragmentSite& s, const std::tuple<T...>& outputs) {
        write(s, outputs);
    }
    // write() off the general path (!general()), where FragmentWrite::other never is: the
    // default raster instance calls this one, so that the other formats' code is not in it
    // (callgrind, phong icosphere:2 at 1024², 1 thread: their call inside it cost shade_quad
    // +1.2% to +3.5% instructions, register allocation; without it, as before).
    void write_default(const FragmentSite& s, const glm::vec4& color) {
        if (depth_write_) fb_.set_depth(s.x, s.y, s.z);
        if (write_ == FragmentWrite::rgba8) {
            unorm8x4_from_float(color, fb_.rgba8_at(s.x, s.y));
        } else if (write_ == FragmentWrite::rgba32f) {
            fb_.rgba32f_at(s.x, s.y) = color;
        } else {
            write_general(s, color);
        }
    }

    // The stencil's dppass update of a fragment that passed both tests (nothing with the
    // stencil test off).
    void stencil_pass_update(const FragmentSite& s) {
        if (!stencil_) return;
        const StencilFaceOps& f = face(s);
        f.update(*fb_.stencil_at(s.x, s.y), f.dppass);
    }

    // Early fragment tests requested by the shader, which then discarded a fragment that passed
    // them: its depth and stencil updates stay (GL 4.6 §15.2.4), its colour is not written.
    void write_depth_stencil(const FragmentSite& s) {
        if (depth_write_) fb_.set_depth(s.x, s.y, s.z);
        if (depth24_write_) fb_.set_depth(s.x, s.y, depth24_value(s.z));
        stencil_pass_update(s);
    }

    // The writes of a shader with several outputs (shader.hpp, FragmentOutputs): depth, then
    // output i to target i for every i both have, each with its own blending and write mask.
    template <class... T>
    void write(const FragmentSite& s, const std::tuple<T...>& outputs) {
        if (depth_write_) fb_.set_depth(s.x, s.y, s.z);
        if (depth24_write_) fb_.set_depth(s.x, s.y, depth24_value(s.z));
        write_outputs(fb_.element(s.x, s.y), outputs);
    }
    template <class... T>
    void sample_write(const SampleSite& s, const std::tuple<T...>& outputs) {
        if (depth_write_) fb_.set_depth(s.x, s.y, s.sample, s.z);
        if (depth24_write_) fb_.set_depth(s.x, s.y, s.sample, depth24_value(s.z));
        write_outputs(fb_.element(s.x, s.y, s.sample), outputs);
    }

    // --- Per sample (multisampled framebuffers; the same rules as the members above) ---------

    // The stencil test, then the depth test, of one sample, with their failure updates.
    bool sample_tests(const SampleSite& s) {
        const float stored = fb_.depth(s.x, s.y, s.sample);
        const float z = stored_depth(s.z);
        if (stencil_) {
            const StencilFaceOps& f = s.front_facing ? front_ : back_;
            std::uint8_t& stencil = *fb_.stencil_at(s.x, s.y, s.sample);
            if (!f.passes(stencil)) {
                f.update(stencil, f.sfail);
                return false;
            }
            if (!depth_passes(depth_test_, z, stored)) {
                f.update(stencil, f.dpfail);
                return false;
            }
            return true;
        }
        return depth_passes(depth_test_, z, stored);
    }

    // The depth and colour writes of a sample that passed the tests.
    void sample_write(const SampleSite& s, const glm::vec4& color) {
        if (depth_write_) fb_.set_depth(s.x, s.y, s.sample, s.z);
        if (depth24_write_) fb_.set_depth(s.x, s.y, s.sample, depth24_value(s.z));
        if (write_ == FragmentWrite::rgba8) {
            unorm8x4_from_float(color, fb_.rgba8_at(s.x, s.y, s.sample));
        } else if (write_ == FragmentWrite::rgba32f) {
            fb_.rgba32f_at(s.x, s.y, s.sample) = color;
        } else if (fb_.format() == ColorFormat::rgba8) {
            write_general_rgba8(fb_.rgba8_at(s.x, s.y, s.sample), color);
        } else if (fb_.format() == ColorFormat::rgba32f) {
            write_general_rgba32f(fb_.rgba32f_at(s.x, s.y, s.sample), color);
        } else {
            write_target(0, fb_.element(s.x, s.y, s.sample), color);
        }
    }

    void sample_stencil_pass_update(const SampleSite& s) {
        if (!stencil_) return;
        const StencilFaceOps& f = s.front_facing ? front_ : back_;
        f.update(*fb_.stencil_at(s.x, s.y, s.sample), f.dppass);
    }

    void sample_write_depth_stencil(const SampleSite& s) {
        if (depth_write_) fb_.set_depth(s.x, s.y, s.sample, s.z);
        if (depth24_write_) fb_.set_depth(s.x, s.y, s.sample, depth24_value(s.z));
        sample_stencil_pass_update(s);
    }

private:
    const StencilFaceOps& face(const FragmentSite& s) const { return s.front_facing ? front_ : back_; }

    // write_general's two halves for one stored colour (write_general and the per-sample writes).
    [[gnu::always_inline]] inline void write_general_rgba8(std::uint8_t* p, const glm::vec4& color) const {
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
    }
    [[gnu::always_inline]] inline void write_general_rgba32f(glm::vec4& p, const glm::vec4& color) const {
        const glm::vec4 out = blend_.enabled ? blend_rgba(blend_, color, p, constant_, false) : color;
        const ColorMask& m = blend_.write_mask;
        if (m.r) p.r = out.r;
        if (m.g) p.g = out.g;
        if (m.b) p.b = out.b;
        if (m.a) p.a = out.a;
    }

    // Inlined: an out-of-line call in shade_quad's loop made GCC keep fewer values in registers
    // (+1.6% instructions at the defaults, measured); inlined, the cold branch costs +0.3%.
    [[gnu::always_inline]] inline void write_general(const FragmentSite& s, const glm::vec4& color) {
        if (fb_.format() == ColorFormat::rgba8) {
            write_general_rgba8(fb_.rgba8_at(s.x, s.y), color);
        } else {
            write_general_rgba32f(fb_.rgba32f_at(s.x, s.y), color);
        }
    }
    // FragmentWrite::other: the 24-bit depth, then target 0 in any format.
    [[gnu::noinline, gnu::cold]] void write_other(const FragmentSite& s, const glm::vec4& color) {
        if (depth24_write_) fb_.set_depth(s.x, s.y, depth24_value(s.z));
        if (fb_.format() == ColorFormat::rgba8 || fb_.format() == ColorFormat::rgba32f) {
            write_general(s, color);
        } else {
            write_target(0, fb_.element(s.x, s.y), color);
        }
    }

    // One output to target t's element i: any float or unorm format (blended, converted and
    // masked: color_target.hpp), or an integer one (masked only). Out of line and cold: the
    // formats other than rgba8 and rgba32f, and several outputs.
    [[gnu::noinline, gnu::cold]] void write_target(int t, std::size_t i, const glm::vec4& color) {
        ColorTarget& c = fb_.target(t);
        const BlendState& b = target_blend_[static_cast<std::size_t>(t)];
        const glm::vec4 out = b.enabled ? blend_rgba(b, color, c.load(i), constant_, is_unorm8_format(c.format())) : color;
        c.store(i, out, b.write_mask);
    }
    [[gnu::noinline, gnu::cold]] void write_target(int t, std::size_t i, const glm::uvec4& value) {
        fb_.target(t).store_uint(i, value, target_blend_[static_cast<std::size_t>(t)].write_mask);
    }
    template <class... T>
    void write_outputs(std::size_t i, const std::tuple<T...>& outputs) {
        [&]<std::size_t... I>(std::index_sequence<I...>) {
            ((static_cast<int>(I) < targets_ ? write_target(static_cast<int>(I), i, std::get<I>(outputs)) : void()), ...);
        }(std::index_sequence_for<T...>{});
    }

    Framebuffer& fb_;
    DepthTest depth_test_;
    bool depth24_;          // a depth24_stencil8 buffer: depths converted (stored_depth)
    bool depth_write_;      // the depth test is on and depth writes are enabled (a float depth buffer)
    bool depth24_write_;    // the same on a depth24_stencil8 buffer (written by the general paths)
    bool stencil_;  // the stencil test is on and the framebuffer has a stencil buffer
    TestTiming timing_;
    bool general_;
    FragmentWrite write_;
    // For FragmentWrite::general.
    BlendState blend_;
    glm::vec4 constant_;
    std::uint32_t mask8_ = 0;  // the write mask as bytes 0xFF / 0x00 in r, g, b, a order
    StencilFaceOps back_, front_;
    int targets_;
    std::array<BlendState, kMaxColorTargets> target_blend_{};  // blend_state_of each target
};

}  // namespace baryviz::detail
