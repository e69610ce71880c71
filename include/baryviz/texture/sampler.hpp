#pragma once
// The reference texture sampler: GLSL's texture(), textureLod(), textureGrad(), texelFetch() and
// textureSize() on a baryviz::Texture (texture.hpp), computed as GL 4.6 §8.13 – §8.14 specifies,
// in float with IEEE basic operations only (+ − × ÷ sqrt, floor, comparisons) in the fixed order
// written below, so that the result is bit-reproducible and a GPU implementer can follow it step
// by step. The one transcendental, log2 of the LOD, is frexp plus baryviz::repro::log.
//
// Coordinates: one glm::vec3 for every target (vec2 and float overloads pad with zeros):
//   1-D (s), 2-D (s, t), 2-D array (s, t, layer), cube map (the direction r_x, r_y, r_z).
//
// The arithmetic, in order (each line one float rounding unless said):
//  1. Cube maps (§8.13, Table 8.19): the major axis is the largest of |r_x|, |r_y|, |r_z|; ties go
//     to x, then y (x ≥ y and x ≥ z -> x; else y ≥ z -> y; else z: softpipe's and llvmpipe's
//     rule; GL lets the implementation choose); the sign of that component picks the face
//     (≥ 0, so +0 -> positive face, −0 too). (s_c, t_c, m_a) per Table 8.19:
//       +X (−r_z, −r_y, r_x)  −X (r_z, −r_y, r_x)  +Y (r_x, r_z, r_y)  −Y (r_x, −r_z, r_y)
//       +Z (r_x, −r_y, r_z)   −Z (−r_x, −r_y, r_z)
//     s = (s_c / |m_a| + 1) · 0.5, t = (t_c / |m_a| + 1) · 0.5 (§8.13); the face is then
//     sampled as a 2-D image with the sampler's wrap modes (TEXTURE_CUBE_MAP_SEAMLESS off, GL's
//     default: no filtering across faces) -- GL 4.6 §8.13 read literally: "the (s, t) are then
//     processed as for a two-dimensional texture", wraps included. SamplerState::cube_wrap =
//     CubeWrap::clamp_to_edge instead applies CLAMP_TO_EDGE to both face coordinates whatever
//     wrap_s and wrap_t say, as Mesa's llvmpipe (and softpipe) sample a non-seamless cube map:
//     for verifying such a GPU (effective_sampler below; the lookup verifier applies it too).
//  2. λ_base (§8.14.1): the derivatives' scale factor. With dP/dx, dP/dy given (textureGrad, or
//     the quad's fine derivatives for the implicit texture()): for each of x and y,
//       ∂u = ∂s · w_b, ∂v = ∂t · h_b  (w_b × h_b: the size of level_base; ∂v = 0 for 1-D),
//       ρ_x = sqrt(∂u_x · ∂u_x + ∂v_x · ∂v_x), the same for y, ρ = max(ρ_x, ρ_y)  (§8.14.1:
//     the exact lengths, not the max-of-abs approximation GL also allows; the layer
//     coordinate does not count). For a cube map ∂s, ∂t are those of the face coordinates of
//     step 1 on this coordinate's face, by the quotient rule:
//       ∂s = ((∂s_c · |m_a| − s_c · ∂|m_a|) / (|m_a| · |m_a|)) · 0.5, the same for t,
//     where ∂s_c, ∂|m_a| are the derivative components that s_c and |m_a| are made of (signs
//     included). λ_base = log2 ρ, computed as ρ = m · 2^e with m ∈ [1, 2) (frexp, exact), then
//     e + repro::log(m) / ln 2 in double, rounded once to float: exact when ρ is a power of two,
//     within an ulp or so of float otherwise; ρ = 0 gives −inf, ρ = inf gives +inf.
//     textureLod: λ_base = its lod argument; texture() without a fragment: λ_base = 0 (GLSL
//     4.60 §8.9 for stages other than the fragment shader).
//  3. λ' = λ_base + clamp(lod_bias + bias_shader, −kMaxTextureLodBias, kMaxTextureLodBias)
//     (§8.14.1; the sum of the two biases first), λ = clamp(λ', min_lod, max_lod); NaN -> min_lod.
//  4. λ ≤ 0: magnification, mag_filter on level_base; λ > 0: minification, min_filter (§8.14,
//     c = 0).  Levels (§8.14.3): level_base = base_level, q = min(level_base + ⌊log2 of the
//     largest dimension of level_base⌋, max_level, levels() − 1) (the last stored level stands
//     for a texture whose max_level is that level). NEAREST / LINEAR: level_base.
//     *_MIPMAP_NEAREST: d = level_base if λ ≤ ½, else level_base + ⌈λ + ½⌉ − 1, at most q.
//     *_MIPMAP_LINEAR: if level_base + λ ≥ q, level q alone; else d1 = level_base + ⌊λ⌋,
//     d2 = d1 + 1, f = λ − ⌊λ⌋, τ = (1 − f) · τ1 + f · τ2 (per component: two products, a sum).
//  5. In level d of size w × h (§8.14.2): u = s · w, v = t · h.
//     NEAREST: i = wrap(⌊u⌋), j = wrap(⌊v⌋).
//     LINEAR:  u' = u − 0.5, i0 = ⌊u'⌋, α = u' − i0 (exact), i1 = i0 + 1, both wrapped; the same
//     for v -> j0, j1, β; w00 = (1 − α) · (1 − β), w10 = α · (1 − β), w01 = (1 − α) · β,
//     w11 = α · β; τ = ((w00 · τ00 + w10 · τ10) + w01 · τ01) + w11 · τ11 (§8.14.2's sum, left to right).
//     1-D: τ = (1 − α) · τ0 + α · τ1.
//     Wrap (Table 8.20, on integer indices, n = w or h): CLAMP_TO_EDGE clamp(i, 0, n − 1);
//     CLAMP_TO_BORDER clamp(i, −1, n), and an index outside [0, n) reads the border colour;
//     REPEAT i mod n (the non-negative remainder); MIRRORED_REPEAT
//     (n − 1) − mirror((i mod 2n) − n), mirror(a) = a ≥ 0 ? a : −(1 + a).
//     2-D array layer (§8.14.2): l = clamp(⌊layer + 0.5⌋, 0, layers − 1), never filtered.
//  6. The border colour (§8.14.2): clamped to [0, 1] for rgba8 and srgb8_alpha8 (used as linear,
//     not sRGB-decoded), (R, 0, 0, 1) for r32f, as given for the float formats.
//
// Results outside what GL defines, chosen here: texelFetch out of range (level, layer or texel;
// GL: undefined, robust access: zeros) returns (0, 0, 0, 0); textureSize of a level out of range
// returns (0, 0, 0). textureSize gives (w, 0, 0) for 1-D, (w, h, 0) for 2-D and cube maps,
// (w, h, layers) for arrays: GLSL's int / ivec2 / ivec3, zeros beyond.
//
// What it does NOT do: seamless cube filtering, anisotropic filtering, depth comparison,
// textureOffset / textureProj / textureGather, 3-D textures (wrap_r is kept for them and unused),
// MIRROR_CLAMP_TO_EDGE, the GPU's reduced precision (that is a verifier's parameter, not the
// reference's).
//
// Bad input (a one-line baryviz::InputError): a mag_filter that is a mipmap filter, base_level
// outside the texture's levels, max_level < base_level, a NaN min_lod, max_lod or lod_bias.
//
// Limits: an index beyond ±2^31 texels (|s · w| ≥ 2^31) is clamped to ±2^31 before the wrap, and a
// NaN coordinate reads as 0; at such magnitudes float's spacing is above 100 texels, so no
// texel there means anything.
#include <cstdint>

#include <glm/glm.hpp>

#include "baryviz/pipeline/shader.hpp"
#include "baryviz/texture/texture.hpp"

namespace baryviz {

enum class TextureFilter : std::uint8_t {
    nearest,
    linear,
    nearest_mipmap_nearest,
    linear_mipmap_nearest,
    nearest_mipmap_linear,
    linear_mipmap_linear,
};
enum class TextureWrap : std::uint8_t { repeat, clamp_to_edge, mirrored_repeat, clamp_to_border };

// How a cube map's face coordinates (s, t) are wrapped (step 1). as_specified: with wrap_s and
// wrap_t, as GL 4.6 §8.13 reads (the reference's default). clamp_to_edge: CLAMP_TO_EDGE on both,
// whatever wrap_s and wrap_t are -- what Mesa's llvmpipe does (measured, Mesa 22.3.6: every
// float-format cube lookup it returns outside the verifier's bounds under REPEAT,
// MIRRORED_REPEAT or CLAMP_TO_BORDER is inside under CLAMP_TO_EDGE; tests/gl/
// test_texture_vs_reference.cpp), so a user verifying llvmpipe, or a GPU that does the same,
// asks for it. The two differ only where a face coordinate's texel footprint leaves the face:
// LINEAR within half a texel of a face edge, or any coordinate a GPU's error pushes past it.
// Not a GL state: the GL backend (gl/texture.hpp) ignores it. Other targets ignore it.
enum class CubeWrap : std::uint8_t { as_specified, clamp_to_edge };

// GL's MAX_TEXTURE_LOD_BIAS here (GL's minimum is 2; llvmpipe reports 16).
inline constexpr float kMaxTextureLodBias = 16.0f;

// A sampler object plus the texture object's base and max level (GL 4.6 §8.2, §8.10), with
// GL's defaults.
struct SamplerState {
    TextureFilter min_filter = TextureFilter::nearest_mipmap_linear;
    TextureFilter mag_filter = TextureFilter::linear;
    TextureWrap wrap_s = TextureWrap::repeat;
    TextureWrap wrap_t = TextureWrap::repeat;
    TextureWrap wrap_r = TextureWrap::repeat;
    glm::vec4 border_color{0.0f};
    float min_lod = -1000.0f;
    float max_lod = 1000.0f;
    float lod_bias = 0.0f;
    int base_level = 0;
    int max_level = 1000;
    CubeWrap cube_wrap = CubeWrap::as_specified;  // the reference's own choice, not GL state (above)
};

// The sampler as the lookup applies it to `tex`: a copy with wrap_s = wrap_t = CLAMP_TO_EDGE for
// a cube map sampled with cube_wrap = CubeWrap::clamp_to_edge, else `sampler` unchanged.
// sample_with_lod (so every GLSL function here) and the lookup verifier call it first.
SamplerState effective_sampler(const SamplerState& sampler, const Texture& tex);

// The InputError checks above (every sampling function runs them).
void validate_sampler(const SamplerState& sampler, const Texture& tex);

// λ_base of step 2 (before bias and clamping) for derivatives dPdx, dPdy at `coord`.
float lod_from_gradients(const SamplerState& sampler, const Texture& tex, const glm::vec3& coord,
                         const glm::vec3& dPdx, const glm::vec3& dPdy);
// log2 ρ as step 2 computes it.
float repro_log2(float rho);

// The cube face (0..5 = +X, −X, +Y, −Y, +Z, −Z) and its (s, t) for a direction (step 1).
struct CubeFaceCoord {
    int face;
    float s, t;
};
CubeFaceCoord cube_face_coord(const glm::vec3& direction);

// Steps 3 – 6 from λ_base and a shader bias: the sample.
glm::vec4 sample_with_lod(const SamplerState& sampler, const Texture& tex, const glm::vec3& coord, float lambda_base,
                          float bias_shader = 0.0f);

// GLSL's functions.
glm::vec4 texture(const SamplerState& sampler, const Texture& tex, const glm::vec3& coord, float bias = 0.0f);
glm::vec4 textureLod(const SamplerState& sampler, const Texture& tex, const glm::vec3& coord, float lod);
glm::vec4 textureGrad(const SamplerState& sampler, const Texture& tex, const glm::vec3& coord, const glm::vec3& dPdx,
                      const glm::vec3& dPdy);
inline glm::vec4 texture(const SamplerState& sampler, const Texture& tex, const glm::vec2& coord, float bias = 0.0f) {
    return texture(sampler, tex, glm::vec3(coord, 0.0f), bias);
}
inline glm::vec4 textureLod(const SamplerState& sampler, const Texture& tex, const glm::vec2& coord, float lod) {
    return textureLod(sampler, tex, glm::vec3(coord, 0.0f), lod);
}
inline glm::vec4 textureGrad(const SamplerState& sampler, const Texture& tex, const glm::vec2& coord,
                             const glm::vec2& dPdx, const glm::vec2& dPdy) {
    return textureGrad(sampler, tex, glm::vec3(coord, 0.0f), glm::vec3(dPdx, 0.0f), glm::vec3(dPdy, 0.0f));
}
// `texel` = (x, y, layer or face); y and layer are ignored for 1-D, layer for 2-D.
glm::vec4 texelFetch(const Texture& tex, const glm::ivec3& texel, int level);
glm::ivec3 textureSize(const Texture& tex, int level);

namespace detail {
inline glm::vec3 texture_coord3(float s) { return {s, 0.0f, 0.0f}; }
inline glm::vec3 texture_coord3(const glm::vec2& st) { return {st, 0.0f}; }
inline glm::vec3 texture_coord3(const glm::vec3& p) { return p; }
}  // namespace detail

// GLSL's texture() in a fragment shader: the implicit LOD from the quad's fine derivatives
// (shader.hpp, dFdx / dFdy) of the coordinate `coord(fragment)` returns (a float, vec2 or vec3),
// i.e. textureGrad(coord, dFdx(coord), dFdy(coord)) plus `bias` (GLSL 4.60 §8.9.1). The quad's
// helper lanes supply the neighbours, so the shader must not declare uses_derivatives = false.
template <class V, class Coord>
glm::vec4 texture(const SamplerState& sampler, const Texture& tex, const Fragment<V>& fragment, Coord&& coord,
                  float bias = 0.0f) {
    auto at = [&coord](const Fragment<V>& g) { return detail::texture_coord3(coord(g)); };
    const glm::vec3 p = at(fragment);
    const float lambda_base = lod_from_gradients(sampler, tex, p, dFdx(fragment, at), dFdy(fragment, at));
    return sample_with_lod(sampler, tex, p, lambda_base, bias);
}

}  // namespace baryviz
