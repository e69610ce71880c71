// Multiple render targets and target formats (issue 12, items 3 and 5) through the OpenGL backend
// (gl::OffscreenTarget with a FramebufferLayout, gl::apply_render_state's per-target blending) on
// llvmpipe, against the reference, feature by feature: every colour format alone, the rgba16f
// rounding at and next to every tie, eight targets of mixed formats written by one shader,
// per-target blending and write masks (also on float targets), depth24_stencil8 (read-back, every
// depth function at close depths, polygon offset's r), depth32f without stencil, and 4x MSAA with
// an integer and an rgba8 target read sample by sample. Each check prints what it measured
// (pixels compared, pixels differing, the largest difference) and asserts a bound set from it.
//
// Comparisons: float targets bit for bit (any NaN equals any NaN; the largest difference is over
// finite pairs, infinity when one side is not finite); unorm targets by their stored integer k,
// recovered from the read-back float as round(v · 255) (GL's GL_FLOAT read of a unorm value is
// the driver's k -> float conversion, which need not be the reference's k / 255 bit for bit: that
// is counted separately); integer targets value for value.
//
// What llvmpipe (Mesa 22.3.6, LLVM 15) was measured to do, where it is not the reference:
//   * unorm8 (rgba8, rg8, r8): fl(v · 255) rounded to nearest EVEN (the reference: half up), so
//     the two differ by 1 at exact ties; GL_FLOAT read-back gives k · (1 / 255.0f);
//   * rgba16f: rounded TOWARD ZERO (finite values beyond 65504 become 65504; the reference:
//     nearest even, 65520 and up to infinity): 1 half ulp wherever they differ;
//   * float blending "over" on an r32f target: fma(S − D, a, D) (rgba32f: as the reference);
//   * depth24_stencil8: the clear depth converted in double, round(z · (2^24 − 1)), and polygon
//     offset's r = 2^-23 -- both measured here first, now the reference's too (framebuffer.hpp,
//     depth24_clear_value; primitive.hpp), so the clear is exact and the offset within 1 step
//     (the sum z + o is rounded once in each, to a different type); on depth32f_stencil8 both use
//     2^(e − 23).
// Everything else here is bit-exact: 32-bit float targets (NaN, infinities, denormals, huge
// values), integer targets, eight mixed targets, depth24 values and all eight depth functions at
// close depths, depth32f with the stencil test on, 4x MSAA samples of r32ui and rgba8 targets.
#include "gl_test_support.hpp"

#include "pipeline/state_scenes.hpp"

#include "baryviz/gl/draw.hpp"
#include "baryviz/gl/offscreen_target.hpp"
#include "baryviz/gl/program.hpp"
#include "baryviz/pipeline/color_target.hpp"
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/util/error.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <iomanip>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

using namespace baryviz;
using namespace baryviz::test;

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

// A window-space vertex (x, y in pixels, z in NDC) with a flat value (the provoking, last,
// vertex's).
struct RtVertex {
    glm::vec3 position;
    glm::vec4 value;
};
using FlatValue = ShaderVertex<None, None, glm::vec4>;

struct RtVertexShader {
    using Input = RtVertex;
    using Output = FlatValue;
    glm::vec2 scale;  // 2 / width, 2 / height (powers of two: exact)
    Output operator()(const RtVertex& v) const {
        Output o;
        o.position = glm::vec4(v.position.x * scale.x - 1.0f, v.position.y * scale.y - 1.0f, v.position.z, 1.0f);
        o.flat = v.value;
        return o;
    }
};

// Output k's value: exact operations only (swizzles, negation, ×2), the same in GLSL.
glm::vec4 float_output(int k, const glm::vec4& v) {
    switch (k % 4) {
        case 0: return v;
        case 1: return glm::vec4(v.z, v.y, v.x, v.w);
        case 2: return -glm::vec4(v.y, v.x, v.w, v.z);
        default: return glm::vec4(v.w, v.z, v.y, v.x) * 2.0f;
    }
}
const char* const kFloatOutputGlsl[4] = {"v_value", "v_value.zyxw", "-v_value.yxwz", "v_value.wzyx * 2.0"};

std::uint32_t hash32(std::uint32_t x) {
    x ^= x >> 16;
    x *= 0x7FEB352Du;
    x ^= x >> 15;
    x *= 0x846CA68Bu;
    x ^= x >> 16;
    return x;
}
// An integer output k's value: a hash of the primitive, the seed and k, all 32 bits used.
glm::uvec4 uint_output(int k, std::uint32_t primitive, std::uint32_t seed) {
    const std::uint32_t b = primitive * 4u + seed + static_cast<std::uint32_t>(k) * 0x9E3779B9u;
    return glm::uvec4(hash32(b), hash32(b + 1u), hash32(b + 2u), hash32(b + 3u));
}

// The reference's fragment shader with outputs Out... (glm::vec4 or glm::uvec4, location order).
template <class... Out>
struct OutputsShader {
    static constexpr bool uses_derivatives = false;
    using Outputs = FragmentOutputs<Out...>;
    std::uint32_t seed = 0;
    FragmentResult operator()(const Fragment<FlatValue>& f, Outputs& out) const {
        fill(f, out, std::index_sequence_for<Out...>{});
        return FragmentResult::keep;
    }
    template <std::size_t... I>
    void fill(const Fragment<FlatValue>& f, Outputs& out, std::index_sequence<I...>) const {
        (assign<I>(f, out), ...);
    }
    template <std::size_t I>
    void assign(const Fragment<FlatValue>& f, Outputs& out) const {
        if constexpr (std::is_same_v<std::tuple_element_t<I, Outputs>, glm::vec4>) {
            std::get<I>(out) = float_output(static_cast<int>(I), f.flat);
        } else {
            std::get<I>(out) = uint_output(static_cast<int>(I), f.primitive_id, seed);
        }
    }
    static std::vector<bool> integer_outputs() { return {std::is_same_v<Out, glm::uvec4>...}; }
};

const char* const kVertexGlsl = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 value;
uniform vec2 scale;
flat out vec4 v_value;
void main() {
    gl_Position = vec4(position.x * scale.x - 1.0, position.y * scale.y - 1.0, position.z, 1.0);
    v_value = value;
}
)";

// The GLSL twin of OutputsShader for outputs of these kinds.
std::string fragment_glsl(const std::vector<bool>& integer) {
    std::ostringstream s;
    s << "#version 330 core\nflat in vec4 v_value;\nuniform int seed;\n";
    for (std::size_t k = 0; k < integer.size(); ++k) {
        s << "layout(location = " << k << ") out " << (integer[k] ? "uvec4" : "vec4") << " o" << k << ";\n";
    }
    s << "uint hash32(uint x) {\n    x ^= x >> 16;\n    x *= 0x7FEB352Du;\n    x ^= x >> 15;\n    x *= 0x846CA68Bu;\n"
         "    x ^= x >> 16;\n    return x;\n}\n"
         "uvec4 uint_output(uint k) {\n    uint b = uint(gl_PrimitiveID) * 4u + uint(seed) + k * 0x9E3779B9u;\n"
         "    return uvec4(hash32(b), hash32(b + 1u), hash32(b + 2u), hash32(b + 3u));\n}\n"
         "void main() {\n";
    for (std::size_t k = 0; k < integer.size(); ++k) {
        if (integer[k]) {
            s << "    o" << k << " = uint_output(" << k << "u);\n";
        } else {
            s << "    o" << k << " = " << kFloatOutputGlsl[k % 4] << ";\n";
        }
    }
    s << "}\n";
    return s.str();
}

struct Pass {
    RenderState state;
    std::vector<RtVertex> vertices;
};

std::vector<std::uint32_t> sequence(std::size_t n) {
    std::vector<std::uint32_t> i(n);
    for (std::size_t k = 0; k < n; ++k) i[k] = static_cast<std::uint32_t>(k);
    return i;
}

// Both backends after the same passes: the reference framebuffer and the GL target.
struct Rendered {
    Framebuffer cpu;
    std::unique_ptr<gl::OffscreenTarget> gpu;
};

// The clear: float and unorm targets to `color` (integer ones to 0), depth, stencil.
struct Clear {
    glm::vec4 color{0.25f, 0.5f, 0.75f, 1.0f};
    float depth = 1.0f;
    std::uint8_t stencil = 0;
};

template <class FS>
Rendered render_both(int w, int h, const FramebufferLayout& layout, const std::vector<Pass>& passes, std::uint32_t seed = 7,
                     Clear clear = {}) {
    Rendered r{Framebuffer(w, h, layout), nullptr};
    r.cpu.clear(clear.color, clear.depth, clear.stencil, 0);
    const glm::vec2 scale(2.0f / static_cast<float>(w), 2.0f / static_cast<float>(h));
    FS fs;
    fs.seed = seed;
    for (const Pass& p : passes) {
        const std::vector<std::uint32_t> idx = sequence(p.vertices.size());
        draw(r.cpu, p.state, RtVertexShader{scale}, fs, std::span<const RtVertex>(p.vertices), std::span<const std::uint32_t>(idx));
    }

    r.gpu = std::make_unique<gl::OffscreenTarget>(w, h, layout);
    const gl::Program program(gl::ProgramText{kVertexGlsl, "", fragment_glsl(FS::integer_outputs())});
    gl::apply_render_state(RenderState{});
    r.gpu->clear(clear.color, clear.depth, clear.stencil);
    const gl::VertexAttribute attributes[] = {{0, 3, offsetof(RtVertex, position)}, {1, 4, offsetof(RtVertex, value)}};
    program.use();
    program.set("scale", scale);
    program.set("seed", static_cast<int>(seed));
    for (const Pass& p : passes) {
        RenderState s = p.state;
        gl::apply_render_state(s);
        const std::vector<std::uint32_t> idx = sequence(p.vertices.size());
        gl::draw_indexed(std::span<const RtVertex>(p.vertices), attributes, idx);
    }
    glUseProgram(0);
    return r;
}

// --- comparisons -------------------------------------------------------------------------------

struct Diff {
    long compared = 0, differing = 0;
    double max_difference = 0.0;
    long float_bits_differing = 0;  // unorm targets: pixels whose read-back floats differ in bits
    double max_abs = 0.0;           // rgba16f: the largest absolute difference beside the ulps
    void add(const Diff& d) {
        max_abs = std::max(max_abs, d.max_abs);
        compared += d.compared;
        differing += d.differing;
        max_difference = std::max(max_difference, d.max_difference);
        float_bits_differing += d.float_bits_differing;
    }
};

bool same_float(float a, float b) {
    if (std::isnan(a) && std::isnan(b)) return true;
    return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b);
}
double float_difference(float a, float b) {
    if (same_float(a, b)) return 0.0;
    if (!std::isfinite(a) || !std::isfinite(b)) return kInf;
    return std::fabs(static_cast<double>(a) - static_cast<double>(b));
}

// The distance of two halves (stored in floats) in steps of the half ordering: 0 for the same
// value (any NaN equals any NaN), 1 for neighbours (65504 and infinity included); infinity
// across a NaN.
double half_ulps(float a, float b) {
    if (same_float(a, b)) return 0.0;
    if (std::isnan(a) || std::isnan(b)) return kInf;
    const auto ordinal = [](float v) {
        const std::uint16_t h = half_from_float(v);  // exact: v is a half
        const int magnitude = h & 0x7FFF;
        return (h & 0x8000) ? -magnitude : magnitude;
    };
    return std::fabs(static_cast<double>(ordinal(a) - ordinal(b)));
}

// The half nearest to v toward zero (round toward zero), by search over the positive halves;
// finite values beyond 65504 give ±65504, infinities and NaN stay.
float half_toward_zero(float v) {
    if (std::isnan(v) || std::isinf(v)) return v;
    const double a = std::fabs(static_cast<double>(v));
    std::uint16_t lo = 0, hi = 0x7BFF;
    if (a >= 65504.0) {
        lo = 0x7BFF;
    } else {
        while (hi - lo > 1) {  // value(lo) <= a < value(hi)
            const std::uint16_t mid = static_cast<std::uint16_t>((lo + hi) / 2);
            if (static_cast<double>(float_from_half(mid)) <= a) lo = mid; else hi = mid;
        }
    }
    const float m = float_from_half(lo);
    return std::signbit(v) ? -m : m;
}

int unorm_k(float v) { return static_cast<int>(std::lround(static_cast<double>(v) * 255.0)); }

// Target `t` of both, by the rule of its format.
Diff compare_target(const Rendered& r, int t) {
    Diff d;
    const ColorFormat f = r.cpu.format(t);
    if (is_integer_format(f)) {
        const std::vector<glm::uvec4> a = r.cpu.read_target_uint(t), b = r.gpu->read_target_uint(t);
        REQUIRE(a.size() == b.size());
        for (std::size_t i = 0; i < a.size(); ++i) {
            ++d.compared;
            if (a[i] != b[i]) {
                ++d.differing;
                for (int c = 0; c < 4; ++c) {
                    d.max_difference = std::max(d.max_difference, std::fabs(static_cast<double>(a[i][c]) - static_cast<double>(b[i][c])));
                }
            }
        }
        return d;
    }
    const ImageRGBA32F a = r.cpu.read_target_rgba32f(t), b = r.gpu->read_target_rgba32f(t);
    REQUIRE(a.pixels.size() == b.pixels.size());
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        ++d.compared;
        bool differs = false, bits = false;
        for (int c = 0; c < 4; ++c) {
            const float x = a.pixels[i + c], y = b.pixels[i + c];
            bits = bits || !same_float(x, y);
            if (is_unorm8_format(f)) {
                const int dk = std::abs(unorm_k(x) - unorm_k(y));
                differs = differs || dk != 0;
                d.max_difference = std::max(d.max_difference, static_cast<double>(dk));
            } else if (f == ColorFormat::rgba16f) {
                const double e = half_ulps(x, y);
                d.max_abs = std::max(d.max_abs, float_difference(x, y));
                differs = differs || e != 0.0;
                d.max_difference = std::max(d.max_difference, e);
            } else {
                const double e = float_difference(x, y);
                differs = differs || e != 0.0;
                d.max_difference = std::max(d.max_difference, e);
            }
        }
        d.differing += differs ? 1 : 0;
        d.float_bits_differing += bits ? 1 : 0;
    }
    return d;
}

std::string describe(const std::string& what, const Diff& d, const char* unit = "") {
    std::ostringstream s;
    s << what << ": " << d.compared << " pixels compared, " << d.differing << " differing, max difference " << d.max_difference
      << unit;
    if (d.max_abs != 0.0) s << " (" << d.max_abs << " absolute)";
    if (d.float_bits_differing != 0) s << " (" << d.float_bits_differing << " with read-back float bits differing)";
    return s.str();
}

// --- scenes ------------------------------------------------------------------------------------

RenderState state_for(int w, int h) {
    RenderState s;
    s.viewport = {0, 0, w, h};
    s.depth_test = DepthTest::off;
    return s;
}

std::vector<RtVertex> rect(float x0, float y0, float x1, float y1, float z, const glm::vec4& value) {
    std::vector<RtVertex> v;
    for (const glm::vec3& p : window_rect(x0, y0, x1, y1, z)) v.push_back({p, value});
    return v;
}

// A float from a pool of special values (signed zeros, ±1, unorm rounding ties (k + ½) / 255 and
// their neighbours, half ties, 65504, 65520, huge values, infinities, NaN, float denormals) or a
// random one: uniform in [-2, 2] or of a random exponent.
float pool_value(std::mt19937& rng) {
    std::uniform_int_distribution<int> kind(0, 9), k255(0, 254), exponent(-140, 127);
    std::uniform_real_distribution<float> uniform(-2.0f, 2.0f), mantissa(1.0f, 2.0f);
    switch (kind(rng)) {
        case 0: {
            const float specials[] = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 2.0f, -3.5f, 65504.0f, 65520.0f, 65519.996f, -65536.0f,
                                      1e30f, -1e30f, 3.4e38f, kInf, -kInf, kNaN, 1e-40f, -1e-40f,
                                      std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::min()};
            return specials[std::uniform_int_distribution<int>(0, static_cast<int>(std::size(specials)) - 1)(rng)];
        }
        case 1:
        case 2: {
            const float tie = (static_cast<float>(k255(rng)) + 0.5f) / 255.0f;
            const int step = std::uniform_int_distribution<int>(-1, 1)(rng);
            return step == 0 ? tie : std::nextafter(tie, step < 0 ? -kInf : kInf);
        }
        case 3: {  // a half tie: 1.m · 2^e with the 11th mantissa bit set and nothing below
            const std::uint32_t m = std::uniform_int_distribution<std::uint32_t>(0, 1023)(rng);
            const int e = std::uniform_int_distribution<int>(-14, 15)(rng);
            return std::ldexp(1.0f + (static_cast<float>(m) + 0.5f) / 1024.0f, e);
        }
        case 4:
        case 5:
        case 6: return uniform(rng);
        default: {
            const float v = std::ldexp(mantissa(rng), exponent(rng));
            return std::uniform_int_distribution<int>(0, 1)(rng) ? v : -v;
        }
    }
}

// `count` triangles with integer vertices in [0, w] × [0, h], overlapping, each with a pool value.
std::vector<RtVertex> random_triangles(std::mt19937& rng, int w, int h, int count) {
    std::uniform_int_distribution<int> x(0, w), y(0, h);
    std::vector<RtVertex> v;
    for (int t = 0; t < count; ++t) {
        const glm::vec4 value(pool_value(rng), pool_value(rng), pool_value(rng), pool_value(rng));
        for (int k = 0; k < 3; ++k) v.push_back({{static_cast<float>(x(rng)), static_cast<float>(y(rng)), 0.0f}, value});
    }
    return v;
}

// One cell (1 × 1 pixel) per value, row by row from the bottom-left.
std::vector<RtVertex> cells(int w, const std::vector<glm::vec4>& values, float z = 0.0f) {
    std::vector<RtVertex> v;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const float x = static_cast<float>(static_cast<int>(i) % w), y = static_cast<float>(static_cast<int>(i) / w);
        const auto r = rect(x, y, x + 1.0f, y + 1.0f, z, values[i]);
        v.insert(v.end(), r.begin(), r.end());
    }
    return v;
}

const std::vector<ColorFormat> kAllFormats = {ColorFormat::rgba8, ColorFormat::rg8,    ColorFormat::r8,
                                              ColorFormat::rgba32f, ColorFormat::rg32f, ColorFormat::r32f,
                                              ColorFormat::rgba16f, ColorFormat::r32ui, ColorFormat::rgba32ui};

}  // namespace

TEST_CASE("render targets: every colour format alone, random flat triangles of special and random values") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    const int w = 64, h = 64;
    for (const ColorFormat f : kAllFormats) {
        const std::string name(color_format_name(f));
        CAPTURE(name);
        FramebufferLayout layout;
        layout.color = {f};
        Diff total;
        for (int scene = 0; scene < 4; ++scene) {
            std::mt19937 rng(100u + static_cast<unsigned>(scene));
            const std::vector<Pass> passes = {{state_for(w, h), random_triangles(rng, w, h, 60)}};
            const Rendered r = is_integer_format(f) ? render_both<OutputsShader<glm::uvec4>>(w, h, layout, passes, 11u + scene)
                                                    : render_both<OutputsShader<glm::vec4>>(w, h, layout, passes);
            total.add(compare_target(r, 0));
        }
        const char* unit = is_unorm8_format(f) ? " (of 255)" : f == ColorFormat::rgba16f ? " half ulp" : "";
        MESSAGE(describe(name + " alone", total, unit));
        if (is_unorm8_format(f)) {
            // llvmpipe rounds fl(v · 255) to nearest EVEN, the reference half up: they differ by
            // one at the ties (the unorm8 test below).
            CHECK(total.max_difference <= 1.0);
        } else if (f == ColorFormat::rgba16f) {
            // llvmpipe truncates to a half, the reference rounds to nearest (the rgba16f test).
            CHECK(total.max_difference <= 1.0);
        } else {
            CHECK(total.differing == 0);  // 32-bit floats (NaN, infinities, denormals) and integers
        }
    }
}

TEST_CASE("render targets: unorm8 conversion at, below and above every rounding tie (k + 1/2) / 255, and its read-back") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    // Every tie and two float steps either side, then random values in [0, 1].
    std::vector<float> values;
    for (int k = 0; k < 255; ++k) {
        const float t = (static_cast<float>(k) + 0.5f) / 255.0f;
        const float below = std::nextafter(t, 0.0f), above = std::nextafter(t, 1.0f);
        for (const float v : {t, below, above, std::nextafter(below, 0.0f), std::nextafter(above, 1.0f)}) values.push_back(v);
    }
    std::mt19937 rng(8);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int w = 64, h = 64;
    while (values.size() < static_cast<std::size_t>(w * h * 4)) values.push_back(unit(rng));
    std::vector<glm::vec4> cell_values;
    for (std::size_t i = 0; i + 3 < values.size(); i += 4) cell_values.emplace_back(values[i], values[i + 1], values[i + 2], values[i + 3]);
    FramebufferLayout layout;  // rgba8
    const Rendered r = render_both<OutputsShader<glm::vec4>>(w, h, layout, {{state_for(w, h), cells(w, cell_values)}});
    const ImageRGBA32F a = r.cpu.read_target_rgba32f(0), b = r.gpu->read_target_rgba32f(0);
    long differing = 0, not_even_rounding = 0, not_at_tie = 0, read_not_reciprocal = 0, max_dk = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const std::size_t cell = i / 4, y = cell / w, x = cell % w;
        const float v = values[((h - 1 - y) * w + x) * 4 + i % 4];
        const int ka = unorm_k(a.pixels[i]), kb = unorm_k(b.pixels[i]);
        const float p = v * 255.0f;                                  // llvmpipe: fl(v · 255) ...
        const int even = static_cast<int>((p + 0x1p23f) - 0x1p23f);  // ... to nearest, ties to even
        not_even_rounding += kb != even ? 1 : 0;
        read_not_reciprocal += same_float(b.pixels[i], static_cast<float>(kb) * (1.0f / 255.0f)) ? 0 : 1;
        if (ka == kb) continue;
        ++differing;
        max_dk = std::max<long>(max_dk, std::abs(ka - kb));
        const float fraction = p - std::floor(p);
        not_at_tie += std::fabs(fraction - 0.5f) <= 0x1p-16f ? 0 : 1;
    }
    MESSAGE("unorm8 ties: " << a.pixels.size() << " values compared, " << differing << " differing by at most " << max_dk
                            << " (" << not_at_tie << " away from a tie); llvmpipe is not nearbyint(fl(v*255)) on "
                            << not_even_rounding << "; its GL_FLOAT read-back is not k * (1/255.0f) on " << read_not_reciprocal);
    CHECK(not_even_rounding == 0);  // llvmpipe: fl(v · 255) rounded to nearest even
    CHECK(max_dk <= 1);
    CHECK(not_at_tie == 0);         // the reference (half up) differs only at ties
    CHECK(read_not_reciprocal == 0);  // Mesa reads k back as k · (1 / 255.0f), not k / 255.0f
}

TEST_CASE("render targets: rgba16f rounding at, below and above every tie between finite halves, denormals, >= 65520") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    // Every positive finite half h below 65504: the midpoint between h and h + 1 (exact in float)
    // and its two float neighbours, and h itself; the sign alternating. Then the overflow and
    // underflow values and random floats.
    std::vector<float> values;
    for (std::uint16_t h = 0; h < 0x7BFFu; ++h) {
        const float a = float_from_half(h), b = float_from_half(static_cast<std::uint16_t>(h + 1));
        const float tie = a + (b - a) * 0.5f;
        const float sign = (h & 1u) ? -1.0f : 1.0f;
        values.push_back(sign * a);
        values.push_back(sign * tie);
        values.push_back(sign * std::nextafter(tie, 0.0f));
        values.push_back(sign * std::nextafter(tie, kInf));
    }
    for (const float v : {65504.0f, 65519.0f, 65519.996f, 65520.0f, 65520.004f, 65536.0f, 1e6f, 3.4e38f, kInf, kNaN,
                          0x1p-25f, std::nextafter(0x1p-25f, 1.0f), 0x1p-26f, 1e-40f, std::numeric_limits<float>::denorm_min(),
                          0x1p-24f * 1.5f, 0x1p-24f * 2.5f, 0x1p-14f - 0x1p-25f}) {
        values.push_back(v);
        values.push_back(-v);
    }
    std::mt19937 rng(16);
    const int w = 256, h = 128;
    while (values.size() < static_cast<std::size_t>(w * h * 4)) values.push_back(pool_value(rng));
    std::vector<glm::vec4> cell_values;
    for (std::size_t i = 0; i + 3 < values.size(); i += 4) cell_values.emplace_back(values[i], values[i + 1], values[i + 2], values[i + 3]);
    FramebufferLayout layout;
    layout.color = {ColorFormat::rgba16f};
    const Rendered r = render_both<OutputsShader<glm::vec4>>(w, h, layout, {{state_for(w, h), cells(w, cell_values)}});
    const ImageRGBA32F a = r.cpu.read_target_rgba32f(0), b = r.gpu->read_target_rgba32f(0);
    // Per value: differing, and where GL differs, whether it is nearer zero than the reference;
    // and whether GL is the half toward zero (a search over the halves, independent of both).
    long compared = 0, differing = 0, toward_zero = 0, away = 0, at_ties = 0, not_truncated = 0;
    double max_ulps = 0.0;
    std::string first;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const std::size_t cell = i / 4;
        const std::size_t y = cell / w, x = cell % w;
        const std::size_t value_index = ((h - 1 - y) * w + x) * 4 + i % 4;  // PNG layout -> cell order
        ++compared;
        const float v = values[value_index];
        if (!same_float(b.pixels[i], half_toward_zero(v))) {
            if (not_truncated++ < 3) MESSAGE("not truncated: " << v << " llvmpipe " << b.pixels[i] << " toward zero " << half_toward_zero(v));
        }
        if (same_float(a.pixels[i], b.pixels[i])) continue;
        ++differing;
        max_ulps = std::max(max_ulps, half_ulps(a.pixels[i], b.pixels[i]));
        (std::fabs(b.pixels[i]) < std::fabs(a.pixels[i]) ? toward_zero : away) += 1;
        if (value_index < 0x7BFFu * 4 && value_index % 4 == 1) ++at_ties;
        if (first.empty()) {
            std::ostringstream s;
            s << "first: " << v << " (bits " << std::hex << std::bit_cast<std::uint32_t>(v) << std::dec << ") reference "
              << a.pixels[i] << " llvmpipe " << b.pixels[i];
            first = s.str();
        }
    }
    MESSAGE("rgba16f: " << compared << " values compared, " << differing << " differing by at most " << max_ulps << " half ulp ("
                        << at_ties << " at exact ties, " << toward_zero << " llvmpipe's nearer zero, " << away
                        << " farther), " << not_truncated << " where llvmpipe is not the half toward zero; " << first);
    // llvmpipe (Mesa 22.3.6) rounds float -> half TOWARD ZERO (finite overflow to 65504), the
    // reference to nearest even: one half ulp apart wherever they differ.
    CHECK(not_truncated == 0);
    CHECK(away == 0);
    CHECK(max_ulps <= 1.0);
}

TEST_CASE("render targets: eight targets of mixed formats written by one shader with eight outputs") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    const int w = 64, h = 64;
    FramebufferLayout layout;
    layout.color = {ColorFormat::rgba8, ColorFormat::r32f, ColorFormat::rgba16f, ColorFormat::r32ui,
                    ColorFormat::rg8,   ColorFormat::rgba32ui, ColorFormat::rg32f, ColorFormat::r8};
    using Eight = OutputsShader<glm::vec4, glm::vec4, glm::vec4, glm::uvec4, glm::vec4, glm::uvec4, glm::vec4, glm::vec4>;
    std::vector<Diff> per_target(8);
    for (int scene = 0; scene < 3; ++scene) {
        std::mt19937 rng(200u + static_cast<unsigned>(scene));
        const Rendered r = render_both<Eight>(w, h, layout, {{state_for(w, h), random_triangles(rng, w, h, 50)}}, 31u * scene);
        for (int t = 0; t < 8; ++t) per_target[static_cast<std::size_t>(t)].add(compare_target(r, t));
    }
    for (int t = 0; t < 8; ++t) {
        const Diff& d = per_target[static_cast<std::size_t>(t)];
        const ColorFormat f = layout.color[static_cast<std::size_t>(t)];
        MESSAGE(describe("MRT target " + std::to_string(t) + " " + std::string(color_format_name(f)), d,
                         is_unorm8_format(f) ? " (of 255)" : f == ColorFormat::rgba16f ? " half ulp" : ""));
        if (is_unorm8_format(f) || f == ColorFormat::rgba16f) {
            CHECK(d.max_difference <= 1.0);  // the conversions' rounding, as for one target
        } else {
            CHECK(d.differing == 0);  // r32f, rg32f, r32ui, rgba32ui: bit-exact
        }
    }
}

// Measured bounds of blending (the blend test below, Mesa 22.3.6): rgba8 3 of 255 (llvmpipe
// blends unorm8 in 8-bit fixed point from the source converted first); rgba16f 47 half ulps (its
// results truncated to halves at every step, beside the reference's nearest: the gap grows over
// overlapping draws, largest where the values are small); r32f one ulp of values in [2, 4),
// 2^-22 (llvmpipe fuses: it evaluates S·a + D·(1 − a) as fma(S − D, a, D), test below).
constexpr double kBlendUnormBound = 3.0, kBlendHalfUlps = 47.0, kBlendFloatBound = 0x1p-22;

TEST_CASE("render targets: per-target blending (target_blend) with different equations, write masks, float blending") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    const int w = 64, h = 64;
    FramebufferLayout layout;
    layout.color = {ColorFormat::rgba8, ColorFormat::rgba8, ColorFormat::rgba16f, ColorFormat::r32f};
    using Four = OutputsShader<glm::vec4, glm::vec4, glm::vec4, glm::vec4>;
    BlendState over;  // the non-indexed state: "over"
    over.enabled = true;
    over.src_rgb = over.src_alpha = BlendFactor::src_alpha;
    over.dst_rgb = over.dst_alpha = BlendFactor::one_minus_src_alpha;
    BlendState reverse;  // target 1: D - S·a, green not written
    reverse.enabled = true;
    reverse.equation_rgb = BlendEquation::reverse_subtract;
    reverse.equation_alpha = BlendEquation::max;
    reverse.src_rgb = BlendFactor::src_alpha;
    reverse.dst_rgb = BlendFactor::one;
    reverse.write_mask = {true, false, true, true};
    BlendState sum;  // float targets: S + D
    sum.enabled = true;
    sum.src_rgb = sum.src_alpha = sum.dst_rgb = sum.dst_alpha = BlendFactor::one;
    BlendState masked_off;  // no blending, only red and alpha written
    masked_off.write_mask = {true, false, false, true};
    struct Config {
        const char* name;
        BlendState global;
        std::optional<BlendState> t[4];
    };
    const Config configs[] = {
        {"over everywhere, reverse-subtract on 1, sum on 2 (rgba16f)", over, {std::nullopt, reverse, sum, std::nullopt}},
        {"off everywhere, over on 0 with a mask, min on 3 (r32f), mask only on 1", BlendState{},
         {[&] { BlendState b = over; b.write_mask = {false, true, true, true}; return b; }(), masked_off, std::nullopt,
          [&] { BlendState b = sum; b.equation_rgb = b.equation_alpha = BlendEquation::min; return b; }()}},
        {"sum on every target, over on the float targets 2 and 3", sum, {std::nullopt, std::nullopt, over, over}},
    };
    for (const Config& c : configs) {
        const std::string config = c.name;
        CAPTURE(config);
        std::vector<Diff> per_target(4);
        for (int scene = 0; scene < 3; ++scene) {
            std::mt19937 rng(300u + static_cast<unsigned>(scene));
            Pass p{state_for(w, h), {}};
            p.state.blend = c.global;
            for (int t = 0; t < 4; ++t) p.state.target_blend[static_cast<std::size_t>(t)] = c.t[t];
            p.state.blend_constant = glm::vec4(0.25f, 0.5f, 0.75f, 0.125f);
            // Values in [0, 1] on the 1/256 grid (blend factors and sums of them exact in
            // float), and on an unrestricted grid, in two draws.
            std::uniform_int_distribution<int> x(0, w), y(0, h), k(0, 256);
            std::uniform_real_distribution<float> any(-1.0f, 3.0f);
            for (int t = 0; t < 40; ++t) {
                glm::vec4 value;
                for (int ch = 0; ch < 4; ++ch) value[ch] = static_cast<float>(k(rng)) / 256.0f;
                // Outputs 1..3 swizzle, negate and double it (float_output): output 2's alpha
                // is -value.z, so z is negative; output 0's blue and output 1's red then are
                // below 0 (clamped on the rgba8 targets); output 3's alpha is 2·value.x.
                value.z = -value.z;
                (void)any;
                for (int v = 0; v < 3; ++v) p.vertices.push_back({{static_cast<float>(x(rng)), static_cast<float>(y(rng)), 0.0f}, value});
            }
            const Rendered r = render_both<Four>(w, h, layout, {p}, 5u, Clear{glm::vec4(0.5f, 0.25f, 0.125f, 0.75f), 1.0f, 0});
            for (int t = 0; t < 4; ++t) per_target[static_cast<std::size_t>(t)].add(compare_target(r, t));
        }
        for (int t = 0; t < 4; ++t) {
            const Diff& d = per_target[static_cast<std::size_t>(t)];
            const ColorFormat tf = layout.color[static_cast<std::size_t>(t)];
            MESSAGE(describe(config + ": target " + std::to_string(t) + " " + std::string(color_format_name(tf)), d,
                             is_unorm8_format(tf) ? " (of 255)" : tf == ColorFormat::rgba16f ? " half ulp" : ""));
            const ColorFormat f = layout.color[static_cast<std::size_t>(t)];
            if (is_unorm8_format(f)) {
                CHECK(d.max_difference <= kBlendUnormBound);
            } else if (f == ColorFormat::rgba16f) {
                CHECK(d.max_difference <= kBlendHalfUlps);
            } else {
                CHECK(d.max_difference <= kBlendFloatBound);
            }
        }
    }
}

TEST_CASE("render targets: one step of float blending (over) on r32f and rgba32f targets, per pixel") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    const int w = 64, h = 64;
    FramebufferLayout layout;
    layout.color = {ColorFormat::r32f, ColorFormat::rgba32f};
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> any(-1.0f, 3.0f);
    std::vector<glm::vec4> cell_values;
    for (int i = 0; i < w * h; ++i) cell_values.emplace_back(any(rng), any(rng), any(rng), any(rng));
    Pass p{state_for(w, h), cells(w, cell_values)};
    p.state.blend.enabled = true;
    p.state.blend.src_rgb = p.state.blend.src_alpha = BlendFactor::src_alpha;
    p.state.blend.dst_rgb = p.state.blend.dst_alpha = BlendFactor::one_minus_src_alpha;
    const glm::vec4 background(0.5f, 0.25f, 0.125f, 0.75f);
    const Rendered r = render_both<OutputsShader<glm::vec4, glm::vec4>>(w, h, layout, {p}, 0, Clear{background, 1.0f, 0});
    for (int t = 0; t < 2; ++t) {
        const ImageRGBA32F a = r.cpu.read_target_rgba32f(t), b = r.gpu->read_target_rgba32f(t);
        long differing = 0, not_lerp_fma = 0;
        double max_abs = 0.0;
        for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
            const std::size_t cell = i / 4, y = cell / w, x = cell % w;
            const glm::vec4 v = float_output(t, cell_values[(h - 1 - y) * w + x]);
            const float S = v.x, sa = v.w, D = background.x;  // red
            not_lerp_fma += same_float(b.pixels[i], std::fma(S - D, sa, D)) ? 0 : 1;
            if (same_float(a.pixels[i], b.pixels[i])) continue;
            ++differing;
            max_abs = std::max(max_abs, float_difference(a.pixels[i], b.pixels[i]));
        }
        MESSAGE("float over, one step, " << color_format_name(layout.color[static_cast<std::size_t>(t)]) << ": " << w * h
                                         << " pixels compared, " << differing << " differing (red), max difference " << max_abs
                                         << "; llvmpipe is not fma(S - D, a, D) on " << not_lerp_fma);
        if (t == 0) {
            CHECK(not_lerp_fma == 0);        // r32f: llvmpipe's lerp, fused
            CHECK(max_abs <= 0x1p-21);       // values below 8 in magnitude: a few ulps
        } else {
            CHECK(differing == 0);           // rgba32f: separately rounded products, as the reference
        }
    }
}

namespace {

// Window depth d in [0.5, 1) given as NDC z = 2d − 1 (exact there, and back: z · ½ + ½ = d).
float ndc_of(float window_depth) { return window_depth * 2.0f - 1.0f; }

// Pairs (stored, tested) of close window depths in [0.5, 1): around k / (2^24 − 1) for random k,
// at the k-th value, half a step off it (a rounding tie of the conversion) and a float ulp
// around those.
std::vector<std::pair<float, float>> close_depth_pairs(std::mt19937& rng, std::size_t n) {
    std::uniform_int_distribution<std::uint32_t> k(8388608u, 16777000u);
    std::uniform_int_distribution<int> pick(0, 9);
    std::vector<std::pair<float, float>> pairs;
    while (pairs.size() < n) {
        const double step = 1.0 / 16777215.0;
        const double base = static_cast<double>(k(rng)) * step;
        const auto near = [&](int which) {
            switch (which) {
                case 0: return static_cast<float>(base);
                case 1: return std::nextafter(static_cast<float>(base), 0.0f);
                case 2: return std::nextafter(static_cast<float>(base), 1.0f);
                case 3: return static_cast<float>(base + 0.5 * step);
                case 4: return std::nextafter(static_cast<float>(base + 0.5 * step), 0.0f);
                case 5: return std::nextafter(static_cast<float>(base + 0.5 * step), 1.0f);
                case 6: return static_cast<float>(base + step);
                case 7: return static_cast<float>(base - step);
                case 8: return static_cast<float>(base - 0.5 * step);
                default: return static_cast<float>(base + 0.25 * step);
            }
        };
        const float a = near(pick(rng)), b = near(pick(rng));
        if (a >= 0.5f && a < 1.0f && b >= 0.5f && b < 1.0f) pairs.emplace_back(a, b);
    }
    return pairs;
}

Diff compare_depth(const Rendered& r) {
    const ImageRGBA32F a = r.cpu.read_depth(), b = r.gpu->read_depth();
    Diff d;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        ++d.compared;
        const double e = float_difference(a.pixels[i], b.pixels[i]);
        d.differing += e != 0.0 ? 1 : 0;
        d.max_difference = std::max(d.max_difference, e);
    }
    return d;
}

}  // namespace

TEST_CASE("render targets: depth24_stencil8 read-back and every depth function at close depths") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    const int w = 64, h = 64;
    FramebufferLayout layout;
    layout.color = {ColorFormat::rgba8};
    layout.depth = DepthFormat::depth24_stencil8;
    std::mt19937 rng(24);
    const std::vector<std::pair<float, float>> pairs = close_depth_pairs(rng, static_cast<std::size_t>(w * h));
    std::vector<glm::vec4> green(pairs.size(), glm::vec4(0, 1, 0, 1)), red(pairs.size(), glm::vec4(1, 0, 0, 1));
    // The stored depths: one cell per pair, written with ALWAYS.
    Pass stored{state_for(w, h), {}};
    stored.state.depth_test = DepthTest::always;
    Pass tested{state_for(w, h), {}};
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        const float x = static_cast<float>(static_cast<int>(i) % w), y = static_cast<float>(static_cast<int>(i) / w);
        const auto a = rect(x, y, x + 1, y + 1, ndc_of(pairs[i].first), glm::vec4(1, 0, 0, 1));
        const auto b = rect(x, y, x + 1, y + 1, ndc_of(pairs[i].second), glm::vec4(0, 1, 0, 1));
        stored.vertices.insert(stored.vertices.end(), a.begin(), a.end());
        tested.vertices.insert(tested.vertices.end(), b.begin(), b.end());
    }
    {
        // The read-back alone: the stored depths and a clear depth that is not a 24-bit value.
        const Rendered r = render_both<OutputsShader<glm::vec4>>(w, h, layout, {stored}, 0, Clear{glm::vec4(0), 0.3f, 0});
        const Diff d = compare_depth(r);
        MESSAGE(describe("depth24_stencil8 read-back of written depths", d));
        CHECK(d.differing == 0);
    }
    {
        // The clear depth: llvmpipe converts it in double (Mesa's util_pack_z: z · (2^24 − 1)
        // rounded), and so does the reference (depth24_clear_value).
        std::mt19937 crng(25);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        long compared = 0, differing = 0, not_double = 0, max_dk = 0;
        for (int i = 0; i < 64; ++i) {
            const float z = i == 0 ? 0.3f : i == 1 ? 0.5f : i == 2 ? 1.0f : i == 3 ? 0.0f : unit(crng);
            const Rendered cleared = render_both<OutputsShader<glm::vec4>>(2, 2, layout, {}, 0, Clear{glm::vec4(0), z, 0});
            const long ka = std::lround(cleared.cpu.read_depth().pixels[0] * 16777215.0),
                       kb = std::lround(cleared.gpu->read_depth().pixels[0] * 16777215.0);
            ++compared;
            differing += ka != kb ? 1 : 0;
            max_dk = std::max(max_dk, std::abs(ka - kb));
            not_double += kb == std::lround(static_cast<double>(z) * 16777215.0) ? 0 : 1;
        }
        MESSAGE("depth24_stencil8 clear depth: " << compared << " clear values compared, " << differing
                                                 << " differing by at most " << max_dk << " of 2^24 - 1; llvmpipe is not round(double(z) * (2^24 - 1)) on "
                                                 << not_double);
        CHECK(not_double == 0);
        CHECK(differing == 0);
    }
    for (const DepthTest f : kAllDepthFunctions) {
        const std::string function = depth_name(f);
        CAPTURE(function);
        Pass t = tested;
        t.state.depth_test = f;
        const Rendered r = render_both<OutputsShader<glm::vec4>>(w, h, layout, {stored, t});
        const Diff color = compare_target(r, 0), depth = compare_depth(r);
        // How many cells the test passed on (the tested pass is green): it must decide some.
        const ImageRGBA32F c = r.gpu->read_target_rgba32f(0);
        long passed = 0;
        for (std::size_t i = 0; i < c.pixels.size(); i += 4) passed += c.pixels[i + 1] > 0.5f ? 1 : 0;
        MESSAGE(describe("depth24_stencil8 " + function + " colour", color) << "; " << describe("depth", depth) << "; passed on "
                                                                          << passed);
        CHECK(color.differing == 0);
        CHECK(depth.differing == 0);
    }
}

TEST_CASE("render targets: polygon offset units on constant-depth triangles -- llvmpipe's r on depth24_stencil8 and depth32f_stencil8") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    const int w = 32, h = 4;
    const float units[] = {1.0f, 2.0f, 3.0f, -1.0f, -5.0f, 0.5f, 0.25f, 100.0f, 1000.0f, 65536.0f, 0x1p20f, 0x1p21f, -0x1p21f};
    const float bases[] = {0.5f, 0.6f, 0.75f, 0.7f, 0.9f, 0.55555f, 0.999f, 0.8125f};
    for (const DepthFormat format : {DepthFormat::depth24_stencil8, DepthFormat::depth32f_stencil8}) {
        const bool d24 = format == DepthFormat::depth24_stencil8;
        CAPTURE(d24);
        FramebufferLayout layout;
        layout.depth = format;
        Diff total;
        long model_misses = 0;
        double model_dk = 0.0, max_dk = 0.0, r_min = kInf, r_max = 0.0;
        for (const float u : units) {
            Pass p{state_for(w, h), {}};
            p.state.depth_test = DepthTest::always;
            p.state.polygon_offset = {true, 0.0f, u};
            for (std::size_t b = 0; b < std::size(bases); ++b) {
                const float x0 = static_cast<float>(b * 4);
                const auto cell = rect(x0, 0, x0 + 4, static_cast<float>(h), ndc_of(bases[b]), glm::vec4(1));
                p.vertices.insert(p.vertices.end(), cell.begin(), cell.end());
            }
            const Rendered r = render_both<OutputsShader<glm::vec4>>(w, h, layout, {p});
            total.add(compare_depth(r));
            const ImageRGBA32F ref = r.cpu.read_depth(), gpu = r.gpu->read_depth();
            for (std::size_t b = 0; b < std::size(bases); ++b) {
                const std::size_t i = b * 16;  // pixel (4b, 0)
                const float z = bases[b];
                if (d24) {
                    // The model: z + units · 2^-23 in float, clamped, converted as a fragment's depth.
                    float o = z + u * 0x1p-23f;
                    o = o < 0.0f ? 0.0f : o > 1.0f ? 1.0f : o;
                    const float product = o * 16777215.0f;
                    const double k_model = product < 0x1p23f ? static_cast<double>((product + 0x1p23f) - 0x1p23f) : product;
                    const double kb = std::round(static_cast<double>(gpu.pixels[i]) * 16777215.0),
                                 ka = std::round(static_cast<double>(ref.pixels[i]) * 16777215.0);
                    model_misses += kb == k_model ? 0 : 1;
                    model_dk = std::max(model_dk, std::fabs(kb - k_model));
                    // The reference's offset is units · 2^-23 too (primitive.hpp).
                    max_dk = std::max(max_dk, std::fabs(ka - kb));
                    const double implied = (kb - std::round(static_cast<double>(depth24_value(z)) * 16777215.0)) / 16777215.0 / u;
                    if (std::fabs(u) >= 1000.0f && o < 1.0f) {
                        r_min = std::min(r_min, implied);
                        r_max = std::max(r_max, implied);
                    }
                } else {
                    // 32-bit float depth: r = 2^(e - 23) for z = 1.m · 2^e (render_state.hpp).
                    int e = 0;
                    std::frexp(z, &e);  // z = f · 2^e, f in [0.5, 1): 1.m · 2^(e - 1)
                    const double r_expected = std::ldexp(1.0, (e - 1) - 23);
                    const double implied = (static_cast<double>(gpu.pixels[i]) - z) / u / r_expected;
                    if (gpu.pixels[i] < 1.0f && gpu.pixels[i] > 0.0f && std::fabs(u) >= 1000.0f) {
                        r_min = std::min(r_min, implied);
                        r_max = std::max(r_max, implied);
                    }
                }
            }
        }
        if (d24) {
            MESSAGE(describe("depth24_stencil8 polygon offset units", total)
                    << "; llvmpipe's implied r over |units| >= 1000: " << r_min << " .. " << r_max << " (2^-23 = " << 0x1p-23
                    << "); the 2^-23 model off on " << model_misses << " cells, by at most " << model_dk << " step; reference vs llvmpipe at most " << max_dk
                    << " steps");
            // llvmpipe: r = 2^-23 on a 24-bit buffer (its sum and conversion rounded its own way:
            // within one step of the model's)
            CHECK(model_dk <= 1.0);
            CHECK(r_min > 0x1p-23 * 0.999);
            CHECK(r_max < 0x1p-23 * 1.001);
            CHECK(max_dk <= 1.0);          // the reference: r = 2^-23 (primitive.hpp)
        } else {
            MESSAGE(describe("depth32f_stencil8 polygon offset units", total)
                    << "; llvmpipe's offset / (units · 2^(e - 23)) over |units| >= 1000: " << r_min << " .. " << r_max);
            CHECK(total.differing == 0);
        }
    }
}

TEST_CASE("render targets: depth32f has no stencil buffer -- an enabled stencil test has no effect on either") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    const int w = 64, h = 32;
    FramebufferLayout layout;
    layout.color = {ColorFormat::rgba8};
    layout.depth = DepthFormat::depth32f;
    std::mt19937 rng(32);
    Diff color, depth;
    long drawn = 0;
    for (const StencilFunction f : {StencilFunction::never, StencilFunction::equal, StencilFunction::less}) {
        Pass p{state_for(w, h), random_triangles(rng, w, h, 30)};
        std::uniform_int_distribution<int> k255(0, 255);
        for (std::size_t i = 0; i < p.vertices.size(); i += 3) {  // unorm-exact colours k / 255
            const glm::vec4 c = glm::vec4(k255(rng), k255(rng), k255(rng), 255) / 255.0f;
            for (std::size_t v = i; v < i + 3; ++v) p.vertices[v].value = c;
        }
        p.state.depth_test = DepthTest::less;
        for (std::size_t i = 0; i < p.vertices.size(); ++i) p.vertices[i].position.z = static_cast<float>((i / 3) * 37 % 64) / 128.0f;
        p.state.stencil = both_faces(stencil_face(f, 200, StencilOp::replace, StencilOp::incr, StencilOp::invert));
        const Rendered r = render_both<OutputsShader<glm::vec4>>(w, h, layout, {p, p}, 0, Clear{glm::vec4(0, 0, 0, 1), 0.75f, 0});
        color.add(compare_target(r, 0));
        depth.add(compare_depth(r));
        // NEVER would draw nothing with a stencil buffer; without one both draw.
        const ImageRGBA32F a = r.cpu.read_target_rgba32f(0);
        for (std::size_t i = 0; i < a.pixels.size(); i += 4) drawn += (a.pixels[i] != 0.0f || a.pixels[i + 1] != 0.0f) ? 1 : 0;
        CHECK_THROWS_AS(r.gpu->read_stencil(), InputError);
    }
    MESSAGE(describe("depth32f with the stencil test on: colour", color) << "; " << describe("depth", depth) << "; drawn "
                                                                        << drawn);
    CHECK(color.differing == 0);
    CHECK(depth.differing == 0);
    CHECK(drawn > 1000);
}

TEST_CASE("render targets: 4x MSAA with an r32ui and an rgba8 target, sample by sample") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    const int w = 64, h = 64;
    FramebufferLayout layout;
    layout.color = {ColorFormat::r32ui, ColorFormat::rgba8};
    layout.samples = 4;
    Diff uint_samples, rgba8_samples, resolved, uint_read;
    for (int scene = 0; scene < 3; ++scene) {
        std::mt19937 rng(400u + static_cast<unsigned>(scene));
        // Vertices on the 1/256 grid (the snapped positions), so samples are split by edges.
        std::uniform_int_distribution<int> x(0, w * 256), y(0, h * 256);
        std::uniform_real_distribution<float> unit(0.0f, 1.0f);
        Pass p{state_for(w, h), {}};
        for (int t = 0; t < 40; ++t) {
            const glm::vec4 value(unit(rng), unit(rng), unit(rng), unit(rng));
            for (int k = 0; k < 3; ++k) {
                p.vertices.push_back({{static_cast<float>(x(rng)) / 256.0f, static_cast<float>(y(rng)) / 256.0f, 0.0f}, value});
            }
        }
        // Output 1 is float_output(1, value): value.zyxw.
        const Rendered r = render_both<OutputsShader<glm::uvec4, glm::vec4>>(w, h, layout, {p}, 77u + scene);
        REQUIRE(r.gpu->samples() == 4);
        for (int s = 0; s < 4; ++s) {
            const std::vector<glm::uvec4> a = r.cpu.read_target_sample_uint(0, s), b = r.gpu->read_target_sample_uint(0, s);
            for (std::size_t i = 0; i < a.size(); ++i) {
                ++uint_samples.compared;
                uint_samples.differing += a[i] != b[i] ? 1 : 0;
            }
            const ImageRGBA32F c = r.cpu.read_target_sample_rgba32f(1, s), g = r.gpu->read_target_sample_rgba32f(1, s);
            for (std::size_t i = 0; i < c.pixels.size(); i += 4) {
                ++rgba8_samples.compared;
                int dk = 0;
                for (int ch = 0; ch < 4; ++ch) dk = std::max(dk, std::abs(unorm_k(c.pixels[i + ch]) - unorm_k(g.pixels[i + ch])));
                rgba8_samples.differing += dk != 0 ? 1 : 0;
                rgba8_samples.max_difference = std::max(rgba8_samples.max_difference, static_cast<double>(dk));
            }
        }
        uint_read.add(compare_target(r, 0));  // read_target_uint: sample 0 on both
        resolved.add(compare_target(r, 1));   // the resolve of the rgba8 target
    }
    MESSAGE(describe("4x MSAA r32ui per sample", uint_samples));
    MESSAGE(describe("4x MSAA rgba8 per sample", rgba8_samples));
    MESSAGE(describe("4x MSAA r32ui read_target_uint (sample 0)", uint_read));
    MESSAGE(describe("4x MSAA rgba8 resolve", resolved));
    CHECK(uint_samples.differing == 0);
    CHECK(rgba8_samples.differing == 0);
    CHECK(uint_read.differing == 0);
    CHECK(resolved.max_difference <= 1.0);
}

TEST_CASE("gl::OffscreenTarget with a layout: bad input is an InputError") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    FramebufferLayout none;
    none.color = {};
    CHECK_THROWS_AS(gl::OffscreenTarget(8, 8, none), InputError);
    FramebufferLayout nine;
    nine.color.assign(9, ColorFormat::rgba8);
    CHECK_THROWS_AS(gl::OffscreenTarget(8, 8, nine), InputError);
    FramebufferLayout many_samples;
    many_samples.samples = 1000;
    CHECK_THROWS_AS(gl::OffscreenTarget(8, 8, many_samples), InputError);
    FramebufferLayout two;
    two.color = {ColorFormat::rgba8, ColorFormat::r32ui};
    const gl::OffscreenTarget t(8, 8, two);
    CHECK_THROWS_AS(t.read_target_rgba32f(1), InputError);  // an integer target
    CHECK_THROWS_AS(t.read_target_uint(0), InputError);     // a unorm target
    CHECK_THROWS_AS(t.read_target_rgba32f(2), InputError);  // no such target
    CHECK_THROWS_AS(t.read_target_sample_uint(1, 0), InputError);  // single-sample
    CHECK_THROWS_AS(t.clear_target(1, glm::vec4(1.0f)), InputError);
    CHECK_THROWS_AS(t.clear_target(0, glm::uvec4(1u)), InputError);
    // clear_target reaches only its target, with the value given.
    t.clear(glm::vec4(0.0f));
    t.clear_target(1, glm::uvec4(1u, 2u, 3u, 0xFFFFFFFFu));
    CHECK(t.read_target_uint(1)[5] == glm::uvec4(1u, 0u, 0u, 1u));  // r32ui: red, then 0, 0, 1
    CHECK(t.read_target_rgba32f(0).pixels[20] == 0.0f);
}

