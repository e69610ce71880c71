#include "baryviz/pipeline/fixed_point.hpp"

#include <cmath>

namespace baryviz {

WindowVertex window_from_clip(const glm::vec4& clip, const Viewport& viewport) {
    const float inv_w = 1.0f / clip.w;
    const float half_w = 0.5f * static_cast<float>(viewport.width);
    const float half_h = 0.5f * static_cast<float>(viewport.height);
    WindowVertex out;
    out.x = (clip.x * inv_w) * half_w + (static_cast<float>(viewport.x) + half_w);
    out.y = (clip.y * inv_w) * half_h + (static_cast<float>(viewport.y) + half_h);
    out.z = (clip.z * inv_w) * 0.5f + 0.5f;
    out.inv_w = inv_w;
    return out;
}

std::int64_t snap_to_subpixel(float v, int subpixel_bits) {
    // v · 2^bits is exact in double; std::round rounds half away from zero.
    return static_cast<std::int64_t>(std::round(static_cast<double>(v) * static_cast<double>(1 << subpixel_bits)));
}

}  // namespace baryviz
