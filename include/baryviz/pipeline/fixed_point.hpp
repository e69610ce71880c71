#pragma once
// Viewport transform and vertex snapping: from clip space to the integer sub-pixel grid.
//
// Window coordinates are computed in single precision exactly as written in
// `window_from_clip`, then snapped ONCE to the sub-pixel grid by `snap_to_subpixel`.
// Everything downstream -- culling, coverage, barycentrics -- uses only the snapped integers,
// so it is exact. Both steps are Mesa llvmpipe's (Mesa 22.3, verified by fuzzing against it):
//   rhw = 1/w;  x_w = fma(x·rhw, width/2, x0 + width/2)      (draw_llvm.c generate_viewport)
//   X = round_half_even((x_w − ½) · 2^8)                      (lp_setup_tri.c, cvtps2dq)
// Implicit contraction stays off (-ffp-contract=off); the one fma is explicit and exactly
// rounded everywhere.
//
// Range: snapped coordinates must stay within ±kSnappedLimit sub-pixel units so that the
// 64-bit edge functions of setup.hpp cannot overflow (|A·x + B·y + C| < 2^62). Vertices
// beyond the guard band (half of that range, in window pixels: guard_band_pixels()) are
// clipped in clip space first, which a normal scene never needs (the band is millions of
// pixels wide at 8 sub-pixel bits).
#include "baryviz/pipeline/render_state.hpp"

#include <cmath>
#include <cstdint>
#include <glm/vec4.hpp>

namespace baryviz {

inline constexpr std::int64_t kSnappedLimit = std::int64_t{1} << 29;
inline constexpr int kMinSubpixelBits = 1;
inline constexpr int kMaxSubpixelBits = 12;

// Half the representable range, in window pixels: vertices are kept inside ±this.
inline double guard_band_pixels(int subpixel_bits) {
    return static_cast<double>(kSnappedLimit >> subpixel_bits) * 0.5;
}

struct WindowVertex {
    float x, y;   // window coordinates, pixels, origin bottom-left
    float z;      // window depth in [0, 1]
    float inv_w;  // 1 / w_clip, for perspective-correct interpolation
};

// OpenGL's viewport transform (GL 4.6 §13.8.1), in float, in this exact operation order.
// z_w = fma(z·rhw, ½, ½) for glDepthRange(0, 1).
inline WindowVertex window_from_clip(const glm::vec4& clip, const Viewport& viewport) {
    const float inv_w = 1.0f / clip.w;
    const float half_w = 0.5f * static_cast<float>(viewport.width);
    const float half_h = 0.5f * static_cast<float>(viewport.height);
    WindowVertex out;
    // One fused multiply-add per coordinate, as llvmpipe's JIT emits on any x86-64 CPU with FMA
    // (draw_llvm.c, generate_viewport). std::fma is exactly rounded on every platform, with or
    // without FMA hardware, so this stays bit-reproducible.
    out.x = std::fma(clip.x * inv_w, half_w, static_cast<float>(viewport.x) + half_w);
    out.y = std::fma(clip.y * inv_w, half_h, static_cast<float>(viewport.y) + half_h);
    out.z = std::fma(clip.z * inv_w, 0.5f, 0.5f);
    out.inv_w = inv_w;
    return out;
}

// The snapping rule: v · 2^bits rounded to the nearest integer, ties to EVEN (as llvmpipe's
// cvtps2dq under the default rounding mode), computed exactly in double for every float v
// and bits <= 12. Returns the sub-pixel integer. Setup then subtracts half a pixel, 2^(bits−1),
// which is even, so this equals llvmpipe's rounding of (v − ½) · 2^bits.
inline std::int64_t snap_to_subpixel(float v, int subpixel_bits) {
    // v · 2^bits, v − floor and the comparisons are exact in double; the tie rule is written
    // out rather than taken from the floating-point environment's rounding mode.
    const double scaled = static_cast<double>(v) * static_cast<double>(1 << subpixel_bits);
    if (std::fabs(scaled) < 0x1p52) [[likely]] {
        // The same floor without libm's (a call on x86-64's baseline SSE2; 34 -> 26 Ir a snap
        // when this function was out of line, two snaps a vertex): truncation toward zero,
        // exact below 2^52, then one step down for a negative non-integer.
        auto r = static_cast<std::int64_t>(scaled);
        double below = static_cast<double>(r);
        if (below > scaled) {
            --r;
            below -= 1.0;
        }
        const double fraction = scaled - below;
        if (fraction > 0.5 || (fraction == 0.5 && (r & 1) != 0)) ++r;
        return r;
    }
    const double below = std::floor(scaled);
    const double fraction = scaled - below;
    auto r = static_cast<std::int64_t>(below);
    if (fraction > 0.5 || (fraction == 0.5 && (r & 1) != 0)) ++r;
    return r;
}

}  // namespace baryviz
