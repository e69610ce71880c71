// Multiple render targets, the colour target formats and the depth formats (issue 12, item 3):
// the half-float rounding against an independent oracle, the 24-bit depth conversion over every
// value, each format's stored and read-back values worked out by hand, per-target blending and
// write masks, the output / target pairing rules, multisampled targets, and 1-vs-N-thread identity.
#include "state_scenes.hpp"

#include "baryviz/pipeline/color_target.hpp"
#include "baryviz/pipeline/draw_primitives.hpp"
#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

using namespace baryviz;
using namespace baryviz::test;

namespace {

constexpr int kSide = 8;

// The nearest half to f by search over the sorted positive halves, ties to the even mantissa:
// an oracle that shares nothing with half_from_float's bit arithmetic. Finite |f| < 65520 only.
std::uint16_t nearest_half(float f) {
    const double a = std::fabs(static_cast<double>(f));
    std::uint16_t lo = 0, hi = 0x7BFF;  // [0, 65504]
    if (a >= 65504.0) return static_cast<std::uint16_t>((std::signbit(f) ? 0x8000u : 0u) | 0x7BFFu);
    while (hi - lo > 1) {  // invariant: value(lo) <= a < value(hi)
        const std::uint16_t mid = static_cast<std::uint16_t>((lo + hi) / 2);
        if (static_cast<double>(float_from_half(mid)) <= a) lo = mid; else hi = mid;
    }
    const double dl = a - float_from_half(lo), dh = float_from_half(hi) - a;
    std::uint16_t h = dl < dh ? lo : dh < dl ? hi : ((lo & 1u) ? hi : lo);
    if (a == static_cast<double>(float_from_half(hi))) h = hi;
    return static_cast<std::uint16_t>((std::signbit(f) ? 0x8000u : 0u) | h);
}

// Writes eight outputs of the eight formats below (location order).
struct EightOutputs {
    static constexpr bool uses_derivatives = false;
    using Outputs = FragmentOutputs<glm::vec4, glm::vec4, glm::vec4, glm::uvec4, glm::vec4, glm::uvec4, glm::vec4, glm::vec4>;
    FragmentResult operator()(const Fragment<ShaderVertex<>>& f, Outputs& out) const {
        const float x = f.frag_coord.x;  // 0.5 .. 7.5: a value per column
        std::get<0>(out) = glm::vec4(0.5f, 0.25f, 1.5f, -1.0f);             // rgba8: clamped, rounded
        std::get<1>(out) = glm::vec4(-3.5f, 7.0f, 9.0f, 9.0f);              // r32f: red only
        std::get<2>(out) = glm::vec4(0.1f, 65519.0f, 65520.0f, 1e-7f);      // rgba16f: rounded to halves
        std::get<3>(out) = glm::uvec4(0xDEADBEEFu + static_cast<unsigned>(x), 1u, 2u, 3u);  // r32ui: red only
        std::get<4>(out) = glm::vec4(0.2f, 0.6f, 0.9f, 0.9f);               // rg8
        std::get<5>(out) = glm::uvec4(1u, 0xFFFFFFFFu, 7u, static_cast<unsigned>(x));        // rgba32ui
        std::get<6>(out) = glm::vec4(std::numeric_limits<float>::infinity(), -0.0f, 5.0f, 5.0f);  // rg32f
        std::get<7>(out) = glm::vec4(x / 8.0f, 0.0f, 0.0f, 0.0f);          // r8
        return FragmentResult::keep;
    }
};
const std::vector<ColorFormat> kEightFormats = {ColorFormat::rgba8, ColorFormat::r32f, ColorFormat::rgba16f, ColorFormat::r32ui,
                                                ColorFormat::rg8,   ColorFormat::rgba32ui, ColorFormat::rg32f, ColorFormat::r8};

// Two float outputs and a uvec4.
struct TwoColorsAndId {
    static constexpr bool uses_derivatives = false;
    using Outputs = FragmentOutputs<glm::vec4, glm::vec4, glm::uvec4>;
    glm::vec4 a, b;
    unsigned id;
    FragmentResult operator()(const Fragment<ShaderVertex<>>&, Outputs& out) const {
        std::get<0>(out) = a;
        std::get<1>(out) = b;
        std::get<2>(out) = glm::uvec4(id, id + 1, id + 2, id + 3);
        return FragmentResult::keep;
    }
};

// White, 9 and 0.1 to an rgba8, an r32ui and an rgba16f target.
struct WhiteNineTenth {
    static constexpr bool uses_derivatives = false;
    using Outputs = FragmentOutputs<glm::vec4, glm::uvec4, glm::vec4>;
    FragmentResult operator()(const Fragment<ShaderVertex<>>&, Outputs& out) const {
        std::get<0>(out) = glm::vec4(1.0f);
        std::get<1>(out) = glm::uvec4(9u);
        std::get<2>(out) = glm::vec4(0.1f);
        return FragmentResult::keep;
    }
};

// A uvec4 output 0.
struct IdOnly {
    static constexpr bool uses_derivatives = false;
    using Outputs = FragmentOutputs<glm::uvec4>;
    FragmentResult operator()(const Fragment<ShaderVertex<>>&, Outputs& out) const {
        std::get<0>(out) = glm::uvec4(42u);
        return FragmentResult::keep;
    }
};

bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

glm::vec4 pixel(const ImageRGBA32F& im, int x, int y) {
    const float* p = im.at(x, y);
    return glm::vec4(p[0], p[1], p[2], p[3]);
}

}  // namespace

TEST_CASE("half_from_float: every half round-trips, every tie goes to the even half, neighbours of a tie to the nearer") {
    int checked = 0;
    for (std::uint32_t h = 0; h < 0x10000u; ++h) {
        const std::uint16_t half = static_cast<std::uint16_t>(h);
        const float f = float_from_half(half);
        if (std::isnan(f)) {
            CHECK(std::isnan(float_from_half(half_from_float(f))));
            continue;
        }
        REQUIRE(half_from_float(f) == half);
        const std::uint32_t magnitude = h & 0x7FFFu;
        if (magnitude >= 0x7BFFu) continue;  // the largest finite and infinity have no finite upper neighbour
        const float next = float_from_half(static_cast<std::uint16_t>(h + 1));
        const float tie = (f + next) / 2.0f;  // exact: halves have 11 significant bits
        const std::uint16_t even = (h & 1u) ? static_cast<std::uint16_t>(h + 1) : half;
        REQUIRE(half_from_float(tie) == even);
        REQUIRE(half_from_float(std::nextafter(tie, f)) == half);
        REQUIRE(half_from_float(std::nextafter(tie, next)) == static_cast<std::uint16_t>(h + 1));
        ++checked;
    }
    CHECK(checked == 2 * 0x7BFF);
    // The ends: 65504 is the largest half; from 65520 (the tie with 2^16, which is even) infinity.
    CHECK(half_from_float(65504.0f) == 0x7BFFu);
    CHECK(half_from_float(std::nextafter(65520.0f, 0.0f)) == 0x7BFFu);
    CHECK(half_from_float(65520.0f) == 0x7C00u);
    CHECK(half_from_float(-65520.0f) == 0xFC00u);
    CHECK(half_from_float(std::numeric_limits<float>::infinity()) == 0x7C00u);
    CHECK(half_from_float(std::numeric_limits<float>::max()) == 0x7C00u);
    // 2^-25 is the tie between 0 and the smallest denormal 2^-24: 0 (even); just above it: 2^-24.
    CHECK(half_from_float(0x1p-25f) == 0x0000u);
    CHECK(half_from_float(std::nextafter(0x1p-25f, 1.0f)) == 0x0001u);
    CHECK(half_from_float(-0x1p-26f) == 0x8000u);
    CHECK(half_from_float(std::numeric_limits<float>::denorm_min()) == 0x0000u);
    CHECK(half_from_float(0x1p-14f) == 0x0400u);  // the smallest normal
    // A NaN stays a NaN (quiet), infinity's bit pattern is never made of one.
    const std::uint16_t nan = half_from_float(std::numeric_limits<float>::quiet_NaN());
    CHECK((nan & 0x7C00u) == 0x7C00u);
    CHECK((nan & 0x03FFu) != 0u);
    CHECK(half_from_float(std::bit_cast<float>(0x7F800001u)) != 0x7C00u);  // a signalling NaN with a low payload
}

TEST_CASE("half_from_float agrees with a search for the nearest half on 200000 random floats") {
    std::mt19937 rng(1234);
    std::uniform_int_distribution<std::uint32_t> bits;
    int compared = 0;
    while (compared < 200000) {
        // Magnitudes from 2^-30 to 2^16, where both the normal and the denormal halves lie.
        const std::uint32_t b = (bits(rng) & 0x807FFFFFu) | ((97u + bits(rng) % 46u) << 23);
        const float f = std::bit_cast<float>(b);
        if (!(std::fabs(f) < 65520.0f)) continue;
        REQUIRE(half_from_float(f) == nearest_half(f));
        ++compared;
    }
    CHECK(compared == 200000);
}

TEST_CASE("depth24: every 24-bit value's float converts back to itself, in order, 0 and 1 at the ends") {
    float previous = -1.0f;
    std::uint32_t bad_round_trips = 0, out_of_order = 0;
    for (std::uint32_t k = 0; k <= kDepth24Max; ++k) {
        const float f = depth24_to_float(k);
        if (depth24_from_float(f) != k) ++bad_round_trips;
        if (!(f > previous)) ++out_of_order;
        previous = f;
    }
    CHECK(bad_round_trips == 0);
    CHECK(out_of_order == 0);
    CHECK(depth24_to_float(0) == 0.0f);
    CHECK(depth24_to_float(kDepth24Max) == 1.0f);
    // fl(0.5 · (2^24 − 1)) = 8388607.5, a tie, rounds to the even 8388608.
    CHECK(depth24_from_float(0.5f) == 8388608u);
    CHECK(depth24_from_float(-1.0f) == 0u);
    CHECK(depth24_from_float(2.0f) == kDepth24Max);
    CHECK(depth24_from_float(std::numeric_limits<float>::quiet_NaN()) == 0u);
}

TEST_CASE("eight render targets of eight formats: each stores its output as its format says and reads back as GL does") {
    FramebufferLayout layout;
    layout.color = kEightFormats;
    Framebuffer fb(kSide, kSide, layout);
    REQUIRE(fb.color_targets() == 8);
    RenderState state = full_state(kSide, kSide);
    draw_window(fb, state, full_screen_pair(kSide, kSide, 0.5f), EightOutputs{});

    const ImageRGBA32F rgba8 = fb.read_target_rgba32f(0);
    CHECK(pixel(rgba8, 3, 4) == glm::vec4(128.0f / 255.0f, 64.0f / 255.0f, 1.0f, 0.0f));  // 0.5·255 + 0.5 = 128
    const ImageRGBA32F r32f = fb.read_target_rgba32f(1);
    CHECK(pixel(r32f, 3, 4) == glm::vec4(-3.5f, 0.0f, 0.0f, 1.0f));  // green, blue 0, alpha 1
    const ImageRGBA32F rgba16f = fb.read_target_rgba32f(2);
    const glm::vec4 h = pixel(rgba16f, 3, 4);
    CHECK(same_bits(h.r, float_from_half(0x2E66u)));  // 0.1 -> 0.0999755859375
    CHECK(h.r == 0.0999755859375f);
    CHECK(h.g == 65504.0f);                           // 65519 rounds down
    CHECK(std::isinf(h.b));                           // 65520 rounds to infinity
    CHECK(h.a == float_from_half(half_from_float(1e-7f)));
    CHECK(h.a == 2.0f * 0x1p-24f);                    // 1e-7 is nearest 2 · 2^-24
    const std::vector<glm::uvec4> r32ui = fb.read_target_uint(3);
    // PNG layout: row 0 is the top, so read-back row r is window row kSide - 1 - r.
    for (int x = 0; x < kSide; ++x) CHECK(r32ui[static_cast<std::size_t>(2 * kSide + x)] == glm::uvec4(0xDEADBEEFu + x, 0u, 0u, 1u));
    const ImageRGBA32F rg8 = fb.read_target_rgba32f(4);
    CHECK(pixel(rg8, 0, 0) == glm::vec4(51.0f / 255.0f, 153.0f / 255.0f, 0.0f, 1.0f));
    const std::vector<glm::uvec4> rgba32ui = fb.read_target_uint(5);
    CHECK(rgba32ui[static_cast<std::size_t>(5)] == glm::uvec4(1u, 0xFFFFFFFFu, 7u, 5u));
    const ImageRGBA32F rg32f = fb.read_target_rgba32f(6);
    const glm::vec4 g = pixel(rg32f, 1, 1);
    CHECK(std::isinf(g.r));
    CHECK(same_bits(g.g, -0.0f));
    CHECK(g.b == 0.0f);
    CHECK(g.a == 1.0f);
    const ImageRGBA32F r8 = fb.read_target_rgba32f(7);
    for (int x = 0; x < kSide; ++x) {
        const float v = (static_cast<float>(x) + 0.5f) / 8.0f;
        CHECK(pixel(r8, x, 0) == glm::vec4(static_cast<float>(unorm8_from_float(v)) / 255.0f, 0.0f, 0.0f, 1.0f));
    }
    // Target 0 through the single-target read-back too.
    const ImageRGBA8 bytes = fb.read_rgba8();
    CHECK(bytes.at(3, 4)[0] == 128);
    CHECK(bytes.at(3, 4)[3] == 0);
}

TEST_CASE("render targets: a single-colour shader writes target 0 only, extra outputs are dropped, the clear and clear_target values") {
    FramebufferLayout layout;
    layout.color = {ColorFormat::rgba32f, ColorFormat::r32ui, ColorFormat::rg32f};
    Framebuffer fb(kSide, kSide, layout);
    fb.clear(glm::vec4(0.25f), 1.0f);
    fb.clear_target(2, glm::vec4(-2.0f, 3.0f, 9.0f, 9.0f));
    fb.clear_target(1, glm::uvec4(77u));
    CHECK(fb.read_target_uint(1)[0] == glm::uvec4(77u, 0u, 0u, 1u));
    RenderState state = full_state(kSide, kSide);
    draw_window(fb, state, window_rect(0, 0, 4, 8, 0.5f), ConstantColor{glm::vec4(0.75f)});
    CHECK(pixel(fb.read_target_rgba32f(0), 1, 1) == glm::vec4(0.75f));
    CHECK(pixel(fb.read_target_rgba32f(0), 6, 1) == glm::vec4(0.25f));
    CHECK(pixel(fb.read_target_rgba32f(2), 1, 1) == glm::vec4(-2.0f, 3.0f, 0.0f, 1.0f));  // untouched
    CHECK(fb.read_target_uint(1)[1] == glm::uvec4(77u, 0u, 0u, 1u));

    // Three outputs on a one-target framebuffer: outputs 1 and 2 have nowhere to go.
    Framebuffer one(kSide, kSide, ColorFormat::rgba32f);
    draw_window(one, state, full_screen_pair(kSide, kSide, 0.5f), TwoColorsAndId{glm::vec4(0.5f), glm::vec4(0.125f), 9u});
    CHECK(pixel(one.read_rgba32f(), 2, 2) == glm::vec4(0.5f));

    // clear() sets integer targets to 0.
    fb.clear(glm::vec4(0.5f), 1.0f);
    CHECK(fb.read_target_uint(1)[3] == glm::uvec4(0u, 0u, 0u, 1u));
}

TEST_CASE("render targets: an output of the wrong kind for its target, and the wrong read-back, are one-line InputErrors") {
    RenderState state = full_state(kSide, kSide);
    FramebufferLayout layout;
    layout.color = {ColorFormat::r32ui};
    Framebuffer ids(kSide, kSide, layout);
    CHECK_THROWS_AS(draw_window(ids, state, full_screen_pair(kSide, kSide, 0.5f), ConstantColor{glm::vec4(1.0f)}), InputError);
    Framebuffer colour(kSide, kSide);
    CHECK_THROWS_AS(draw_window(colour, state, full_screen_pair(kSide, kSide, 0.5f), IdOnly{}), InputError);
    try {
        draw_window(colour, state, full_screen_pair(kSide, kSide, 0.5f), IdOnly{});
    } catch (const InputError& e) {
        const std::string message = e.what();
        CHECK(message.find('\n') == std::string::npos);
        CHECK(message.find("rgba8") != std::string::npos);
    }
    draw_window(ids, state, full_screen_pair(kSide, kSide, 0.5f), IdOnly{});
    CHECK(ids.read_target_uint(0)[9] == glm::uvec4(42u, 0u, 0u, 1u));
    CHECK_THROWS_AS(ids.read_rgba8(), InputError);
    CHECK_THROWS_AS(ids.read_target_rgba32f(0), InputError);
    CHECK_THROWS_AS(ids.read_target_uint(1), InputError);
    CHECK_THROWS_AS(colour.read_target_uint(0), InputError);
    CHECK_THROWS_AS(ids.clear_target(0, glm::vec4(1.0f)), InputError);
    FramebufferLayout none;
    none.color.clear();
    CHECK_THROWS_AS(Framebuffer(kSide, kSide, none), InputError);
    FramebufferLayout nine;
    nine.color.assign(9, ColorFormat::rgba8);
    CHECK_THROWS_AS(Framebuffer(kSide, kSide, nine), InputError);
}

TEST_CASE("render targets: each target blends and masks with its own state, rgba16f and r32f blend in float") {
    FramebufferLayout layout;
    layout.color = {ColorFormat::rgba16f, ColorFormat::r32f, ColorFormat::rgba32ui};
    Framebuffer fb(kSide, kSide, layout);
    fb.clear(glm::vec4(0.1f), 1.0f);
    RenderState state = full_state(kSide, kSide);
    state.depth_test = DepthTest::off;
    BlendState add;
    add.enabled = true;
    add.src_rgb = add.dst_rgb = add.src_alpha = add.dst_alpha = BlendFactor::one;
    state.blend = add;  // every target's ...
    BlendState masked;  // ... but target 1: no blending, only red written (it has only red)
    masked.write_mask = ColorMask{true, false, false, false};
    state.target_blend[1] = masked;
    BlendState id_mask;  // target 2 (integer: never blended): green and alpha only
    id_mask.enabled = true;
    id_mask.write_mask = ColorMask{false, true, false, true};
    state.target_blend[2] = id_mask;
    const TwoColorsAndId fs{glm::vec4(0.1f), glm::vec4(-7.25f), 100u};
    draw_window(fb, state, full_screen_pair(kSide, kSide, 0.5f), fs);
    draw_window(fb, state, full_screen_pair(kSide, kSide, 0.5f), fs);
    // rgba16f: the stored half of 0.1, plus 0.1 (the shader's float), rounded to a half; twice.
    const float h01 = float_from_half(half_from_float(0.1f));
    const float once = float_from_half(half_from_float(h01 + 0.1f));
    const float twice = float_from_half(half_from_float(once + 0.1f));
    CHECK(pixel(fb.read_target_rgba32f(0), 4, 4) == glm::vec4(twice));
    CHECK(twice == 0.300048828125f);  // 0.0999755859375 -> 0.199951171875 -> 0.300048828125
    CHECK(pixel(fb.read_target_rgba32f(1), 4, 4) == glm::vec4(-7.25f, 0.0f, 0.0f, 1.0f));
    CHECK(fb.read_target_uint(2)[0] == glm::uvec4(0u, 101u, 0u, 103u));
}

TEST_CASE("render targets: the default layout draws what Framebuffer(width, height) draws, bit for bit") {
    RenderState state = full_state(kSide, kSide);
    const auto scene = full_screen_pair(kSide, kSide, 0.25f);
    Framebuffer plain(kSide, kSide);
    Framebuffer laid_out(kSide, kSide, FramebufferLayout{});
    draw_window(plain, state, scene, ConstantColor{glm::vec4(0.3f, 0.6f, 0.9f, 0.5f)});
    draw_window(laid_out, state, scene, ConstantColor{glm::vec4(0.3f, 0.6f, 0.9f, 0.5f)});
    CHECK(plain.read_rgba8().pixels == laid_out.read_rgba8().pixels);
    CHECK(plain.read_depth().pixels == laid_out.read_depth().pixels);
}

TEST_CASE("depth24_stencil8: depths are tested and stored as 24-bit values, polygon offset's r is 2^-23") {
    RenderState state = full_state(kSide, kSide);
    FramebufferLayout d24;
    d24.color = {ColorFormat::rgba32f};
    d24.depth = DepthFormat::depth24_stencil8;
    // Two depths one float ulp (2^-25) apart, in the same 24-bit step: a float buffer tells them
    // apart, a 24-bit one does not (WindowSpaceVertexShader's z · 2 − 1 and back are exact here).
    const float z0 = 0.375f, z1 = 0.375f + 0x1p-25f;
    REQUIRE(z0 != z1);
    REQUIRE(depth24_from_float(z0) == depth24_from_float(z1));
    for (const DepthFormat format : {DepthFormat::depth24_stencil8, DepthFormat::depth32f_stencil8}) {
        FramebufferLayout layout = d24;
        layout.depth = format;
        Framebuffer fb(kSide, kSide, layout);
        fb.clear(glm::vec4(0.0f), 1.0f);
        state.depth_test = DepthTest::less;
        draw_window(fb, state, full_screen_pair(kSide, kSide, z1), ConstantColor{glm::vec4(1.0f)});
        state.depth_test = DepthTest::equal;
        draw_window(fb, state, full_screen_pair(kSide, kSide, z0), ConstantColor{glm::vec4(0.5f)});
        const bool fixed = format == DepthFormat::depth24_stencil8;
        CHECK(pixel(fb.read_rgba32f(), 3, 3) == glm::vec4(fixed ? 0.5f : 1.0f));
        const float stored = fb.read_depth().at(3, 3)[0];
        if (fixed) {
            CHECK(stored == depth24_value(z1));
            CHECK(depth24_from_float(stored) == 6291456u);  // fl(0.375 · (2^24 − 1)) = 6291455.625, rounded
        } else {
            CHECK(stored == z1);
        }
    }
    // Polygon offset units = 3 on a constant-depth rectangle: 3 · 2^-23, six 24-bit steps.
    Framebuffer fb(kSide, kSide, d24);
    state.depth_test = DepthTest::always;
    state.polygon_offset = PolygonOffset{true, 0.0f, 3.0f};
    draw_window(fb, state, full_screen_pair(kSide, kSide, 0.5f), ConstantColor{glm::vec4(1.0f)});
    CHECK(fb.read_depth().at(2, 2)[0] == depth24_to_float(depth24_from_float(0.5f + 3.0f * 0x1p-23f)));
    CHECK(depth24_from_float(fb.read_depth().at(2, 2)[0]) == 8388613u);  // 8388607.5 + 5.9999996 = 8388613.4999996, to nearest
    // The clear depth is converted too, in double: 1 is 2^24 − 1, 0.3 the nearest 24-bit value to
    // 0.3f · (2^24 − 1) = 5033164.6 (5033165).
    Framebuffer cleared(kSide, kSide, d24);
    CHECK(cleared.read_depth().at(0, 0)[0] == 1.0f);
    cleared.clear(glm::vec4(0.0f), 0.3f);
    CHECK(cleared.read_depth().at(0, 0)[0] == depth24_to_float(5033165u));
    CHECK(cleared.read_depth().at(0, 0)[0] == depth24_clear_value(0.3f));
    CHECK(cleared.read_depth().at(0, 0)[0] != 0.3f);
}

TEST_CASE("depth32f has no stencil buffer: an enabled stencil test passes and writes nothing, read_stencil is an InputError") {
    FramebufferLayout layout;
    layout.depth = DepthFormat::depth32f;
    Framebuffer fb(kSide, kSide, layout);
    CHECK_FALSE(fb.has_stencil_buffer());
    RenderState state = full_state(kSide, kSide);
    state.stencil = both_faces(stencil_face(StencilFunction::never, 1, StencilOp::replace, StencilOp::replace, StencilOp::replace));
    draw_window(fb, state, full_screen_pair(kSide, kSide, 0.5f), ConstantColor{glm::vec4(1.0f)});
    CHECK(fb.read_rgba8().at(3, 3)[0] == 255);  // drawn: no stencil buffer, no test
    CHECK_FALSE(fb.has_stencil_memory());
    CHECK_THROWS_AS(fb.read_stencil(), InputError);
    // The same state on the default format fails every fragment.
    Framebuffer with(kSide, kSide);
    draw_window(with, state, full_screen_pair(kSide, kSide, 0.5f), ConstantColor{glm::vec4(1.0f)});
    CHECK(with.read_rgba8().at(3, 3)[0] == 0);
}

TEST_CASE("multisampled render targets: every sample of every target written, resolves per format (integer: sample 0)") {
    FramebufferLayout layout;
    layout.color = {ColorFormat::rgba8, ColorFormat::r32ui, ColorFormat::rgba16f};
    layout.samples = 4;
    Framebuffer fb(kSide, kSide, layout);
    REQUIRE(fb.multisampled());
    fb.clear(glm::vec4(0.0f), 1.0f);
    fb.clear_target(1, glm::uvec4(5u));
    RenderState state = full_state(kSide, kSide);
    // A vertical edge at x = 4.5 splits pixel 4's samples by their x positions.
    draw_window(fb, state, window_rect(0.0f, 0.0f, 4.5f, 8.0f, 0.5f), WhiteNineTenth{});
    const SamplePattern& p = fb.sample_pattern();
    int left = 0;
    for (int s = 0; s < p.count; ++s) left += p.position[s].x < 0.5f ? 1 : 0;
    REQUIRE(left > 0);
    REQUIRE(left < p.count);
    for (int s = 0; s < p.count; ++s) {
        const bool covered = p.position[s].x < 0.5f;
        CHECK(fb.read_target_sample_uint(1, s)[static_cast<std::size_t>(4)] == glm::uvec4(covered ? 9u : 5u, 0u, 0u, 1u));
        CHECK(fb.read_target_sample_uint(1, s)[0] == glm::uvec4(9u, 0u, 0u, 1u));
    }
    // Integer resolve: sample 0. rgba8: the byte mean rounded; rgba16f: the mean rounded to a half.
    CHECK(fb.read_target_uint(1)[4] == fb.read_target_sample_uint(1, 0)[4]);
    const float expected8 = static_cast<float>((255u * static_cast<unsigned>(left) + 2u) / 4u) / 255.0f;
    CHECK(pixel(fb.read_target_rgba32f(0), 4, 0).r == expected8);
    const float h = float_from_half(half_from_float(0.1f));
    float sum = 0.0f;
    for (int s = 0; s < p.count; ++s) sum += p.position[s].x < 0.5f ? h : 0.0f;
    CHECK(pixel(fb.read_target_rgba32f(2), 4, 0).r == float_from_half(half_from_float(sum / 4.0f)));
    CHECK(pixel(fb.read_target_rgba32f(2), 1, 0).r == h);
}

TEST_CASE("render targets: eight targets are bit-identical over 1, 2 and 7 threads and tiles of 2, 8 and 64") {
    const int w = 96, h = 80;
    FramebufferLayout layout;
    layout.color = kEightFormats;
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> u(-10.0f, 106.0f), z(0.0f, 1.0f);
    std::vector<glm::vec3> triangles;
    for (int i = 0; i < 3 * 60; ++i) triangles.push_back({u(rng), u(rng) * 0.8f, z(rng)});
    using Floats = ImageRGBA32F::Pixels;
    std::vector<Floats> first;
    std::vector<std::vector<glm::uvec4>> first_ids;
    for (const int threads : {1, 2, 7}) {
        for (const int tile : {2, 8, 64}) {
            Framebuffer fb(w, h, layout);
            RenderState state = full_state(w, h);
            state.threads = threads;
            state.tile_size = tile;
            state.blend.enabled = true;
            state.blend.src_rgb = BlendFactor::src_alpha;
            state.blend.dst_rgb = BlendFactor::one_minus_src_alpha;
            draw_window(fb, state, triangles, EightOutputs{});
            std::vector<Floats> now;
            std::vector<std::vector<glm::uvec4>> now_ids;
            for (int t = 0; t < 8; ++t) {
                if (is_integer_format(fb.format(t))) {
                    now_ids.push_back(fb.read_target_uint(t));
                } else {
                    now.push_back(fb.read_target_rgba32f(t).pixels);
                }
            }
            if (first.empty()) {
                first = now;
                first_ids = now_ids;
            } else {
                CAPTURE(threads);
                CAPTURE(tile);
                for (std::size_t i = 0; i < now.size(); ++i) {
                    CHECK(std::memcmp(now[i].data(), first[i].data(), now[i].size() * sizeof(float)) == 0);
                }
                CHECK(now_ids == first_ids);
            }
        }
    }
}

TEST_CASE("render targets: points and lines write every output too, single-sample and at 4 samples") {
    for (const int samples : {0, 4}) {
        CAPTURE(samples);
        FramebufferLayout layout;
        layout.color = {ColorFormat::rgba32f, ColorFormat::rg32f, ColorFormat::rgba32ui};
        layout.samples = samples;
        Framebuffer fb(kSide, kSide, layout);
        RenderState state = full_state(kSide, kSide);
        const std::vector<glm::vec3> v = {{2.5f, 2.5f, 0.5f}, {0.0f, 6.5f, 0.5f}, {8.0f, 6.5f, 0.5f}};
        const WindowSpaceVertexShader vs{static_cast<float>(kSide), static_cast<float>(kSide)};
        const TwoColorsAndId fs{glm::vec4(0.5f), glm::vec4(-1.0f, 2.0f, 0.0f, 0.0f), 30u};
        draw_arrays(fb, state, vs, fs, std::span<const glm::vec3>(v), PrimitiveTopology::points, 0, 1);
        draw_arrays(fb, state, vs, fs, std::span<const glm::vec3>(v), PrimitiveTopology::lines, 1, 2);
        // The point is pixel (2, 2) (PNG row 5), the line row 6 (PNG row 1).
        for (const std::pair<int, int>& at : {std::pair{2, 5}, std::pair{4, 1}}) {
            const int x = at.first, row = at.second;  // (no structured binding: Clang 14's doctest captures)
            CHECK(pixel(fb.read_target_rgba32f(0), x, row) == glm::vec4(0.5f));
            CHECK(pixel(fb.read_target_rgba32f(1), x, row) == glm::vec4(-1.0f, 2.0f, 0.0f, 1.0f));
            CHECK(fb.read_target_uint(2)[static_cast<std::size_t>(row * kSide + x)] == glm::uvec4(30u, 31u, 32u, 33u));
        }
        CHECK(fb.read_target_uint(2)[0] == glm::uvec4(0u, 0u, 0u, 0u));  // cleared by clear(): 0
    }
}
