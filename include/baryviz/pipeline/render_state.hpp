#pragma once
// The fixed-function state of a draw: viewport, snapping precision, culling, scissor, stencil
// (two-sided), depth, polygon offset, blending and colour write masks, tiling.
//
// Conventions (the same as OpenGL's, so a GPU render of the same scene is comparable):
//   * clip space -> normalized device coordinates by division by w;
//   * window x = (x_ndc + 1) * width/2 + x0, window y = (y_ndc + 1) * height/2 + y0, with the
//     origin at the BOTTOM-left corner of the framebuffer and y pointing up;
//   * window depth = z_ndc * 0.5 + 0.5 (glDepthRange(0, 1)); near and far clipping at z = ±w;
//   * pixel (x, y) has its centre at (x + 0.5, y + 0.5);
//   * front faces are counter-clockwise in window coordinates (glFrontFace(GL_CCW)).
#include <array>
#include <cstdint>
#include <optional>

#include <glm/vec4.hpp>

namespace baryviz {

enum class CullMode : std::uint8_t { none, back, front };
// The depth test: `off` is glDisable(GL_DEPTH_TEST) (no test and no depth write); the others are
// glDepthFunc's eight functions, comparing the fragment's depth z with the stored one, z OP stored
// (never = GL_NEVER, less = GL_LESS, equal = GL_EQUAL, less_equal = GL_LEQUAL, greater =
// GL_GREATER, not_equal = GL_NOTEQUAL, greater_equal = GL_GEQUAL, always = GL_ALWAYS). The first
// four keep their old values.
enum class DepthTest : std::uint8_t { off, less, less_equal, always, never, equal, greater, not_equal, greater_equal };

// glBlendEquationSeparate's equations (GL 4.6 §17.3.6.1, table 17.1): with S, D the source and
// destination and s, d their factors, add = S·s + D·d, subtract = S·s − D·d, reverse_subtract =
// D·d − S·s, min = min(S, D), max = max(S, D) (min and max ignore the factors, as in GL).
enum class BlendEquation : std::uint8_t { add, subtract, reverse_subtract, min, max };

// glBlendFuncSeparate's factors (GL 4.6 table 17.2), for the RGB channels (per channel) and for
// alpha: src_color on alpha is the source alpha, and so on; src_alpha_saturate is
// min(A_s, 1 − A_d) on RGB and 1 on alpha. Constants come from RenderState::blend_constant.
enum class BlendFactor : std::uint8_t {
    zero,
    one,
    src_color,
    one_minus_src_color,
    dst_color,
    one_minus_dst_color,
    src_alpha,
    one_minus_src_alpha,
    dst_alpha,
    one_minus_dst_alpha,
    constant_color,
    one_minus_constant_color,
    constant_alpha,
    one_minus_constant_alpha,
    src_alpha_saturate,
};

// glColorMask: which channels of the colour target a fragment writes.
struct ColorMask {
    bool r = true, g = true, b = true, a = true;
    bool all() const { return r && g && b && a; }
    bool operator==(const ColorMask&) const = default;
};

// GL_MAX_DRAW_BUFFERS / GL_MAX_COLOR_ATTACHMENTS as a GL 4.6 implementation must offer at least:
// the most colour targets a framebuffer has (framebuffer.hpp) and a fragment shader writes.
inline constexpr int kMaxColorTargets = 8;

// The blending and write mask of ONE colour target (as Vulkan's per-attachment
// VkPipelineColorBlendAttachmentState and GL's glEnablei / glBlendFuncSeparatei /
// glColorMaski). RenderState::blend is every target's (GL's non-indexed calls set every draw
// buffer), RenderState::target_blend[i] overrides it for target i (the indexed calls); the blend
// constant is global, as in GL and Vulkan. Integer targets are never blended (GL 4.6 §17.3.6);
// their write mask applies. The arithmetic and its precision: fragment_ops.hpp. The defaults
// (blending off, every channel written) are the plain colour write, at no cost.
struct BlendState {
    bool enabled = false;  // glEnable(GL_BLEND)
    BlendEquation equation_rgb = BlendEquation::add, equation_alpha = BlendEquation::add;
    BlendFactor src_rgb = BlendFactor::one, dst_rgb = BlendFactor::zero;
    BlendFactor src_alpha = BlendFactor::one, dst_alpha = BlendFactor::zero;
    ColorMask write_mask;  // applies with blending on or off
};

// glEnable(GL_SCISSOR_TEST) + glScissor: only pixels with x <= px < x + width and
// y <= py < y + height are written, in window coordinates (origin at the bottom-left, as the
// viewport). Applied as an intersection with the draw's tile-grid rectangle (bin.hpp), so nothing
// outside it is binned or visited. width and height must not be negative (GL_INVALID_VALUE).
struct Scissor {
    bool enabled = false;
    int x = 0, y = 0, width = 0, height = 0;
};

// glEnable(GL_POLYGON_OFFSET_FILL) + glPolygonOffset(factor, units) (GL 4.6 §14.6.5): every
// fragment of a triangle gets o = factor · DZ + r · units added to its window depth, the result
// clamped to [0, 1] (the depth test, the depth written and gl_FragCoord.z all see it). DZ is the
// triangle's largest depth slope max(|∂z/∂x|, |∂z/∂y|) in window pixels; r, the minimum
// resolvable difference of the 32-bit float depth buffer, is 2^(e − 23) with e the exponent of the
// largest of the triangle's three window depths (z = 1.m · 2^e; e = −126 when all three are 0).
// How it is computed: primitive.hpp, polygon_offset. Fill only: there are no line or point modes.
struct PolygonOffset {
    bool fill = false;
    float factor = 0.0f, units = 0.0f;
};

// The stencil test's comparison (glStencilFuncSeparate, GL 4.6 §17.3.3): with r the reference
// value, s the stored stencil value and m the face's value mask, the test passes when
// (r & m) OP (s & m) -- `less` passes when (r & m) < (s & m), and so on (never = GL_NEVER, less =
// GL_LESS, ..., always = GL_ALWAYS).
enum class StencilFunction : std::uint8_t { never, less, equal, less_equal, greater, not_equal, greater_equal, always };

// glStencilOpSeparate's operations (GL 4.6 §17.3.3, table 17.3) on the stored value s of the 8-bit
// buffer: keep = s, zero = 0, replace = the reference value, incr = min(s + 1, 255) (saturates),
// incr_wrap = (s + 1) mod 256, decr = max(s − 1, 0) (saturates), decr_wrap = (s − 1) mod 256,
// invert = ~s. The result is written through the face's write mask: the new value is
// (result & write_mask) | (s & ~write_mask).
enum class StencilOp : std::uint8_t { keep, zero, replace, incr, incr_wrap, decr, decr_wrap, invert };

// The stencil state of one face: glStencilFuncSeparate(face, function, ref, value_mask),
// glStencilMaskSeparate(face, write_mask), glStencilOpSeparate(face, sfail, dpfail, dppass).
//   * sfail: the stencil test failed (the depth test is not run);
//   * dpfail: the stencil test passed, the depth test failed;
//   * dppass: both passed (a disabled depth test passes).
// ref is clamped to [0, 255] when used, as GL clamps it to the buffer's range [0, 2^8 − 1]. GL's
// masks are GLuint; only their low 8 bits reach an 8-bit buffer, so they are bytes here.
struct StencilFace {
    StencilFunction function = StencilFunction::always;
    int ref = 0;
    std::uint8_t value_mask = 0xFF, write_mask = 0xFF;
    StencilOp sfail = StencilOp::keep, dpfail = StencilOp::keep, dppass = StencilOp::keep;
    bool operator==(const StencilFace&) const = default;
};

// glEnable(GL_STENCIL_TEST) and the two faces. A triangle's face is its facing in window
// coordinates: front = counter-clockwise (glFrontFace(GL_CCW), as everywhere here), back =
// clockwise. With the test disabled the stencil buffer is neither tested nor written (GL: "as if
// the test always passes", and no update). The defaults are GL's: disabled, ALWAYS, ref 0, masks
// 0xFF, every operation KEEP. The test, its updates and when they run: fragment_ops.hpp.
struct StencilState {
    bool enabled = false;
    StencilFace front, back;
    bool operator==(const StencilState&) const = default;
};

// Tile sizes accepted (RenderState::tile_size, always even): tiles start on even pixels so
// that no 2×2 quad straddles two tiles, and 2 is one quad. 1024 is a bound on what is
// accepted, not a limit of the rasterizer (larger tiles would only leave threads idle).
inline constexpr int kMinTileSize = 2;
inline constexpr int kMaxTileSize = 1024;

struct Viewport {
    int x = 0, y = 0;           // lower-left corner, in pixels
    int width = 0, height = 0;  // in pixels
};

struct RenderState {
    Viewport viewport;

    // Window coordinates are snapped to 1/2^subpixel_bits of a pixel before coverage,
    // culling and barycentric setup (see fixed_point.hpp). 8 matches llvmpipe and
    // D3D-class GPUs; OpenGL allows as few as 4 (query GL_SUBPIXEL_BITS on your GPU).
    int subpixel_bits = 8;

    CullMode cull = CullMode::none;
    Scissor scissor;
    StencilState stencil;
    DepthTest depth_test = DepthTest::less;
    bool depth_write = true;  // glDepthMask; nothing is written with the depth test off
    PolygonOffset polygon_offset;

    BlendState blend;                     // every colour target's, unless target_blend[i] is set
    // glEnablei(GL_BLEND, i), glBlendFuncSeparatei(i, ...), glBlendEquationSeparatei(i, ...),
    // glColorMaski(i, ...): target i's own state in place of `blend` (blend_state_of).
    std::array<std::optional<BlendState>, kMaxColorTargets> target_blend{};
    glm::vec4 blend_constant{0.0f};       // glBlendColor

    // Multisampled framebuffers only (GL 4.6 §14.3.1: with one sample, neither has any effect).
    //
    // glEnable(GL_SAMPLE_SHADING) + glMinSampleShading(v) (§14.9.3.1): 0 is disabled (GL's
    // default). The shader runs once per covered sample (shader.hpp, "Multisample shading") when
    // ceil(v · N) > 1 for N samples -- Mesa's count of invocations per fragment -- and once per
    // pixel otherwise: GL asks for at least ceil(v · N) distinct invocations and lets an
    // implementation run more, and the reference, like llvmpipe (lp_state_fs.c: min_samples is 1
    // or every sample), runs all N. v is clamped to [0, 1] as GL clamps it; NaN is an InputError.
    float min_sample_shading = 0.0f;
    // glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE) (§17.3.1): the alpha a of the shader's colour (as the
    // shader wrote it, before any clamping or conversion) keeps sample s of the N when
    // a > s / N -- the first ceil(a · N) samples for a in [0, 1]: none at 0, sample 0 alone up to
    // 1/N, all N above (N − 1)/N; NaN keeps none. GL leaves the mapping to the implementation;
    // this one is llvmpipe's (lp_state_fs.c, lp_build_sample_alpha_to_coverage), measured sample
    // for sample by tests/gl/test_msaa_shading_vs_reference.cpp. No dithering. ANDed with the
    // coverage before late tests; the colour's alpha is written unchanged.
    bool alpha_to_coverage = false;

    // Square screen tiles, in pixels; an even number from kMinTileSize to kMaxTileSize. The
    // image does not depend on it, only the speed does.
    int tile_size = 64;

    // Worker threads for the parallel stages; 0 means "as many as OpenMP offers". The image
    // does not depend on it.
    int threads = 0;

    // Shade a lane-parallel fragment shader (fragment_lanes.hpp) four fragments at a time where
    // the lane path applies, and a lane-parallel vertex shader (shader.hpp,
    // vertex_shader_lane_parallel) four vertices at a time; false runs their scalar operator()
    // everywhere. The image does not depend on it (tests/vis/test_reference_images.cpp renders
    // every golden image both ways).
    bool lane_shading = true;

    // Rasterize with the raster stage's AVX2 build on an x86-64 CPU that has AVX2
    // (instruction_set.hpp); false runs the baseline build everywhere. The image does not depend
    // on it (tests/vis/test_reference_images.cpp renders every golden image both ways).
    bool instruction_set_dispatch = true;
};

// The blending and write mask colour target `target` (0 <= target < kMaxColorTargets) is drawn with.
inline const BlendState& blend_state_of(const RenderState& state, int target) {
    const std::optional<BlendState>& own = state.target_blend[static_cast<std::size_t>(target)];
    return own ? *own : state.blend;
}

// Whether RenderState::min_sample_shading `v` makes a draw on `samples` samples shade per
// sample: ceil(clamp(v, 0, 1) · samples) > 1 (NaN: no; validate_render_state rejects it).
constexpr bool min_sample_shading_per_sample(float v, int samples) {
    const float c = v > 1.0f ? 1.0f : v;
    return c * static_cast<float>(samples) > 1.0f;
}

}  // namespace baryviz
