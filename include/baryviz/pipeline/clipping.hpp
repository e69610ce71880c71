#pragma once
// Clipping in homogeneous clip space (Sutherland–Hodgman, in double precision).
//
// Every triangle is clipped against the near (z >= −w) and far (z <= w) planes, which also
// guarantees w > 0 for what is kept, and -- only when a vertex lies beyond the guard band
// (fixed_point.hpp) -- against the four guard-band planes in x and y. Clipping exactly at the
// viewport's x/y edges is never done: it would move triangle edges away from where GPUs put
// them; pixels outside the viewport are simply not visited.
//
// Varyings of new vertices are interpolated linearly in clip space with the same parameter t
// as the position (GL 4.6 §13.7). Flat varyings are not clipped: the pipeline takes them from
// the provoking vertex of the original triangle.
#include "baryviz/pipeline/render_state.hpp"

#include <array>
#include <cstddef>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace baryviz {

// A clip-space plane: a point p is inside when dot(plane, p) >= 0.
using ClipPlane = glm::dvec4;

// Near, far and the guard band's left, right, bottom and top: six planes, one outcode bit each.
inline constexpr int kClipPlaneCount = 6;
// Every plane's outcode bit (bit i: outside plane i), 0x3F.
inline constexpr unsigned kAllClipPlanes = (1u << kClipPlaneCount) - 1u;
// Each plane cuts a convex polygon along one line, adding at most one vertex: 3 + 6.
inline constexpr int kMaxClipPolygonVertices = 3 + kClipPlaneCount;

struct ClipPlanes {
    std::array<ClipPlane, kClipPlaneCount> plane;  // near, far, x >= left, x <= right, y >= bottom, y <= top
};

// The near/far planes and the guard band of `viewport` at `subpixel_bits`.
ClipPlanes make_clip_planes(const Viewport& viewport, int subpixel_bits);

// Bit i set when `p` is outside plane i. Inline, as window_from_clip and snap_to_subpixel are:
// they run for every vertex (out of line, the three cost S4's vertex stage 416M instead of 369M
// instructions).
inline unsigned outcode(const ClipPlanes& planes, const glm::dvec4& p) {
    unsigned code = 0;
    for (int i = 0; i < kClipPlaneCount; ++i) {
        if (glm::dot(planes.plane[i], p) < 0.0) code |= 1u << i;
    }
    return code;
}

template <std::size_t N>
struct ClipVertex {
    glm::dvec4 position;
    std::array<float, N> attributes;
};

// A convex polygon: a triangle clipped by the six planes has at most kMaxClipPolygonVertices.
template <std::size_t N>
struct ClipPolygon {
    std::array<ClipVertex<N>, kMaxClipPolygonVertices> vertex;
    int count = 0;
};

// Clips `polygon` in place against each plane whose bit is set in `planes_to_clip`.
template <std::size_t N>
void clip_polygon(ClipPolygon<N>& polygon, const ClipPlanes& planes, unsigned planes_to_clip) {
    for (int p = 0; p < kClipPlaneCount; ++p) {
        if (!(planes_to_clip & (1u << p)) || polygon.count == 0) continue;
        const ClipPlane& plane = planes.plane[p];
        ClipPolygon<N> out;
        for (int i = 0; i < polygon.count; ++i) {
            const ClipVertex<N>& a = polygon.vertex[i];
            const ClipVertex<N>& b = polygon.vertex[(i + 1) % polygon.count];
            const double da = glm::dot(plane, a.position);
            const double db = glm::dot(plane, b.position);
            if (da >= 0.0) out.vertex[out.count++] = a;
            if ((da >= 0.0) != (db >= 0.0)) {
                // Always interpolate from the inside vertex towards the outside one, so the
                // shared edge of two neighbouring triangles gets the same new vertex.
                const bool a_inside = da >= 0.0;
                const ClipVertex<N>& in = a_inside ? a : b;
                const ClipVertex<N>& outside = a_inside ? b : a;
                const double d_in = a_inside ? da : db;
                const double d_out = a_inside ? db : da;
                const double t = d_in / (d_in - d_out);
                ClipVertex<N>& v = out.vertex[out.count++];
                v.position = in.position + t * (outside.position - in.position);
                for (std::size_t k = 0; k < N; ++k) {
                    const double ai = in.attributes[k], ao = outside.attributes[k];
                    v.attributes[k] = static_cast<float>(ai + t * (ao - ai));
                }
            }
        }
        polygon = out;
    }
}

}  // namespace baryviz
