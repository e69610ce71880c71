#pragma once
// Coverage of one non-antialiased point (GL 4.6 §14.4, "Points"), and gl_PointCoord.
//
// The rule. A point of size s covers the pixels whose centres lie in the square of side s
// centred on the point's snapped window position (x_w, y_w) (core GL: every point is a point
// sprite, GL 4.6 §14.4.1). Fill rule, for a centre exactly on the square's boundary: the left
// and bottom sides are inclusive, the right and top sides exclusive --
//     x_w − s/2 <= x_f < x_w + s/2   and   y_w − s/2 <= y_f < y_w + s/2
// -- the triangles' rule (setup.hpp: left and bottom edges inclusive), so a point of size 1 at
// a pixel corner covers exactly one pixel, the one below and left of the corner (its centre at
// (x_w − 1/2, y_w − 1/2)). In sub-pixel integers: the
// half-size s/2 is snapped like a coordinate (fixed_point.hpp's snap_to_subpixel), so the test
// is exact.
//
// gl_PointCoord (GL 4.6 §14.4.1, eq. 14.4, GL_POINT_SPRITE_COORD_ORIGIN = GL_UPPER_LEFT, the
// default): s = 1/2 + (x_f + 1/2 − x_w) / size, t = 1/2 − (y_f + 1/2 − y_w) / size, computed in
// double from the snapped position and rounded once to float.
//
// Multisampled framebuffers (GL 4.6 §14.4.3, "Point Multisample Rasterization"): the same square
// of side gl_PointSize centred on the point; a SAMPLE is covered when it lies in it, by the same
// half-open rule (left and bottom sides inclusive), each sample at its snapped position
// (multisample.hpp) -- so a pixel may be partly covered (point_sample_coverage).
//
// Does NOT: antialiased points, GL_LOWER_LEFT sprite origin, point size attenuation
// (compatibility profile).
//
// Limits: the size is the vertex's (gl_PointSize) or the draw's, unclamped; a size that is not
// finite or not > 0 draws nothing (GL leaves it undefined).
#include "baryviz/pipeline/bin.hpp"
#include "baryviz/pipeline/fixed_point.hpp"
#include "baryviz/pipeline/line_raster.hpp"
#include "baryviz/pipeline/shader.hpp"

#include <cmath>
#include <cstdint>

#include <glm/vec2.hpp>

namespace baryviz {

// What a fragment shader receives for a fragment of a point: the Fragment of shader.hpp plus
// gl_PointCoord. A shader that wants gl_PointCoord takes `const PointFragment<V>&` (or
// `const auto&`); one that takes `const Fragment<V>&` compiles and runs unchanged on points.
// `quad` (the base's) points at the quad's four Fragments, as for triangles; `point_quad` at the
// same four as PointFragments, for derivatives of point_coord (which are exactly ±1/size).
template <class Vertex>
struct PointFragment : Fragment<Vertex> {
    glm::vec2 point_coord{0.0f};        // gl_PointCoord
    const PointFragment* point_quad = nullptr;
};

namespace detail {

// A set-up point: its snapped centre and snapped half-size, sub-pixel units.
struct PointSquare {
    std::int64_t x, y, half;
    int subpixel_bits;
};

// The pixels the square covers (half-open), by the rule above.
inline PixelRect point_pixels(const PointSquare& p) {
    const std::int64_t S = std::int64_t{1} << p.subpixel_bits, h = S / 2;
    // Centre c = k·S + h covered iff lo <= c < hi: k >= ceil((lo − h) / S), k < ceil((hi − h) / S).
    const auto first = [&](std::int64_t lo) { return -floor_div(-(lo - h), S); };
    const auto clamp_int = [](std::int64_t v) { return static_cast<int>(std::clamp<std::int64_t>(v, -(1LL << 30), 1LL << 30)); };
    return {clamp_int(first(p.x - p.half)), clamp_int(first(p.y - p.half)), clamp_int(first(p.x + p.half)),
            clamp_int(first(p.y + p.half))};
}

// gl_PointCoord of pixel (x, y).
inline glm::vec2 point_coord(const PointSquare& p, float size, int x, int y) {
    const double S = static_cast<double>(std::int64_t{1} << p.subpixel_bits);
    const double xw = static_cast<double>(p.x) / S, yw = static_cast<double>(p.y) / S;
    const double s = 0.5 + ((static_cast<double>(x) + 0.5) - xw) / static_cast<double>(size);
    const double t = 0.5 - ((static_cast<double>(y) + 0.5) - yw) / static_cast<double>(size);
    return {static_cast<float>(s), static_cast<float>(t)};
}

// The pixels (half-open) whose samples the square may cover: those whose square meets it.
inline PixelRect point_sample_pixels(const PointSquare& p) {
    const std::int64_t S = std::int64_t{1} << p.subpixel_bits;
    const auto clamp_int = [](std::int64_t v) { return static_cast<int>(std::clamp<std::int64_t>(v, -(1LL << 30), 1LL << 30)); };
    return {clamp_int(floor_div(p.x - p.half, S)), clamp_int(floor_div(p.y - p.half, S)), clamp_int(floor_div(p.x + p.half, S) + 1),
            clamp_int(floor_div(p.y + p.half, S) + 1)};
}

// The samples of pixel (x, y) in the square: bit s for sample s.
inline std::uint32_t point_sample_coverage(const PointSquare& p, int x, int y, const SampleOffsets& o) {
    const std::int64_t S = std::int64_t{1} << p.subpixel_bits, h = S / 2;
    const std::int64_t cx = std::int64_t{x} * S + h, cy = std::int64_t{y} * S + h;
    std::uint32_t mask = 0;
    for (int s = 0; s < o.count; ++s) {
        const std::int64_t sx = cx + o.dx[s], sy = cy + o.dy[s];
        if (p.x - p.half <= sx && sx < p.x + p.half && p.y - p.half <= sy && sy < p.y + p.half) mask |= 1u << s;
    }
    return mask;
}

}  // namespace detail

}  // namespace baryviz
