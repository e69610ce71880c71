#include "baryviz/pipeline/clipping.hpp"

#include "baryviz/pipeline/fixed_point.hpp"

#include <glm/geometric.hpp>

namespace baryviz {

ClipPlanes make_clip_planes(const Viewport& viewport, int subpixel_bits) {
    // Window x = x_ndc · w/2 + (x0 + w/2) stays within ±G pixels iff
    // (−G − cx)/(w/2) · w_clip <= x_clip <= (G − cx)/(w/2) · w_clip.
    const double g = guard_band_pixels(subpixel_bits);
    const double half_w = 0.5 * viewport.width, half_h = 0.5 * viewport.height;
    const double cx = viewport.x + half_w, cy = viewport.y + half_h;
    const double left = (-g - cx) / half_w, right = (g - cx) / half_w;
    const double bottom = (-g - cy) / half_h, top = (g - cy) / half_h;
    ClipPlanes p;
    p.plane[0] = {0.0, 0.0, 1.0, 1.0};     // z + w >= 0
    p.plane[1] = {0.0, 0.0, -1.0, 1.0};    // w − z >= 0
    p.plane[2] = {1.0, 0.0, 0.0, -left};   // x − left·w >= 0
    p.plane[3] = {-1.0, 0.0, 0.0, right};  // right·w − x >= 0
    p.plane[4] = {0.0, 1.0, 0.0, -bottom};
    p.plane[5] = {0.0, -1.0, 0.0, top};
    return p;
}
}  // namespace baryviz
