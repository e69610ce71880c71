#pragma once
// Render targets: one to eight colour targets (GL's draw buffers, `layout(location = i)` writes
// target i; their formats: color_target.hpp), and a depth buffer with or without an 8-bit stencil
// buffer (DepthFormat: GL's DEPTH32F_STENCIL8 by default, DEPTH24_STENCIL8 or DEPTH_COMPONENT32F).
// The constructors without a FramebufferLayout make one RGBA8 or RGBA32F target with
// DEPTH32F_STENCIL8, as before multiple targets existed; every single-target accessor
// (color, write_color, read_rgba8, ...) is target 0's.
//
// Storage follows OpenGL: row 0 is the BOTTOM row (window y = 0). `read_rgba8`, `read_rgba32f`,
// `read_depth` and `read_stencil` return the image in PNG layout (row 0 at the top), as
// glReadPixels followed by a vertical flip would.
//
// The stencil buffer's memory is allocated by the first draw that enables the stencil test
// (ensure_stencil; draw() calls it before any tile runs), not by the constructor: a framebuffer
// never drawn with stencil -- every render of the CLI -- keeps its memory and its clear time
// (1 byte a pixel more than today's 8) and no pixel changes. Until then every stencil value reads
// the clear value, so the buffer behaves as if it had always been there.
//
// RGBA8 conversion is OpenGL's unsigned-normalized rule (GL 4.6 §2.3.5.2): each channel is
// clamped to [0, 1], multiplied by 255 and rounded to the nearest integer (NaN becomes 0).
//
// Multisampling (GL 4.6 §14.3.1, §9.2.3's renderbuffer samples). A framebuffer made with a
// sample count or a SamplePattern (sample_pattern.hpp) is MULTISAMPLED: every pixel holds
// `samples()` colours, depths and stencil values, one per sample, and its pattern -- the
// standard one by default, or a GPU's GL_SAMPLE_POSITIONs -- is a property of the framebuffer,
// as GL_SAMPLES and GL_SAMPLE_POSITION are of a GL framebuffer. The draw covers, tests and
// writes each sample (tile_raster.hpp). A framebuffer made without one is single-sample, laid
// out and drawn exactly as before. Storage is by sample plane: sample s of every pixel lies in
// plane s, a single-sample-sized buffer, so the pixel accessors (x, y) address sample 0 and the
// (x, y, s) ones any sample; clear() clears every sample.
//
// Read-back of a multisampled framebuffer: read_rgba8, read_rgba32f, read_float and take_rgba8
// return the RESOLVED image (resolve_rgba8 / resolve_rgba32f: glBlitFramebuffer's resolve of a
// multisampled read framebuffer into a single-sample one, GL 4.6 §18.3.1, which GL leaves as
// "the samples combined into a single value", a box filter in practice):
//   * RGBA8: per channel the stored bytes k_0..k_{N-1} of the N samples averaged and rounded
//     half up in integers, (k_0 + ... + k_{N-1} + N/2) / N -- the mean of the unorm values,
//     rounded to the nearest unorm8, ties up;
//   * RGBA32F: per channel ((v_0 + v_1) + v_2) + ... summed in sample order in float, then
//     divided by N (exact: N is a power of two); NaN and infinities propagate.
// read_depth and read_stencil give sample 0 (GL resolves depth and stencil by picking one
// sample, NEAREST); read_sample_rgba8 / _rgba32f / _depth / _stencil give any one sample.
//
// Depth formats (DepthFormat, GL 4.6 table 8.13):
//   * depth32f_stencil8 (the default): 32-bit float depth, stored as tested (the fragment's window
//     depth, or its clamped gl_FragDepth), and an 8-bit stencil buffer;
//   * depth24_stencil8: 24-bit unsigned normalized depth and 8-bit stencil. A depth z in [0, 1]
//     becomes k = the integer nearest to fl(z · (2^24 − 1)), ties to even -- the product rounded
//     to float first, then to an integer (depth24_from_float; llvmpipe's conversion,
//     lp_build_clamped_float_to_unsigned_norm for 24 = 23 + 1 bits) -- before it is tested and
//     stored; the buffer holds k as the float k · (1 / (2^24 − 1)) (the value glReadPixels of
//     GL_DEPTH_COMPONENT as GL_FLOAT returns; Mesa's z24_unorm_to_z32_float), a one-to-one,
//     order-keeping image of k, so every depth function compares what a 24-bit buffer compares.
//     The clear depth is converted in double, k = round(z · (2^24 − 1)) (depth24_clear_value:
//     glClearDepth's conversion as llvmpipe does it, Mesa's util_pack_z; it differs from a
//     fragment's by at most one step). Polygon offset's r is 2^-23 on this buffer (primitive.hpp);
//   * depth32f: 32-bit float depth and NO stencil buffer: the stencil test then always passes
//     and writes nothing (GL 4.6 §17.3.3, "if there is no stencil buffer"), read_stencil is an
//     InputError.
//
// Multiple render targets (GL 4.6 §17.4.1, glDrawBuffers with COLOR_ATTACHMENT0 + i at index i):
// a framebuffer made with a FramebufferLayout has its targets 0 .. n − 1, each with its own
// format, all of the framebuffer's size and samples. A fragment shader's output i
// (shader.hpp, FragmentOutputs) goes to target i; a shader with one glm::vec4 colour writes
// target 0 only and leaves the others as they are. clear() sets every float and unorm target to
// the colour and every integer one to 0 (glClear's effect on an integer target is undefined in
// GL); clear_target gives one target its own value (glClearBufferfv / glClearBufferuiv).
// Read-back of target i: read_target_rgba32f (float and unorm targets, missing channels as
// color_target.hpp says, multisampled: resolved), read_target_uint (integer targets;
// multisampled: sample 0, as GL's blit of an integer multisample buffer takes one sample),
// read_target_sample_*; and read_rgba8 / read_rgba32f as before for target 0 of a float or unorm
// format (an integer target 0 is an InputError there). The resolve of an rgba16f target is the
// float mean of its samples rounded to the nearest half; of r8 and rg8 the rgba8 rule per channel.
//
// Limits: samples × pixels at most kMaxFramebufferPixels (16 samples: 4096 × 4096).
#include "baryviz/image/image.hpp"
#include "baryviz/pipeline/color_target.hpp"
#include "baryviz/pipeline/sample_pattern.hpp"
#include "baryviz/util/default_init_allocator.hpp"

#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <glm/vec4.hpp>

namespace baryviz {

// Largest accepted side and pixel count (a 16384² float target is 4 GiB).
inline constexpr int kMaxFramebufferSide = 16384;
inline constexpr long long kMaxFramebufferPixels = 16384LL * 16384LL;

// unorm8_from_float on the four channels of a pixel. With SSE2 (every x86-64) the four are
// converted together: max(c, 0) (MAXPS gives its second operand, 0, for NaN and for ±0),
// min(·, 1), ×255, +½, truncation -- for every input the same steps and the same result as the
// scalar function (tests/pipeline/test_framebuffer.cpp checks special values and random floats).
inline void unorm8x4_from_float(const glm::vec4& c, std::uint8_t* out) {
#if defined(__SSE2__)
    const __m128 v = _mm_set_ps(c.a, c.b, c.g, c.r);
    const __m128 clamped = _mm_min_ps(_mm_max_ps(v, _mm_setzero_ps()), _mm_set1_ps(1.0f));
    const __m128i i = _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(clamped, _mm_set1_ps(255.0f)), _mm_set1_ps(0.5f)));
    const __m128i bytes = _mm_packus_epi16(_mm_packs_epi32(i, i), _mm_setzero_si128());
    const int packed = _mm_cvtsi128_si32(bytes);
    std::memcpy(out, &packed, 4);
#else
    out[0] = unorm8_from_float(c.r);
    out[1] = unorm8_from_float(c.g);
    out[2] = unorm8_from_float(c.b);
    out[3] = unorm8_from_float(c.a);
#endif
}

enum class DepthFormat : std::uint8_t { depth32f_stencil8, depth24_stencil8, depth32f };

// 2^24 − 1, the largest depth24_stencil8 depth value.
inline constexpr std::uint32_t kDepth24Max = 0xFFFFFFu;

// The 24-bit unsigned normalized value of depth z in [0, 1] (header comment): fl(z · (2^24 − 1))
// rounded to the nearest integer, ties to even, exactly (below 2^23 by adding and subtracting
// 2^23, at and above it the float is an integer already).
inline std::uint32_t depth24_from_float(float z) {
    const float clamped = z > 0.0f ? (z < 1.0f ? z : 1.0f) : 0.0f;
    float p = clamped * static_cast<float>(kDepth24Max);
    if (p < 0x1p23f) p = (p + 0x1p23f) - 0x1p23f;
    return static_cast<std::uint32_t>(p);
}
// The float a depth24_stencil8 buffer holds for k: k · (1 / (2^24 − 1)) in double, then to float.
inline float depth24_to_float(std::uint32_t k) { return static_cast<float>(static_cast<double>(k) * (1.0 / 16777215.0)); }
// What a depth24_stencil8 buffer tests and stores for depth z.
inline float depth24_value(float z) { return depth24_to_float(depth24_from_float(z)); }
// What it holds after a clear to depth z: round(z · (2^24 − 1)) in double, halves away from zero.
inline float depth24_clear_value(float z) {
    const double clamped = z > 0.0f ? (z < 1.0f ? static_cast<double>(z) : 1.0) : 0.0;
    return depth24_to_float(static_cast<std::uint32_t>(clamped * 16777215.0 + 0.5));
}

// What a framebuffer holds (the FramebufferLayout constructor): its colour targets' formats in
// location order (1 to kMaxColorTargets of them), its depth format, and its samples -- 0 for a
// single-sample framebuffer, else 1, 2, 4, 8 or 16 at the standard positions, or the positions
// of `pattern` when it is set (then `samples` must be 0 or its count).
struct FramebufferLayout {
    std::vector<ColorFormat> color{ColorFormat::rgba8};
    DepthFormat depth = DepthFormat::depth32f_stencil8;
    int samples = 0;
    std::optional<SamplePattern> pattern;  // unset: the standard positions
};

class Framebuffer {
public:
    // Throws InputError for a side outside [1, kMaxFramebufferSide]. Cleared to colour 0 and
    // depth 1.
    Framebuffer(int width, int height, ColorFormat format = ColorFormat::rgba8);
    // Cleared to `color` and `depth` by `threads` threads (see clear): the memory is written
    // once, in parallel, instead of zeroed first and then cleared.
    Framebuffer(int width, int height, const glm::vec4& color, float depth, int threads,
                ColorFormat format = ColorFormat::rgba8);
    // A multisampled framebuffer of `samples` samples at the standard positions
    // (standard_sample_pattern), or at `pattern`'s; InputError for a count other than 1, 2, 4,
    // 8, 16, an invalid pattern (validate_sample_pattern) or too many samples × pixels. Cleared
    // to colour 0, depth 1, stencil 0. A count of 1 is a multisampled framebuffer of one sample
    // (drawn by the multisample path at that one position).
    Framebuffer(int width, int height, ColorFormat format, int samples);
    Framebuffer(int width, int height, ColorFormat format, const SamplePattern& pattern);
    // Any targets, depth format and samples (the header comment); InputError for no target or
    // more than kMaxColorTargets, and as above. Cleared to colour 0 (integer targets 0), depth 1,
    // stencil 0.
    Framebuffer(int width, int height, const FramebufferLayout& layout);

    int width() const { return width_; }
    int height() const { return height_; }
    // Target 0's format.
    ColorFormat format() const { return color_[0].format(); }
    int color_targets() const { return targets_; }
    // Target `target`'s format (0 <= target < color_targets(), unchecked).
    ColorFormat format(int target) const { return color_[target].format(); }
    DepthFormat depth_format() const { return depth_format_; }
    bool has_stencil_buffer() const { return depth_format_ != DepthFormat::depth32f; }
    // GL_SAMPLES: 1 for a single-sample framebuffer.
    int samples() const { return pattern_.count; }
    // Made with a sample count or pattern (drawn per sample, read back resolved).
    bool multisampled() const { return multisampled_; }
    // GL_SAMPLE_POSITION of each sample (a single-sample framebuffer: the pixel centre).
    const SamplePattern& sample_pattern() const { return pattern_; }

    // `threads`: OpenMP threads for the row loops, 0 = as many as OpenMP offers. Each row is
    // written by one thread, so the result never depends on it. The stencil buffer is cleared to 0.
    void clear(const glm::vec4& color, float depth = 1.0f, int threads = 0) { clear(color, depth, 0, threads); }
    // The same with the stencil clear value (glClearStencil; GL masks it to the buffer's 8 bits).
    void clear(const glm::vec4& color, float depth, std::uint8_t stencil, int threads);
    // glClearBufferfv(GL_COLOR, target, v) / glClearBufferuiv: every sample of one target.
    // InputError for a target that does not exist or a value of the other kind (a float value for
    // an integer target or the reverse).
    void clear_target(int target, const glm::vec4& value, int threads = 0);
    void clear_target(int target, const glm::uvec4& value, int threads = 0);

    // The stored depth (a depth24_stencil8 buffer: depth24_to_float of the stored value).
    float depth(int x, int y) const { return depth_[index(x, y)]; }
    void set_depth(int x, int y, float d) { depth_[index(x, y)] = d; }
    // Sample s (0 <= s < samples(), unchecked) of pixel (x, y).
    float depth(int x, int y, int s) const { return depth_[sample_index(x, y, s)]; }
    void set_depth(int x, int y, int s, float d) { depth_[sample_index(x, y, s)] = d; }
    std::uint8_t stencil(int x, int y, int s) const {
        return stencil_.empty() ? stencil_clear_ : stencil_[sample_index(x, y, s)];
    }
    std::uint8_t* stencil_at(int x, int y, int s) { return &stencil_[sample_index(x, y, s)]; }
    std::uint8_t* rgba8_at(int x, int y, int s) { return color_[0].rgba8(sample_index(x, y, s)); }
    glm::vec4& rgba32f_at(int x, int y, int s) { return color_[0].rgba32f(sample_index(x, y, s)); }
    glm::vec4 color(int x, int y, int s) const;  // the stored value of one sample (RGBA8 as value / 255)

    // The stored stencil value of pixel (x, y) (the clear value while no draw has used stencil).
    std::uint8_t stencil(int x, int y) const { return stencil_.empty() ? stencil_clear_ : stencil_[index(x, y)]; }
    // Allocates the stencil buffer, filled with the last clear value, if it is not yet (draw()
    // calls it for a draw with the stencil test on); nothing for a depth32f framebuffer, which
    // has none. `threads` as for clear.
    void ensure_stencil(int threads = 0);
    bool has_stencil_memory() const { return !stencil_.empty(); }
    // The stored stencil byte itself, for the fragment operations; only after ensure_stencil.
    std::uint8_t* stencil_at(int x, int y) { return &stencil_[index(x, y)]; }

    // Target 0's colour at (x, y), converted to its format (an integer target: not written).
    void write_color(int x, int y, const glm::vec4& color) {
        const std::size_t i = index(x, y);
        if (format() == ColorFormat::rgba8) {
            unorm8x4_from_float(color, color_[0].rgba8(i));
        } else if (format() == ColorFormat::rgba32f) {
            color_[0].rgba32f(i) = color;
        } else {
            color_[0].store(i, color, ColorMask{});
        }
    }
    glm::vec4 color(int x, int y) const;  // the stored value (RGBA8 as value / 255)
    // The stored colour of pixel (x, y) itself, for the fragment operations' read-modify-write
    // (blending, write masks): an RGBA8 target's 4 bytes (r, g, b, a), an RGBA32F target's value.
    // Only for a target of that format.
    std::uint8_t* rgba8_at(int x, int y) { return color_[0].rgba8(index(x, y)); }
    glm::vec4& rgba32f_at(int x, int y) { return color_[0].rgba32f(index(x, y)); }
    // Any target's storage and the element of pixel (x, y), sample s, for the fragment operations.
    ColorTarget& target(int t) { return color_[t]; }
    const ColorTarget& target(int t) const { return color_[t]; }
    std::size_t element(int x, int y, int s = 0) const { return sample_index(x, y, s); }

    ImageRGBA8 read_rgba8(int threads = 0) const;            // PNG layout: row 0 at the top
    void read_rgba8(ImageRGBA8& into, int threads = 0) const;  // into an image of this size (no allocation)
    // The same image as read_rgba8, made from an RGBA8 target's own colour buffer: its rows are
    // swapped in place and the buffer moved out, so nothing is allocated or copied. The
    // framebuffer is left empty (0 × 0 pixels is not valid: only destroy or assign it).
    ImageRGBA8 take_rgba8(int threads = 0) &&;
    std::vector<glm::vec4> read_float() const;  // PNG layout; raw values of an RGBA32F target

    // The colour buffer as floats, in PNG layout (row 0 at the top): an RGBA32F target's values
    // exactly as the fragment shaders wrote them (not clamped: NaN, negative and > 1 pass through),
    // an RGBA8 target's as value / 255. `threads` as for read_rgba8.
    ImageRGBA32F read_rgba32f(int threads = 0) const;
    // The depth buffer in PNG layout: depth d as (d, d, d, 1); cleared pixels hold the clear depth
    // (1 by default), covered ones the window depth in [0, 1] the depth test compared.
    ImageRGBA32F read_depth(int threads = 0) const;
    // The stencil buffer in PNG layout, width × height values, one byte each (row 0 at the
    // top): glReadPixels(GL_STENCIL_INDEX, GL_UNSIGNED_BYTE) flipped. Raw bytes, not an image:
    // stencil values are counts and masks, not intensities, and a 4-channel image would store
    // each four times. InputError for a depth32f framebuffer (no stencil buffer).
    std::vector<std::uint8_t> read_stencil(int threads = 0) const;

    // The resolve (header comment): one single-sample image in PNG layout. Of a single-sample
    // framebuffer, its colour as read_rgba8 / read_rgba32f give it.
    ImageRGBA8 resolve_rgba8(int threads = 0) const;
    ImageRGBA32F resolve_rgba32f(int threads = 0) const;
    // One sample's colour, depth (as read_depth) and stencil (as read_stencil), PNG layout;
    // InputError for a sample outside [0, samples()).
    ImageRGBA8 read_sample_rgba8(int sample, int threads = 0) const;
    ImageRGBA32F read_sample_rgba32f(int sample, int threads = 0) const;
    ImageRGBA32F read_sample_depth(int sample, int threads = 0) const;
    std::vector<std::uint8_t> read_sample_stencil(int sample, int threads = 0) const;

    // Target `target` in PNG layout (header comment): a float or unorm target as RGBA floats
    // (resolved when multisampled), an integer target as width × height uvec4 values (sample 0
    // when multisampled); _sample_ variants: one sample. InputError for a target or sample that
    // does not exist, or a target of the other kind.
    ImageRGBA32F read_target_rgba32f(int target, int threads = 0) const;
    ImageRGBA32F read_target_sample_rgba32f(int target, int sample, int threads = 0) const;
    std::vector<glm::uvec4> read_target_uint(int target, int threads = 0) const;
    std::vector<glm::uvec4> read_target_sample_uint(int target, int sample, int threads = 0) const;

private:
    std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
    std::size_t sample_index(int x, int y, int s) const { return index(x, y) + static_cast<std::size_t>(s) * plane_; }
    void allocate(const std::vector<ColorFormat>& formats, const glm::vec4& color, float depth, int threads);
    void check_sample(int sample) const;
    void check_target(int target, bool integer) const;
    ImageRGBA32F resolve_target_rgba32f(int target, int threads) const;

    int width_, height_;
    std::size_t plane_ = 0;  // pixels a sample plane (width × height)
    SamplePattern pattern_;  // count 1 at the centre for a single-sample framebuffer
    bool multisampled_ = false;
    DepthFormat depth_format_ = DepthFormat::depth32f_stencil8;
    int targets_ = 1;
    template <class T>
    using Buffer = std::vector<T, DefaultInitAllocator<T>>;  // filled by clear()
    ColorTarget color_[kMaxColorTargets];  // targets_ of them allocated; target 0 first, for the fast paths
    Buffer<float> depth_;
    Buffer<std::uint8_t> stencil_;  // empty until ensure_stencil
    std::uint8_t stencil_clear_ = 0;
};


}  // namespace baryviz
