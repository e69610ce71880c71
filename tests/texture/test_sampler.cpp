// The sampler (sampler.hpp) on known answers derived by hand from GL 4.6 §8.13 – §8.14's
// formulas: NEAREST at texel centres and under every wrap mode, LINEAR midpoints and ramps, the
// level selection of each mipmap filter, λ from derivatives, cube faces and ties, array layers.
#include "baryviz/texture/sampler.hpp"
#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

using namespace baryviz;

namespace {

SamplerState filters(TextureFilter min_filter, TextureFilter mag_filter, TextureWrap wrap = TextureWrap::repeat) {
    SamplerState s;
    s.min_filter = min_filter;
    s.mag_filter = mag_filter;
    s.wrap_s = s.wrap_t = s.wrap_r = wrap;
    return s;
}

// A 1-D r32f texture whose texel i holds `values[i]`.
Texture ramp_1d(const std::vector<float>& values) {
    Texture t = Texture::make_1d(TextureFormat::r32f, static_cast<int>(values.size()), 1);
    std::vector<glm::vec4> texels;
    for (float v : values) texels.push_back({v, 0, 0, 0});
    t.set_image(0, 0, static_cast<int>(values.size()), 1, texels);
    return t;
}

// A 16x16 rgba32f texture with its 5 levels filled by hand: every texel of level k is (k, k, k, 1).
Texture level_index_texture() {
    Texture t = Texture::make_2d(TextureFormat::rgba32f, 16, 16);
    for (int k = 0; k < t.levels(); ++k) {
        const int n = t.width(k);
        t.set_image(k, 0, n, n, std::vector<glm::vec4>(static_cast<std::size_t>(n * n), glm::vec4(glm::vec3(static_cast<float>(k)), 1.0f)));
    }
    return t;
}

struct Random {  // splitmix64: the same sequence with every standard library
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    float unit() { return static_cast<float>(next() >> 40) * 0x1p-24f; }  // [0, 1), 24 bits
};

}  // namespace

TEST_CASE("NEAREST returns the exact texel at every texel centre of a 2D texture") {
    Texture t = Texture::make_2d(TextureFormat::rgba32f, 4, 4, 1);
    std::vector<glm::vec4> texels;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) texels.push_back({0.1f * static_cast<float>(i), 0.7f * static_cast<float>(j), 1.0f / static_cast<float>(i + 4 * j + 1), 1});
    }
    t.set_image(0, 0, 4, 4, texels);
    const SamplerState s = filters(TextureFilter::nearest, TextureFilter::nearest);
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) {
            const glm::vec2 centre((static_cast<float>(i) + 0.5f) / 4.0f, (static_cast<float>(j) + 0.5f) / 4.0f);
            REQUIRE(texture(s, t, centre) == texels[static_cast<std::size_t>(4 * j + i)]);
            // LINEAR at a centre: α = β = 0, w00 = 1 exactly, so also the exact texel.
            REQUIRE(texture(filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::clamp_to_edge), t, centre) ==
                    texels[static_cast<std::size_t>(4 * j + i)]);
        }
    }
}

TEST_CASE("NEAREST under each wrap mode picks the texel GL's Table 8.20 gives") {
    // Texels 10, 11, 12, 13. Coordinates s and their u = 4s, ⌊u⌋:
    //   -1.25 -> -5,  2.75 -> 11,  -0.125 -> -1,  1.0 -> 4,  1.625 -> 6,  0.625 -> 2.
    const Texture t = ramp_1d({10, 11, 12, 13});
    const float coords[] = {-1.25f, 2.75f, -0.125f, 1.0f, 1.625f, 0.625f};
    // REPEAT: ⌊u⌋ mod 4 = 3, 3, 3, 0, 2, 2.
    const float repeat[] = {13, 13, 13, 10, 12, 12};
    // CLAMP_TO_EDGE: clamp(⌊u⌋, 0, 3) = 0, 3, 0, 3, 3, 2.
    const float edge[] = {10, 13, 10, 13, 13, 12};
    // MIRRORED_REPEAT, period 8 with [4, 8) mirrored: -5 ≡ 3 -> 3; 11 ≡ 3 -> 3; -1 is the mirror
    // of 0 -> 0; 4 mirrors 3 -> 3; 6 mirrors 1 -> 1; 2 -> 2.
    const float mirrored[] = {13, 13, 10, 13, 11, 12};
    // CLAMP_TO_BORDER: every index outside [0, 4) reads the border, (R, 0, 0, 1) for r32f.
    const float border[] = {-7, -7, -7, -7, -7, 12};
    for (int k = 0; k < 6; ++k) {
        CAPTURE(coords[k]);
        CHECK(texture(filters(TextureFilter::nearest, TextureFilter::nearest, TextureWrap::repeat), t, glm::vec3(coords[k], 0, 0)).x == repeat[k]);
        CHECK(texture(filters(TextureFilter::nearest, TextureFilter::nearest, TextureWrap::clamp_to_edge), t, glm::vec3(coords[k], 0, 0)).x == edge[k]);
        CHECK(texture(filters(TextureFilter::nearest, TextureFilter::nearest, TextureWrap::mirrored_repeat), t, glm::vec3(coords[k], 0, 0)).x == mirrored[k]);
        SamplerState b = filters(TextureFilter::nearest, TextureFilter::nearest, TextureWrap::clamp_to_border);
        b.border_color = {-7, 5, 5, 5};
        const glm::vec4 v = texture(b, t, glm::vec3(coords[k], 0, 0));
        CHECK(v.x == border[k]);
        CHECK(v.w == 1.0f);
        CHECK(v.y == 0.0f);
    }
}

TEST_CASE("LINEAR halfway between two texels is their mean -- across a wrap it blends the wrapped texels") {
    const float a = 0.1f, b = 0.7f, c = 1e-3f, d = 3.0f;
    const Texture t = ramp_1d({a, b, c, d});
    const SamplerState s = filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::repeat);
    // s = 1/4: u = 1, u - 0.5 = 0.5: texels 0 and 1 with α = 0.5.
    CHECK(texture(s, t, glm::vec3(0.25f, 0, 0)).x == static_cast<float>((double(a) + double(b)) / 2));
    CHECK(texture(s, t, glm::vec3(0.75f, 0, 0)).x == static_cast<float>((double(c) + double(d)) / 2));
    // s = 0: u - 0.5 = -0.5: texels -1 -> 3 (REPEAT) and 0; CLAMP_TO_EDGE: 0 and 0.
    CHECK(texture(s, t, glm::vec3(0.0f, 0, 0)).x == static_cast<float>((double(d) + double(a)) / 2));
    CHECK(texture(filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::clamp_to_edge), t, glm::vec3(0.0f, 0, 0)).x == a);
    // MIRRORED_REPEAT at s = 0: texels -1 -> 0 and 0: a.
    CHECK(texture(filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::mirrored_repeat), t, glm::vec3(0.0f, 0, 0)).x == a);
    // CLAMP_TO_BORDER at s = 1: texels 3 and 4 (border): the mean of d and the border's R.
    SamplerState bs = filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::clamp_to_border);
    bs.border_color = glm::vec4(1.0f);
    CHECK(texture(bs, t, glm::vec3(1.0f, 0, 0)).x == 2.0f);

    // 2-D, values on a 1/64 grid so that every product and sum is exact: the four-texel centre
    // point is the exact mean, a row centre the mean of two.
    Texture q = Texture::make_2d(TextureFormat::rgba32f, 2, 2, 1);
    const glm::vec4 t00(1.0f / 64, 0.5f, 3.0f, 1.0f), t10(5.0f / 64, 0.25f, 1.0f, 1.0f),
        t01(9.0f / 64, 0.75f, 2.0f, 0.0f), t11(1.0f, 1.0f, 6.0f, 0.0f);
    q.set_image(0, 0, 2, 2, std::vector<glm::vec4>{t00, t10, t01, t11});
    const SamplerState e = filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::clamp_to_edge);
    CHECK(texture(e, q, glm::vec2(0.5f, 0.5f)) == (t00 + t10 + t01 + t11) / 4.0f);
    CHECK(texture(e, q, glm::vec2(0.5f, 0.25f)) == (t00 + t10) / 2.0f);
    CHECK(texture(e, q, glm::vec2(0.25f, 0.5f)) == (t00 + t01) / 2.0f);
    // (s, t) = (0.375, 0.25): u - 0.5 = 0.25, α = 0.25, β = 0: 0.75 t00 + 0.25 t10.
    CHECK(texture(e, q, glm::vec2(0.375f, 0.25f)) == 0.75f * t00 + 0.25f * t10);
}

TEST_CASE("LINEAR of a linear ramp reproduces the ramp to within 2^-18") {
    // Texel i = i (16 texels): LINEAR at u in [0.5, 15.5] is exactly u - 0.5 in real arithmetic.
    // In float: u = 16 s and u - 0.5 and α = u' - ⌊u'⌋ are exact (powers of two, Sterbenz); then
    // 1 - α (one rounding, < 2^-25, times i0 ≤ 15), the two products and their sum (values below
    // 16, each rounding ≤ 2^-20): in all < 3 · 2^-20 + 15 · 2^-25 < 2^-18.
    std::vector<float> values;
    for (int i = 0; i < 16; ++i) values.push_back(static_cast<float>(i));
    const Texture t = ramp_1d(values);
    const SamplerState s = filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::clamp_to_edge);
    Random random{42};
    double worst = 0;
    for (int n = 0; n < 20000; ++n) {
        const float u = 0.5f + 15.0f * random.unit();
        const float coord = u / 16.0f;  // exact
        const float got = texture(s, t, glm::vec3(coord, 0, 0)).x;
        const double err = std::fabs(static_cast<double>(got) - (static_cast<double>(u) - 0.5));
        worst = std::max(worst, err);
        REQUIRE(err < 0x1p-18);
    }
    MESSAGE("ramp: largest error " << worst << " (bound 2^-18 = " << 0x1p-18 << ")");
}

TEST_CASE("a constant texture samples to its constant at every LOD and filter") {
    const glm::vec4 c(0.3f, 1.0f, 1e-5f, 0.5f);
    Texture t = Texture::make_2d(TextureFormat::rgba32f, 32, 16);
    t.set_image(0, 0, 32, 16, std::vector<glm::vec4>(32 * 16, c));
    t.generate_mipmaps();
    const TextureFilter all[] = {TextureFilter::nearest, TextureFilter::linear, TextureFilter::nearest_mipmap_nearest,
                                 TextureFilter::linear_mipmap_nearest, TextureFilter::nearest_mipmap_linear,
                                 TextureFilter::linear_mipmap_linear};
    Random random{7};
    for (TextureFilter f : all) {
        const bool linear = f == TextureFilter::linear || f == TextureFilter::linear_mipmap_nearest ||
                            f == TextureFilter::linear_mipmap_linear;
        // The magnification filter matches, so that λ ≤ 0 filters as the rest.
        const SamplerState s = filters(f, linear ? TextureFilter::linear : TextureFilter::nearest);
        const bool blends_levels = f == TextureFilter::nearest_mipmap_linear || f == TextureFilter::linear_mipmap_linear;
        for (int n = 0; n < 500; ++n) {
            const float lod = -2.0f + 9.0f * random.unit();
            const glm::vec2 st(4.0f * random.unit() - 2.0f, 4.0f * random.unit() - 2.0f);
            const glm::vec4 got = textureLod(s, t, st, lod);
            for (int k = 0; k < 4; ++k) {
                CAPTURE(k);
                CAPTURE(lod);
                // NEAREST texels of every level are c exactly (generate_mipmaps keeps constants);
                // LINEAR's four weights sum to 1 up to their roundings: 4 weight products, 4
                // products with c, 3 sums, each ≤ half an ulp of a value ≤ |c| -> < 6 ulp of c,
                // twice that and 3 more roundings when two levels are blended.
                const float ulp = std::nextafter(c[k], 2.0f * c[k]) - c[k];
                const float tolerance = (linear ? 6.0f : 0.0f) * (blends_levels ? 2.0f : 1.0f) * ulp +
                                        (blends_levels ? 3.0f * ulp : 0.0f);
                REQUIRE(std::fabs(got[k] - c[k]) <= tolerance);
            }
        }
        // At an integer LOD and a texel centre of that level, the mipmap filters read one texel
        // with weight 1: exact. (Plain LINEAR reads level 0 there, between four texels.)
        if (f != TextureFilter::linear) CHECK(textureLod(s, t, glm::vec2(0.5f / 8.0f, 0.5f / 4.0f), 2.0f) == c);
    }
}

TEST_CASE("each mipmap filter selects the levels of GL 4.6 §8.14.3") {
    const Texture t = level_index_texture();  // level k reads k; q = 4
    auto level_read = [&](TextureFilter f, float lod, SamplerState s = {}) {
        s.min_filter = f;
        s.mag_filter = TextureFilter::nearest;
        return textureLod(s, t, glm::vec2(0.3f, 0.6f), lod).x;
    };
    // *_MIPMAP_NEAREST: d = 0 for λ ≤ ½, else ⌈λ + ½⌉ − 1, at most q.
    CHECK(level_read(TextureFilter::nearest_mipmap_nearest, 0.25f) == 0.0f);
    CHECK(level_read(TextureFilter::nearest_mipmap_nearest, 0.5f) == 0.0f);
    CHECK(level_read(TextureFilter::nearest_mipmap_nearest, 0.75f) == 1.0f);
    CHECK(level_read(TextureFilter::nearest_mipmap_nearest, 1.5f) == 1.0f);  // ⌈2⌉ − 1
    CHECK(level_read(TextureFilter::nearest_mipmap_nearest, 1.625f) == 2.0f);
    CHECK(level_read(TextureFilter::linear_mipmap_nearest, 3.75f) == 4.0f);
    CHECK(level_read(TextureFilter::nearest_mipmap_nearest, 100.0f) == 4.0f);
    // *_MIPMAP_LINEAR: (1 − f) · level ⌊λ⌋ + f · level ⌊λ⌋ + 1; q alone once λ ≥ q.
    CHECK(level_read(TextureFilter::nearest_mipmap_linear, 1.25f) == 1.25f);
    CHECK(level_read(TextureFilter::linear_mipmap_linear, 3.5f) == 3.5f);
    CHECK(level_read(TextureFilter::nearest_mipmap_linear, 4.0f) == 4.0f);
    CHECK(level_read(TextureFilter::nearest_mipmap_linear, 9.0f) == 4.0f);
    // λ ≤ 0 magnifies: level_base whatever the min filter.
    CHECK(level_read(TextureFilter::nearest_mipmap_linear, 0.0f) == 0.0f);
    CHECK(level_read(TextureFilter::nearest_mipmap_linear, -3.0f) == 0.0f);
    // NEAREST / LINEAR min filters never leave level_base.
    CHECK(level_read(TextureFilter::linear, 3.0f) == 0.0f);
    // Clamps and biases: max_lod, min_lod, the sampler's bias, base and max level.
    SamplerState s;
    s.max_lod = 2.0f;
    CHECK(level_read(TextureFilter::nearest_mipmap_linear, 3.0f, s) == 2.0f);
    s = {};
    s.min_lod = 1.5f;
    CHECK(level_read(TextureFilter::nearest_mipmap_linear, -10.0f, s) == 1.5f);
    s = {};
    s.lod_bias = 1.0f;
    CHECK(level_read(TextureFilter::nearest_mipmap_linear, 0.5f, s) == 1.5f);
    s = {};
    s.base_level = 1;
    CHECK(level_read(TextureFilter::nearest_mipmap_linear, 0.0f, s) == 1.0f);   // magnified at base
    CHECK(level_read(TextureFilter::nearest_mipmap_linear, 1.25f, s) == 2.25f);  // d1 = base + ⌊λ⌋
    s = {};
    s.max_level = 2;
    CHECK(level_read(TextureFilter::nearest_mipmap_linear, 3.5f, s) == 2.0f);
    // texture() without a fragment is λ_base = 0 plus the shader's bias.
    SamplerState m = filters(TextureFilter::nearest_mipmap_linear, TextureFilter::nearest);
    CHECK(texture(m, t, glm::vec2(0.3f, 0.6f), 2.5f).x == 2.5f);
    CHECK(texture(m, t, glm::vec2(0.3f, 0.6f)).x == 0.0f);
}

TEST_CASE("λ from derivatives: one texel per pixel is 0, four texels 2, exactly -- others within an ulp") {
    const Texture t = Texture::make_2d(TextureFormat::rgba8, 64, 32);
    const SamplerState s;
    const glm::vec3 p(0.3f, 0.4f, 0.0f);
    CHECK(lod_from_gradients(s, t, p, {1.0f / 64, 0, 0}, {0, 1.0f / 32, 0}) == 0.0f);
    CHECK(lod_from_gradients(s, t, p, {4.0f / 64, 0, 0}, {0, 4.0f / 32, 0}) == 2.0f);
    CHECK(lod_from_gradients(s, t, p, {0, 0, 0}, {0, 8.0f / 32, 0}) == 3.0f);  // ρ = max of the two
    CHECK(lod_from_gradients(s, t, p, {1.0f / 256, 0, 0}, {0, 1.0f / 128, 0}) == -2.0f);
    // The exact length: (3, 4) texels -> ρ = 5.
    const float l5 = lod_from_gradients(s, t, p, {3.0f / 64, 4.0f / 32, 0}, {0, 0, 0});
    if (LDBL_MANT_DIG >= 64) {
        const long double ref = std::log2(5.0L);
        CHECK(std::fabs(static_cast<long double>(l5) - ref) <= static_cast<long double>(std::nextafter(l5, 10.0f) - l5));
    }
    // The layer derivative of an array does not count; the base level's size scales.
    const Texture a = Texture::make_2d_array(TextureFormat::rgba8, 16, 16, 4);
    CHECK(lod_from_gradients(s, a, p, {1.0f / 16, 0, 100.0f}, {0, 1.0f / 16, 0}) == 0.0f);
    SamplerState b;
    b.base_level = 1;  // level 1 is 8 x 8: 1/16 per pixel is half a texel there
    CHECK(lod_from_gradients(b, a, p, {1.0f / 16, 0, 0}, {0, 1.0f / 16, 0}) == -1.0f);
    // 1-D uses the s derivative only.
    const Texture one = Texture::make_1d(TextureFormat::r32f, 128);
    CHECK(lod_from_gradients(s, one, p, {2.0f / 128, 99.0f, 0}, {0, 0, 0}) == 1.0f);
    // Zero derivatives: −inf (magnified, clamped to min_lod in step 3).
    CHECK(lod_from_gradients(s, t, p, {0, 0, 0}, {0, 0, 0}) == -std::numeric_limits<float>::infinity());
    // Cube: on +X at (1, 0, 0), s = (−r_z / r_x + 1) / 2, so ∂s = −∂r_z / 2; with ∂r_z = −2 / size
    // that is one texel per pixel.
    const Texture cube = Texture::make_cube(TextureFormat::rgba8, 32);
    CHECK(lod_from_gradients(s, cube, {1, 0, 0}, {0, 0, -2.0f / 32}, {0, 0, 0}) == 0.0f);
    CHECK(lod_from_gradients(s, cube, {0, 0, -2}, {8.0f / 32, 0, 0}, {0, 0, 0}) == 1.0f);  // −Z, |m_a| = 2
    // textureGrad uses exactly this λ.
    const Texture levels = level_index_texture();
    const SamplerState lin = filters(TextureFilter::nearest_mipmap_linear, TextureFilter::nearest);
    CHECK(textureGrad(lin, levels, glm::vec2(0.5f), glm::vec2(4.0f / 16, 0), glm::vec2(0)).x == 2.0f);
}

TEST_CASE("repro_log2 is exact at powers of two and within an ulp of float elsewhere") {
    for (int e = -140; e <= 127; ++e) REQUIRE(repro_log2(std::ldexp(1.0f, e)) == static_cast<float>(e));
    if (LDBL_MANT_DIG < 64) return;
    Random random{3};
    for (int n = 0; n < 20000; ++n) {
        const float x = std::ldexp(1.0f + random.unit(), static_cast<int>(random.next() % 60) - 30);
        const float got = repro_log2(x);
        const long double ref = std::log2(static_cast<long double>(x));
        const float mag = std::fabs(got);
        const long double ulp = static_cast<long double>(std::nextafter(mag, 1e30f)) - mag;
        REQUIRE(std::fabs(static_cast<long double>(got) - ref) <= ulp);
    }
    CHECK(std::isnan(repro_log2(std::numeric_limits<float>::quiet_NaN())));
    CHECK(repro_log2(std::numeric_limits<float>::infinity()) == std::numeric_limits<float>::infinity());
}

TEST_CASE("cube maps: the face and face coordinates of Table 8.19, and the documented tie rule") {
    struct Case {
        glm::vec3 r;
        int face;
        float s, t;
    };
    // (s_c, t_c, m_a) by hand from Table 8.19; s = (s_c/|m_a| + 1)/2, t = (t_c/|m_a| + 1)/2.
    const Case cases[] = {
        {{1, 0, 0}, 0, 0.5f, 0.5f},           {{-1, 0, 0}, 1, 0.5f, 0.5f},
        {{0, 1, 0}, 2, 0.5f, 0.5f},           {{0, -1, 0}, 3, 0.5f, 0.5f},
        {{0, 0, 1}, 4, 0.5f, 0.5f},           {{0, 0, -1}, 5, 0.5f, 0.5f},
        {{2, 1, -0.5f}, 0, 0.625f, 0.25f},    // +X: s_c = −r_z = 0.5, t_c = −r_y = −1, |m_a| = 2
        {{-2, 1, -0.5f}, 1, 0.375f, 0.25f},   // −X: s_c = r_z = −0.5
        {{0.5f, 2, -1}, 2, 0.625f, 0.25f},    // +Y: s_c = r_x, t_c = r_z
        {{0.5f, -2, -1}, 3, 0.625f, 0.75f},   // −Y: t_c = −r_z
        {{0.5f, 1, 2}, 4, 0.625f, 0.25f},     // +Z: s_c = r_x, t_c = −r_y
        {{0.5f, 1, -2}, 5, 0.375f, 0.25f},    // −Z: s_c = −r_x
        // Ties: x wins over y and z, y over z; the sign of the winner picks the face.
        {{1, 1, 0}, 0, 0.5f, 0.0f},           {{-1, 1, 0}, 1, 0.5f, 0.0f},
        {{1, 1, 1}, 0, 0.0f, 0.0f},           {{1, -1, -1}, 0, 1.0f, 1.0f},
        {{0, 1, 1}, 2, 0.5f, 1.0f},           {{0, -1, -1}, 3, 0.5f, 1.0f},
        {{-1, 0, -1}, 1, 0.0f, 0.5f},
    };
    for (const Case& c : cases) {
        CAPTURE(c.r.x);
        CAPTURE(c.r.y);
        CAPTURE(c.r.z);
        const CubeFaceCoord f = cube_face_coord(c.r);
        CHECK(f.face == c.face);
        CHECK(f.s == c.s);
        CHECK(f.t == c.t);
    }
    // Sampling reads the selected face: face k filled with k.
    Texture cube = Texture::make_cube(TextureFormat::r32f, 4, 1);
    for (int face = 0; face < 6; ++face) {
        cube.set_image(0, face, 4, 4, std::vector<glm::vec4>(16, glm::vec4(static_cast<float>(face))));
    }
    const SamplerState s = filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::clamp_to_edge);
    for (const Case& c : cases) CHECK(texture(s, cube, c.r).x == static_cast<float>(c.face));
}

TEST_CASE("2D array layers: ⌊r + 0.5⌋ clamped to the layers, never blended") {
    Texture a = Texture::make_2d_array(TextureFormat::r32f, 2, 2, 3, 1);
    for (int layer = 0; layer < 3; ++layer) a.set_image(0, layer, 2, 2, std::vector<glm::vec4>(4, glm::vec4(10.0f * static_cast<float>(layer))));
    // LINEAR at the texel centre (0.25, 0.25): one texel with weight 1, so the layer's value exactly.
    const SamplerState s = filters(TextureFilter::linear, TextureFilter::linear);
    CHECK(texture(s, a, glm::vec3(0.25f, 0.25f, 1.49f)).x == 10.0f);
    CHECK(texture(s, a, glm::vec3(0.25f, 0.25f, 1.5f)).x == 20.0f);
    CHECK(texture(s, a, glm::vec3(0.25f, 0.25f, 0.5f)).x == 10.0f);
    CHECK(texture(s, a, glm::vec3(0.25f, 0.25f, -3.0f)).x == 0.0f);
    CHECK(texture(s, a, glm::vec3(0.25f, 0.25f, 99.0f)).x == 20.0f);
    CHECK(texture(s, a, glm::vec3(0.25f, 0.25f, std::numeric_limits<float>::quiet_NaN())).x == 0.0f);
}

TEST_CASE("bad sampler states are one-line InputErrors -- NaN and huge coordinates do not crash") {
    const Texture t = Texture::make_2d(TextureFormat::rgba8, 4, 4);  // 3 levels
    SamplerState s;
    s.mag_filter = TextureFilter::linear_mipmap_linear;
    CHECK_THROWS_AS((void)texture(s, t, glm::vec2(0.5f)), InputError);
    s = {};
    s.base_level = 3;
    CHECK_THROWS_AS((void)texture(s, t, glm::vec2(0.5f)), InputError);
    s = {};
    s.base_level = 2;
    s.max_level = 1;
    CHECK_THROWS_AS((void)texture(s, t, glm::vec2(0.5f)), InputError);
    s = {};
    s.min_lod = std::numeric_limits<float>::quiet_NaN();
    CHECK_THROWS_AS((void)textureLod(s, t, glm::vec2(0.5f), 1.0f), InputError);
    // Coordinates: NaN reads index 0, ±inf and 1e30 clamp to ±2^31 before the wrap: all defined.
    const SamplerState ok = filters(TextureFilter::linear_mipmap_linear, TextureFilter::linear);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (float x : {nan, inf, -inf, 1e30f, -1e30f}) {
        const glm::vec4 v = textureLod(ok, t, glm::vec2(x, 0.5f), 0.5f);
        CHECK(v == texelFetch(t, {0, 0, 0}, 0));  // the texture is zeros
        CHECK(textureLod(ok, t, glm::vec2(0.5f), x).x == 0.0f);  // NaN, inf LODs clamp
    }
}

TEST_CASE("CubeWrap: clamp_to_edge samples a cube face as CLAMP_TO_EDGE whatever the wraps, as_specified applies them") {
    // A 4 x 4 r32f cube, one level; texel (i, j) of every face holds i + 10 j + 100 face.
    Texture cube = Texture::make_cube(TextureFormat::r32f, 4, 1);
    for (int face = 0; face < 6; ++face) {
        std::vector<glm::vec4> texels;
        for (int j = 0; j < 4; ++j) {
            for (int i = 0; i < 4; ++i) texels.emplace_back(static_cast<float>(i + 10 * j + 100 * face));
        }
        cube.set_image(0, face, 4, 4, texels);
    }
    // +X with r = (1, 0.25, 0.875): s = (−0.875 + 1)/2 = 0.0625, t = (−0.25 + 1)/2 = 0.375 (Table
    // 8.19), all exact. u' = 0.25 − 0.5 = −0.25: i0 = −1, α = 0.75; v' = 1.5 − 0.5 = 1: j0 = 1, β = 0.
    const glm::vec3 edge(1.0f, 0.25f, 0.875f);
    REQUIRE(cube_face_coord(edge).face == 0);
    REQUIRE(cube_face_coord(edge).s == 0.0625f);
    REQUIRE(cube_face_coord(edge).t == 0.375f);
    SamplerState s = filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::repeat);
    CHECK(s.cube_wrap == CubeWrap::as_specified);  // GL's reading is the default
    // REPEAT as specified: texel −1 wraps to column 3, (1 − α)·13 + α·10.
    CHECK(texture(s, cube, edge).x == 0.25f * 13.0f + 0.75f * 10.0f);
    // Clamped: column 0 on both sides, 10.
    s.cube_wrap = CubeWrap::clamp_to_edge;
    CHECK(texture(s, cube, edge).x == 10.0f);

    // clamp_to_edge is the same lookup with CLAMP_TO_EDGE wraps, bit for bit, for every wrap,
    // filter and LOD on random directions; REPEAT differs from it somewhere near the edges.
    Texture mipmapped = Texture::make_cube(TextureFormat::rgba32f, 8);
    Random random{13};
    for (int face = 0; face < 6; ++face) {
        std::vector<glm::vec4> texels;
        for (int n = 0; n < 64; ++n) texels.emplace_back(random.unit(), random.unit(), random.unit(), random.unit());
        mipmapped.set_image(0, face, 8, 8, texels);
    }
    mipmapped.generate_mipmaps();
    int repeat_differs = 0;
    for (int n = 0; n < 2000; ++n) {
        const TextureWrap wrap = static_cast<TextureWrap>(n % 4);
        SamplerState clamped = filters(static_cast<TextureFilter>(random.next() % 6), static_cast<TextureFilter>(random.next() % 2), wrap);
        clamped.cube_wrap = CubeWrap::clamp_to_edge;
        SamplerState edge_wraps = clamped;
        edge_wraps.cube_wrap = CubeWrap::as_specified;
        edge_wraps.wrap_s = edge_wraps.wrap_t = TextureWrap::clamp_to_edge;
        SamplerState specified = clamped;
        specified.cube_wrap = CubeWrap::as_specified;
        const glm::vec3 r(2.0f * random.unit() - 1.0f, 2.0f * random.unit() - 1.0f, 2.0f * random.unit() - 1.0f);
        if (!(std::fabs(r.x) + std::fabs(r.y) + std::fabs(r.z) > 0.01f)) continue;
        const float lambda = 4.0f * random.unit() - 1.0f;
        const glm::vec4 a = sample_with_lod(clamped, mipmapped, r, lambda), b = sample_with_lod(edge_wraps, mipmapped, r, lambda);
        CAPTURE(n);
        for (int k = 0; k < 4; ++k) CHECK(a[k] == b[k]);
        if (wrap == TextureWrap::repeat && sample_with_lod(specified, mipmapped, r, lambda) != a) ++repeat_differs;
    }
    CHECK(repeat_differs > 0);

    // Other targets ignore it: a 2-D REPEAT lookup across the edge still wraps.
    Texture flat = Texture::make_2d(TextureFormat::r32f, 4, 4, 1);
    std::vector<glm::vec4> columns;
    for (int n = 0; n < 16; ++n) columns.emplace_back(static_cast<float>(n % 4));
    flat.set_image(0, 0, 4, 4, columns);
    CHECK(texture(s, flat, glm::vec2(0.0625f, 0.375f)).x == 0.25f * 3.0f);
    CHECK(effective_sampler(s, flat).wrap_s == TextureWrap::repeat);
    CHECK(effective_sampler(s, cube).wrap_s == TextureWrap::clamp_to_edge);
    CHECK(effective_sampler(s, cube).wrap_t == TextureWrap::clamp_to_edge);
}
