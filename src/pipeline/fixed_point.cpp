#include "baryviz/pipeline/fixed_point.hpp"

#include <cmath>

namespace baryviz {

WindowVertex window_from_clip(const glm::vec4& clip, const Viewport& viewport) {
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

std::int64_t snap_to_subpixel(float v, int subpixel_bits) {
    // v · 2^bits, v − floor and the comparisons are exact in double; the tie rule is written
    // out rather than taken from the floating-point environment's rounding mode.
    const double scaled = static_cast<double>(v) * static_cast<double>(1 << subpixel_bits);
    if (std::fabs(scaled) < 0x1p52) [[likely]] {
        // The same floor without libm's (a call on x86-64's baseline SSE2; 34 -> 26 Ir a call,
        // two calls a vertex): truncation toward zero, exact below 2^52, then one step down
        // for a negative non-integer.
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
