#pragma once
// Anti-aliased lines and region borders for the fragment shaders, from barycentric coordinates
// (or data values) and their screen-space derivatives, so that every line is the same number of
// PIXELS wide wherever it is and however the triangle is foreshortened.
//
// The recipe (Bærentzen, Munk-Lund, Gjøl, Larsen, "Two Methods for Antialiased Wireframe
// Drawing with Hidden Line Removal", SCCG 2008; the usual GLSL `fwidth` wireframe): a quantity
// q that is 0 on the line and changes linearly across it is turned into a distance in pixels,
// d = |q| / fwidth(q), and the line covers the fraction of the pixel given by a ramp of d:
//   coverage(d) = S(clamp(w/2 + 1/2 − d, 0, 1)),  S(t) = t²(3 − 2t)  (smoothstep's polynomial)
// i.e. a box filter of a line w pixels wide over a 1-pixel footprint, smoothed. Region steps
// (two colours meeting along a border) are blended the same way: the winner's weight is
// clamp(1/2 + d, 0, 1), so the colour changes across one pixel instead of in a jagged stair.
//
// Plain arithmetic only (no libm), NaN-safe: a NaN distance draws no line.
#include "baryviz/pipeline/fragment_lanes.hpp"
#include "baryviz/pipeline/shader.hpp"
#include "baryviz/vis/value_range.hpp"

#include <cmath>
#include <limits>

#include <glm/glm.hpp>

namespace baryviz::vis {

// clamp(x, 0, 1) with NaN -> 0.
inline float saturate(float x) { return x > 0.0f ? (x < 1.0f ? x : 1.0f) : 0.0f; }

// smoothstep's Hermite polynomial on t in [0, 1].
inline float smooth_ramp(float t) { return t * t * (3.0f - 2.0f * t); }

// |q| / width in pixels; width is fwidth(q). A zero width means q does not change across the
// pixel: the distance is then 0 on the line and "far" off it.
inline float pixel_distance(float q, float width) {
    const float a = std::fabs(q);
    if (width > 0.0f) return a / width;
    return a > 0.0f ? std::numeric_limits<float>::infinity() : 0.0f;
}

// Coverage of a line `width_px` wide by a pixel whose centre is `distance_px` from its middle.
inline float line_coverage(float distance_px, float width_px) {
    return smooth_ramp(saturate(0.5f * width_px + 0.5f - distance_px));
}

// Weight of the region a pixel lies in, against its neighbour across the border at distance
// `distance_px` (≥ 0 inside the region): 1/2 on the border, 1 from half a pixel inside.
inline float region_weight(float distance_px) {
    if (!(distance_px >= 0.0f)) return 0.5f;  // NaN: exactly on a degenerate border
    return saturate(0.5f + distance_px);
}

inline glm::vec3 mix3(const glm::vec3& a, const glm::vec3& b, float t) { return a + (b - a) * t; }

// Distance in pixels to the nearest triangle edge, from the window-space barycentrics (linear in
// the window, so their fwidth is exact up to rounding): min_i λ_i / fwidth(λ_i).
template <class V>
float triangle_edge_distance(const Fragment<V>& f) {
    const glm::vec3 w = fwidth(f, [](const Fragment<V>& q) { return q.barycentric_noperspective; });
    const glm::vec3& b = f.barycentric_noperspective;
    return std::min(pixel_distance(b.x, w.x), std::min(pixel_distance(b.y, w.y), pixel_distance(b.z, w.z)));
}

// What the overlays look like (uniforms shared by every mode's fragment shader). Isolines and
// the wireframe must be told apart in one image: the wireframe is a thin dark line; an isoline
// is a light core inside a dark halo (apply_isolines), light on dark map colours, dark-edged on
// light ones.
struct OverlayUniforms {
    bool wireframe = false;
    float wireframe_width = 1.0f;               // pixels
    glm::vec3 wireframe_color{0.06f, 0.06f, 0.08f};
    bool borders = false;                       // region modes: lines along region borders
    float border_width = 1.0f;                  // pixels
    glm::vec3 border_color{0.0f};
    bool antialias = true;                      // region modes: blend colours across borders
    int isolines = 0;                           // interpolated modes: N lines inside the range
    float isoline_width = 1.0f;                 // pixels, the light core
    glm::vec3 isoline_color{1.0f};              // the core's colour
    float isoline_opacity = 0.7f;               // the dark halo's
    ValueRange range;                           // isolines at lo + k·(hi − lo)/(N + 1), k = 1..N
};

// The isoline's dark halo reaches this many pixels beyond its core on each side, so the line is
// isoline_width + 2·kIsolineHaloPx wide in all (2 px by default): it changes only pixels whose
// centre is within 1.5 px of the level, so a line between two pixel centres still touches just
// those two columns, and on a pixel centre it is white there with darkened neighbours.
inline constexpr float kIsolineHaloPx = 0.5f;

// Isolines: s = (v − lo)/(hi − lo)·(N + 1) crosses an integer k in 1..N on line k; the pixel
// distance to it is |s − k| / fwidth(s) (infinite where no line is near, NaN where v is NaN).
// `value_of` gives the data value at a quad fragment.
template <class V, class ValueOf>
float isoline_distance(const Fragment<V>& f, const OverlayUniforms& u, ValueOf&& value_of) {
    constexpr float far = std::numeric_limits<float>::infinity();
    if (u.isolines <= 0 || !(u.range.hi > u.range.lo)) return far;
    const float scale = static_cast<float>(u.isolines + 1) / (u.range.hi - u.range.lo);
    auto level = [&](const Fragment<V>& q) { return (value_of(q) - u.range.lo) * scale; };
    const float s = level(f);
    if (!(s >= 0.5f && s < static_cast<float>(u.isolines) + 0.5f)) return far;  // also NaN
    const float k = std::floor(s + 0.5f);
    return pixel_distance(s - k, fwidth(f, level));
}

// The isolines drawn over `color`: first the halo, black at isoline_opacity over the line's
// whole width, then the core in isoline_color, opaque.
template <class V, class ValueOf>
glm::vec3 apply_isolines(const Fragment<V>& f, const OverlayUniforms& u, ValueOf&& value_of, glm::vec3 color) {
    const float d = isoline_distance(f, u, value_of);
    const float halo = line_coverage(d, u.isoline_width + 2.0f * kIsolineHaloPx);
    color = mix3(color, glm::vec3(0.0f), halo * u.isoline_opacity);
    return mix3(color, u.isoline_color, line_coverage(d, u.isoline_width));
}

// The wireframe, drawn over `colour`.
template <class V>
glm::vec3 apply_wireframe(const Fragment<V>& f, const OverlayUniforms& u, const glm::vec3& color) {
    if (!u.wireframe) return color;
    return mix3(color, u.wireframe_color, line_coverage(triangle_edge_distance(f), u.wireframe_width));
}

// --- The lane forms (fragment_lanes.hpp): the functions above, per lane ------------------------
// Each computes in every lane the operations of its scalar form above, with select for `?:`.

inline FloatLanes saturate(FloatLanes x) { return select(x > 0.0f, select(x < 1.0f, x, 1.0f), 0.0f); }
inline FloatLanes smooth_ramp(FloatLanes t) { return t * t * (3.0f - 2.0f * t); }
inline FloatLanes pixel_distance(FloatLanes q, FloatLanes width) {
    const FloatLanes a = lane_abs(q);
    return select(width > 0.0f, a / width, select(a > 0.0f, std::numeric_limits<float>::infinity(), 0.0f));
}
inline FloatLanes line_coverage(FloatLanes distance_px, float width_px) {
    return smooth_ramp(saturate(0.5f * width_px + 0.5f - distance_px));
}
inline LaneVec3 mix3(const LaneVec3& a, const LaneVec3& b, FloatLanes t) { return a + (b - a) * t; }

template <class V>
FloatLanes triangle_edge_distance(const FragmentLanes<V>& f) {
    const LaneVec3& b = f.barycentric_noperspective;
    const LaneVec3 w = fwidth(b);
    return lane_min(pixel_distance(b.x, w.x), lane_min(pixel_distance(b.y, w.y), pixel_distance(b.z, w.z)));
}

template <class V>
LaneVec3 apply_wireframe(const FragmentLanes<V>& f, const OverlayUniforms& u, const LaneVec3& color) {
    if (!u.wireframe) return color;
    return mix3(color, LaneVec3(u.wireframe_color), line_coverage(triangle_edge_distance(f), u.wireframe_width));
}

}  // namespace baryviz::vis
