#pragma once
// Coverage of one line segment of width 1: GL's diamond-exit rule, in exact integer arithmetic
// on the snapped endpoints (GL 4.6 §14.5.1, "Basic Line Segment Rasterization"), and the
// clipping of a segment in homogeneous clip space.
//
// The rule. The diamond of pixel f is R_f = { p : |p_x − x_f| + |p_y − y_f| < 1/2 }, (x_f, y_f)
// the pixel's centre. A segment from p_a to p_b produces fragment f when it intersects R_f,
// except when p_b lies in R_f -- so the end point's pixel is not drawn and the segments of a
// strip do not draw their shared vertices twice. Endpoints on a diamond's boundary are decided
// as the specification says, by perturbing both endpoints by −(ε, ε²) for an infinitesimal ε:
// here that perturbation is carried symbolically (a value + c1·ε + c2·ε², compared
// lexicographically), so the test is exact for every snapped input, with no tolerance:
//   * "p_b in R_f": |b_x| + |b_y| < h, or = h with b_x > 0 (b relative to the centre, h half a
//     pixel: the perturbation moves a boundary point inside exactly when b_x > 0);
//   * "the segment intersects R_f": the separating-axis test of the closed segment against the
//     open diamond shifted by +(ε, ε²), on the diamond's two edge normals (1, 1), (1, −1) and
//     the segment's normal (−d_y, d_x).
// Units: snapped window coordinates (fixed_point.hpp, S = 2^bits sub-pixel units a pixel), so a
// pixel centre is (x·S + S/2, y·S + S/2) and h = S/2 (bits >= 1: an integer). Products are
// below 2^62 for |coordinates| <= kSnappedLimit.
//
// Walking. A pixel can be produced only if its centre is within L1 distance h of the segment;
// for an x-major segment (|d_x| >= |d_y|) that puts it at most h above or below the segment's
// line at the column's centre, so each column (from one left of the segment's x range to one
// right of it) tests three rows around the line (a superset), y-major ones the same with rows
// and columns swapped: 3 exact tests per column (or row), whatever the slope.
//
// Wide lines (integer width w > 1): GL 4.6 §14.5.2.1's non-antialiased rule -- the segment moved
// by −(w − 1)/2 in the minor direction is rasterized at width 1, and each of its fragments
// becomes a column (x-major) or row (y-major) of w fragments, itself the lowest (leftmost).
//
// Multisampled framebuffers (GL 4.6 §14.5.4, "Line Multisample Rasterization"): the line is the
// rectangle of the antialiasing rule (§14.5.2.2) -- two sides parallel to the segment at half the
// line width from it, two ends through the end points perpendicular to it, no extension past
// them -- and a sample is covered when it lies inside (line_sample_coverage). The width is the
// draw's, not rounded (the rectangle rule has no rounding); its half is snapped like a coordinate.
// Exact: the sample's projection u = (p − a)·d and cross product c = d × (p − a) are integers
// (128-bit), |c| <= (w/2)·|d| is compared as c² <= (w/2)²·|d|². Ties (a sample exactly on a side
// or an end) follow the triangles' fill rule (setup.hpp): an edge whose inward normal (n_x, n_y)
// has n_x > 0, or n_x = 0 and n_y > 0, is inclusive, the others exclusive -- so two segments
// meeting end to end (a strip) cover a sample on their shared end once.
//
// Does NOT: antialiased (coverage-weighted) or stippled lines, polygon-mode lines.
//
// Limits: the parameter t of a fragment along the segment (GL 4.6 eq. 14.5, from the
// projection of the fragment's centre) is the exact integer quotient rounded once to double;
// it is not clamped, so a fragment whose centre projects before p_a (the first pixel) gets a
// slightly negative t, as a plane equation would give it.
#include "baryviz/pipeline/clipping.hpp"
#include "baryviz/pipeline/bin.hpp"
#include "baryviz/pipeline/fixed_point.hpp"
#include "baryviz/pipeline/multisample.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

namespace baryviz::detail {

// floor(a / b) for b > 0, also for negative a.
constexpr std::int64_t floor_div(std::int64_t a, std::int64_t b) {
    const std::int64_t q = a / b;
    return (a % b != 0 && a < 0) ? q - 1 : q;
}

// v + c1·ε + c2·ε² > 0 for an infinitesimal ε > 0.
constexpr bool symbolic_positive(std::int64_t v, std::int64_t c1, std::int64_t c2) {
    if (v != 0) return v > 0;
    if (c1 != 0) return c1 > 0;
    return c2 > 0;
}

// A segment's snapped endpoints, in sub-pixel units of GL window coordinates (unshifted: the
// centre of pixel (x, y) is (x·S + S/2, y·S + S/2)).
struct LineEndpoints {
    std::int64_t xa, ya, xb, yb;
    int subpixel_bits;
    int width = 1;  // in whole pixels, >= 1 (wide lines: for_each_line_pixel)
};

constexpr bool line_is_x_major(const LineEndpoints& l) {
    const std::int64_t dx = l.xb - l.xa, dy = l.yb - l.ya;
    return (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
}

// The width-1 segment whose fragments a wide line replicates (GL 4.6 §14.5.2.1): the segment
// moved by −(w − 1)/2 in the minor direction (an integer number of sub-pixel units: S is even).
inline LineEndpoints wide_line_base(const LineEndpoints& l) {
    LineEndpoints b = l;
    b.width = 1;
    const std::int64_t shift = static_cast<std::int64_t>(l.width - 1) * ((std::int64_t{1} << l.subpixel_bits) / 2);
    if (line_is_x_major(l)) {
        b.ya -= shift;
        b.yb -= shift;
    } else {
        b.xa -= shift;
        b.xb -= shift;
    }
    return b;
}

// Whether the end point b (relative to the pixel centre) lies in the perturbed diamond.
constexpr bool end_in_diamond(std::int64_t bx, std::int64_t by, std::int64_t h) {
    const std::int64_t f = (bx < 0 ? -bx : bx) + (by < 0 ? -by : by);
    return f < h || (f == h && bx > 0);
}

// Whether the closed segment a-b (relative to the pixel centre) meets the open diamond of
// half-diagonal h centred at (ε, ε²).
constexpr bool segment_meets_diamond(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by, std::int64_t h) {
    // Axis (1, 1): the diamond's projection is (−h, h) + (ε + ε²).
    {
        const std::int64_t s0 = std::min(ax + ay, bx + by), s1 = std::max(ax + ay, bx + by);
        if (!symbolic_positive(s1 + h, -1, -1) || !symbolic_positive(h - s0, 1, 1)) return false;
    }
    // Axis (1, −1): (−h, h) + (ε − ε²).
    {
        const std::int64_t s0 = std::min(ax - ay, bx - by), s1 = std::max(ax - ay, bx - by);
        if (!symbolic_positive(s1 + h, -1, 1) || !symbolic_positive(h - s0, 1, -1)) return false;
    }
    // The segment's normal n = (−d_y, d_x): the segment projects to one value s, the diamond to
    // (−r, r) + (−d_y·ε + d_x·ε²), r = h·max(|d_x|, |d_y|).
    const std::int64_t dx = bx - ax, dy = by - ay;
    if (dx == 0 && dy == 0) return end_in_diamond(ax, ay, h);  // a point (then p_b is inside: not drawn)
    const std::int64_t s = -dy * ax + dx * ay;
    const std::int64_t r = h * std::max(dx < 0 ? -dx : dx, dy < 0 ? -dy : dy);
    // s − c > −r and s − c < r, c = −d_y·ε + d_x·ε².
    return symbolic_positive(s + r, dy, -dx) && symbolic_positive(r - s, -dy, dx);
}

// GL's diamond-exit rule for pixel (x, y).
inline bool line_covers_pixel(const LineEndpoints& l, int x, int y) {
    const std::int64_t S = std::int64_t{1} << l.subpixel_bits, h = S / 2;
    const std::int64_t cx = std::int64_t{x} * S + h, cy = std::int64_t{y} * S + h;
    const std::int64_t ax = l.xa - cx, ay = l.ya - cy, bx = l.xb - cx, by = l.yb - cy;
    if (end_in_diamond(bx, by, h)) return false;
    return segment_meets_diamond(ax, ay, bx, by, h);
}

// The pixels that may be produced (a superset of for_each_line_pixel's), as a rectangle.
inline PixelRect line_candidate_bounds(const LineEndpoints& l) {
    const LineEndpoints b = l.width > 1 ? wide_line_base(l) : l;
    const std::int64_t S = std::int64_t{1} << l.subpixel_bits;
    const auto lo = [&](std::int64_t p, std::int64_t q) { return floor_div(std::min(p, q), S) - 1; };
    const auto hi = [&](std::int64_t p, std::int64_t q) { return floor_div(std::max(p, q), S) + 2; };
    const auto clamp_int = [](std::int64_t v) { return static_cast<int>(std::clamp<std::int64_t>(v, -(1LL << 30), 1LL << 30)); };
    const std::int64_t extra = l.width - 1;  // the replicated fragments above (x-major) or right (y-major)
    const bool x_major = line_is_x_major(l);
    return {clamp_int(lo(b.xa, b.xb)), clamp_int(lo(b.ya, b.yb)), clamp_int(hi(b.xa, b.xb) + (x_major ? 0 : extra)),
            clamp_int(hi(b.ya, b.yb) + (x_major ? extra : 0))};
}

// Calls visit(x, y) for every pixel of `r` the width-1 segment `l` produces (its width is
// ignored), each once, columns (x-major) or rows (y-major) in increasing order.
template <class Visit>
void for_each_thin_line_pixel(const LineEndpoints& l, const PixelRect& r, Visit&& visit) {
    const std::int64_t S = std::int64_t{1} << l.subpixel_bits, h = S / 2;
    std::int64_t dx = l.xb - l.xa, dy = l.yb - l.ya;
    if (dx == 0 && dy == 0) return;
    const bool x_major = (dx < 0 ? -dx : dx) >= (dy < 0 ? -dy : dy);
    const PixelRect c = intersect(r, line_candidate_bounds(l));
    if (c.empty()) return;
    if (x_major) {
        // The line's y at the column centre cx: ya + (cx − xa)·dy/dx, floored to a row.
        const std::int64_t sign = dx < 0 ? -1 : 1;
        const std::int64_t adx = dx * sign, sdy = dy * sign;
        for (int x = c.x0; x < c.x1; ++x) {
            const std::int64_t cx = std::int64_t{x} * S + h;
            const std::int64_t row = floor_div(l.ya * adx + (cx - l.xa) * sdy, adx * S);
            const int y0 = static_cast<int>(std::max<std::int64_t>(c.y0, row - 1));
            const int y1 = static_cast<int>(std::min<std::int64_t>(c.y1, row + 2));
            for (int y = y0; y < y1; ++y) {
                if (line_covers_pixel(l, x, y)) visit(x, y);
            }
        }
    } else {
        const std::int64_t sign = dy < 0 ? -1 : 1;
        const std::int64_t ady = dy * sign, sdx = dx * sign;
        for (int y = c.y0; y < c.y1; ++y) {
            const std::int64_t cy = std::int64_t{y} * S + h;
            const std::int64_t column = floor_div(l.xa * ady + (cy - l.ya) * sdx, ady * S);
            const int x0 = static_cast<int>(std::max<std::int64_t>(c.x0, column - 1));
            const int x1 = static_cast<int>(std::min<std::int64_t>(c.x1, column + 2));
            for (int x = x0; x < x1; ++x) {
                if (line_covers_pixel(l, x, y)) visit(x, y);
            }
        }
    }
}

// Calls visit(x, y) for every pixel of `r` the segment produces, columns (x-major) or rows
// (y-major) in increasing order; for width 1 each pixel once. Width w > 1 (GL 4.6 §14.5.2.1):
// the fragments of the width-1 segment wide_line_base(l), each replicated into a column of w
// fragments upwards (x-major) or a row of w to the right (y-major), itself the lowest or
// leftmost one; a pixel may then be visited twice (the caller removes repeats).
template <class Visit>
void for_each_line_pixel(const LineEndpoints& l, const PixelRect& r, Visit&& visit) {
    if (l.width <= 1) {
        for_each_thin_line_pixel(l, r, visit);
        return;
    }
    const int extra = l.width - 1;
    const bool x_major = line_is_x_major(l);
    const PixelRect wider = x_major ? PixelRect{r.x0, r.y0 - extra, r.x1, r.y1} : PixelRect{r.x0 - extra, r.y0, r.x1, r.y1};
    for_each_thin_line_pixel(wide_line_base(l), wider, [&](int x, int y) {
        for (int k = 0; k <= extra; ++k) {
            const int px = x_major ? x : x + k, py = x_major ? y + k : y;
            if (px >= r.x0 && px < r.x1 && py >= r.y0 && py < r.y1) visit(px, py);
        }
    });
}

// The parameter t of pixel (x, y)'s centre along the segment (GL 4.6 eq. 14.5):
// t = ((p_r − p_a)·(p_b − p_a)) / |p_b − p_a|², exact integers, one rounding to double.
inline double line_parameter(const LineEndpoints& l, int x, int y) {
    const std::int64_t S = std::int64_t{1} << l.subpixel_bits, h = S / 2;
    const std::int64_t cx = std::int64_t{x} * S + h, cy = std::int64_t{y} * S + h;
    const std::int64_t dx = l.xb - l.xa, dy = l.yb - l.ya;
    const std::int64_t num = (cx - l.xa) * dx + (cy - l.ya) * dy;
    const std::int64_t den = dx * dx + dy * dy;
    return static_cast<double>(num) / static_cast<double>(den);
}

// Clips the segment a-b (clip space) against the planes whose bits are set (Liang-Barsky, in
// double, GL 4.6 §13.7): false when nothing is left; else t0 <= t1 are the parameters of the
// kept part's ends, a + t·(b − a).
inline bool clip_segment(const glm::dvec4& a, const glm::dvec4& b, const ClipPlanes& planes, unsigned planes_to_clip,
                         double& t0, double& t1) {
    t0 = 0.0;
    t1 = 1.0;
    for (int p = 0; p < kClipPlaneCount; ++p) {
        if (!(planes_to_clip & (1u << p))) continue;
        const double da = glm::dot(planes.plane[p], a), db = glm::dot(planes.plane[p], b);
        if (da < 0.0 && db < 0.0) return false;
        if (da >= 0.0 && db >= 0.0) continue;
        const double t = da / (da - db);
        if (da < 0.0) {
            t0 = std::max(t0, t);
        } else {
            t1 = std::min(t1, t);
        }
    }
    return t0 <= t1;
}

// --- Multisample rasterization (GL 4.6 §14.5.4; the rule above) ------------------------------

// A segment's rectangle: its snapped end points and snapped half-width, sub-pixel units (the
// end points' grid, pixel X's centre at X·2^bits + 2^(bits−1)).
struct LineRectangle {
    std::int64_t xa, ya, xb, yb, half_width;
    int subpixel_bits;
};

inline LineRectangle line_rectangle(const LineEndpoints& l, float width) {
    return {l.xa, l.ya, l.xb, l.yb, snap_to_subpixel(0.5f * width, l.subpixel_bits), l.subpixel_bits};
}

// The pixels (half-open) whose samples the rectangle may cover: those whose square meets its
// bounding box, the end points' box widened by the half-width.
inline PixelRect line_rectangle_pixels(const LineRectangle& r) {
    const std::int64_t S = std::int64_t{1} << r.subpixel_bits;
    const auto clamp_int = [](std::int64_t v) { return static_cast<int>(std::clamp<std::int64_t>(v, -(1LL << 30), 1LL << 30)); };
    return {clamp_int(floor_div(std::min(r.xa, r.xb) - r.half_width, S)), clamp_int(floor_div(std::min(r.ya, r.yb) - r.half_width, S)),
            clamp_int(floor_div(std::max(r.xa, r.xb) + r.half_width, S) + 1),
            clamp_int(floor_div(std::max(r.ya, r.yb) + r.half_width, S) + 1)};
}

// The samples of pixel (x, y) inside the rectangle: bit s for sample s (`o` from multisample.hpp).
inline std::uint32_t line_sample_coverage(const LineRectangle& r, int x, int y, const SampleOffsets& o) {
    using Wide = __int128;
    const std::int64_t S = std::int64_t{1} << r.subpixel_bits, h = S / 2;
    const std::int64_t dx = r.xb - r.xa, dy = r.yb - r.ya;
    if ((dx == 0 && dy == 0) || r.half_width <= 0) return 0;
    const Wide length2 = Wide{dx} * dx + Wide{dy} * dy;
    const Wide limit = Wide{r.half_width} * r.half_width * length2;  // (w/2)² |d|²
    // Inclusive edges (inward normals): start d, end −d, left side (dy, −dx), right side (−dy, dx).
    const bool start_inclusive = dx > 0 || (dx == 0 && dy > 0);
    const bool left_inclusive = dy > 0 || (dy == 0 && dx < 0);
    std::uint32_t mask = 0;
    for (int s = 0; s < o.count; ++s) {
        const std::int64_t px = std::int64_t{x} * S + h + o.dx[s] - r.xa, py = std::int64_t{y} * S + h + o.dy[s] - r.ya;
        const Wide u = Wide{px} * dx + Wide{py} * dy;
        if (u < 0 || (u == 0 && !start_inclusive)) continue;
        if (u > length2 || (u == length2 && start_inclusive)) continue;  // the end's inclusion is the start's opposite
        const Wide c = Wide{dx} * py - Wide{dy} * px;  // > 0 to the left of a -> b
        const Wide c2 = c * c;
        if (c > 0 && (c2 > limit || (c2 == limit && !left_inclusive))) continue;
        if (c < 0 && (c2 > limit || (c2 == limit && left_inclusive))) continue;  // right side: the left's opposite
        mask |= 1u << s;
    }
    return mask;
}

// The parameter t of a sample (x, y, s) along the segment: its projection, in [0, 1] for a
// covered sample (depth per sample: window depth is linear in t).
inline double line_sample_parameter(const LineRectangle& r, int x, int y, const SampleOffsets& o, int s) {
    const std::int64_t S = std::int64_t{1} << r.subpixel_bits, h = S / 2;
    const std::int64_t dx = r.xb - r.xa, dy = r.yb - r.ya;
    const std::int64_t px = std::int64_t{x} * S + h + o.dx[s] - r.xa, py = std::int64_t{y} * S + h + o.dy[s] - r.ya;
    const __int128 u = static_cast<__int128>(px) * dx + static_cast<__int128>(py) * dy;
    const __int128 length2 = static_cast<__int128>(dx) * dx + static_cast<__int128>(dy) * dy;
    return static_cast<double>(u) / static_cast<double>(length2);
}

}  // namespace baryviz::detail
