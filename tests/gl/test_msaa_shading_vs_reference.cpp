// Multisample shading against llvmpipe (issue 12, item 4): centroid interpolation, the `sample`
// qualifier, gl_SampleID and gl_SampleMaskIn (per-sample and per-pixel shading), glMinSampleShading,
// gl_SampleMask and alpha-to-coverage, each drawn by the reference into a 4x multisampled
// Framebuffer and by llvmpipe into a 4x multisampled OffscreenTarget (the only count it offers),
// compared sample by sample (texelFetch(sampler2DMS)). Every colour channel is a multiple of
// 15/255 or 60/255 of an exact quantity (a sample offset k/16, an id, a mask), so rounding
// cannot hide a wrong location: a sample differs only where its value does.
//
// Measured (Mesa 22.3.6, 250 random triangles at 64x64, 16384 samples per case, depth off unless
// said): the `sample` qualifier, gl_SampleID per sample, glMinSampleShading 0.25 / 0.5 / 0.75 / 1
// (per pixel at 0.25, every sample above: llvmpipe's rule), gl_SampleMaskIn shaded per sample
// (its own bit), gl_SampleMask (per pixel, with depth LESS, per sample) and alpha-to-coverage
// (the mapping at alpha = k/64 for k = 0..64: sample s when alpha > s/4, every k equal; and a
// random scene) are exact: 0 samples differ but the 0 or 1 pixel per case where llvmpipe's
// coverage differs (multisample coverage: test_msaa_vs_reference.cpp). Per-pixel shading,
// centroid and gl_SampleMaskIn are not: llvmpipe sometimes shades one triangle's samples of a
// pixel in two invocations, each seeing part of the coverage (e.g. samples {0, 2} and {1, 3}),
// so its centroid is another covered sample (379 of 11171 covered samples differ, each a legal
// centroid) and its gl_SampleMaskIn a part of the coverage holding the sample's own bit (399 of
// 11440 per pixel, 472 of 11319 with glMinSampleShading 0.25), never a sample outside it; the
// reference shades each pixel once with the whole coverage, as GL 4.6 §14.3.1 describes.
#include "gl_test_support.hpp"

#include "pipeline/state_scenes.hpp"

#include "baryviz/gl/draw.hpp"
#include "baryviz/gl/offscreen_target.hpp"
#include "baryviz/gl/program.hpp"
#include "baryviz/pipeline/tile_raster.hpp"

#include <epoxy/gl.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <memory>
#include <random>
#include <sstream>
#include <string>

using namespace baryviz;
using namespace baryviz::test;

namespace {

constexpr int kSamples = 4;

struct GVertex {
    glm::vec3 position;  // window coordinates
    glm::vec2 flat;      // (id, alpha)
};
struct Flat {
    float id, alpha;
};
using GOut = ShaderVertex<None, glm::vec2, Flat>;

struct GVertexShader {
    using Input = GVertex;
    using Output = GOut;
    float size;
    Output operator()(const GVertex& v) const {
        Output o;
        o.position = glm::vec4(v.position.x * (2.0f / size) - 1.0f, v.position.y * (2.0f / size) - 1.0f,
                               v.position.z * 2.0f - 1.0f, 1.0f);
        o.noperspective = glm::vec2(v.position.x, v.position.y);
        o.flat = {v.flat.x, v.flat.y};
        return o;
    }
};

// colour = ((position − floor(gl_FragCoord.xy)) · 240/255, id / 255, 1): where in the pixel the
// varying was evaluated, in steps of 15/255 per 1/16 pixel.
template <Interpolation I>
struct RefWhere {
    static constexpr bool uses_derivatives = false;
    static constexpr Interpolation interpolation = I;
    FragmentResult operator()(const Fragment<GOut>& f, glm::vec4& c) const {
        const glm::vec2 o = f.noperspective - glm::floor(glm::vec2(f.frag_coord));
        c = glm::vec4(o * (240.0f / 255.0f), f.flat.id / 255.0f, 1.0f);
        return FragmentResult::keep;
    }
};
// colour = (gl_SampleID · 60/255, gl_SampleMaskIn · 15/255, id / 255, 1); reading gl_SampleID
// makes a GLSL shader run per sample: PerSample (without it red is 0, as kMaskInGlsl's).
template <bool PerSample>
struct RefSampleId {
    static constexpr bool uses_derivatives = false;
    static constexpr bool per_sample = PerSample;
    FragmentResult operator()(const Fragment<GOut>& f, glm::vec4& c) const {
        c = glm::vec4(PerSample ? static_cast<float>(f.sample_id) * (60.0f / 255.0f) : 0.0f,
                      static_cast<float>(f.sample_mask_in) * (15.0f / 255.0f),
                      f.flat.id / 255.0f, 1.0f);
        return FragmentResult::keep;
    }
};
// gl_SampleMask[0] = (7 id) & 15; colour (1, 0, id / 255, 1).
struct RefMask {
    static constexpr bool uses_derivatives = false;
    static constexpr bool writes_sample_mask = true;
    FragmentResult operator()(const Fragment<GOut>& f, glm::vec4& c, std::uint32_t& mask) const {
        mask = (static_cast<std::uint32_t>(f.flat.id) * 7u) & 15u;
        c = glm::vec4(1.0f, 0.0f, f.flat.id / 255.0f, 1.0f);
        return FragmentResult::keep;
    }
};
// colour (1, 0, id / 255, alpha).
struct RefAlpha {
    static constexpr bool uses_derivatives = false;
    FragmentResult operator()(const Fragment<GOut>& f, glm::vec4& c) const {
        c = glm::vec4(1.0f, 0.0f, f.flat.id / 255.0f, f.flat.alpha);
        return FragmentResult::keep;
    }
};

// The vertex stage; `qualifier` (centroid, sample or nothing) on v_pos as in the fragment stage
// (GLSL 4.00 matches them across the interface).
std::string vertex_glsl(const std::string& qualifier) {
    return "#version 400 core\nnoperspective " + qualifier + R"( out vec2 v_pos;
layout(location = 0) in vec3 position;
layout(location = 1) in vec2 flat_in;
uniform vec2 scale;
flat out vec2 v_flat;
void main() {
    gl_Position = vec4(position.x * scale.x - 1.0, position.y * scale.y - 1.0, position.z * 2.0 - 1.0, 1.0);
    v_pos = position.xy;
    v_flat = flat_in;
}
)";
}

std::string where_glsl(const std::string& qualifier) {
    return "#version 400 core\nnoperspective " + qualifier + R"( in vec2 v_pos;
flat in vec2 v_flat;
out vec4 frag_color;
void main() {
    vec2 o = v_pos - floor(gl_FragCoord.xy);
    frag_color = vec4(o * (240.0 / 255.0), v_flat.x / 255.0, 1.0);
}
)";
}
const char* const kSampleIdGlsl = R"(#version 400 core
noperspective in vec2 v_pos;
flat in vec2 v_flat;
out vec4 frag_color;
void main() {
    frag_color = vec4(float(gl_SampleID) * (60.0 / 255.0), float(gl_SampleMaskIn[0]) * (15.0 / 255.0), v_flat.x / 255.0, 1.0);
}
)";
const char* const kMaskInGlsl = R"(#version 400 core
noperspective in vec2 v_pos;
flat in vec2 v_flat;
out vec4 frag_color;
void main() {
    frag_color = vec4(0.0, float(gl_SampleMaskIn[0]) * (15.0 / 255.0), v_flat.x / 255.0, 1.0);
}
)";
const char* const kMaskGlsl = R"(#version 400 core
noperspective in vec2 v_pos;
flat in vec2 v_flat;
out vec4 frag_color;
void main() {
    gl_SampleMask[0] = (int(v_flat.x) * 7) & 15;
    frag_color = vec4(1.0, 0.0, v_flat.x / 255.0, 1.0);
}
)";
const char* const kAlphaGlsl = R"(#version 400 core
noperspective in vec2 v_pos;
flat in vec2 v_flat;
out vec4 frag_color;
void main() { frag_color = vec4(1.0, 0.0, v_flat.x / 255.0, v_flat.y); }
)";

// Random triangles in the window, vertices on the 1/256 grid, ids 1..count (<= 255), alpha a
// random multiple of 1/64.
std::vector<GVertex> random_triangles(std::mt19937_64& rng, int count, float size) {
    std::uniform_real_distribution<float> p(-1.0f, size + 1.0f), d(-7.0f, 7.0f), z(0.05f, 0.95f);
    std::uniform_int_distribution<int> alpha(0, 64);
    std::vector<GVertex> v;
    for (int i = 0; i < count; ++i) {
        const float id = static_cast<float>(i + 1), a = static_cast<float>(alpha(rng)) / 64.0f;
        const float scale = i % 10 == 0 ? 4.0f : 1.0f;
        const glm::vec2 c(p(rng), p(rng));
        for (int k = 0; k < 3; ++k) {
            const glm::vec2 q = k == 0 ? c : c + scale * glm::vec2(d(rng), d(rng));
            v.push_back({{std::round(q.x * 256.0f) / 256.0f, std::round(q.y * 256.0f) / 256.0f, z(rng)}, {id, a}});
        }
    }
    return v;
}

struct Samples {
    std::vector<ImageRGBA8> reference, gl;
};

template <class FS>
Samples render_both(int size, const std::vector<GVertex>& v, const RenderState& state, const FS& fs,
                    const std::string& fragment_glsl, const std::string& qualifier = "") {
    Samples out;
    std::vector<std::uint32_t> idx(v.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<std::uint32_t>(i);
    Framebuffer fb(size, size, ColorFormat::rgba8, kSamples);
    draw(fb, state, GVertexShader{static_cast<float>(size)}, fs, std::span<const GVertex>(v), std::span<const std::uint32_t>(idx));
    for (int s = 0; s < kSamples; ++s) out.reference.push_back(fb.read_sample_rgba8(s));

    const gl::OffscreenTarget target(size, size, kSamples);
    target.bind();
    const gl::Program program(gl::ProgramText{vertex_glsl(qualifier), "", fragment_glsl});
    gl::apply_render_state(RenderState{});
    gl::clear(glm::vec4(0.0f), 1.0f, 0);
    program.use();
    const float k = 2.0f / static_cast<float>(size);
    program.set("scale", glm::vec2(k, k));
    gl::apply_render_state(state);
    const gl::VertexAttribute layout[] = {{0, 3, offsetof(GVertex, position)}, {1, 2, offsetof(GVertex, flat)}};
    gl::draw_indexed(std::span<const GVertex>(v), layout, idx);
    for (int s = 0; s < kSamples; ++s) out.gl.push_back(target.read_sample_rgba8(s));
    gl::apply_render_state(RenderState{});
    return out;
}

// Samples that differ, split by whether their pixel's coverage (the id in blue, per sample)
// differs somewhere (then a different centroid or mask-in follows from coverage alone) or not.
// `border`: of `values`, those in the window's outermost rows and columns; `green_only`: of
// `values`, those whose red, blue and alpha agree.
struct Differences {
    int samples = 0, coverage = 0, values = 0, border = 0, green_only = 0, pixels_with_coverage_difference = 0, covered = 0;
    // Of `values`: llvmpipe's (red, green) is the position of a sample the reference's triangle
    // covers in that pixel (a legal centroid, GL 4.6 §14.3.1), or its green a gl_SampleMaskIn that
    // holds the sample's own bit and no sample the triangle does not cover.
    int legal_centroid = 0, mask_subset = 0;
};

// (red, green) of RefWhere at sample s of the standard 4-sample pattern: position · 240.
constexpr int kWhereBytes[4][2] = {{90, 30}, {210, 90}, {30, 150}, {150, 210}};
Differences compare(const Samples& r, int size) {
    Differences d;
    for (std::size_t i = 0; i < static_cast<std::size_t>(size) * size; ++i) {
        bool coverage_differs = false;
        for (int s = 0; s < kSamples; ++s) coverage_differs |= r.reference[s].pixels[i * 4 + 2] != r.gl[s].pixels[i * 4 + 2];
        d.pixels_with_coverage_difference += coverage_differs;
        for (int s = 0; s < kSamples; ++s) {
            d.covered += r.reference[s].pixels[i * 4 + 2] != 0;
            if (std::memcmp(&r.reference[s].pixels[i * 4], &r.gl[s].pixels[i * 4], 4) == 0) continue;
            ++d.samples;
            if (coverage_differs) {
                ++d.coverage;
            } else {
                ++d.values;
                const int x = static_cast<int>(i % size), y = static_cast<int>(i / size);
                d.border += x == 0 || y == 0 || x == size - 1 || y == size - 1;
                const auto* a = &r.reference[s].pixels[i * 4];
                const auto* b = &r.gl[s].pixels[i * 4];
                d.green_only += a[0] == b[0] && a[2] == b[2] && a[3] == b[3];
                bool legal = false;
                for (int k = 0; k < kSamples; ++k) {
                    legal |= r.reference[k].pixels[i * 4 + 2] == a[2] && b[0] == kWhereBytes[k][0] && b[1] == kWhereBytes[k][1];
                }
                d.legal_centroid += legal;
                const unsigned ref_mask = a[1] / 15u, gl_mask = b[1] / 15u;
                d.mask_subset += b[1] % 15 == 0 && (gl_mask & (1u << s)) != 0 && (gl_mask & ~ref_mask) == 0;
            }
        }
    }
    return d;
}

RenderState base_state(int size) {
    RenderState s = full_state(size, size);
    s.depth_test = DepthTest::off;
    return s;
}

// How exact a case is expected to be where its coverage agrees: every sample; or where llvmpipe
// differs (it sometimes shades a pixel's samples of one triangle in two invocations, each seeing
// part of the coverage), only by another legal centroid, or by a gl_SampleMaskIn that is a part
// of the coverage holding the sample's own bit.
enum class Expect { exact, legal_centroid, mask_subset };

template <class FS>
Differences run_case(const std::string& name, int seed, const FS& fs, const std::string& glsl, RenderState state = base_state(64),
                     const std::string& qualifier = "", Expect expect = Expect::exact) {
    std::mt19937_64 rng(static_cast<std::uint64_t>(seed));
    const int size = 64;
    const std::vector<GVertex> tris = random_triangles(rng, 250, static_cast<float>(size));
    const Differences d = compare(render_both(size, tris, state, fs, glsl, qualifier), size);
    MESSAGE(name << ": " << d.samples << " of " << size * size * kSamples << " samples differ (" << d.covered
                 << " covered): " << d.coverage << " in the " << d.pixels_with_coverage_difference
                 << " pixels whose coverage differs, " << d.values << " elsewhere (" << d.border << " in border pixels, "
                 << d.green_only << " in green alone, " << d.legal_centroid << " legal centroids, " << d.mask_subset
                 << " masks a part of the coverage)");
    CHECK(d.covered > size * size);
    if (expect == Expect::exact) CHECK(d.values == 0);
    // A sample the triangle covered but a later triangle overwrote is not seen in the final
    // images: such a legal centroid is counted illegal (4 of 379, measured; each one a sample of
    // its pixel that another triangle holds at the end). The random scene differs between
    // compilers (argument evaluation order in the generator): Clang's gave 9 of 374. At most 5%.
    if (expect == Expect::legal_centroid) CHECK((d.values - d.legal_centroid) * 20 <= d.values);
    if (expect == Expect::mask_subset) {
        CHECK(d.values == d.green_only);
        CHECK(d.values == d.mask_subset);
    }
    CHECK(d.pixels_with_coverage_difference * 200 <= size * size);  // coverage: at most 0.5% of the pixels
    return d;
}

}  // namespace

TEST_CASE("msaa shading vs llvmpipe: centroid interpolation") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    BARYVIZ_REQUIRE_FMA();
    if (epoxy_gl_version() < 40) {
        cannot_run("GLSL 4.00 needed");
        return;
    }
    run_case("centroid", 51, RefWhere<Interpolation::centroid>{}, where_glsl("centroid"), base_state(64), "centroid",
             Expect::legal_centroid);
    run_case("centre", 52, RefWhere<Interpolation::center>{}, where_glsl(""));
}

TEST_CASE("msaa shading vs llvmpipe: the sample qualifier and gl_SampleID and gl_SampleMaskIn") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    BARYVIZ_REQUIRE_FMA();
    if (epoxy_gl_version() < 40) {
        cannot_run("GLSL 4.00 needed");
        return;
    }
    run_case("sample qualifier", 53, RefWhere<Interpolation::sample>{}, where_glsl("sample"), base_state(64), "sample");
    run_case("gl_SampleID (per sample)", 54, RefSampleId<true>{}, kSampleIdGlsl);
    run_case("gl_SampleMaskIn (per pixel)", 55, RefSampleId<false>{}, kMaskInGlsl, base_state(64), "", Expect::mask_subset);
}

TEST_CASE("msaa shading vs llvmpipe: glMinSampleShading") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    BARYVIZ_REQUIRE_FMA();
    if (epoxy_gl_version() < 40) {
        cannot_run("GLSL 4.00 needed");
        return;
    }
    // A shader with no qualifier: per pixel at 0.25 (ceil(0.25 · 4) = 1), every sample above.
    for (const float v : {0.25f, 0.5f, 0.75f, 1.0f}) {
        CAPTURE(v);
        RenderState s = base_state(64);
        s.min_sample_shading = v;
        const std::string name = "min sample shading " + std::to_string(v);
        run_case(name, 56, RefWhere<Interpolation::center>{}, where_glsl(""), s);
        run_case(name + ", gl_SampleMaskIn", 57, RefSampleId<false>{}, kMaskInGlsl, s, "", Expect::mask_subset);
    }
}

TEST_CASE("msaa shading vs llvmpipe: gl_SampleMask") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    BARYVIZ_REQUIRE_FMA();
    if (epoxy_gl_version() < 40) {
        cannot_run("GLSL 4.00 needed");
        return;
    }
    run_case("gl_SampleMask", 58, RefMask{}, kMaskGlsl);
    RenderState s = base_state(64);
    s.depth_test = DepthTest::less;
    run_case("gl_SampleMask, depth less", 59, RefMask{}, kMaskGlsl, s);
    s.min_sample_shading = 1.0f;
    run_case("gl_SampleMask, per sample", 60, RefMask{}, kMaskGlsl, s);
}

TEST_CASE("msaa shading vs llvmpipe: alpha to coverage") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    BARYVIZ_REQUIRE_FMA();
    if (epoxy_gl_version() < 40) {
        cannot_run("GLSL 4.00 needed");
        return;
    }
    // The mapping: a window-filling quad of alpha k/64, k = 0..64; the samples llvmpipe keeps.
    RenderState s = base_state(8);
    s.alpha_to_coverage = true;
    std::ostringstream table;
    int mismatches = 0;
    for (int k = 0; k <= 64; ++k) {
        const float a = static_cast<float>(k) / 64.0f;
        const std::vector<GVertex> quad = {{{-1, -1, 0.5f}, {1, a}}, {{9, -1, 0.5f}, {1, a}}, {{9, 9, 0.5f}, {1, a}},
                                           {{-1, -1, 0.5f}, {1, a}}, {{9, 9, 0.5f}, {1, a}}, {{-1, 9, 0.5f}, {1, a}}};
        const Samples r = render_both(8, quad, s, RefAlpha{}, kAlphaGlsl);
        unsigned gl_mask = 0, ref_mask = 0;
        for (int sample = 0; sample < kSamples; ++sample) {
            const std::size_t i = (3 * 8 + 3) * 4;
            if (r.gl[sample].pixels[i] != 0) gl_mask |= 1u << sample;
            if (r.reference[sample].pixels[i] != 0) ref_mask |= 1u << sample;
        }
        CHECK(ref_mask == detail::alpha_to_coverage_mask(a, kSamples));
        mismatches += gl_mask != ref_mask;
        table << k << ":" << gl_mask << (k == 64 ? "" : " ");
    }
    MESSAGE("llvmpipe alpha-to-coverage masks at 4 samples, alpha = k/64 -> mask: " << table.str());
    CHECK(mismatches == 0);
    RenderState scene = base_state(64);
    scene.alpha_to_coverage = true;
    run_case("alpha to coverage", 61, RefAlpha{}, kAlphaGlsl, scene);
}
