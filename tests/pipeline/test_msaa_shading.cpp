// Multisample shading (shader.hpp, "Multisample shading"; tile_raster.hpp's multisample path;
// render_state.hpp's min_sample_shading and alpha_to_coverage): centroid interpolation, per-sample
// shading (the trait and glMinSampleShading), gl_SampleMaskIn / gl_SampleMask and
// alpha-to-coverage, with known answers from the standard 4-sample pattern alone, identity
// across threads and tile sizes, and the single-sample path unchanged by the traits.
#include "state_scenes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace baryviz;

namespace {

// The standard 4-sample pattern (Vulkan / D3D): (0.375, 0.125), (0.875, 0.375), (0.125, 0.625),
// (0.625, 0.875) -- written out here, not read from standard_sample_pattern.
constexpr float kPos4[4][2] = {{0.375f, 0.125f}, {0.875f, 0.375f}, {0.125f, 0.625f}, {0.625f, 0.875f}};

// Window-space vertices; the noperspective varying is the window position itself, so its value
// at a fragment says where the fragment was interpolated.
using PosVertex = ShaderVertex<None, glm::vec2>;
struct PosVertexShader {
    using Input = glm::vec3;
    using Output = PosVertex;
    float size;
    Output operator()(const glm::vec3& p) const {
        Output o;
        o.position = glm::vec4(p.x * (2.0f / size) - 1.0f, p.y * (2.0f / size) - 1.0f, p.z * 2.0f - 1.0f, 1.0f);
        o.noperspective = glm::vec2(p.x, p.y);
        return o;
    }
};

// colour = (interpolated position, gl_FragCoord.xy).
template <Interpolation I>
struct WhereShader {
    static constexpr bool uses_derivatives = false;
    static constexpr Interpolation interpolation = I;
    FragmentResult operator()(const Fragment<PosVertex>& f, glm::vec4& c) const {
        c = glm::vec4(f.noperspective.x, f.noperspective.y, f.frag_coord.x, f.frag_coord.y);
        return FragmentResult::keep;
    }
};

// colour = (gl_SampleID / 4, gl_SampleMaskIn, gl_SamplePosition); per sample when PerSample.
template <bool PerSample>
struct SampleIdShader {
    static constexpr bool uses_derivatives = false;
    static constexpr bool per_sample = PerSample;
    FragmentResult operator()(const Fragment<PosVertex>& f, glm::vec4& c) const {
        c = glm::vec4(static_cast<float>(f.sample_id) / 4.0f, static_cast<float>(f.sample_mask_in), f.sample_position.x,
                      f.sample_position.y);
        return FragmentResult::keep;
    }
};

// gl_SampleMask[0] = mask; colour 1.
struct MaskShader {
    static constexpr bool uses_derivatives = false;
    static constexpr bool writes_sample_mask = true;
    std::uint32_t mask;
    FragmentResult operator()(const Fragment<PosVertex>&, glm::vec4& c, std::uint32_t& sample_mask) const {
        c = glm::vec4(1.0f);
        sample_mask = mask;
        return FragmentResult::keep;
    }
};

// colour = (1, 1, 1, alpha).
struct AlphaShader {
    static constexpr bool uses_derivatives = false;
    float alpha;
    FragmentResult operator()(const Fragment<PosVertex>&, glm::vec4& c) const {
        c = glm::vec4(1.0f, 1.0f, 1.0f, alpha);
        return FragmentResult::keep;
    }
};

constexpr int kSize = 32;

RenderState shading_state(int size = kSize) {
    RenderState s = test::full_state(size, size);
    s.depth_test = DepthTest::off;
    return s;
}

template <class FS>
void draw_tris(Framebuffer& fb, const RenderState& state, const FS& fs, const std::vector<glm::vec3>& v) {
    std::vector<std::uint32_t> idx(v.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<std::uint32_t>(i);
    draw(fb, state, PosVertexShader{static_cast<float>(fb.width())}, fs, std::span<const glm::vec3>(v),
         std::span<const std::uint32_t>(idx));
}

// Sample s of window pixel (x, y) of an RGBA32F framebuffer.
glm::vec4 at(const Framebuffer& fb, int x, int y, int s) { return fb.color(x, y, s); }

// The quad [x0, x1] × [0, kSize] as two counter-clockwise triangles.
std::vector<glm::vec3> band(float x0, float x1) {
    return {{x0, 0.0f, 0.5f}, {x1, 0.0f, 0.5f}, {x1, 32.0f, 0.5f}, {x0, 0.0f, 0.5f}, {x1, 32.0f, 0.5f}, {x0, 32.0f, 0.5f}};
}

// One triangle whose vertical edge x = edge crosses the whole window: it covers x < edge (left)
// or x > edge, and no other edge comes near rows 0 to 32.
std::vector<glm::vec3> half_plane(float edge, bool left) {
    if (left) return {{edge, -64.0f, 0.5f}, {edge, 96.0f, 0.5f}, {edge - 160.0f, 16.0f, 0.5f}};
    return {{edge, -64.0f, 0.5f}, {edge + 160.0f, 16.0f, 0.5f}, {edge, 96.0f, 0.5f}};
}

}  // namespace

TEST_CASE("msaa centroid: a vertical edge through a pixel puts the centroid on its lowest covered sample") {
    // The edge x = 10 + 17/32 crosses pixel column 10 right of its centre: the band left of it
    // covers samples 0 and 2 (x offsets 0.375, 0.125) and the centre, the band right of it
    // samples 1 and 3 (0.875, 0.625). Centroid: sample 0 on the left (although the centre is
    // covered: the centre counts only when every sample is), sample 1 on the right; a fully
    // covered pixel: its centre; gl_FragCoord: the centre always.
    const float edge = 10.0f + 17.0f / 32.0f;
    for (const bool left : {true, false}) {
        CAPTURE(left);
        Framebuffer fb(kSize, kSize, ColorFormat::rgba32f, 4);
        draw_tris(fb, shading_state(), WhereShader<Interpolation::centroid>{}, half_plane(edge, left));
        Framebuffer centre(kSize, kSize, ColorFormat::rgba32f, 4);
        draw_tris(centre, shading_state(), WhereShader<Interpolation::center>{}, half_plane(edge, left));
        const int chosen = left ? 0 : 1;
        const std::uint32_t covered = left ? 0b0101u : 0b1010u;
        for (int y = 4; y < 28; ++y) {
            CAPTURE(y);
            for (int s = 0; s < 4; ++s) {
                const glm::vec4 c = at(fb, 10, y, s);
                if (!(covered & (1u << s))) {
                    CHECK(c == glm::vec4(0.0f));
                    continue;
                }
                CHECK(c.x == doctest::Approx(10.0f + kPos4[chosen][0]).epsilon(1e-6));
                CHECK(c.y == doctest::Approx(static_cast<float>(y) + kPos4[chosen][1]).epsilon(1e-6));
                CHECK(c.z == 10.5f);
                CHECK(c.w == static_cast<float>(y) + 0.5f);
                // Without centroid: the centre, also for the band that does not cover it.
                const glm::vec4 d = at(centre, 10, y, s);
                CHECK(d.x == doctest::Approx(10.5f).epsilon(1e-6));
                CHECK(d.y == doctest::Approx(static_cast<float>(y) + 0.5f).epsilon(1e-6));
            }
            // A fully covered pixel is interpolated at its centre, with or without centroid.
            const int full = left ? 6 : 14;
            for (int s = 0; s < 4; ++s) CHECK(at(fb, full, y, s) == at(centre, full, y, s));
            CHECK(at(fb, full, y, 0).x == doctest::Approx(static_cast<float>(full) + 0.5f).epsilon(1e-6));
        }
    }
}

TEST_CASE("msaa per-sample shading: gl_SampleID and gl_SamplePosition and gl_SampleMaskIn and the resolve") {
    // Shaded per sample, sample s gets gl_SampleID = s: a fully covered pixel resolves to
    // (0 + 1 + 2 + 3) / 4 / 4 = 0.375 in red; pixel 10, half covered by the band right of
    // x = 10 + 17/32 (samples 1 and 3), to ((1 + 3) / 4 + 0 + 0) / 4 = 0.25 over a cleared 0.
    const float edge = 10.0f + 17.0f / 32.0f;
    Framebuffer fb(kSize, kSize, ColorFormat::rgba32f, 4);
    draw_tris(fb, shading_state(), SampleIdShader<true>{}, half_plane(edge, false));
    const ImageRGBA32F resolved = fb.read_rgba32f();
    const auto resolved_at = [&](int x, int y) { return resolved.at(x, kSize - 1 - y); };
    for (int y = 4; y < 28; ++y) {
        CAPTURE(y);
        CHECK(resolved_at(14, y)[0] == 0.375f);
        CHECK(resolved_at(10, y)[0] == 0.25f);
        for (int s = 0; s < 4; ++s) {
            const glm::vec4 c = at(fb, 14, y, s);
            CHECK(c.x == static_cast<float>(s) / 4.0f);
            CHECK(c.y == static_cast<float>(1u << s));  // only its own bit
            CHECK(c.z == kPos4[s][0]);
            CHECK(c.w == kPos4[s][1]);
        }
    }
    // Per sample, the varyings and gl_FragCoord are at the sample.
    Framebuffer where(kSize, kSize, ColorFormat::rgba32f, 4);
    struct PerSampleWhere : WhereShader<Interpolation::sample> {};
    draw_tris(where, shading_state(), PerSampleWhere{}, half_plane(edge, false));
    for (int s : {1, 3}) {
        const glm::vec4 c = at(where, 10, 7, s);
        CHECK(c.x == doctest::Approx(10.0f + kPos4[s][0]).epsilon(1e-6));
        CHECK(c.y == doctest::Approx(7.0f + kPos4[s][1]).epsilon(1e-6));
        CHECK(c.z == 10.0f + kPos4[s][0]);
        CHECK(c.w == 7.0f + kPos4[s][1]);
    }
    // Shaded per pixel: gl_SampleID 0, gl_SampleMaskIn the covered samples, the centre.
    Framebuffer once(kSize, kSize, ColorFormat::rgba32f, 4);
    draw_tris(once, shading_state(), SampleIdShader<false>{}, half_plane(edge, false));
    CHECK(at(once, 10, 7, 1) == glm::vec4(0.0f, 10.0f, 0.5f, 0.5f));
    CHECK(at(once, 10, 7, 3) == glm::vec4(0.0f, 10.0f, 0.5f, 0.5f));
    CHECK(at(once, 14, 7, 2) == glm::vec4(0.0f, 15.0f, 0.5f, 0.5f));
}

TEST_CASE("msaa min sample shading: per sample exactly when ceil(v * N) > 1") {
    CHECK_FALSE(min_sample_shading_per_sample(0.0f, 4));
    CHECK_FALSE(min_sample_shading_per_sample(0.25f, 4));
    CHECK(min_sample_shading_per_sample(0.2500001f, 4));
    CHECK(min_sample_shading_per_sample(1.0f, 4));
    CHECK(min_sample_shading_per_sample(7.0f, 4));  // clamped to 1
    CHECK_FALSE(min_sample_shading_per_sample(0.5f, 2));
    CHECK(min_sample_shading_per_sample(0.07f, 16));
    CHECK_FALSE(min_sample_shading_per_sample(std::numeric_limits<float>::quiet_NaN(), 4));
    Framebuffer trait(kSize, kSize, ColorFormat::rgba32f, 4);
    draw_tris(trait, shading_state(), SampleIdShader<true>{}, band(3.0f, 29.0f));
    for (const float v : {0.25f, 0.5f, 1.0f}) {
        CAPTURE(v);
        RenderState s = shading_state();
        s.min_sample_shading = v;
        Framebuffer fb(kSize, kSize, ColorFormat::rgba32f, 4);
        draw_tris(fb, s, SampleIdShader<false>{}, band(3.0f, 29.0f));
        const bool per_sample = v > 0.25f;
        CHECK((at(fb, 8, 8, 3).x == 0.75f) == per_sample);
        if (per_sample) CHECK(fb.read_sample_rgba32f(2).pixels == trait.read_sample_rgba32f(2).pixels);
    }
    RenderState nan = shading_state();
    nan.min_sample_shading = std::numeric_limits<float>::quiet_NaN();
    Framebuffer fb(kSize, kSize, ColorFormat::rgba32f, 4);
    CHECK_THROWS_AS(draw_tris(fb, nan, SampleIdShader<false>{}, band(3.0f, 29.0f)), InputError);
}

TEST_CASE("msaa gl_SampleMask: 0b0101 on a covered pixel writes exactly samples 0 and 2") {
    for (const bool per_sample : {false, true}) {
        CAPTURE(per_sample);
        RenderState s = shading_state();
        if (per_sample) s.min_sample_shading = 1.0f;
        Framebuffer fb(kSize, kSize, ColorFormat::rgba8, 4);
        draw_tris(fb, s, MaskShader{0b0101u}, band(3.0f, 29.0f));
        for (int sample = 0; sample < 4; ++sample) {
            const ImageRGBA8 img = fb.read_sample_rgba8(sample);
            const std::uint8_t expected = (sample == 0 || sample == 2) ? 255 : 0;
            int wrong = 0;
            for (int y = 0; y < kSize; ++y) {
                for (int x = 4; x < 28; ++x) wrong += img.pixels[(static_cast<std::size_t>(y) * kSize + x) * 4] != expected;
            }
            CHECK(wrong == 0);
        }
        // ANDed with coverage: pixel 10 of the band right of 10 + 17/32 covers 1 and 3: nothing.
        Framebuffer half(kSize, kSize, ColorFormat::rgba8, 4);
        draw_tris(half, s, MaskShader{0b0101u}, half_plane(10.0f + 17.0f / 32.0f, false));
        for (int sample = 0; sample < 4; ++sample) CHECK(half.color(10, 9, sample) == glm::vec4(0.0f));
        CHECK(half.color(11, 9, 2) == glm::vec4(1.0f));
    }
    // A sample the mask removes is neither tested nor updated: stencil INCR on depth pass
    // (early tests), or INCR_WRAP on depth fail under a NEVER depth test (late tests: a failing
    // fragment's update writes), counts samples 0 and 2 only.
    for (const bool depth_fails : {false, true}) {
        CAPTURE(depth_fails);
        RenderState s = shading_state();
        s.stencil.enabled = true;
        s.stencil.front.dppass = s.stencil.back.dppass = StencilOp::incr;
        s.stencil.front.dpfail = s.stencil.back.dpfail = StencilOp::incr_wrap;
        s.depth_test = depth_fails ? DepthTest::never : DepthTest::always;
        Framebuffer fb(kSize, kSize, ColorFormat::rgba8, 4);
        draw_tris(fb, s, MaskShader{0b0101u}, band(3.0f, 29.0f));
        for (int sample = 0; sample < 4; ++sample) {
            const std::vector<std::uint8_t> st = fb.read_sample_stencil(sample);
            CHECK(st[static_cast<std::size_t>(kSize - 1 - 8) * kSize + 8] == ((sample == 0 || sample == 2) ? 1 : 0));
        }
    }
    // Ignored on a single-sample framebuffer.
    Framebuffer single(kSize, kSize);
    draw_tris(single, shading_state(), MaskShader{0u}, band(3.0f, 29.0f));
    CHECK(single.color(8, 8) == glm::vec4(1.0f));
}

TEST_CASE("msaa alpha to coverage: sample s is kept when alpha > s / N") {
    using detail::alpha_to_coverage_mask;
    CHECK(alpha_to_coverage_mask(0.0f, 4) == 0u);
    CHECK(alpha_to_coverage_mask(0.25f, 4) == 0b0001u);
    CHECK(alpha_to_coverage_mask(0.5f, 4) == 0b0011u);  // the documented 2 samples: 0 and 1
    CHECK(alpha_to_coverage_mask(0.515625f, 4) == 0b0111u);
    CHECK(alpha_to_coverage_mask(1.0f, 4) == 0b1111u);
    CHECK(alpha_to_coverage_mask(-1.0f, 4) == 0u);
    CHECK(alpha_to_coverage_mask(2.0f, 16) == 0xFFFFu);
    CHECK(alpha_to_coverage_mask(std::numeric_limits<float>::quiet_NaN(), 4) == 0u);
    for (int k = 0; k <= 64; ++k) {  // the first ceil(64 a / 16) samples at 4
        CAPTURE(k);
        const int n = (k + 15) / 16;
        CHECK(alpha_to_coverage_mask(static_cast<float>(k) / 64.0f, 4) == (1u << n) - 1u);
    }
    RenderState s = shading_state();
    s.alpha_to_coverage = true;
    Framebuffer fb(kSize, kSize, ColorFormat::rgba8, 4);
    draw_tris(fb, s, AlphaShader{0.5f}, band(3.0f, 29.0f));
    for (int sample = 0; sample < 4; ++sample) {
        CHECK(fb.color(8, 8, sample).r == (sample < 2 ? 1.0f : 0.0f));
    }
    // No effect on a single-sample framebuffer.
    Framebuffer single(kSize, kSize);
    draw_tris(single, s, AlphaShader{0.0f}, band(3.0f, 29.0f));
    CHECK(single.color(8, 8).r == 1.0f);
}

namespace {
// Every feature at once, for the identity test: centroid (or per-sample) interpolation of the
// position, a sample mask from the primitive id, alpha from the position.
template <Interpolation I>
struct EverythingShader {
    static constexpr bool uses_derivatives = false;
    static constexpr Interpolation interpolation = I;
    static constexpr bool writes_sample_mask = true;
    FragmentResult operator()(const Fragment<PosVertex>& f, glm::vec4& c, std::uint32_t& mask) const {
        c = glm::vec4(f.noperspective.x / 64.0f, f.noperspective.y / 64.0f, static_cast<float>(f.sample_mask_in) / 255.0f,
                      f.noperspective.x / 64.0f);
        mask = ~(f.primitive_id * 2654435761u);
        return FragmentResult::keep;
    }
};
}  // namespace

TEST_CASE("msaa shading: threads 1 2 7 and tile sizes 2 8 64 give identical samples") {
    std::mt19937_64 rng(77);
    std::uniform_real_distribution<float> p(-2.0f, 66.0f), d(-9.0f, 9.0f), z(0.05f, 0.95f);
    std::vector<glm::vec3> v;
    for (int i = 0; i < 300; ++i) {
        const glm::vec2 a(p(rng), p(rng));
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 q = k == 0 ? a : a + glm::vec2(d(rng), d(rng));
            v.push_back({std::round(q.x * 256.0f) / 256.0f, std::round(q.y * 256.0f) / 256.0f, z(rng)});
        }
    }
    for (const int n : {4, 8}) {
        for (const int mode : {0, 1, 2}) {
            CAPTURE(n);
            CAPTURE(mode);
            std::vector<ImageRGBA8::Pixels> first;
            for (const int threads : {1, 2, 7}) {
                for (const int tile : {2, 8, 64}) {
                    RenderState s = shading_state(64);
                    s.depth_test = DepthTest::less;
                    s.threads = threads;
                    s.tile_size = tile;
                    s.alpha_to_coverage = mode != 1;
                    if (mode == 2) s.min_sample_shading = 1.0f;
                    Framebuffer fb(64, 64, ColorFormat::rgba8, n);
                    if (mode == 0) {
                        draw_tris(fb, s, EverythingShader<Interpolation::centroid>{}, v);
                    } else if (mode == 1) {
                        draw_tris(fb, s, EverythingShader<Interpolation::sample>{}, v);
                    } else {
                        draw_tris(fb, s, EverythingShader<Interpolation::center>{}, v);
                    }
                    std::vector<ImageRGBA8::Pixels> samples;
                    for (int k = 0; k < n; ++k) samples.push_back(fb.read_sample_rgba8(k).pixels);
                    if (first.empty()) {
                        first = samples;
                        int written = 0;
                        for (const auto& img : samples) {
                            for (std::size_t i = 0; i < img.size(); i += 4) written += img[i + 2] != 0;
                        }
                        CHECK(written > 64 * 64 * n / 8);
                    } else {
                        CHECK(samples == first);
                    }
                }
            }
        }
    }
}

TEST_CASE("msaa shading traits leave a single-sample draw as it was") {
    // On a single-sample framebuffer centroid, sample and the sample mask are ignored: the image
    // is the one of the same shader without them, bit for bit.
    std::mt19937_64 rng(78);
    std::uniform_real_distribution<float> p(-2.0f, 34.0f), d(-9.0f, 9.0f);
    std::vector<glm::vec3> v;
    for (int i = 0; i < 80; ++i) {
        const glm::vec2 a(p(rng), p(rng));
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 q = k == 0 ? a : a + glm::vec2(d(rng), d(rng));
            v.push_back({std::round(q.x * 256.0f) / 256.0f, std::round(q.y * 256.0f) / 256.0f, 0.5f});
        }
    }
    RenderState s = shading_state();
    s.alpha_to_coverage = true;
    s.min_sample_shading = 1.0f;
    Framebuffer plain(kSize, kSize, ColorFormat::rgba32f);
    draw_tris(plain, shading_state(), WhereShader<Interpolation::center>{}, v);
    Framebuffer centroid(kSize, kSize, ColorFormat::rgba32f), sample(kSize, kSize, ColorFormat::rgba32f);
    draw_tris(centroid, s, WhereShader<Interpolation::centroid>{}, v);
    draw_tris(sample, s, WhereShader<Interpolation::sample>{}, v);
    CHECK(centroid.read_rgba32f().pixels == plain.read_rgba32f().pixels);
    CHECK(sample.read_rgba32f().pixels == plain.read_rgba32f().pixels);
}
