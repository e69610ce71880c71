#pragma once
// The reference pipeline for points and lines: one draw of a point list or a line list (one or
// two vertex numbers a primitive, as draw_primitives.hpp's assembly makes them from GL_POINTS,
// GL_LINES, GL_LINE_STRIP and GL_LINE_LOOP), from vertex shading to pixels.
//
//   1. vertex stage    -- draw.hpp's detail::run_vertex_stage: every vertex shaded once;
//   2. primitive stage -- per primitive, in parallel, each into its own slot: clipping, the
//                         viewport transform and snapping (fixed_point.hpp), then its pixel
//                         bounds (line_raster.hpp, point_raster.hpp); then, in submission
//                         order, binning by bounding box into screen tiles;
//   3. raster stage    -- tiles in parallel (OpenMP); within a tile the binned primitives in
//                         submission order, their fragments shaded in 2×2 quads with helper
//                         lanes (shader.hpp: dFdx / dFdy work as on triangles), between the
//                         tests and the writes of fragment_ops.hpp (FragmentOps, as
//                         tile_raster.hpp's general path; points and lines are front-facing
//                         in GL, for gl_FrontFacing and for the stencil's front state).
//
// Lines: GL's diamond-exit rule, exact (line_raster.hpp). Per fragment, t from the
// projection of its centre (GL 4.6 §14.5.1, eq. 14.5); window depth and noperspective varyings
// (1 − t)·a + t·b, smooth ones perspective-correct, ((1 − t)·a/w_a + t·b/w_b) / ((1 − t)/w_a +
// t/w_b) (§14.5.1, the equation after 14.5), each in double rounded once to float; flat ones from
// the provoking vertex, the segment's last (GL_LAST_VERTEX_CONVENTION; for a loop's closing
// segment that is vertex 0: GL 4.6's provoking-vertex table, "i + 1 ... 1"). Fragment::barycentric
// is (1 − t', t', 0), t' the perspective-corrected parameter; barycentric_noperspective is
// (1 − t, t, 0). Clipping: the segment is clipped in homogeneous space (GL 4.6 §13.7) against the
// planes triangles are clipped against (clipping.hpp: near, far and the guard band), the new
// endpoints' varyings interpolated linearly in clip space; pixels outside the viewport and the
// scissor rectangle are not visited. So a segment is cut exactly at the near and far planes, and
// at the viewport's sides it draws the pixels the unclipped segment draws there (GL's clip
// volume would move the endpoint onto the viewport's side; the two agree except, possibly, for
// the one pixel at that side where the diamond of a moved end point would not be exited).
// Polygon offset does not apply to lines.
//
// Points: GL 4.6 §14.4's square (point_raster.hpp), gl_PointCoord in PointFragment. Size: a
// `float point_size` member of the vertex shader's FLAT block is gl_PointSize (GLSL writes it
// per vertex; a point has one vertex, so it is never interpolated), which is GL with
// GL_PROGRAM_POINT_SIZE enabled; without that member, PointLineState::point_size (glPointSize).
// Clipping: a point is drawn only when its centre is inside the clip volume, −w <= x, y, z <= w
// (GL 4.6 §13.7: "clipping passes it unchanged if it lies within the clip volume; otherwise, it
// is discarded"), so a wide point whose centre is off the viewport draws nothing, even where its
// square would reach into it. Every varying is the vertex's.
//
// Wide lines: the width is rounded to the nearest integer (halves away from zero) and clamped
// to [1, 255], and GL 4.6 §14.5.2.1's non-antialiased rule applies (line_raster.hpp: the segment
// moved by −(w − 1)/2 in the minor direction, each width-1 fragment replicated into w fragments
// in the minor direction -- y for an x-major line, x for a y-major one). Each fragment's t is its
// own centre's projection onto the segment, as for width 1. llvmpipe (lp_setup_line.c) draws
// every line, of any width, as a parallelogram through its triangle edge functions and fill
// rule: the segment's ends moved by half a pixel along the major axis where its float
// diamond-exit tests say, its sides round(width)/2 above and below (x-major) or left and right
// (y-major). Measured (tests/gl/test_lines_points_vs_reference.cpp): at width 1 the same pixels
// but for ties and sub-pixel precision (about 1 in 1000 to 3000 differ, each within 1/256 px of a
// diamond's boundary); at odd widths identical; at even widths GL decides the end pixels on the
// segment moved by half a pixel, llvmpipe on the segment itself, and about 1.3% differ. Per
// lp_setup_line.c (read, not measured) llvmpipe also interpolates along the major axis only
// (t = (x_f − x_a)/Δx for an x-major line), not by GL's projection.
//
// Geometry stages that output points or line strips (geometry_output.hpp): the draw() overload at
// the end of this header runs them on triangles and draws what they emit by these same rules.
//
// Multisampled framebuffers (Framebuffer::multisampled): coverage per sample -- a point is GL 4.6
// §14.4.3's square of side gl_PointSize, a line §14.5.4's rectangle of the draw's width (not
// rounded) from end to end (point_raster.hpp, line_raster.hpp: exact, ties by the triangles' fill
// rule) -- and, as for triangles shaded per pixel (tile_raster.hpp), the shader once per pixel
// with a covered sample, at the pixel centre (the same inputs as single-sample: t of the centre's
// projection, gl_PointCoord of the centre); depth per sample (a point's is its own, a line's the
// depth at the sample's projection onto the segment), tested and written per sample through
// fragment_ops.hpp's sample members. Not applied to points and lines: per-sample shading, centroid
// interpolation, gl_SampleMask and alpha-to-coverage (shader.hpp's multisample traits).
//
// Does NOT: stippled or antialiased (coverage-weighted) points and lines, geometry stages taking
// points or lines (they take triangles).
//
// Cost: a tile receives every primitive whose bounding box meets it; a line walks only its
// columns (or rows) inside the tile, 3 exact tests each, so a diagonal line L pixels long costs
// about (L / tile)² bin entries and 3·L tests in all. Memory: the shaded vertices, one setup per
// primitive and one bin entry per (primitive, tile) pair, for the whole draw (no batching).
//
// Bit-reproducibility: each primitive is set up alone, binning is serial in submission order,
// and a tile walks its primitives in that order: every pixel sees the same fragments in the
// same order for any thread count or tile size.
#include "baryviz/pipeline/draw.hpp"
#include "baryviz/pipeline/geometry_output.hpp"
#include "baryviz/pipeline/line_raster.hpp"
#include "baryviz/pipeline/point_raster.hpp"
#include "baryviz/pipeline/topology.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace baryviz {

// A fragment stage for points: callable with a PointFragment<Vertex> (every FragmentStage is,
// since PointFragment derives from Fragment; a shader that reads gl_PointCoord takes
// `const PointFragment<V>&` or `const auto&`).
template <class FS, class Vertex>
concept PointFragmentStage =
    (!fragment_shader_writes_depth<FS>() &&
     requires(const FS& fs, const PointFragment<Vertex>& f, fragment_color_t<FS>& color) {
         { fs(f, color) } -> std::same_as<FragmentResult>;
     }) ||
    (fragment_shader_writes_depth<FS>() &&
     requires(const FS& fs, const PointFragment<Vertex>& f, fragment_color_t<FS>& color, float& frag_depth) {
         { fs(f, color, frag_depth) } -> std::same_as<FragmentResult>;
     });

namespace detail {

template <class V>
float vertex_point_size(const V& v, float fallback) {
    if constexpr (requires { v.flat.point_size; }) {
        return static_cast<float>(v.flat.point_size);
    } else {
        return fallback;
    }
}

template <class V>
struct SetupPoint {
    PointSquare square;
    float size, z, inv_w;
    V vertex;
    std::uint32_t primitive_id;
    PixelRect bounds;  // covered pixels within the scissor rectangle, not empty
};

template <class V>
struct SetupLine {
    LineEndpoints ends;
    float za, zb, inv_wa, inv_wb;
    std::array<float, attribute_count_v<V>> attr_a, attr_b;
    typename V::Flat flat;
    std::uint32_t primitive_id;
    PixelRect bounds;  // candidate pixels within the scissor rectangle, not empty
    LineRectangle rectangle{};  // multisampled framebuffers only (GL 4.6 §14.5.4)
};

inline bool inside_clip_volume(const glm::vec4& p) {
    return p.w > 0.0f && -p.w <= p.x && p.x <= p.w && -p.w <= p.y && p.y <= p.w && -p.w <= p.z && p.z <= p.w;
}

template <class V>
std::optional<SetupPoint<V>> setup_point(const V& v, const ProjectedVertex& p, std::uint32_t id, const RenderState& state,
                                         const TileGrid& grid, float default_size, bool multisample) {
    if (!inside_clip_volume(v.position) || p.outcode != 0) return std::nullopt;
    const float size = vertex_point_size(v, default_size);
    if (!(std::isfinite(size) && size > 0.0f)) return std::nullopt;
    SetupPoint<V> s{};
    s.square = {p.x, p.y, snap_to_subpixel(size * 0.5f, state.subpixel_bits), state.subpixel_bits};
    s.size = size;
    s.z = p.z;
    s.inv_w = p.inv_w;
    s.vertex = v;
    s.primitive_id = id;
    s.bounds = intersect(multisample ? point_sample_pixels(s.square) : point_pixels(s.square), grid.scissor);
    if (s.bounds.empty()) return std::nullopt;
    return s;
}

template <class V>
std::optional<SetupLine<V>> setup_line(const V& va, const V& vb, const ProjectedVertex& pa, const ProjectedVertex& pb,
                                       std::uint32_t id, const RenderState& state, const ClipPlanes& planes,
                                       const TileGrid& grid, int width, float multisample_width) {
    constexpr std::size_t N = attribute_count_v<V>;
    if ((pa.outcode | pb.outcode) & kUnprojectable) return std::nullopt;
    if (pa.outcode & pb.outcode & kAllClipPlanes) return std::nullopt;
    SetupLine<V> s{};
    s.attr_a = pack_attributes(va);
    s.attr_b = pack_attributes(vb);
    ProjectedVertex a = pa, b = pb;
    if ((pa.outcode | pb.outcode) != 0) {
        const glm::dvec4 ca(va.position), cb(vb.position);
        double t0, t1;
        if (!clip_segment(ca, cb, planes, (pa.outcode | pb.outcode) & kAllClipPlanes, t0, t1)) return std::nullopt;
        const std::array<float, N> attr_a = s.attr_a, attr_b = s.attr_b;
        const auto at = [&](double t, ProjectedVertex& out, std::array<float, N>& attr) {
            const glm::vec4 clip(ca + t * (cb - ca));
            if (!(clip.w > 0.0f)) return false;
            out = project_window_vertex(window_from_clip(clip, state.viewport), state.subpixel_bits);
            if (out.outcode & kUnprojectable) return false;
            for (std::size_t k = 0; k < N; ++k) {
                const double x = attr_a[k], y = attr_b[k];
                attr[k] = static_cast<float>(x + t * (y - x));
            }
            return true;
        };
        if (!at(t0, a, s.attr_a) || !at(t1, b, s.attr_b)) return std::nullopt;
    }
    s.ends = {a.x, a.y, b.x, b.y, state.subpixel_bits, width};
    if (a.x == b.x && a.y == b.y) return std::nullopt;  // no length after snapping: nothing drawn
    s.za = a.z;
    s.zb = b.z;
    s.inv_wa = a.inv_w;
    s.inv_wb = b.inv_w;
    s.flat = vb.flat;  // the provoking vertex: the segment's last, also when clipping moved it
    s.primitive_id = id;
    if (multisample_width > 0.0f) {
        s.rectangle = line_rectangle(s.ends, multisample_width);
        s.bounds = intersect(line_rectangle_pixels(s.rectangle), grid.scissor);
    } else {
        s.bounds = intersect(line_candidate_bounds(s.ends), grid.scissor);
    }
    if (s.bounds.empty()) return std::nullopt;
    return s;
}

template <class FS, class F, class Color>
FragmentResult call_point_line_shader(const FS& fs, const F& f, Color& color, float& frag_depth) {
    if constexpr (fragment_shader_writes_depth<FS>()) {
        return fs(f, color, frag_depth);
    } else {
        (void)frag_depth;
        return fs(f, color);
    }
}

// One quad of a point or a line: `fill(lane, x, y, fragment)` sets a lane's inputs (all lanes
// when the shader takes derivatives, else the covered ones), `link()` sets the quad pointers;
// then the tests, the shader and the writes, in tile_raster.hpp's general-path order.
template <class FragT, class FS, class Fill, class Link>
void shade_point_line_quad(int x, int y, unsigned mask, FragmentOps& ops, const FS& fs, std::array<FragT, kQuadLanes>& quad,
                           Fill&& fill, Link&& link) {
    constexpr bool derivatives = fragment_shader_uses_derivatives<FS>();
    for (int lane = 0; lane < kQuadLanes; ++lane) {
        const bool covered = (mask & lane_bit(lane)) != 0;
        if (!derivatives && !covered) continue;
        FragT& f = quad[lane];
        fill(lane, x + lane_dx(lane), y + lane_dy(lane), f);
        f.front_facing = true;
        f.helper = !covered;
        f.lane = lane;
    }
    link();
    const bool early = ops.timing() == TestTiming::early, late = ops.timing() == TestTiming::late;
    unsigned passed = mask;
    if (early) {
        passed = 0;
        for (int lane = 0; lane < kQuadLanes; ++lane) {
            if (!(mask & lane_bit(lane))) continue;
            if (ops.tests({x + lane_dx(lane), y + lane_dy(lane), quad[lane].frag_coord.z, true})) passed |= lane_bit(lane);
        }
    }
    for (int lane = 0; lane < kQuadLanes; ++lane) {
        if (!(passed & lane_bit(lane))) continue;
        const FragT& f = quad[lane];
        fragment_color_t<FS> color = initial_fragment_color<FS>();
        float frag_depth = f.frag_coord.z;
        const FragmentResult verdict = call_point_line_shader(fs, f, color, frag_depth);
        const int px = x + lane_dx(lane), py = y + lane_dy(lane);
        if (verdict == FragmentResult::discard) {
            if (fragment_shader_early_fragment_tests<FS>() && early) ops.write_depth_stencil({px, py, f.frag_coord.z, true});
            continue;
        }
        float z = f.frag_coord.z;
        if (late) {
            if (fragment_shader_writes_depth<FS>()) z = clamp_frag_depth(frag_depth);
            if (!ops.tests({px, py, z, true})) continue;
        }
        ops.write({px, py, z, true}, color);
        ops.stencil_pass_update({px, py, z, true});
    }
}

// The fragment inputs of pixel (x, y) of a line.
template <class V>
void fill_line_fragment(const SetupLine<V>& l, int x, int y, Fragment<V>& f) {
    constexpr std::size_t ns = smooth_count_v<V>, nn = float_count_v<typename V::NoPerspective>;
    const double t = line_parameter(l.ends, x, y), u = 1.0 - t;
    const double wa = l.inv_wa, wb = l.inv_wb;
    const double den = u * wa + t * wb;
    const double tp = t * wb / den;  // the perspective-corrected parameter
    if constexpr (ns > 0) {
        std::array<float, ns> values;
        for (std::size_t k = 0; k < ns; ++k) {
            const double a = l.attr_a[k], b = l.attr_b[k];
            values[k] = static_cast<float>((u * a * wa + t * b * wb) / den);
        }
        std::memcpy(&f.smooth, values.data(), sizeof(values));
    }
    if constexpr (nn > 0) {
        std::array<float, nn> values;
        for (std::size_t k = 0; k < nn; ++k) {
            const double a = l.attr_a[ns + k], b = l.attr_b[ns + k];
            values[k] = static_cast<float>(u * a + t * b);
        }
        std::memcpy(&f.noperspective, values.data(), sizeof(values));
    }
    f.flat = l.flat;
    f.barycentric = glm::vec3(static_cast<float>(1.0 - tp), static_cast<float>(tp), 0.0f);
    f.barycentric_noperspective = glm::vec3(static_cast<float>(u), static_cast<float>(t), 0.0f);
    const double za = l.za, zb = l.zb;
    const float z = std::clamp(static_cast<float>(u * za + t * zb), 0.0f, 1.0f);
    f.frag_coord = glm::vec4(static_cast<float>(x) + 0.5f, static_cast<float>(y) + 0.5f, z, static_cast<float>(den));
    f.primitive_id = l.primitive_id;
}

template <class V, class FS>
void rasterize_line_in_tile(const SetupLine<V>& l, const PixelRect& tile, FragmentOps& ops, const FS& fs,
                            std::array<Fragment<V>, kQuadLanes>& quad, std::vector<std::uint64_t>& keys) {
    const PixelRect r = intersect(l.bounds, tile);
    if (r.empty()) return;
    // The line's pixels in the tile, grouped into quads: key = quad row, quad column, lane.
    keys.clear();
    for_each_line_pixel(l.ends, r, [&](int x, int y) {
        const int lane = (x & 1) | ((y & 1) << 1);
        keys.push_back((static_cast<std::uint64_t>(y >> 1) << 33) | (static_cast<std::uint64_t>(x >> 1) << 2) |
                       static_cast<std::uint64_t>(lane));
    });
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());  // a wide line's replicated runs may overlap
    for (std::size_t i = 0; i < keys.size();) {
        const std::uint64_t q = keys[i] >> 2;
        unsigned mask = 0;
        for (; i < keys.size() && (keys[i] >> 2) == q; ++i) mask |= lane_bit(static_cast<int>(keys[i] & 3u));
        const int qx = static_cast<int>((q & ((std::uint64_t{1} << 31) - 1)) << 1);
        const int qy = static_cast<int>((q >> 31) << 1);
        shade_point_line_quad(
            qx, qy, mask, ops, fs, quad, [&](int, int x, int y, Fragment<V>& f) { fill_line_fragment(l, x, y, f); },
            [&] {
                for (auto& f : quad) f.quad = quad.data();
            });
    }
}

// The fragment inputs of pixel (x, y) of a point (z its clamped depth), and the quad's links.
template <class V>
void fill_point_fragment(const SetupPoint<V>& p, float z, int px, int py, PointFragment<V>& f) {
    f.smooth = p.vertex.smooth;
    f.noperspective = p.vertex.noperspective;
    f.flat = p.vertex.flat;
    f.barycentric = glm::vec3(1.0f, 0.0f, 0.0f);
    f.barycentric_noperspective = glm::vec3(1.0f, 0.0f, 0.0f);
    f.frag_coord = glm::vec4(static_cast<float>(px) + 0.5f, static_cast<float>(py) + 0.5f, z, p.inv_w);
    f.primitive_id = p.primitive_id;
    f.point_coord = point_coord(p.square, p.size, px, py);
}
template <class V>
void link_point_quad(std::array<PointFragment<V>, kQuadLanes>& quad, std::array<Fragment<V>, kQuadLanes>& base) {
    for (int lane = 0; lane < kQuadLanes; ++lane) {
        quad[lane].quad = base.data();
        quad[lane].point_quad = quad.data();
        base[lane] = static_cast<const Fragment<V>&>(quad[lane]);
    }
}

template <class V, class FS>
void rasterize_point_in_tile(const SetupPoint<V>& p, const PixelRect& tile, FragmentOps& ops, const FS& fs,
                             std::array<PointFragment<V>, kQuadLanes>& quad, std::array<Fragment<V>, kQuadLanes>& base) {
    const PixelRect r = intersect(p.bounds, tile);
    if (r.empty()) return;
    const float z = std::clamp(p.z, 0.0f, 1.0f);
    for (int y = quad_origin(r.y0); y < r.y1; y += 2) {
        for (int x = quad_origin(r.x0); x < r.x1; x += 2) {
            unsigned mask = kAllLanes;
            if (x < r.x0) mask &= ~kLeftColumnLanes;
            if (x + 1 >= r.x1) mask &= ~kRightColumnLanes;
            if (y < r.y0) mask &= ~kBottomRowLanes;
            if (y + 1 >= r.y1) mask &= ~kTopRowLanes;
            shade_point_line_quad(
                x, y, mask, ops, fs, quad, [&](int, int px, int py, PointFragment<V>& f) { fill_point_fragment(p, z, px, py, f); },
                [&] { link_point_quad(quad, base); });
        }
    }
}

// --- Multisampled framebuffers (GL 4.6 §14.4.3, §14.5.4) ------------------------------------
// One quad of a point or a line on a multisampled framebuffer: cover[lane] holds the lane's
// covered samples (bit s: sample s), sample_z(lane, x, y, s) each covered sample's depth. The
// steps are shade_point_line_quad's, per sample, as tile_raster.hpp's multisample path runs them
// for triangles shaded per pixel: early tests on each covered sample; the shader once per lane
// with a sample that passed (late tests: with any covered sample), at the pixel centre; its colour
// to each such sample, tested (late) and written per sample through FragmentOps' sample members.
template <class FragT, class FS, class Fill, class Link, class SampleZ>
void shade_point_line_quad_multisample(int x, int y, const std::array<std::uint32_t, kQuadLanes>& cover, FragmentOps& ops,
                                       const FS& fs, std::array<FragT, kQuadLanes>& quad, Fill&& fill, Link&& link,
                                       SampleZ&& sample_z) {
    constexpr bool derivatives = fragment_shader_uses_derivatives<FS>();
    for (int lane = 0; lane < kQuadLanes; ++lane) {
        const bool covered = cover[lane] != 0;
        if (!derivatives && !covered) continue;
        FragT& f = quad[lane];
        fill(lane, x + lane_dx(lane), y + lane_dy(lane), f);
        f.front_facing = true;
        f.helper = !covered;
        f.lane = lane;
    }
    link();
    const bool early = ops.timing() == TestTiming::early, late = ops.timing() == TestTiming::late;
    std::array<std::array<float, kMaxSamples>, kQuadLanes> z;
    std::array<std::uint32_t, kQuadLanes> passed = cover;
    for (int lane = 0; lane < kQuadLanes; ++lane) {
        const int px = x + lane_dx(lane), py = y + lane_dy(lane);
        for (std::uint32_t m = cover[lane]; m != 0; m &= m - 1) {
            const int s = __builtin_ctz(m);
            z[lane][s] = sample_z(lane, px, py, s);
            if (early && !ops.sample_tests({px, py, s, z[lane][s], true})) passed[lane] &= ~(1u << s);
        }
    }
    for (int lane = 0; lane < kQuadLanes; ++lane) {
        if (passed[lane] == 0) continue;
        const FragT& f = quad[lane];
        fragment_color_t<FS> color = initial_fragment_color<FS>();
        float frag_depth = f.frag_coord.z;
        const FragmentResult verdict = call_point_line_shader(fs, f, color, frag_depth);
        const int px = x + lane_dx(lane), py = y + lane_dy(lane);
        for (std::uint32_t m = passed[lane]; m != 0; m &= m - 1) {
            const int s = __builtin_ctz(m);
            SampleSite site{px, py, s, z[lane][s], true};
            if (verdict == FragmentResult::discard) {
                if (fragment_shader_early_fragment_tests<FS>() && early) ops.sample_write_depth_stencil(site);
                continue;
            }
            if (late) {
                if (fragment_shader_writes_depth<FS>()) site.z = clamp_frag_depth(frag_depth);
                if (!ops.sample_tests(site)) continue;
            }
            ops.sample_write(site, color);
            ops.sample_stencil_pass_update(site);
        }
    }
}

template <class V, class FS>
void rasterize_line_in_tile_multisample(const SetupLine<V>& l, const PixelRect& tile, const SampleOffsets& so, FragmentOps& ops,
                                        const FS& fs, std::array<Fragment<V>, kQuadLanes>& quad) {
    const PixelRect r = intersect(l.bounds, tile);
    if (r.empty()) return;
    for (int y = quad_origin(r.y0); y < r.y1; y += 2) {
        for (int x = quad_origin(r.x0); x < r.x1; x += 2) {
            std::array<std::uint32_t, kQuadLanes> cover{};
            std::uint32_t any = 0;
            for (int lane = 0; lane < kQuadLanes; ++lane) {
                const int px = x + lane_dx(lane), py = y + lane_dy(lane);
                if (px < r.x0 || px >= r.x1 || py < r.y0 || py >= r.y1) continue;
                cover[lane] = line_sample_coverage(l.rectangle, px, py, so);
                any |= cover[lane];
            }
            if (any == 0) continue;
            shade_point_line_quad_multisample(
                x, y, cover, ops, fs, quad, [&](int, int px, int py, Fragment<V>& f) { fill_line_fragment(l, px, py, f); },
                [&] {
                    for (auto& f : quad) f.quad = quad.data();
                },
                [&](int, int px, int py, int s) {
                    const double t = line_sample_parameter(l.rectangle, px, py, so, s);
                    return std::clamp(static_cast<float>((1.0 - t) * static_cast<double>(l.za) + t * static_cast<double>(l.zb)), 0.0f, 1.0f);
                });
        }
    }
}

template <class V, class FS>
void rasterize_point_in_tile_multisample(const SetupPoint<V>& p, const PixelRect& tile, const SampleOffsets& so, FragmentOps& ops,
                                         const FS& fs, std::array<PointFragment<V>, kQuadLanes>& quad,
                                         std::array<Fragment<V>, kQuadLanes>& base) {
    const PixelRect r = intersect(p.bounds, tile);
    if (r.empty()) return;
    const float z = std::clamp(p.z, 0.0f, 1.0f);
    for (int y = quad_origin(r.y0); y < r.y1; y += 2) {
        for (int x = quad_origin(r.x0); x < r.x1; x += 2) {
            std::array<std::uint32_t, kQuadLanes> cover{};
            std::uint32_t any = 0;
            for (int lane = 0; lane < kQuadLanes; ++lane) {
                const int px = x + lane_dx(lane), py = y + lane_dy(lane);
                if (px < r.x0 || px >= r.x1 || py < r.y0 || py >= r.y1) continue;
                cover[lane] = point_sample_coverage(p.square, px, py, so);
                any |= cover[lane];
            }
            if (any == 0) continue;
            shade_point_line_quad_multisample(
                x, y, cover, ops, fs, quad,
                [&](int, int px, int py, PointFragment<V>& f) { fill_point_fragment(p, z, px, py, f); },
                [&] { link_point_quad(quad, base); }, [&](int, int, int, int) { return z; });
        }
    }
}

// Bins primitive i (bounds `b`) into every tile its bounds meet.
inline void bin_bounds(const TileGrid& grid, const PixelRect& b, std::uint32_t i, std::vector<std::vector<std::uint32_t>>& bins) {
    const int ts = grid.tile_size;
    const int tx0 = b.x0 / ts, tx1 = (b.x1 - 1) / ts, ty0 = b.y0 / ts, ty1 = (b.y1 - 1) / ts;
    for (int ty = ty0; ty <= ty1 && ty < grid.rows; ++ty) {
        for (int tx = tx0; tx <= tx1 && tx < grid.columns; ++tx) bins[static_cast<std::size_t>(ty * grid.columns + tx)].push_back(i);
    }
}

// Stages 2 and 3 of a point or line list whose vertices are shaded and classified: each
// primitive set up alone (in parallel), binned in submission order, rasterized tile by tile.
// Primitive i's gl_PrimitiveID is primitive_ids[i], or i when primitive_ids is empty.
template <class V, class FS>
void draw_shaded_points_lines(Framebuffer& fb, const RenderState& state, const FS& fragment_shader, const V* shaded,
                              const ProjectedVertex* projected, bool points, std::span<const std::uint32_t> elements,
                              std::span<const std::uint32_t> primitive_ids, float point_size, float line_width, int threads,
                              const TileGrid& grid, const ClipPlanes& planes) {
    const bool multisample = fb.multisampled();
    const SampleOffsets so = sample_offsets(fb.sample_pattern(), state.subpixel_bits);
    // Single-sample lines: the width rounded to an integer in [1, 255] (GL 4.6 §14.5.2.1);
    // multisampled: the rectangle's width as given (§14.5.4).
    const int rounded_width = static_cast<int>(std::clamp(std::floor(line_width + 0.5f), 1.0f, 255.0f));
    const float multisample_width = multisample ? line_width : 0.0f;
    const long long count = static_cast<long long>(points ? elements.size() : elements.size() / 2);
    const auto id_of = [&](long long i) {
        return primitive_ids.empty() ? static_cast<std::uint32_t>(i) : primitive_ids[static_cast<std::size_t>(i)];
    };
    std::vector<std::vector<std::uint32_t>> bins(static_cast<std::size_t>(grid.count()));
    if (points) {
        std::vector<std::optional<SetupPoint<V>>> setups(static_cast<std::size_t>(count));
#pragma omp parallel for schedule(static) num_threads(threads)
        for (long long i = 0; i < count; ++i) {
            const std::uint32_t v = elements[i];
            setups[i] = setup_point(shaded[v], projected[v], id_of(i), state, grid, point_size, multisample);
        }
        for (long long i = 0; i < count; ++i) {
            if (setups[i]) bin_bounds(grid, setups[i]->bounds, static_cast<std::uint32_t>(i), bins);
        }
        // 3. Raster stage.
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
        for (int tile_index = 0; tile_index < grid.count(); ++tile_index) {
            const PixelRect tile = intersect(grid.tile(tile_index), grid.scissor);
            if (tile.empty() || bins[tile_index].empty()) continue;
            FragmentOps ops(fb, state, ShaderTestTraits{fragment_shader_writes_depth<FS>(), fragment_shader_early_fragment_tests<FS>()});
            std::array<PointFragment<V>, kQuadLanes> quad{};
            std::array<Fragment<V>, kQuadLanes> base{};
            for (const std::uint32_t i : bins[tile_index]) {
                if (multisample) {
                    rasterize_point_in_tile_multisample(*setups[i], tile, so, ops, fragment_shader, quad, base);
                } else {
                    rasterize_point_in_tile(*setups[i], tile, ops, fragment_shader, quad, base);
                }
            }
        }
    } else {
        if constexpr (FragmentStage<FS, V>) {
            std::vector<std::optional<SetupLine<V>>> setups(static_cast<std::size_t>(count));
#pragma omp parallel for schedule(static) num_threads(threads)
            for (long long i = 0; i < count; ++i) {
                const std::uint32_t a = elements[2 * i], b = elements[2 * i + 1];
                setups[i] = setup_line(shaded[a], shaded[b], projected[a], projected[b], id_of(i), state, planes, grid,
                                       rounded_width, multisample_width);
            }
            for (long long i = 0; i < count; ++i) {
                if (setups[i]) bin_bounds(grid, setups[i]->bounds, static_cast<std::uint32_t>(i), bins);
            }
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
            for (int tile_index = 0; tile_index < grid.count(); ++tile_index) {
                const PixelRect tile = intersect(grid.tile(tile_index), grid.scissor);
                if (tile.empty() || bins[tile_index].empty()) continue;
                FragmentOps ops(fb, state,
                                ShaderTestTraits{fragment_shader_writes_depth<FS>(), fragment_shader_early_fragment_tests<FS>()});
                std::array<Fragment<V>, kQuadLanes> quad{};
                std::vector<std::uint64_t> keys;
                for (const std::uint32_t i : bins[tile_index]) {
                    if (multisample) {
                        rasterize_line_in_tile_multisample(*setups[i], tile, so, ops, fragment_shader, quad);
                    } else {
                        rasterize_line_in_tile(*setups[i], tile, ops, fragment_shader, quad, keys);
                    }
                }
            }
        }
    }
}

// The checks draw_points_lines and the point / line geometry stages share: InputError for a
// size or width that is not finite and > 0, or an invalid state.
inline void check_point_line_draw(const char* who, Framebuffer& fb, const RenderState& state, bool points,
                                 const PointLineState& raster) {
    if (!points && !(std::isfinite(raster.line_width) && raster.line_width > 0.0f)) {
        throw InputError(std::string(who) + ": line width " + std::to_string(raster.line_width) + " is not finite and > 0");
    }
    if (points && !(std::isfinite(raster.point_size) && raster.point_size > 0.0f)) {
        throw InputError(std::string(who) + ": point size " + std::to_string(raster.point_size) + " is not finite and > 0");
    }
    validate_render_state(state, fb);
}

}  // namespace detail

// Draws a point list (topology points: one vertex number a point) or a line list (topology
// lines: two a segment) of `vertices` into `fb`. draw_elements / draw_arrays (draw_primitives.hpp)
// assemble GL's strips, loops and restarts into these lists. Throws InputError for an element out
// of range, an odd element count for lines, another topology, a line width or a
// point size (PointLineState) that is not finite and > 0, or an invalid state.
template <class VS, class FS>
    requires VertexStage<VS> && PointFragmentStage<FS, typename VS::Output>
void draw_points_lines(Framebuffer& fb, const RenderState& state, const VS& vertex_shader, const FS& fragment_shader,
                       std::span<const typename VS::Input> vertices, PrimitiveTopology topology,
                       std::span<const std::uint32_t> elements, PointLineState raster = {}) {
    using V = typename VS::Output;
    check_fp_contraction();
    const bool points = topology == PrimitiveTopology::points;
    if (!points && topology != PrimitiveTopology::lines) {
        throw InputError("draw_points_lines: topology " + std::to_string(static_cast<int>(topology)) +
                         " is not a point or line list");
    }
    if constexpr (!FragmentStage<FS, V>) {
        if (!points) throw InputError("draw_points_lines: this fragment shader takes PointFragment: it draws points only");
    }
    detail::check_point_line_draw("draw_points_lines", fb, state, points, raster);
    detail::check_fragment_outputs<FS>(fb);
    if (!points && elements.size() % 2 != 0) {
        throw InputError("draw_points_lines: " + std::to_string(elements.size()) + " vertex numbers for lines (not even)");
    }
    for (std::size_t i = 0; i < elements.size(); ++i) {
        if (elements[i] >= vertices.size()) {
            throw InputError("draw_points_lines: index " + std::to_string(elements[i]) + " at position " + std::to_string(i) +
                             " is out of range (" + std::to_string(vertices.size()) + " vertices)");
        }
    }
    const int threads = resolve_thread_count(state.threads);
    if (state.stencil.enabled) fb.ensure_stencil(threads);
    const detail::TileGrid grid = detail::make_tile_grid(fb.width(), fb.height(), state, fb.multisampled());
    const ClipPlanes planes = make_clip_planes(state.viewport, state.subpixel_bits);

    // 1. Vertex stage.
    std::vector<V> shaded(vertices.size());
    std::vector<detail::ProjectedVertex> projected(vertices.size());
    detail::run_vertex_stage(vertex_shader, vertices, planes, state, threads, shaded.data(), projected.data());

    // 2.-3. Setup, binning and raster stage.
    detail::draw_shaded_points_lines(fb, state, fragment_shader, shaded.data(), projected.data(), points, elements, {},
                                     raster.point_size, raster.line_width, threads, grid, planes);
}

// What a fragment shader must take after a point or line-strip geometry stage GS: a
// PointFragmentStage for points, a FragmentStage for line strips.
template <class FS, class GS>
concept GeometryOutputFragmentStage =
    (geometry_output_v<GS> == GeometryOutput::points && PointFragmentStage<FS, typename GS::Output>) ||
    (geometry_output_v<GS> == GeometryOutput::line_strip && FragmentStage<FS, typename GS::Output>);

// draw() with a geometry stage that outputs points or line strips (geometry_output.hpp): indexed
// triangles (three indices a triangle) through the vertex stage, then the geometry stage once per
// triangle, in parallel, each invocation into its own emitter; its points or segments are then
// gathered in submission order (triangle k's before triangle k + 1's, each triangle's in emit
// order) and drawn as draw_points_lines draws a point or line list: clipped, rasterized by GL's
// rules (line_raster.hpp, point_raster.hpp), gl_PointSize from the output's flat `point_size`
// member or raster.point_size, the line width raster.line_width. gl_PrimitiveID is the input
// triangle's number k (geometry_output.hpp says why). Multisampled framebuffers as above. Throws
// InputError as draw() does, and for a size or width draw_points_lines refuses.
// Memory: every emitted vertex of the draw at once (no batching), plus its classification.
template <class VS, class GS, class FS>
    requires VertexStage<VS> && PointOrLineGeometryStage<GS, typename VS::Output> && GeometryOutputFragmentStage<FS, GS>
void draw(Framebuffer& fb, const RenderState& state, const VS& vertex_shader, const GS& geometry_shader,
          const FS& fragment_shader, std::span<const typename VS::Input> vertices, std::span<const std::uint32_t> indices,
          PointLineState raster = {}) {
    using VOut = typename VS::Output;
    using GOut = typename GS::Output;
    constexpr bool points = geometry_output_v<GS> == GeometryOutput::points;
    check_fp_contraction();
    detail::check_point_line_draw("draw", fb, state, points, raster);
    detail::check_fragment_outputs<FS>(fb);
    const int threads = resolve_thread_count(state.threads);
    detail::check_indices(indices, vertices.size(), threads);
    if (state.stencil.enabled) fb.ensure_stencil(threads);
    const detail::TileGrid grid = detail::make_tile_grid(fb.width(), fb.height(), state, fb.multisampled());
    const ClipPlanes planes = make_clip_planes(state.viewport, state.subpixel_bits);

    // 1. Vertex stage.
    std::vector<VOut> shaded(vertices.size());
    std::vector<detail::ProjectedVertex> projected(vertices.size());
    detail::run_vertex_stage(vertex_shader, vertices, planes, state, threads, shaded.data(), projected.data());

    // 2a. Geometry stage: chunks of triangles in parallel, each chunk's outputs in its own list.
    const long long triangle_count = static_cast<long long>(indices.size() / 3);
    const long long chunk_count = (triangle_count + detail::kChunkTriangles - 1) / detail::kChunkTriangles;
    struct ChunkOut {
        std::vector<GOut> vertices;          // points: one a point; lines: two a segment
        std::vector<std::uint32_t> ids;      // the input triangle of each point or segment
    };
    std::vector<ChunkOut> chunks(static_cast<std::size_t>(chunk_count));
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (long long c = 0; c < chunk_count; ++c) {
        ChunkOut& out = chunks[static_cast<std::size_t>(c)];
        std::conditional_t<points, PointEmitter<GOut>, LineStripEmitter<GOut>> emitter;
        const long long end = std::min(triangle_count, (c + 1) * detail::kChunkTriangles);
        for (long long p = c * detail::kChunkTriangles; p < end; ++p) {
            const std::uint32_t* const t = &indices[static_cast<std::size_t>(3 * p)];
            const std::array<VOut, 3> tri = {shaded[t[0]], shaded[t[1]], shaded[t[2]]};
            emitter.reset();
            geometry_shader(tri, static_cast<std::uint32_t>(p), emitter);
            if constexpr (points) {
                for (const GOut& v : emitter.points()) {
                    out.vertices.push_back(v);
                    out.ids.push_back(static_cast<std::uint32_t>(p));
                }
            } else {
                for (const auto& segment : emitter.segments()) {
                    out.vertices.push_back(segment[0]);
                    out.vertices.push_back(segment[1]);
                    out.ids.push_back(static_cast<std::uint32_t>(p));
                }
            }
        }
    }
    // 2b. Gathered in submission order, classified and snapped (in parallel, each alone).
    std::vector<GOut> emitted;
    std::vector<std::uint32_t> ids;
    for (const ChunkOut& c : chunks) {
        emitted.insert(emitted.end(), c.vertices.begin(), c.vertices.end());
        ids.insert(ids.end(), c.ids.begin(), c.ids.end());
    }
    chunks.clear();
    const long long emitted_count = static_cast<long long>(emitted.size());
    if (emitted_count > static_cast<long long>(std::numeric_limits<std::uint32_t>::max())) {
        throw InputError("draw: the geometry stage emitted more than 2^32 - 1 vertices");
    }
    std::vector<detail::ProjectedVertex> emitted_projected(emitted.size());
    std::vector<std::uint32_t> elements(emitted.size());
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long long i = 0; i < emitted_count; ++i) {
        emitted_projected[i] = detail::project_vertex(emitted[i].position, planes, state);
        elements[i] = static_cast<std::uint32_t>(i);
    }

    // 2c.-3. Setup, binning and raster stage, as for a point or line list.
    detail::draw_shaded_points_lines(fb, state, fragment_shader, emitted.data(), emitted_projected.data(), points, elements, ids,
                                     raster.point_size, raster.line_width, threads, grid, planes);
}

}  // namespace baryviz
