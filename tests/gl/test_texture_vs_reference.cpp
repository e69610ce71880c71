// Textures through the OpenGL backend (gl/texture.hpp) on llvmpipe, against the reference sampler
// (texture/sampler.hpp) and its lookup verifier (texture/lookup_verifier.hpp): issue 13, parts 3-4.
//
// Every target (1-D, 2-D, 2-D array, cube) x format (rgba8, srgb8_alpha8, r32f, rgba32f, rgba16f)
// x filter pair (7 min/mag pairs) x wrap (4) is drawn once (a quarter of the samplers with a LOD
// bias; outside the NEAREST pairs, a third each with base level 1, max level 2, LOD range
// [0.5, 2.25]): a full-screen triangle over a
// kW x kH RGBA32F target whose fragment shader reads its lookup's inputs from a parameter texture
// (texelFetch at gl_FragCoord) and returns the lookup, read back as floats. The lookups are, per
// 2 x 2 quad, one of
//   texture(tex, P, bias)   -- implicit LOD: P = B + dx * fx + dy * fy over the quad (fx, fy the
//                              pixel's place in the quad), every value a multiple of 2^-16 below
//                              128 in magnitude, so P and its differences are exact and
//                              dFdx(P) = dx, dFdy(P) = dy bit for bit on any GPU;
//   textureLod(tex, P, lod) -- random P (outside [0, 1] too) and LOD, or a texel centre at an
//                              integer LOD (NEAREST filters: must be bit-exact);
//   textureGrad(tex, P, dPdx, dPdy).
// A second program per target texelFetches every texel of every level and layer and
// textureSizes every level: bit-exact.
//
// What must hold (measured on llvmpipe, Mesa 22.3.6):
//   * texelFetch and textureSize: textureSize bit-exact; texelFetch bit-exact for r32f, rgba32f,
//     rgba16f; rgba8 within 1 ulp (llvmpipe decodes c · (1/255), the reference c / 255 correctly
//     rounded); srgb8_alpha8's R, G, B within 1.25e-3 (gallivm decodes sRGB with a cubic
//     polynomial, lp_bld_format_srgb.c; measured max 1.1945e-3). NEAREST at texel centres: the same.
//   * every filtered result inside lookup_bounds at llvmpipe_precision() below, with cube maps
//     verified as CLAMP_TO_EDGE (the sampler's CubeWrap::clamp_to_edge): llvmpipe samples a
//     (non-seamless) cube map so whatever the wraps.
// The test also searches the tightest precision that accepts every result per format and filter
// pair and MESSAGEs it with the distance to the reference (the README table).
#include "gl_test_support.hpp"

#include "baryviz/gl/program.hpp"
#include "baryviz/gl/texture.hpp"
#include "baryviz/texture/lookup_verifier.hpp"
#include "baryviz/texture/sampler.hpp"
#include "baryviz/texture/texture.hpp"
#include "baryviz/util/error.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>
#include <string>
#include <vector>

using namespace baryviz;
using namespace baryviz::test;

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
    // Uniform in [lo, hi), a multiple of 2^-16.
    float grid(float lo, float hi) { return std::floor((lo + (hi - lo) * unit()) * 65536.0f) / 65536.0f; }
};

float q16(float x) { return std::round(x * 65536.0f) / 65536.0f; }

constexpr TextureTarget kTargets[] = {TextureTarget::tex_1d, TextureTarget::tex_2d, TextureTarget::tex_2d_array,
                                      TextureTarget::cube_map};
constexpr TextureFormat kFormats[] = {TextureFormat::rgba8, TextureFormat::srgb8_alpha8, TextureFormat::r32f,
                                      TextureFormat::rgba32f, TextureFormat::rgba16f};
constexpr TextureWrap kWraps[] = {TextureWrap::repeat, TextureWrap::clamp_to_edge, TextureWrap::mirrored_repeat,
                                  TextureWrap::clamp_to_border};
struct FilterPair {
    TextureFilter min, mag;
    const char* name;
};
constexpr FilterPair kFilters[] = {
    {TextureFilter::nearest, TextureFilter::nearest, "NEAREST"},
    {TextureFilter::linear, TextureFilter::linear, "LINEAR"},
    {TextureFilter::nearest_mipmap_nearest, TextureFilter::nearest, "NEAREST_MIPMAP_NEAREST"},
    {TextureFilter::linear_mipmap_nearest, TextureFilter::linear, "LINEAR_MIPMAP_NEAREST"},
    {TextureFilter::nearest_mipmap_linear, TextureFilter::nearest, "NEAREST_MIPMAP_LINEAR"},
    {TextureFilter::linear_mipmap_linear, TextureFilter::linear, "LINEAR_MIPMAP_LINEAR"},
    {TextureFilter::linear_mipmap_linear, TextureFilter::nearest, "LINEAR_MIPMAP_LINEAR/mag NEAREST"},
};
constexpr int kFilterCount = static_cast<int>(std::size(kFilters));

const char* format_name(TextureFormat f) {
    switch (f) {
        case TextureFormat::rgba8: return "rgba8";
        case TextureFormat::srgb8_alpha8: return "srgb8_alpha8";
        case TextureFormat::r32f: return "r32f";
        case TextureFormat::rgba32f: return "rgba32f";
        case TextureFormat::rgba16f: return "rgba16f";
    }
    return "?";
}
const char* target_name(TextureTarget t) {
    switch (t) {
        case TextureTarget::tex_1d: return "1d";
        case TextureTarget::tex_2d: return "2d";
        case TextureTarget::tex_2d_array: return "2d_array";
        case TextureTarget::cube_map: return "cube";
    }
    return "?";
}
const char* wrap_name(TextureWrap w) {
    switch (w) {
        case TextureWrap::repeat: return "REPEAT";
        case TextureWrap::clamp_to_edge: return "CLAMP_TO_EDGE";
        case TextureWrap::mirrored_repeat: return "MIRRORED_REPEAT";
        case TextureWrap::clamp_to_border: return "CLAMP_TO_BORDER";
    }
    return "?";
}

// A texture with random, independent contents in every level (levels that disagree show a wrong
// level choice): 1-D 37, 2-D 13 x 8, 2-D array 11 x 6 x 3, cube 8 (non-powers of two but the cube).
Texture random_texture(Random& random, TextureTarget target, TextureFormat format) {
    Texture t = target == TextureTarget::tex_1d         ? Texture::make_1d(format, 37)
                : target == TextureTarget::tex_2d       ? Texture::make_2d(format, 13, 8)
                : target == TextureTarget::tex_2d_array ? Texture::make_2d_array(format, 11, 6, 3)
                                                        : Texture::make_cube(format, 8);
    for (int level = 0; level < t.levels(); ++level) {
        const int w = t.width(level), h = t.height(level);
        for (int layer = 0; layer < t.layers(); ++layer) {
            const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
            if (format == TextureFormat::rgba8 || format == TextureFormat::srgb8_alpha8) {
                std::vector<std::uint8_t> bytes(n * 4);
                for (auto& b : bytes) b = static_cast<std::uint8_t>(random.below(256));
                t.set_image_rgba8(level, layer, w, h, bytes);
            } else {
                std::vector<glm::vec4> texels(n);
                for (auto& c : texels) c = {4.0f * random.unit() - 2.0f, random.unit(), 3.0f * random.unit() - 1.0f, random.unit()};
                t.set_image(level, layer, w, h, texels);
            }
        }
    }
    return t;
}

// ---- GL side ----------------------------------------------------------------------------------

constexpr int kW = 24, kH = 8;  // one draw: 192 lookups, 48 quads

const char* const kVertexGlsl = R"(#version 330 core
void main() {
    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
    gl_Position = vec4(p, 0.0, 1.0);
}
)";

// Per target: the sampler type, P, a gradient's swizzle, the texelFetch and the textureSize expressions.
struct TargetGlsl {
    const char *sampler, *coord, *grad, *fetch, *size;
};
TargetGlsl target_glsl(TextureTarget t) {
    switch (t) {
        case TextureTarget::tex_1d:
            return {"sampler1D", "a.x", ".x", "texelFetch(tex, int(a.x), int(a.w))",
                    "vec4(float(textureSize(tex, size_level)), 0.0, 0.0, 0.0)"};
        case TextureTarget::tex_2d:
            return {"sampler2D", "a.xy", ".xy", "texelFetch(tex, ivec2(a.xy), int(a.w))",
                    "vec4(vec2(textureSize(tex, size_level)), 0.0, 0.0)"};
        case TextureTarget::tex_2d_array:
            return {"sampler2DArray", "a.xyz", ".xy", "texelFetch(tex, ivec3(a.xyz), int(a.w))",
                    "vec4(vec3(textureSize(tex, size_level)), 0.0)"};
        case TextureTarget::cube_map:
            return {"samplerCube", "a.xyz", ".xyz", "vec4(0.0)", "vec4(vec2(textureSize(tex, size_level)), 0.0, 0.0)"};
    }
    return {};
}

// fetch_program = false: per pixel, mode dx.w = 0 texture(P, bias = a.w), 1 textureLod(P, a.w),
// 2 textureGrad(P, dx, dy); every lookup is made in uniform control flow and one is kept.
// fetch_program = true: dx.w = 0 texelFetch(a.xyz, level a.w), 1 textureSize(level a.w).
std::string fragment_glsl(TextureTarget t, bool fetch_program) {
    const TargetGlsl g = target_glsl(t);
    std::ostringstream s;
    s << "#version 330 core\nuniform " << g.sampler << " tex;\nuniform sampler2D params;\nuniform int size_level;\nout vec4 color;\n"
      << "void main() {\n"
      << "    ivec2 p = ivec2(gl_FragCoord.xy);\n"
      << "    vec4 a = texelFetch(params, ivec2(3 * p.x, p.y), 0);\n"
      << "    vec4 dx = texelFetch(params, ivec2(3 * p.x + 1, p.y), 0);\n"
      << "    vec4 dy = texelFetch(params, ivec2(3 * p.x + 2, p.y), 0);\n";
    if (fetch_program) {
        s << "    color = dx.w == 0.0 ? " << g.fetch << " : " << g.size << ";\n";
    } else {
        s << "    vec4 r0 = texture(tex, " << g.coord << ", a.w);\n"
          << "    vec4 r1 = textureLod(tex, " << g.coord << ", a.w);\n"
          << "    vec4 r2 = textureGrad(tex, " << g.coord << ", " << "dx" << g.grad << ", dy" << g.grad
          << ");\n"
          << "    color = dx.w == 0.0 ? r0 : dx.w == 1.0 ? r1 : r2;\n";
    }
    s << "}\n";
    return s.str();
}

// A lookup's inputs: a = (P, bias or LOD), dx = (dPdx, mode), dy = (dPdy, 0).
struct Params {
    glm::vec4 a, dx, dy;
};

class Rig {
public:
    Rig() {
        glGenVertexArrays(1, &vao_);
        glGenTextures(1, &params_);
        glBindTexture(GL_TEXTURE_2D, params_);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
        glGenTextures(1, &color_);
        glBindTexture(GL_TEXTURE_2D, color_);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, kW, kH, 0, GL_RGBA, GL_FLOAT, nullptr);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
        glGenFramebuffers(1, &fbo_);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
        complete_ = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
        for (TextureTarget t : kTargets) {
            for (bool fetch : {false, true}) {
                programs_[{t, fetch}] = std::make_unique<gl::Program>(gl::ProgramText{kVertexGlsl, "", fragment_glsl(t, fetch)});
            }
        }
    }
    ~Rig() {
        glDeleteFramebuffers(1, &fbo_);
        glDeleteTextures(1, &color_);
        glDeleteTextures(1, &params_);
        glDeleteVertexArrays(1, &vao_);
    }
    bool complete() const { return complete_; }

    // The kW × kH results (row-major from the bottom row) of `params` (one a pixel).
    std::vector<glm::vec4> draw(const gl::TextureObject& object, const Texture& tex, const gl::SamplerObject& so,
                                const SamplerState& s, bool fetch, const std::vector<Params>& params, int size_level = 0) {
        std::vector<float> data;
        for (const Params& p : params) {
            for (const glm::vec4& v : {p.a, p.dx, p.dy}) data.insert(data.end(), {v.x, v.y, v.z, v.w});
        }
        glActiveTexture(GL_TEXTURE1);
        glBindSampler(1, 0);
        glBindTexture(GL_TEXTURE_2D, params_);
        glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
        glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
        glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA32F, 3 * kW, kH, 0, GL_RGBA, GL_FLOAT, data.data());
        gl::bind_texture(0, object, tex, so, s);
        const gl::Program& program = *programs_.at({tex.target(), fetch});
        program.use();
        program.set("tex", 0);
        program.set("params", 1);
        program.set("size_level", size_level);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        glViewport(0, 0, kW, kH);
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_STENCIL_TEST);
        glDisable(GL_BLEND);
        glDisable(GL_CULL_FACE);
        glDisable(GL_SCISSOR_TEST);
        glDisable(GL_TEXTURE_CUBE_MAP_SEAMLESS);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glBindVertexArray(vao_);
        glDrawArrays(GL_TRIANGLES, 0, 3);
        std::vector<glm::vec4> out(static_cast<std::size_t>(kW) * kH);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glPixelStorei(GL_PACK_ROW_LENGTH, 0);
        glReadPixels(0, 0, kW, kH, GL_RGBA, GL_FLOAT, out.data());
        return out;
    }

private:
    unsigned vao_ = 0, params_ = 0, color_ = 0, fbo_ = 0;
    bool complete_ = false;
    std::map<std::pair<TextureTarget, bool>, std::unique_ptr<gl::Program>> programs_;
};

// ---- the lookups ----------------------------------------------------------------------------

enum class Mode { implicit, lod, grad };

// A derivative vector of length about 2^λ / w (λ in [-2.5, levels + 1)), a multiple of 2^-16.
glm::vec3 random_derivative(Random& random, const Texture& tex, float lambda) {
    const int e = static_cast<int>(std::floor(lambda));
    const float len = std::ldexp(1.0f + (lambda - static_cast<float>(e)), e) / static_cast<float>(tex.width(0));
    glm::vec3 d(2.0f * random.unit() - 1.0f, 2.0f * random.unit() - 1.0f, 2.0f * random.unit() - 1.0f);
    if (tex.target() == TextureTarget::tex_1d) d.y = d.z = 0.0f;
    if (tex.target() != TextureTarget::cube_map) d.z = 0.0f;
    const float m = std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z), 0.125f});
    d *= len / m;
    return {q16(d.x), q16(d.y), q16(d.z)};
}

glm::vec3 random_coord(Random& random, const Texture& tex) {
    switch (tex.target()) {
        case TextureTarget::tex_1d: return {random.grid(-1.5f, 2.5f), 0.0f, 0.0f};
        case TextureTarget::tex_2d: return {random.grid(-1.5f, 2.5f), random.grid(-1.5f, 2.5f), 0.0f};
        case TextureTarget::tex_2d_array:
            return {random.grid(-1.5f, 2.5f), random.grid(-1.5f, 2.5f), random.grid(-0.75f, 3.75f)};
        case TextureTarget::cube_map: {
            glm::vec3 r;
            do {
                r = {random.grid(-1.0f, 1.0f), random.grid(-1.0f, 1.0f), random.grid(-1.0f, 1.0f)};
            } while (std::max({std::fabs(r.x), std::fabs(r.y), std::fabs(r.z)}) < 0.25f);
            return r;
        }
    }
    return {};
}

// The centre of a texel (i, j) of level `level` (i, j may lie outside the level: wrapped), and for
// a cube map of face `face` (the direction through it, Table 8.19 inverted).
glm::vec3 texel_centre(const Texture& tex, int level, int i, int j, int layer) {
    const float w = static_cast<float>(tex.width(level)), h = static_cast<float>(tex.height(level));
    const float s = (static_cast<float>(i) + 0.5f) / w, t = (static_cast<float>(j) + 0.5f) / h;
    switch (tex.target()) {
        case TextureTarget::tex_1d: return {s, 0.0f, 0.0f};
        case TextureTarget::tex_2d: return {s, t, 0.0f};
        case TextureTarget::tex_2d_array: return {s, t, static_cast<float>(layer)};
        case TextureTarget::cube_map: {
            const float sc = 2.0f * s - 1.0f, tc = 2.0f * t - 1.0f;
            switch (layer) {
                case 0: return {1.0f, -tc, -sc};
                case 1: return {-1.0f, -tc, sc};
                case 2: return {sc, 1.0f, tc};
                case 3: return {sc, -1.0f, -tc};
                case 4: return {sc, -tc, 1.0f};
                default: return {-sc, -tc, -1.0f};
            }
        }
    }
    return {};
}

struct Lookup {
    Params p;
    Mode mode;
    bool exact;  // a NEAREST lookup at a texel centre: bit-exact expected
};

bool nearest_only(const FilterPair& f) {
    return f.mag == TextureFilter::nearest &&
           (f.min == TextureFilter::nearest || f.min == TextureFilter::nearest_mipmap_nearest);
}

std::vector<Lookup> make_lookups(Random& random, const Texture& tex, const FilterPair& filter) {
    std::vector<Lookup> out(static_cast<std::size_t>(kW) * kH);
    const float lambda_hi = static_cast<float>(tex.levels()) + 1.0f;
    for (int qy = 0; qy < kH / 2; ++qy) {
        for (int qx = 0; qx < kW / 2; ++qx) {
            const int quad = qy * (kW / 2) + qx;
            const Mode mode = static_cast<Mode>(quad % 3);
            const float bias_choices[] = {0.0f, 0.0f, 0.5f, -1.25f, 2.0f};
            const float bias = bias_choices[random.below(5)];
            const glm::vec3 base = random_coord(random, tex);
            const glm::vec3 dx = random_derivative(random, tex, -2.5f + (lambda_hi + 2.5f) * random.unit());
            const glm::vec3 dy = random_derivative(random, tex, -2.5f + (lambda_hi + 2.5f) * random.unit());
            for (int fy = 0; fy < 2; ++fy) {
                for (int fx = 0; fx < 2; ++fx) {
                    Lookup& l = out[static_cast<std::size_t>(2 * qy + fy) * kW + static_cast<std::size_t>(2 * qx + fx)];
                    l.mode = mode;
                    l.exact = false;
                    const float mode_id = static_cast<float>(static_cast<int>(mode));
                    if (mode == Mode::implicit) {
                        const glm::vec3 p = (base + dx * static_cast<float>(fx)) + dy * static_cast<float>(fy);
                        l.p = {glm::vec4(p, bias), glm::vec4(dx, mode_id), glm::vec4(dy, 0.0f)};
                    } else if (mode == Mode::lod && nearest_only(filter) && random.below(2) == 0) {
                        // A texel centre of a level the LOD selects exactly (λ = level: NEAREST_MIPMAP_NEAREST
                        // picks d = ⌈λ + ½⌉ − 1 = level; NEAREST reads level 0 at any λ).
                        const int level = filter.min == TextureFilter::nearest ? 0 : random.below(tex.levels());
                        const int w = tex.width(level), h = tex.height(level);
                        // Beyond the level too (wrapped), but a cube map's centres stay on their face: a
                        // direction beyond it is another face's, or a tie of two axes (GL lets either win).
                        const bool cube = tex.target() == TextureTarget::cube_map;
                        const int i = cube ? random.below(w) : random.below(w + 4) - 2;
                        const int j = cube ? random.below(h) : random.below(h + 4) - 2;
                        const glm::vec3 c = texel_centre(tex, level, i, j, random.below(tex.layers()));
                        const float lod = filter.min == TextureFilter::nearest ? 0.0f : static_cast<float>(level);
                        l.p = {glm::vec4(c, lod), glm::vec4(0.0f, 0.0f, 0.0f, mode_id), glm::vec4(0.0f)};
                        // Inside the level under every wrap, or an exactly representable border case.
                        l.exact = true;
                    } else {
                        const glm::vec3 p = random_coord(random, tex);
                        const float lod = -2.0f + (lambda_hi + 2.0f) * random.unit();
                        const glm::vec3 gx = random_derivative(random, tex, -2.5f + (lambda_hi + 2.5f) * random.unit());
                        const glm::vec3 gy = random_derivative(random, tex, -2.5f + (lambda_hi + 2.5f) * random.unit());
                        l.p = {glm::vec4(p, mode == Mode::lod ? lod : 0.0f), glm::vec4(gx, mode_id), glm::vec4(gy, 0.0f)};
                    }
                }
            }
        }
    }
    return out;
}

// The reference's λ_base and shader bias of a lookup.
void reference_lod(const SamplerState& s, const Texture& tex, const Lookup& l, float& lambda_base, float& bias) {
    const glm::vec3 p(l.p.a);
    switch (l.mode) {
        case Mode::implicit:
            lambda_base = lod_from_gradients(s, tex, p, glm::vec3(l.p.dx), glm::vec3(l.p.dy));
            bias = l.p.a.w;
            return;
        case Mode::lod:
            lambda_base = l.p.a.w;
            bias = 0.0f;
            return;
        case Mode::grad:
            lambda_base = lod_from_gradients(s, tex, p, glm::vec3(l.p.dx), glm::vec3(l.p.dy));
            bias = 0.0f;
            return;
    }
}

// The distance of two floats in units in the last place (0: the same bits; a NaN: a large number).
int ulps(float a, float b) {
    if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b) ? 0 : 1 << 30;
    std::int32_t ia, ib;
    std::memcpy(&ia, &a, 4);
    std::memcpy(&ib, &b, 4);
    if (ia < 0) ia = static_cast<std::int32_t>(0x80000000u - static_cast<std::uint32_t>(ia));
    if (ib < 0) ib = static_cast<std::int32_t>(0x80000000u - static_cast<std::uint32_t>(ib));
    const std::int64_t d = static_cast<std::int64_t>(ia) - ib;
    return static_cast<int>(std::min<std::int64_t>(d < 0 ? -d : d, 1 << 30));
}

bool same_bits(const glm::vec4& a, const glm::vec4& b) { return std::memcmp(&a, &b, sizeof(glm::vec4)) == 0; }

// llvmpipe's texel decode, measured against the reference's exact one (texture.hpp): the float
// formats bit for bit; rgba8 within 1 ulp (c · (1/255), not the correctly rounded c / 255);
// srgb8_alpha8's R, G, B within kSrgbDecodeError (gallivm's sRGB decode is a cubic polynomial,
// lp_bld_format_srgb.c; measured max 1.1945e-3), its A as rgba8's.
constexpr float kSrgbDecodeError = 1.25e-3f;
bool decoded_alike(TextureFormat format, const glm::vec4& gpu, const glm::vec4& ref) {
    for (int c = 0; c < 4; ++c) {
        switch (format) {
            case TextureFormat::rgba8:
                if (ulps(gpu[c], ref[c]) > 1) return false;
                break;
            case TextureFormat::srgb8_alpha8:
                if (c < 3 ? !(std::fabs(gpu[c] - ref[c]) <= kSrgbDecodeError) : ulps(gpu[c], ref[c]) > 1) return false;
                break;
            default:
                if (ulps(gpu[c], ref[c]) != 0) return false;
        }
    }
    return true;
}

// One filtered lookup, what the GPU gave and the reference's inputs, for the verifier.
struct Result {
    int target, format, filter, wrap;
    Mode mode;
    glm::vec3 coord;
    float lambda_base, bias;
    glm::vec4 gpu, ref;
};

// The precision a verifier call is made with (coord bits, sub-texel and weight bits, LOD error).
LookupPrecision precision(int coord_bits, int subtexel_bits, int weight_bits, float lod_error) {
    LookupPrecision p;
    p.coord_bits = coord_bits;
    p.subtexel_bits = subtexel_bits;
    p.weight_bits = weight_bits;
    p.lod_error = lod_error;
    return p;
}

SamplerState sampler_for(const FilterPair& f, TextureWrap wrap, TextureFormat format, Random& random) {
    SamplerState s;
    s.min_filter = f.min;
    s.mag_filter = f.mag;
    s.wrap_s = s.wrap_t = s.wrap_r = wrap;
    // Exactly representable in every format the border is converted to (multiples of 1/4, and
    // in [0, 1] for the unorm formats, where GL and the reference clamp).
    s.border_color = format == TextureFormat::rgba8 || format == TextureFormat::srgb8_alpha8
                         ? glm::vec4(0.25f, 0.5f, 1.0f, 0.75f)
                         : glm::vec4(0.25f, -0.5f, 1.5f, 0.75f);
    if (random.below(4) == 0) s.lod_bias = 0.75f;
    // Base and max level, min and max LOD (every texture has at least 4 levels); not with the
    // NEAREST pairs, whose texel-centre lookups are made for levels counted from 0.
    if (!nearest_only(f)) {
        if (random.below(3) == 0) s.base_level = 1;
        if (random.below(3) == 0) s.max_level = 2;
        if (random.below(3) == 0) {
            s.min_lod = 0.5f;
            s.max_lod = 2.25f;
        }
    }
    return s;
}

int texel_count(const Texture& tex) {
    int n = 0;
    for (int level = 0; level < tex.levels(); ++level) n += tex.width(level) * tex.height(level) * tex.layers();
    return n;
}

}  // namespace

TEST_CASE("gl texture: bad input to the texture and sampler objects is a one-line InputError") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    const Texture tex = Texture::make_2d(TextureFormat::rgba8, 4, 4);
    const gl::TextureObject object(tex);
    const gl::SamplerObject so;
    SamplerState s;
    s.mag_filter = TextureFilter::linear_mipmap_linear;
    CHECK_THROWS_AS(so.set(s), InputError);
    s = SamplerState{};
    s.min_lod = std::nanf("");
    CHECK_THROWS_AS(so.set(s), InputError);
    s = SamplerState{};
    s.base_level = 3;  // levels 0..2
    CHECK_THROWS_AS(object.apply_levels(s, tex), InputError);
    s = SamplerState{};
    CHECK_THROWS_AS(gl::bind_texture(-1, object, tex, so, s), InputError);
    CHECK_THROWS_AS(gl::bind_texture(1 << 20, object, tex, so, s), InputError);
    const Texture other = Texture::make_1d(TextureFormat::rgba8, 4);
    CHECK_THROWS_AS(object.apply_levels(s, other), InputError);
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    if (max_size < kMaxTextureSize) {
        const Texture wide = Texture::make_1d(TextureFormat::rgba8, max_size + 1, 1);
        CHECK_THROWS_AS(gl::TextureObject{wide}, InputError);
    }
    try {
        so.set(SamplerState{.mag_filter = TextureFilter::nearest_mipmap_nearest});
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find('\n') == std::string::npos);
    }
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("gl texture: texelFetch and textureSize of every texel and level on llvmpipe: sizes and float formats bit for bit and rgba8 within 1 ulp and sRGB within its decode error") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    Rig rig;
    REQUIRE(rig.complete());
    Random random{1313};
    int fetched = 0, sized = 0, size_wrong = 0, decode_wrong = 0;
    std::array<int, 5> max_ulps{}, fetch_wrong{};
    std::array<float, 5> max_abs{};
    for (TextureTarget target : kTargets) {
        for (TextureFormat format : kFormats) {
            const std::string target_s = target_name(target), format_s = format_name(format);
            CAPTURE(target_s);
            CAPTURE(format_s);
            const Texture tex = random_texture(random, target, format);
            const gl::TextureObject object(tex);
            const gl::SamplerObject so;
            SamplerState s;
            s.min_filter = TextureFilter::nearest_mipmap_nearest;
            s.mag_filter = TextureFilter::nearest;
            // Every texel (cube maps: textureSize only; GLSL has no texelFetch of a samplerCube), then
            // every level's size.
            std::vector<std::pair<glm::ivec4, bool>> items;  // (x, y, layer, level), is_size
            if (target != TextureTarget::cube_map) {
                for (int level = 0; level < tex.levels(); ++level) {
                    for (int layer = 0; layer < tex.layers(); ++layer) {
                        for (int y = 0; y < tex.height(level); ++y) {
                            for (int x = 0; x < tex.width(level); ++x) items.push_back({{x, y, layer, level}, false});
                        }
                    }
                }
            }
            for (int level = 0; level < tex.levels(); ++level) items.push_back({{0, 0, 0, level}, true});
            for (std::size_t first = 0; first < items.size();) {
                // A draw's textureSize level is a uniform: llvmpipe takes the level of one lane for all
                // (a non-uniform level gives other levels' sizes), so each level has its own draw.
                std::vector<Params> params(static_cast<std::size_t>(kW) * kH, Params{glm::vec4(0.0f), glm::vec4(1.0f), glm::vec4(0.0f)});
                std::size_t n = 0;
                const bool sizes = items[first].second;
                const int size_level = sizes ? items[first].first.w : 0;
                while (n < params.size() && first + n < items.size() && items[first + n].second == sizes &&
                       (!sizes || items[first + n].first.w == size_level)) {
                    ++n;
                }
                for (std::size_t k = 0; k < n; ++k) {
                    const auto& [v, is_size] = items[first + k];
                    params[k].a = glm::vec4(v);
                    params[k].dx.w = is_size ? 1.0f : 0.0f;
                }
                const std::vector<glm::vec4> gpu = rig.draw(object, tex, so, s, true, params, size_level);
                for (std::size_t k = 0; k < n; ++k) {
                    const auto& [v, is_size] = items[first + k];
                    const glm::vec4 ref = is_size ? glm::vec4(glm::vec3(textureSize(tex, v.w)), 0.0f)
                                                  : texelFetch(tex, glm::ivec3(v.x, v.y, v.z), v.w);
                    if (is_size) {
                        if (!same_bits(gpu[k], ref)) {
                            ++size_wrong;
                            if (size_wrong <= 8) {
                                MESSAGE("textureSize " << target_s << " " << format_s << " level " << v.w << ": gpu (" << gpu[k].x
                                                       << ", " << gpu[k].y << ", " << gpu[k].z << ") ref (" << ref.x << ", "
                                                       << ref.y << ", " << ref.z << ")");
                            }
                        }
                    } else {
                        for (int c = 0; c < 4; ++c) {
                            const int u = ulps(gpu[k][c], ref[c]);
                            int& m = max_ulps[static_cast<std::size_t>(format)];
                            m = std::max(m, u);
                            float& a = max_abs[static_cast<std::size_t>(format)];
                            a = std::max(a, std::fabs(gpu[k][c] - ref[c]));
                            if (u > 0) ++fetch_wrong[static_cast<std::size_t>(format)];
                        }
                        if (!decoded_alike(format, gpu[k], ref)) ++decode_wrong;
                    }
                    (is_size ? sized : fetched) += 1;
                }
                first += n;
            }
            if (target != TextureTarget::cube_map) CHECK(fetched >= texel_count(tex));
        }
    }
    std::ostringstream m;
    for (TextureFormat format : kFormats) {
        m << "\n  " << format_name(format) << ": " << fetch_wrong[static_cast<std::size_t>(format)]
          << " channels differ, at most " << max_ulps[static_cast<std::size_t>(format)] << " ulps, max abs "
          << max_abs[static_cast<std::size_t>(format)];
    }
    MESSAGE("texelFetch: " << fetched << " texels, textureSize: " << sized << " levels (" << size_wrong << " wrong)" << m.str());
    CHECK(size_wrong == 0);
    CHECK(decode_wrong == 0);
    for (TextureFormat format : {TextureFormat::r32f, TextureFormat::rgba32f, TextureFormat::rgba16f}) {
        CHECK(max_ulps[static_cast<std::size_t>(format)] == 0);
    }
}

namespace {

// llvmpipe's precision for the verifier, per format and filter pair: the tightest that accepts
// every result of the test below (measured by it; see the MESSAGE it prints).
LookupPrecision llvmpipe_precision(TextureFormat format, int filter) {
    const bool mipmapped = filter >= 2;
    // Measured tightest (the search below), with a margin: coordinate bits 22 (CTS's default; 23
    // measured), a LOD error twice the measured 1/16. The float formats and srgb8_alpha8 lose no
    // sub-texel or weight bits at all (30 accepted): llvmpipe filters them in float.
    LookupPrecision p = precision(22, 30, 30, mipmapped ? 0.125f : 0.0f);
    if (format == TextureFormat::rgba8) {
        // rgba8 with REPEAT / CLAMP_TO_EDGE goes through llvmpipe's 8-bit AoS path: its results are
        // unorm8 (every one measured is a multiple of 1/255), hence the 1/255 threshold; measured
        // at that threshold: 11 sub-texel and weight bits, LOD error 1/16 (asserted: 10, 1/8).
        p = precision(22, 10, 10, mipmapped ? 0.125f : 0.0f);
        p.color_threshold = glm::vec4(1.0f / 255.0f);
    }
    if (format == TextureFormat::srgb8_alpha8) p.color_threshold = glm::vec4(kSrgbDecodeError, kSrgbDecodeError, kSrgbDecodeError, 0.0f);
    return p;
}

// A precision found by the search (found = false: none accepts every result).
struct Search {
    bool found = false;
    int coord_bits = 0, subtexel_bits = 0, weight_bits = 0;
    float lod_error = 0.0f;
};

}  // namespace

TEST_CASE("gl texture: filtered lookups on llvmpipe are inside the lookup verifier's bounds at llvmpipe's precision and NEAREST at texel centres read as texelFetch") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    Rig rig;
    REQUIRE(rig.complete());
    Random random{4242};
    // The samplers of one format (filter-major, 4 wraps each); their border colours depend on the format.
    std::vector<std::vector<SamplerState>> samplers(std::size(kFormats));
    for (std::size_t f = 0; f < std::size(kFormats); ++f) {
        for (const FilterPair& filter : kFilters) {
            for (TextureWrap wrap : kWraps) samplers[f].push_back(sampler_for(filter, wrap, kFormats[f], random));
        }
    }
    std::vector<Texture> textures;
    for (TextureTarget target : kTargets) {
        for (TextureFormat format : kFormats) textures.push_back(random_texture(random, target, format));
    }
    std::vector<Result> results;
    int exact = 0, exact_wrong = 0, exact_not_bits = 0;
    for (int ti = 0; ti < 4; ++ti) {
        for (int fi = 0; fi < 5; ++fi) {
            const Texture& tex = textures[static_cast<std::size_t>(ti * 5 + fi)];
            const gl::TextureObject object(tex);
            const gl::SamplerObject so;
            for (int li = 0; li < kFilterCount; ++li) {
                for (int wi = 0; wi < 4; ++wi) {
                    const SamplerState& s = samplers[static_cast<std::size_t>(fi)][static_cast<std::size_t>(li * 4 + wi)];
                    const std::vector<Lookup> lookups = make_lookups(random, tex, kFilters[li]);
                    std::vector<Params> params;
                    for (const Lookup& l : lookups) params.push_back(l.p);
                    const std::vector<glm::vec4> gpu = rig.draw(object, tex, so, s, false, params);
                    for (std::size_t k = 0; k < lookups.size(); ++k) {
                        const Lookup& l = lookups[k];
                        Result r{ti, fi, li, wi, l.mode, glm::vec3(l.p.a), 0.0f, 0.0f, gpu[k], glm::vec4(0.0f)};
                        reference_lod(s, tex, l, r.lambda_base, r.bias);
                        r.ref = sample_with_lod(s, tex, r.coord, r.lambda_base, r.bias);
                        if (l.exact) {
                            ++exact;
                            // llvmpipe samples cube maps as CLAMP_TO_EDGE (below): a centre beyond the face reads its edge.
                            SamplerState as_llvmpipe = s;
                            as_llvmpipe.cube_wrap = CubeWrap::clamp_to_edge;  // other targets ignore it
                            const glm::vec4 expected = sample_with_lod(as_llvmpipe, tex, r.coord, r.lambda_base, r.bias);
                            if (!same_bits(r.gpu, expected)) ++exact_not_bits;
                            if (!decoded_alike(kFormats[fi], r.gpu, expected)) {
                                ++exact_wrong;
                                if (exact_wrong <= 8) {
                                    INFO(std::string(target_name(kTargets[ti])) << " " << std::string(format_name(kFormats[fi])) << " "
                                                                   << std::string(kFilters[li].name) << " " << std::string(wrap_name(kWraps[wi]))
                                                                   << " coord (" << r.coord.x << ", " << r.coord.y << ", "
                                                                   << r.coord.z << ") lod " << r.lambda_base << " gpu ("
                                                                   << r.gpu.r << ", " << r.gpu.g << ", " << r.gpu.b << ", "
                                                                   << r.gpu.a << ") expected (" << expected.r << ", " << expected.g
                                                                   << ", " << expected.b << ", " << expected.a << ")");
                                    CHECK(decoded_alike(kFormats[fi], r.gpu, expected));
                                }
                            }
                        }
                        results.push_back(r);
                    }
                }
            }
        }
    }
    CHECK(exact_wrong == 0);
    CHECK(exact > 500);

    // The verifier at llvmpipe's precision; then the tightest precision per format and filter, and
    // the distance to the reference.
    // llvmpipe samples a cube map (TEXTURE_CUBE_MAP_SEAMLESS off) as if both wraps were
    // CLAMP_TO_EDGE, whatever they are (measured: every float-format cube lookup outside the bounds
    // with the sampler's REPEAT, MIRRORED_REPEAT or CLAMP_TO_BORDER is inside with CLAMP_TO_EDGE);
    // GL 4.6 §8.13 applies the sampler's wraps to the face's (s, t). The verifier is asked about
    // what llvmpipe does (SamplerState::cube_wrap = CubeWrap::clamp_to_edge, sampler.hpp), and the
    // cube lookups that depend on it are counted.
    auto sampler_of = [&](const Result& r, bool as_llvmpipe) {
        SamplerState s = samplers[static_cast<std::size_t>(r.format)][static_cast<std::size_t>(r.filter * 4 + r.wrap)];
        if (as_llvmpipe) s.cube_wrap = CubeWrap::clamp_to_edge;  // only cube maps read it
        return s;
    };
    auto accepts = [&](const Result& r, const LookupPrecision& p, bool as_llvmpipe = true) {
        const Texture& tex = textures[static_cast<std::size_t>(r.target * 5 + r.format)];
        try {
            return is_lookup_result_valid(sampler_of(r, as_llvmpipe), tex, r.coord, r.lambda_base, r.bias, p, r.gpu);
        } catch (const InputError&) {
            return false;
        }
    };
    int outside = 0, cube_clamped = 0;
    for (const Result& r : results) {
        if (accepts(r, llvmpipe_precision(kFormats[r.format], r.filter))) {
            if (kTargets[r.target] == TextureTarget::cube_map && !accepts(r, llvmpipe_precision(kFormats[r.format], r.filter), false)) ++cube_clamped;
            continue;
        }
        ++outside;
        if (outside <= 12) {
            const Texture& tex = textures[static_cast<std::size_t>(r.target * 5 + r.format)];
            const SamplerState s = sampler_of(r, true);
            const LookupBounds b = lookup_bounds(s, tex, r.coord, r.lambda_base, r.bias, llvmpipe_precision(kFormats[r.format], r.filter));
            MESSAGE("outside: " << std::string(target_name(kTargets[r.target])) << " " << std::string(format_name(kFormats[r.format])) << " "
                                << std::string(kFilters[r.filter].name) << " " << std::string(wrap_name(kWraps[r.wrap])) << " mode "
                                << static_cast<int>(r.mode) << " coord (" << r.coord.x << ", " << r.coord.y << ", "
                                << r.coord.z << ") lambda_base " << r.lambda_base << " bias " << r.bias << " lod_bias "
                                << s.lod_bias << "\n  gpu (" << r.gpu.r << ", " << r.gpu.g << ", " << r.gpu.b << ", "
                                << r.gpu.a << ")\n  ref (" << r.ref.r << ", " << r.ref.g << ", " << r.ref.b << ", "
                                << r.ref.a << ")\n  lo  (" << b.lo.r << ", " << b.lo.g << ", " << b.lo.b << ", " << b.lo.a
                                << ")\n  hi  (" << b.hi.r << ", " << b.hi.g << ", " << b.hi.b << ", " << b.hi.a << ")");
        }
    }
    CHECK(outside == 0);
    CHECK(cube_clamped > 0);  // llvmpipe's cube clamping is seen (else the wraps are honoured: say so)
    // The bounds discriminate: a neighbour's result (another coordinate) is mostly outside.
    int swapped = 0, swapped_outside = 0;
    for (std::size_t i = 0; i + 1 < results.size(); ++i) {
        if (results[i].format != results[i + 1].format || results[i].filter != results[i + 1].filter ||
            results[i].target != results[i + 1].target || results[i].wrap != results[i + 1].wrap) {
            continue;
        }
        Result r = results[i];
        r.gpu = results[i + 1].gpu;
        ++swapped;
        swapped_outside += accepts(r, llvmpipe_precision(kFormats[r.format], r.filter)) ? 0 : 1;
    }
    MESSAGE("a neighbour's result instead: " << swapped_outside << " of " << swapped << " outside");
    CHECK(swapped_outside > swapped / 2);  // measured 81 225 of 106 960 (the rest: quad neighbours, alike)

    const float lod_errors[] = {0.0f, 1.0f / 1024, 1.0f / 256, 1.0f / 64, 1.0f / 32, 1.0f / 16, 1.0f / 8, 1.0f / 4, 1.0f / 2, 1.0f};
    std::ostringstream table;
    table << "| format | filter (min / mag) | lookups | bit-identical | 99th pct abs(llvmpipe - reference) | max abs | tightest accepting precision (coord, sub-texel, weight bits, LOD error) |\n"
          << "|---|---|---|---|---|---|---|\n";
    for (int fi = 0; fi < 5; ++fi) {
        for (int li = 0; li < kFilterCount; ++li) {
            std::vector<const Result*> group, failing;
            std::vector<float> diffs;
            float max_diff = 0.0f;
            int identical = 0;
            LookupPrecision tight = precision(23, 30, 30, 0.0f);
            const glm::vec4 threshold = llvmpipe_precision(kFormats[fi], li).color_threshold;

            tight.color_threshold = threshold;
            for (const Result& r : results) {
                if (r.format != fi || r.filter != li) continue;
                group.push_back(&r);
                // Against the reference as llvmpipe samples (cube maps clamped to edge).
                glm::vec4 ref = r.ref;
                if (kTargets[r.target] == TextureTarget::cube_map) {
                    ref = sample_with_lod(sampler_of(r, true), textures[static_cast<std::size_t>(r.target * 5 + r.format)],
                                          r.coord, r.lambda_base, r.bias);
                }
                const glm::vec4 d = glm::abs(r.gpu - ref);
                const float m = std::max({d.r, d.g, d.b, d.a});
                max_diff = std::max(max_diff, m);
                diffs.push_back(m);
                identical += same_bits(r.gpu, ref) ? 1 : 0;
                if (!accepts(r, tight)) failing.push_back(&r);
            }
            auto all = [&](LookupPrecision p) {
                p.color_threshold = threshold;
                return std::all_of(failing.begin(), failing.end(), [&](const Result* r) { return accepts(*r, p); });
            };
            // Monotone in every parameter (fewer bits, a larger LOD error: wider bounds), so binary searches.
            auto largest = [&](int lo, int hi, auto&& ok) {  // the largest v in [lo, hi] with ok(v); ok(lo) holds
                while (lo < hi) {
                    const int mid = (lo + hi + 1) / 2;
                    if (ok(mid)) lo = mid; else hi = mid - 1;
                }
                return lo;
            };
            // At 22 coordinate bits (CTS's default; llvmpipe's coordinates are floats): the smallest LOD
            // error that CTS's 8 sub-texel and weight bits allow, then the most bits b (sub-texel =
            // weight) at that error, weight and sub-texel bits raised apart, then the most coordinate
            // bits (each parameter can absorb another's error, so the order is a choice).
            Search found;
            for (int c0 = 22; c0 >= 10 && !found.found; c0 -= 4) {
                float e = -1.0f;
                for (float candidate : lod_errors) {
                    if (all(precision(c0, 8, 8, candidate))) {
                        e = candidate;
                        break;
                    }
                }
                if (e < 0.0f) continue;
                const int b = largest(8, 30, [&](int v) { return all(precision(c0, v, v, e)); });
                const int w = largest(b, 30, [&](int v) { return all(precision(c0, b, v, e)); });
                const int t = largest(b, 30, [&](int v) { return all(precision(c0, v, w, e)); });
                const int c = largest(c0, 23, [&](int v) { return all(precision(v, t, w, e)); });
                found = {true, c, t, w, e};
            }
            std::sort(diffs.begin(), diffs.end());
            const float p99 = diffs.empty() ? 0.0f : diffs[(diffs.size() * 99) / 100];
            table << "| " << format_name(kFormats[fi]) << " | " << kFilters[li].name << " | " << group.size() << " | "
                  << identical << " | " << p99 << " | " << max_diff << " | ";
            if (found.found) {
                table << found.coord_bits << ", " << found.subtexel_bits << ", " << found.weight_bits << ", " << found.lod_error
                      << " (" << failing.size() << " outside at 23, 30, 30, 0) |\n";
            } else {
                table << "none found (" << failing.size() << " outside at 23, 30, 30, 0) |\n";
            }
        }
    }
    MESSAGE(results.size() << " filtered lookups (" << cube_clamped << " cube lookups inside only as CLAMP_TO_EDGE), " << exact << " of them NEAREST at texel centres (bit-exact: "
                           << exact - exact_not_bits << ", as texelFetch decodes: " << exact - exact_wrong << "); " << outside << " outside the bounds at llvmpipe's precision\n"
                           << table.str());
}
