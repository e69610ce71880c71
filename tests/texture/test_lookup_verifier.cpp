// The lookup verifier (lookup_verifier.hpp): the reference's own result is always inside the
// bounds (random textures, coordinates, filters, wraps, LODs, all targets); results a GPU of the
// stated precision could give are inside, results off by more than the bound are outside, on
// cases whose bounds are derived by hand.
#include "baryviz/texture/lookup_verifier.hpp"
#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstdint>
#include <vector>

using namespace baryviz;

namespace {

struct Random {  // splitmix64
    std::uint64_t state;
    std::uint64_t next() {
        std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    float unit() { return static_cast<float>(next() >> 40) * 0x1p-24f; }
    int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

Texture random_texture(Random& random, TextureTarget target, TextureFormat format) {
    const int w = 1 + random.below(12), h = 1 + random.below(12), layers = 1 + random.below(3);
    Texture t = target == TextureTarget::tex_1d         ? Texture::make_1d(format, w)
                : target == TextureTarget::tex_2d       ? Texture::make_2d(format, w, h)
                : target == TextureTarget::tex_2d_array ? Texture::make_2d_array(format, w, h, layers)
                                                        : Texture::make_cube(format, w);
    for (int layer = 0; layer < t.layers(); ++layer) {
        std::vector<glm::vec4> texels;
        for (int n = 0; n < t.width(0) * t.height(0); ++n) {
            texels.push_back({random.unit(), random.unit(), 4.0f * random.unit() - 2.0f, random.unit()});
        }
        t.set_image(0, layer, t.width(0), t.height(0), texels);
    }
    t.generate_mipmaps();
    return t;
}

Texture ramp_1d(const std::vector<float>& values) {
    Texture t = Texture::make_1d(TextureFormat::r32f, static_cast<int>(values.size()), 1);
    std::vector<glm::vec4> texels;
    for (float v : values) texels.push_back({v, 0, 0, 0});
    t.set_image(0, 0, static_cast<int>(values.size()), 1, texels);
    return t;
}

SamplerState filters(TextureFilter min_filter, TextureFilter mag_filter, TextureWrap wrap) {
    SamplerState s;
    s.min_filter = min_filter;
    s.mag_filter = mag_filter;
    s.wrap_s = s.wrap_t = s.wrap_r = wrap;
    s.border_color = {0.25f, 0.5f, -1.0f, 1.0f};
    return s;
}

}  // namespace

TEST_CASE("the reference's own result is inside the bounds for random lookups of every kind") {
    Random random{2024};
    const TextureTarget targets[] = {TextureTarget::tex_1d, TextureTarget::tex_2d, TextureTarget::tex_2d_array,
                                     TextureTarget::cube_map};
    const TextureFormat formats[] = {TextureFormat::rgba8, TextureFormat::srgb8_alpha8, TextureFormat::r32f,
                                     TextureFormat::rgba32f, TextureFormat::rgba16f};
    const TextureWrap wraps[] = {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat,
                                 TextureWrap::clamp_to_border};
    int checked = 0;
    for (int n = 0; n < 4000; ++n) {
        const Texture tex = random_texture(random, targets[random.below(4)], formats[random.below(5)]);
        SamplerState s = filters(static_cast<TextureFilter>(random.below(6)), static_cast<TextureFilter>(random.below(2)),
                                 wraps[random.below(4)]);
        s.lod_bias = random.below(4) == 0 ? 0.75f : 0.0f;
        const glm::vec3 coord(6.0f * random.unit() - 3.0f, 6.0f * random.unit() - 3.0f, 6.0f * random.unit() - 3.0f);
        const float lambda = 8.0f * random.unit() - 3.0f;
        LookupPrecision p;
        p.coord_bits = 23;
        p.subtexel_bits = 12;
        p.weight_bits = 12;
        p.lod_error = random.below(2) == 0 ? 0.0f : 0.125f;
        if (tex.target() == TextureTarget::cube_map && !(std::fabs(coord.x) + std::fabs(coord.y) + std::fabs(coord.z) > 0.01f)) continue;
        const glm::vec4 exact = sample_with_lod(s, tex, coord, lambda);
        const LookupBounds b = lookup_bounds(s, tex, coord, lambda, 0.0f, p);
        CAPTURE(n);
        REQUIRE(b.contains(exact));
        ++checked;
    }
    CHECK(checked > 3900);
}

TEST_CASE("a model GPU with 8-bit sub-texel positions and weights is always accepted at that precision") {
    // The model: u, v rounded to 8 fractional bits, α, β truncated to 8 bits (a different
    // rounding from the verifier's centre), REPEAT, weights and sums in float in another order.
    Random random{99};
    const LookupPrecision p;  // coord 22, sub-texel 8, weights 8
    int linear_cases = 0;
    for (int n = 0; n < 3000; ++n) {
        const int w = 1 + random.below(16), h = 1 + random.below(16);
        Texture tex = Texture::make_2d(TextureFormat::rgba8, w, h, 1);
        std::vector<std::uint8_t> bytes(static_cast<std::size_t>(w * h * 4));
        for (auto& b : bytes) b = static_cast<std::uint8_t>(random.below(256));
        tex.set_image_rgba8(0, 0, w, h, bytes);
        const bool linear = random.below(2) == 0;
        const SamplerState s = filters(linear ? TextureFilter::linear : TextureFilter::nearest,
                                       linear ? TextureFilter::linear : TextureFilter::nearest, TextureWrap::repeat);
        const glm::vec2 st(4.0f * random.unit() - 2.0f, 4.0f * random.unit() - 2.0f);
        auto wrap = [](int i, int size) { return ((i % size) + size) % size; };
        auto at = [&](int i, int j) { return texelFetch(tex, {wrap(i, w), wrap(j, h), 0}, 0); };
        const float u = std::round(st.x * static_cast<float>(w) * 256.0f) / 256.0f;
        const float v = std::round(st.y * static_cast<float>(h) * 256.0f) / 256.0f;
        glm::vec4 gpu;
        if (!linear) {
            gpu = at(static_cast<int>(std::floor(u)), static_cast<int>(std::floor(v)));
        } else {
            ++linear_cases;
            const float fu = std::floor(u - 0.5f), fv = std::floor(v - 0.5f);
            const float a = std::floor((u - 0.5f - fu) * 256.0f) / 256.0f, b = std::floor((v - 0.5f - fv) * 256.0f) / 256.0f;
            const int i = static_cast<int>(fu), j = static_cast<int>(fv);
            const glm::vec4 top = at(i, j) + a * (at(i + 1, j) - at(i, j));
            const glm::vec4 bottom = at(i, j + 1) + a * (at(i + 1, j + 1) - at(i, j + 1));
            gpu = top + b * (bottom - top);
        }
        CAPTURE(n);
        REQUIRE(is_lookup_result_valid(s, tex, glm::vec3(st, 0.0f), 0.0f, 0.0f, p, gpu));
    }
    CHECK(linear_cases > 1000);
}

TEST_CASE("LINEAR: an 8-bit-weight GPU's result is accepted, one 2^-6 further off is rejected") {
    // Texels 0 and 1; at u − 0.5 = α the exact result is α. Coordinate error at coord_bits 22 for
    // s ∈ [0.25, 0.75) is at most 2^-23, times w = 2 is 2^-22; sub-texel 2^-8; weight 2^-8: the bound is
    // α ± (2^-22 + 2^-8 + 2^-8) plus 8 ulps of float (≤ 2^-20): within 2^-7 + 2^-18.
    const Texture t = ramp_1d({0.0f, 1.0f});
    const SamplerState s = filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::clamp_to_edge);
    LookupPrecision p;  // 22, 8, 8
    Random random{11};
    for (int n = 0; n < 2000; ++n) {
        const float alpha = random.unit();
        const float coord = (alpha + 0.5f) / 2.0f;  // u = 2 · coord = α + 0.5
        const LookupBounds b = lookup_bounds(s, t, glm::vec3(coord, 0, 0), 0.0f, 0.0f, p);
        // A GPU with u on 8 fractional bits and α rounded to 8 bits.
        const float u8 = std::round((2.0f * coord) * 256.0f) / 256.0f;
        const float a8 = std::round((u8 - 0.5f) * 256.0f) / 256.0f;
        CAPTURE(alpha);
        REQUIRE(b.contains(glm::vec4(a8, 0, 0, 1)));
        REQUIRE(b.lo.x >= alpha - 0x1p-7f - 0x1p-18f);
        REQUIRE(b.hi.x <= alpha + 0x1p-7f + 0x1p-18f);
        REQUIRE_FALSE(b.contains(glm::vec4(alpha + 0x1p-7f + 0x1p-6f, 0, 0, 1)));
        REQUIRE_FALSE(b.contains(glm::vec4(alpha, 0.01f, 0, 1)));  // G must be 0
    }
    // A 4-bit-weight GPU is off by up to 2^-5 and is caught somewhere.
    int caught = 0;
    for (int n = 0; n < 200; ++n) {
        const float alpha = random.unit();
        const float a4 = std::round(alpha * 16.0f) / 16.0f;
        if (!is_lookup_result_valid(s, t, glm::vec3((alpha + 0.5f) / 2.0f, 0, 0), 0.0f, 0.0f, p, glm::vec4(a4, 0, 0, 1))) ++caught;
    }
    CHECK(caught > 100);
    // The colour threshold widens every channel by its own amount.
    p.color_threshold = {0.05f, 0, 0, 0};
    CHECK(is_lookup_result_valid(s, t, glm::vec3(0.5f, 0, 0), 0.0f, 0.0f, p, glm::vec4(0.54f, 0, 0, 1)));
    CHECK_FALSE(is_lookup_result_valid(s, t, glm::vec3(0.5f, 0, 0), 0.0f, 0.0f, p, glm::vec4(0.5f, 0, 0, 1.01f)));
}

TEST_CASE("NEAREST at a texel edge accepts both neighbours and nothing else, across a REPEAT wrap") {
    const Texture t = ramp_1d({10, 11, 12, 13});
    const SamplerState s = filters(TextureFilter::nearest, TextureFilter::nearest, TextureWrap::repeat);
    const LookupPrecision p;
    // s = 0: u = 0, on the edge between texel −1 (-> 3 under REPEAT) and texel 0.
    const LookupBounds b = lookup_bounds(s, t, glm::vec3(0.0f, 0, 0), 0.0f, 0.0f, p);
    CHECK(b.contains({10, 0, 0, 1}));
    CHECK(b.contains({13, 0, 0, 1}));
    CHECK(b.lo.x >= 10.0f - 0.001f);
    CHECK(b.hi.x <= 13.0f + 0.001f);
    // s = 0.5: u = 2, between texels 1 and 2: 11 and 12, not 10 or 13.
    const LookupBounds m = lookup_bounds(s, t, glm::vec3(0.5f, 0, 0), 0.0f, 0.0f, p);
    CHECK(m.contains({11, 0, 0, 1}));
    CHECK(m.contains({12, 0, 0, 1}));
    CHECK_FALSE(m.contains({10, 0, 0, 1}));
    CHECK_FALSE(m.contains({13, 0, 0, 1}));
    // A texel centre: only that texel.
    const LookupBounds c = lookup_bounds(s, t, glm::vec3(0.375f, 0, 0), 0.0f, 0.0f, p);
    CHECK(c.lo.x == doctest::Approx(11.0f).epsilon(1e-6));
    CHECK(c.hi.x == doctest::Approx(11.0f).epsilon(1e-6));
}

TEST_CASE("an LOD error widens the mipmap levels and blend a result may come from") {
    Texture t = Texture::make_2d(TextureFormat::rgba32f, 16, 16);
    for (int k = 0; k < t.levels(); ++k) {
        const int n = t.width(k);
        t.set_image(k, 0, n, n, std::vector<glm::vec4>(static_cast<std::size_t>(n * n), glm::vec4(glm::vec3(static_cast<float>(k)), 1.0f)));
    }
    LookupPrecision p;
    p.lod_error = 0.125f;
    const SamplerState lin = filters(TextureFilter::nearest_mipmap_linear, TextureFilter::nearest, TextureWrap::repeat);
    // λ = 1.5 ± 0.125: the blend of levels 1 and 2 with f ∈ [0.375, 0.625] ± 2^-8.
    const LookupBounds b = lookup_bounds(lin, t, glm::vec3(0.3f, 0.6f, 0), 1.5f, 0.0f, p);
    CHECK(b.contains(glm::vec4(1.4f, 1.4f, 1.4f, 1.0f)));
    CHECK(b.contains(glm::vec4(1.6f, 1.6f, 1.6f, 1.0f)));
    CHECK(b.lo.x == doctest::Approx(1.375 - 1.0 / 256).epsilon(1e-5));
    CHECK(b.hi.x == doctest::Approx(1.625 + 1.0 / 256).epsilon(1e-5));
    CHECK_FALSE(b.contains(glm::vec4(1.7f, 1.7f, 1.7f, 1.0f)));
    // NEAREST_MIPMAP_NEAREST at λ = 0.5 ± 0.125: level 0 (λ ≤ ½) or level 1, never 2.
    const SamplerState near = filters(TextureFilter::nearest_mipmap_nearest, TextureFilter::nearest, TextureWrap::repeat);
    const LookupBounds n = lookup_bounds(near, t, glm::vec3(0.3f, 0.6f, 0), 0.5f, 0.0f, p);
    CHECK(n.contains(glm::vec4(0, 0, 0, 1)));
    CHECK(n.contains(glm::vec4(1, 1, 1, 1)));
    CHECK_FALSE(n.contains(glm::vec4(2, 2, 2, 1)));
    // Without an LOD error, only level 0.
    p.lod_error = 0.0f;
    CHECK_FALSE(is_lookup_result_valid(near, t, glm::vec3(0.3f, 0.6f, 0), 0.5f, 0.0f, p, glm::vec4(1, 1, 1, 1)));
}

TEST_CASE("a cube-map direction on a face edge accepts either face") {
    Texture cube = Texture::make_cube(TextureFormat::r32f, 4, 1);
    for (int face = 0; face < 6; ++face) cube.set_image(0, face, 4, 4, std::vector<glm::vec4>(16, glm::vec4(static_cast<float>(face))));
    const SamplerState s = filters(TextureFilter::nearest, TextureFilter::nearest, TextureWrap::clamp_to_edge);
    const LookupPrecision p;
    // (1, 1, 0.2): x and y tie; the reference picks +X (0), a GPU may pick +Y (2); never +Z (4).
    const LookupBounds e = lookup_bounds(s, cube, glm::vec3(1.0f, 1.0f, 0.2f), 0.0f, 0.0f, p);
    CHECK(e.contains({0, 0, 0, 1}));
    CHECK(e.contains({2, 0, 0, 1}));
    CHECK_FALSE(e.contains({4, 0, 0, 1}));
    // Well inside +Y: only face 2.
    const LookupBounds y = lookup_bounds(s, cube, glm::vec3(0.3f, 1.0f, 0.2f), 0.0f, 0.0f, p);
    CHECK(y.contains({2, 0, 0, 1}));
    CHECK_FALSE(y.contains({0, 0, 0, 1}));
}

TEST_CASE("CubeWrap::clamp_to_edge: the bounds of a REPEAT cube lookup at a face edge are those of CLAMP_TO_EDGE") {
    // Texel (i, j) of every face holds i + 10 j (r32f, 4 x 4). +X at r = (1, 0.25, 0.875): s = 0.0625,
    // t = 0.375 (sampler test): LINEAR reads columns 3 and 0 with α = 0.75 under REPEAT (10.75), column
    // 0 twice when clamped (10).
    Texture cube = Texture::make_cube(TextureFormat::r32f, 4, 1);
    std::vector<glm::vec4> texels;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 4; ++i) texels.emplace_back(static_cast<float>(i + 10 * j));
    }
    for (int face = 0; face < 6; ++face) cube.set_image(0, face, 4, 4, texels);
    const glm::vec3 edge(1.0f, 0.25f, 0.875f);
    SamplerState s = filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::repeat);
    LookupPrecision p;  // CTS's defaults: 22 coordinate bits, 8 sub-texel, 8 weight
    const LookupBounds specified = lookup_bounds(s, cube, edge, 0.0f, 0.0f, p);
    CHECK(specified.contains({10.75f, 0, 0, 1}));
    CHECK_FALSE(specified.contains({10.0f, 0, 0, 1}));
    s.cube_wrap = CubeWrap::clamp_to_edge;
    const LookupBounds clamped = lookup_bounds(s, cube, edge, 0.0f, 0.0f, p);
    CHECK(clamped.contains({10.0f, 0, 0, 1}));
    CHECK_FALSE(clamped.contains({10.75f, 0, 0, 1}));
    SamplerState edge_wraps = filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::clamp_to_edge);
    const LookupBounds reference = lookup_bounds(edge_wraps, cube, edge, 0.0f, 0.0f, p);
    for (int k = 0; k < 4; ++k) {
        CHECK(clamped.lo[k] == reference.lo[k]);
        CHECK(clamped.hi[k] == reference.hi[k]);
    }
    // The reference's own clamped result is inside the clamped bounds.
    CHECK(clamped.contains(sample_with_lod(s, cube, edge, 0.0f)));
}

TEST_CASE("bad verifier input is a one-line InputError") {
    const Texture t = ramp_1d({0.0f, 1.0f});
    const SamplerState s = filters(TextureFilter::linear, TextureFilter::linear, TextureWrap::repeat);
    LookupPrecision p;
    p.coord_bits = 40;
    CHECK_THROWS_AS((void)lookup_bounds(s, t, glm::vec3(0.5f, 0, 0), 0.0f, 0.0f, p), InputError);
    p = {};
    p.lod_error = -1.0f;
    CHECK_THROWS_AS((void)lookup_bounds(s, t, glm::vec3(0.5f, 0, 0), 0.0f, 0.0f, p), InputError);
    p = {};
    CHECK_THROWS_AS((void)lookup_bounds(s, t, glm::vec3(NAN, 0, 0), 0.0f, 0.0f, p), InputError);
    // 3 coordinate bits on s = 1000 leave an error of 2^6 · 2 texels: too many cells.
    p.coord_bits = 3;
    CHECK_THROWS_AS((void)lookup_bounds(s, t, glm::vec3(1000.0f, 0, 0), 0.0f, 0.0f, p), InputError);
    const Texture cube = Texture::make_cube(TextureFormat::r32f, 2, 1);
    CHECK_THROWS_AS((void)lookup_bounds(s, cube, glm::vec3(0, 0, 0), 0.0f, 0.0f, LookupPrecision{}), InputError);
}
