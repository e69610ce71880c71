#pragma once
// A texture-lookup verifier: given the exact inputs of one lookup (sampler, texture, coordinate,
// λ_base, shader bias) and the precision a GPU is allowed, the interval of results per channel
// that a conforming GPU may return, and whether a GPU's result lies inside it. The idea is CTS's
// (dEQP tcuTexLookupVerifier: coordinate bounds from the coordinate's accurate bits, the
// sub-texel position's fixed-point bits, the filter weights' bits, an LOD error), written here
// for the reference sampler's steps (sampler.hpp): the reference computes one exact answer, the
// verifier says which answers a GPU may give instead.
//
// How the interval is built (each step widens, none narrows; sampler.hpp numbers the steps):
//   * Wraps: those the reference applies (effective_sampler, sampler.hpp): with
//     SamplerState::cube_wrap = CubeWrap::clamp_to_edge a cube map's faces are bounded as
//     CLAMP_TO_EDGE whatever wrap_s and wrap_t are -- set it to verify llvmpipe, or any GPU that
//     clamps non-seamless cube faces, against the lookups it can produce.
//   * Coordinates: each of s, t (and the direction of a cube map) may be off by
//     err(x) = 2^(e − coord_bits) where 2^e ≤ |x| < 2^(e+1) (CTS computeFloatingPointError: the
//     bits beyond coord_bits are garbage; 2^-126 for x = 0). Cube maps: every face whose axis is
//     within the error of the major one is tried (a GPU may pick either at a face edge), its
//     (s, t) per Table 8.19 with the error of the division added.
//   * Texel space: u ∈ [(s − err) · w, (s + err) · w] widened by 2^-subtexel_bits (GL 4.6 §8.14.2
//     leaves the sub-texel precision to the implementation; GL requires none, CTS assumes 8 bits
//     for ES). NEAREST: every texel ⌊u⌋ in that range (wrapped) is possible. LINEAR: for each
//     cell i0 = ⌊u − 0.5⌋ the range meets, α ∈ [max(u_lo − 0.5 − i0, 0), min(u_hi − 0.5 − i0, 1)]
//     widened by 2^-weight_bits (the weight's quantization), clamped to [0, 1]; the bilinear
//     form is linear in α and in β, so its extremes over that box are at its four corners,
//     evaluated in double.
//   * LOD: λ ∈ [λ' − lod_error, λ' + lod_error] (λ' = λ_base + bias; step 3's clamps are
//     monotone, applied to both ends); magnification and minification both tried when the range straddles
//     0; *_MIPMAP_NEAREST: every level d between those of the two ends; *_MIPMAP_LINEAR: for
//     each level pair the range meets, the blend f over its part of the range widened by
//     2^-weight_bits, and the union.
//   * The reference's own roundings, so that its result is inside at any precision: u and v
//     widened by 2 ulps of float at |u| + 1 (s · w and u − 0.5), α, β and f by 2^-23 (1 − α),
//     a cube face's s and t by 2^-23 (the quotient and + 1). λ' is formed in float exactly as
//     the reference forms it (λ_base + the clamped float sum of the biases), then ± lod_error.
//   * Arithmetic: the bounds are then widened by `color_threshold` (per channel: the GPU's
//     result format, e.g. 1/255 for an 8-bit readback) and by 8 ulps of float at the largest
//     |texel| that went into the channel (the float roundings of the reference's and a GPU's
//     weighted sums: at most 7 roundings of partial sums bounded by that magnitude, plus the
//     mipmap blend's).
//
// What it does NOT do: decide which precision a GPU has (that is the caller's, e.g. from the
// vendor's documentation or CTS's defaults: coord 22 bits, sub-texel 8, weights 8); verify
// derivatives (give λ_ref and an lod_error that covers the GPU's derivative and log2 error,
// GL allows the max-of-abs ρ approximation: its λ is up to log2 √2 = 0.5 below the exact one);
// seamless cube filtering; texelFetch (exact, nothing to verify).
//
// Bad input: a negative bit count or one above 23 (coord) or 30 (sub-texel, weights), a NaN or
// negative lod_error, a coordinate range spanning more than kMaxVerifierCells texel cells per
// axis (a precision too coarse for the texture) -> baryviz::InputError, one line; plus the
// sampler's own checks (validate_sampler).
//
// Limits: the interval is a per-channel box, the union of the boxes of every case; a result can
// be inside it and still not come from any one case (a texel edge under NEAREST accepts any value
// between the two texels, not just the two). An inf or NaN texel gives NaN bounds: nothing is
// accepted there. Measured: over 4000 random lookups (every target, format, filter and wrap,
// LOD error 0 or 1/8) the reference's result is inside at 12, 24 and 30 sub-texel and weight
// bits (tests/texture/test_lookup_verifier.cpp runs 12).
#include <glm/glm.hpp>

#include "baryviz/texture/sampler.hpp"
#include "baryviz/texture/texture.hpp"

namespace baryviz {

inline constexpr int kMaxVerifierCells = 256;

struct LookupPrecision {
    int coord_bits = 22;     // accurate bits of the float coordinate (CTS LookupPrecision::coordBits)
    int subtexel_bits = 8;   // fractional bits of u, v in texel space (CTS uvwBits)
    int weight_bits = 8;     // bits of α, β and the mipmap blend factor
    float lod_error = 0.0f;  // largest |λ_gpu − λ_ref|, before bias and clamping
    glm::vec4 color_threshold{0.0f};
};

struct LookupBounds {
    glm::vec4 lo, hi;
    bool contains(const glm::vec4& result) const;
};

// The interval of possible results of sample_with_lod(sampler, tex, coord, lambda_base,
// bias_shader) on a GPU of precision `precision`. sample_with_lod's result is always inside.
LookupBounds lookup_bounds(const SamplerState& sampler, const Texture& tex, const glm::vec3& coord, float lambda_base,
                           float bias_shader, const LookupPrecision& precision);

// lookup_bounds(...).contains(result); a NaN result is never valid.
bool is_lookup_result_valid(const SamplerState& sampler, const Texture& tex, const glm::vec3& coord, float lambda_base,
                            float bias_shader, const LookupPrecision& precision, const glm::vec4& result);

}  // namespace baryviz
