#pragma once
// The raster stage of one tile: coverage, barycentrics and interpolation, the fragment shader,
// and the hand-over to the fragment operations (Mesa llvmpipe's lp_rast; the Khronos CTS
// reference renderer's rasterize and shade steps).
//
// Does:
//   * walks the triangles binned into a tile (bin.hpp) in submission order;
//   * per triangle, finds the covered 2×2 quads of the tile, rows bottom to top and quads left
//     to right: small triangles by testing each quad of their bounding box, larger ones by
//     solving each row's exact span (raster.hpp) -- the same integer test, the same pixels;
//     a tiny triangle's quads come from setup (bin.hpp, tiny_quad_masks), and a fully covered
//     tile's quads (kBinFullTile) are shaded untested;
//   * per quad, when the draw's tests run early (fragment_ops.hpp, TestTiming): the stencil
//     and depth tests of the covered lanes on the window depth alone, then barycentrics and
//     varyings for the lanes that need them (interpolation.hpp; helper lanes too when the
//     shader takes derivatives), then the shader on each covered lane that passed, then the
//     writes of the fragments it kept; when they run late: the interpolation and the shader of
//     every covered lane, then the tests (on the depth the shader wrote, if it writes
//     gl_FragDepth) and writes of the fragments it kept; a lane-parallel shader on the default
//     path (fragment_lanes.hpp) has the quad's four lanes interpolated and shaded in one call
//     (shade_quad_lanes), with the same values in every lane;
//   * on a multisampled framebuffer (Framebuffer::multisampled, chosen once per tile task, so
//     the single-sample path's code is the same as without it): coverage per sample
//     (multisample.hpp: the same edge functions and fill rule at each snapped sample position),
//     over the triangle's bounds widened by one pixel; by default a pixel is shaded ONCE, at its
//     centre (GL 4.6 §14.3.1's default without `centroid` or `sample` qualifiers: the varyings,
//     gl_FragCoord and helper lanes exactly as single-sample), or at its centroid (the
//     shader's Interpolation::centroid), when any of its samples is covered and (with early
//     tests) passed; or, shaded per sample (shader.hpp, "Multisample shading"; RenderState::
//     min_sample_shading), once per covered sample at that sample; each covered sample's depth
//     is the depth plane at the sample position (§14.6.6), tested and written per sample,
//     stencil per sample; the shader's colour goes to every covered sample that passed and that
//     its gl_SampleMask and alpha-to-coverage keep (§17.3.1). gl_FragDepth, when written, is the
//     depth of every sample the invocation writes.
// Does NOT:
//   * decide what a test or a write does (fragment_ops.hpp), nor which triangles reach the
//     tile (primitive.hpp, bin.hpp);
//   * share anything between tiles: each tile is one task with its own quad, so the tiles of
//     a batch can run on any threads in any order.
//
// Limits: barycentrics are E_i · (1 / 2A) in double and varyings are rounded once to float
// (interpolation.hpp): within an ulp or two of the exact quotients, the same on every platform.
// Helper lanes are extrapolated outside the triangle; their depth is clamped to [0, 1] like
// every sample's.
#include "baryviz/pipeline/bin.hpp"
#include "baryviz/pipeline/fragment_ops.hpp"
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/pipeline/interpolation.hpp"
#include "baryviz/pipeline/instruction_set.hpp"
#include "baryviz/pipeline/lane_interpolation.hpp"
#include "baryviz/pipeline/multisample.hpp"
#include "baryviz/pipeline/raster.hpp"
#include "baryviz/pipeline/render_state.hpp"
#include "baryviz/pipeline/setup.hpp"
#include "baryviz/pipeline/shader.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cstring>
#include <span>
#include <utility>

namespace baryviz::detail {

// --- The 2×2 quad ------------------------------------------------------------------------------
// Lane i of the quad whose lane 0 is pixel (x, y), x and y even, is pixel
// (x + lane_dx(i), y + lane_dy(i)): 0 = (x, y), 1 = (x+1, y), 2 = (x, y+1), 3 = (x+1, y+1)
// (shader.hpp, Fragment::quad). A lane mask has bit i for lane i.
inline constexpr int kQuadLanes = 4;
constexpr int lane_dx(int lane) { return lane & 1; }
constexpr int lane_dy(int lane) { return lane >> 1; }
constexpr unsigned lane_bit(int lane) { return 1u << lane; }
inline constexpr unsigned kAllLanes = 0xFu;                         // lanes 0-3
inline constexpr unsigned kLeftColumnLanes = lane_bit(0) | lane_bit(2);   // 0b0101: x
inline constexpr unsigned kRightColumnLanes = lane_bit(1) | lane_bit(3);  // 0b1010: x + 1
inline constexpr unsigned kBottomRowLanes = lane_bit(0) | lane_bit(1);    // 0b0011: y
inline constexpr unsigned kTopRowLanes = lane_bit(2) | lane_bit(3);       // 0b1100: y + 1
static_assert(kAllLanes == (1u << kQuadLanes) - 1u && kLeftColumnLanes == 5u && kRightColumnLanes == 10u &&
              kBottomRowLanes == 3u && kTopRowLanes == 12u);
// The even coordinate of the quad holding pixel coordinate v (also for negative v).
constexpr int quad_origin(int v) { return v & ~1; }

// A triangle whose tile-clipped bounding box is at most this many pixels on both sides takes
// the direct path: testing each of its few quads (at most 5 × 5, from an odd start) is cheaper
// than solving two row spans, with up to three 64-bit divisions each, per row of quads. The
// value is the one a3c7d18 introduced the path with; either path gives the same pixels.
inline constexpr int kSmallTriangleMaxSide = 8;

// Window depth at a sample from its screen-space barycentrics, clamped to [0, 1].
template <class V>
float sample_depth(const SetupTriangle<V>& t, double lambda1, double lambda2) {
    return std::clamp(evaluate(t.z, lambda1, lambda2), 0.0f, 1.0f);
}

// The single-sample path's call of the fragment shader: always inlined, and flattened (the
// shader inlined into it, with everything it calls). See shade_quad for why.
template <class FS, class V, class Color>
[[gnu::always_inline, gnu::flatten]] inline FragmentResult run_fragment_shader_inlined(const FS& fs, const Fragment<V>& f,
                                                                                      Color& color, float& frag_depth) {
    return run_fragment_shader(fs, f, color, frag_depth);
}

// Whether shade_quad_as<false> shades FS's quads lane-parallel (fragment_lanes.hpp, "Where the lane
// path runs"): the shader opts in, has one colour output and writes neither depth nor a sample
// mask, and does not ask for early_fragment_tests (whose discards keep their updates).
template <class FS>
constexpr bool lane_path_applies() {
    return fragment_shader_lane_parallel<FS>() && !fragment_shader_writes_depth<FS>() && !fragment_shader_has_outputs<FS>() &&
           !fragment_shader_writes_sample_mask<FS>() && !fragment_shader_early_fragment_tests<FS>();
}

// shade_quad_as's default path for a lane-parallel shader: the same steps, four lanes at a time --
// window barycentrics and depth of the four lanes (lane_interpolation.hpp), the early depth test
// of each covered lane, the varyings of all four, ONE call of the shader's lane operator(), then
// the writes of the lanes it kept that are covered and passed. Every value a lane computes is the
// one the scalar path computes for that pixel (lane_interpolation.hpp; test_lane_shading.cpp).
template <class V, class FS>
[[gnu::always_inline]] inline void shade_quad_lanes(const SetupTriangle<V>& t, int x, int y, unsigned mask, FragmentOps& ops,
                                                    const FS& fs) {
    const QuadScreen screen = quad_screen(t, x, y);
    unsigned passed = mask;
    if (ops.depth_test_enabled()) {
        passed = 0;
        for (int lane = 0; lane < kQuadLanes; ++lane) {
            if (!(mask & lane_bit(lane))) continue;
            const FragmentSite site{x + lane_dx(lane), y + lane_dy(lane), screen.z[lane], t.edges.counter_clockwise};
            if (ops.early_depth_test(site)) passed |= lane_bit(lane);
        }
        if (passed == 0) return;
    }
    FragmentLanes<V> f;
    interpolate_quad(t, x, y, passed, screen, f);
    LaneVec4 color{0.0f, 0.0f, 0.0f, 0.0f};
    const unsigned kept = fs(std::as_const(f), color) & passed;
    for (int lane = 0; lane < kQuadLanes; ++lane) {
        if (!(kept & lane_bit(lane))) continue;
        ops.write_default({x + lane_dx(lane), y + lane_dy(lane), screen.z[lane], t.edges.counter_clockwise}, color.lane(lane));
    }
}

// Shades the covered lanes (bits of `mask`) of the quad whose lane 0 is pixel (x, y).
//
// With early tests (the default), the tests come first and need only the window depth, so a
// quad whose covered lanes all fail them ends before anything is interpolated (an occluded quad
// costs a few multiplications per lane, not a full interpolation). Nothing is written between
// those tests and the writes at the end but their own failure updates, of other pixels, so
// testing once is the same as testing just before the write. With late tests every covered
// lane is shaded and then tested.
//
// `General`: the stencil test is on or the tests run late (FragmentOps::general). The other
// instance, the default path, compiles none of that code, and the choice is made once per
// triangle (rasterize_tile), not per quad. What the default path's instructions depend on
// (callgrind, phong icosphere:2 at 1024², 1 thread; the total: fragment_ops.hpp, "Cost at the
// defaults"): one instance with both paths, their stencil and late-test branches never taken,
// +1.5%; without always_inline GCC stops inlining the phong shader, +3.1%; telling early tests
// from timing() instead of the depth test (FragmentOps::depth_test_enabled) keeps GCC from
// unrolling the four lanes' early depth tests, +0.7%; gl_FragDepth's variable set from
// frag_coord.z for a shader that does not write it keeps that value in a register across the
// shader, +0.1%; the facing held in a variable instead of read where it is used is spilled,
// +0.05% (vertex-flat +0.07%); the general-path test per quad instead of per triangle, +0.05%.
template <bool General, class V, class FS>
[[gnu::always_inline]] inline void shade_quad_as(const SetupTriangle<V>& t, int x, int y, unsigned mask, FragmentOps& ops,
                                                 const FS& fs, std::array<Fragment<V>, kQuadLanes>& quad) {
    if constexpr (!General && lane_path_applies<FS>()) {
        shade_quad_lanes(t, x, y, mask, ops, fs);
        return;
    }
    constexpr bool derivatives = fragment_shader_uses_derivatives<FS>();
    // Off the general path the tests run early exactly when the depth test is on (timing() is
    // early then, none when it is off).
    const bool early = General ? ops.timing() == TestTiming::early : ops.depth_test_enabled();
    const bool late = General && ops.timing() == TestTiming::late;
    // The facing: on the default path read where it is used (see above), on the general path
    // held (read again at each use, it cost that path's shade_quad 0.7% to 1.2%, measured).
    const bool facing = t.edges.counter_clockwise;
    const auto front = [&] { return General ? facing : t.edges.counter_clockwise; };
    // 1. Early fragment tests, on the covered lanes.
    std::array<float, kQuadLanes> depth{};
    unsigned passed = mask;
    if (early) {
        passed = 0;
        for (int lane = 0; lane < kQuadLanes; ++lane) {
            if (!(mask & lane_bit(lane))) continue;
            const int px = x + lane_dx(lane), py = y + lane_dy(lane);
            const auto e = edge_values_at_pixel(t.edges, px, py);
            // The same products as barycentrics_from_edges' screen-space λ_1, λ_2.
            depth[lane] = sample_depth(t, static_cast<double>(e[1]) * t.inv_twice_area,
                                       static_cast<double>(e[2]) * t.inv_twice_area);
            const FragmentSite site{px, py, depth[lane], front()};
            if (General ? ops.tests(site) : ops.early_depth_test(site)) passed |= lane_bit(lane);
        }
        if (passed == 0) return;
    }
    // 2. Interpolation -- barycentrics, varyings, built-ins -- of every lane when the shader
    //    takes derivatives, else of the lanes it runs on. (Written out here, not in a function
    //    of its own: GCC does not inline one, and it costs 2.5% of a phong frame's instructions.)
    constexpr std::size_t ns = smooth_count_v<V>;
    constexpr std::size_t nn = float_count_v<typename V::NoPerspective>;
    for (int lane = 0; lane < kQuadLanes; ++lane) {
        if (!derivatives && !(passed & lane_bit(lane))) continue;
        const bool covered = (mask & lane_bit(lane)) != 0;
        const int px = x + lane_dx(lane), py = y + lane_dy(lane);
        const SampleBarycentrics b = barycentrics_from_edges(edge_values_at_pixel(t.edges, px, py), t.inv_twice_area, t.inv_w);
        Fragment<V>& f = quad[lane];
        if constexpr (ns > 0) {
            std::array<float, ns> values;
            interpolate_attributes(t.attributes, b.perspective[1], b.perspective[2], values.data(), 0, ns);
            std::memcpy(&f.smooth, values.data(), sizeof(values));
        }
        if constexpr (nn > 0) {
            std::array<float, nn> values;
            interpolate_attributes(t.attributes, b.screen[1], b.screen[2], values.data(), ns, nn);
            std::memcpy(&f.noperspective, values.data(), sizeof(values));
        }
        f.flat = t.flat;
        f.barycentric = glm::vec3(b.perspective[0], b.perspective[1], b.perspective[2]);
        f.barycentric_noperspective = glm::vec3(b.screen[0], b.screen[1], b.screen[2]);
        // A covered lane's depth is the one the early tests used; any other lane's is computed here.
        const float z = (covered && early) ? depth[lane] : sample_depth(t, b.screen[1], b.screen[2]);
        f.frag_coord = glm::vec4(static_cast<float>(px) + 0.5f, static_cast<float>(py) + 0.5f, z,
                                 static_cast<float>(b.inv_w));
        f.front_facing = front();
        f.helper = !covered;
        f.primitive_id = t.primitive_id;
        f.lane = lane;
        f.quad = quad.data();
    }
    // 3. The shader, and 4. the tests (when late) and the writes of the fragments it kept. With
    //    late tests `passed` is `mask`.
    for (int lane = 0; lane < kQuadLanes; ++lane) {
        if (!(passed & lane_bit(lane))) continue;
        const Fragment<V>& f = quad[lane];
        fragment_color_t<FS> color = initial_fragment_color<FS>();
        // gl_FragDepth, starting as gl_FragCoord.z; it counts only with late tests.
        float frag_depth = fragment_shader_writes_depth<FS>() ? f.frag_coord.z : 0.0f;
        const FragmentResult verdict = run_fragment_shader_inlined(fs, f, color, frag_depth);
        const int px = x + lane_dx(lane), py = y + lane_dy(lane);
        if constexpr (General) {
            if (verdict == FragmentResult::discard) {
                // layout(early_fragment_tests): the tests' updates stay (GL 4.6 §15.2.4).
                if (fragment_shader_early_fragment_tests<FS>() && early) ops.write_depth_stencil({px, py, f.frag_coord.z, front()});
                continue;
            }
            if (late) {
                const float z = fragment_shader_writes_depth<FS>() ? clamp_frag_depth(frag_depth) : f.frag_coord.z;
                if (!ops.tests({px, py, z, front()})) continue;
                ops.write({px, py, z, front()}, color);
                ops.stencil_pass_update({px, py, z, front()});
            } else {
                ops.write({px, py, f.frag_coord.z, front()}, color);
                ops.stencil_pass_update({px, py, f.frag_coord.z, front()});
            }
        } else {
            if (verdict == FragmentResult::discard) continue;
            ops.write_default({px, py, f.frag_coord.z, front()}, color);
        }
    }
}

// One quad, out of line (one call per covered quad from rasterize_in_tile's coverage loops).
// `flatten` (with run_fragment_shader_inlined; either alone was not enough): everything it
// calls is inlined, the fragment shader above all. GCC inlined the shader into the two
// shade_quad instances by its own choice while they were its only callers; the multisample
// path's call, a third, made it keep the shader out of line everywhere (phong icosphere:2 at
// 1024², 1 thread: 1,821,930,070 Ir against 1,785,401,865, +2.0%, measured). Before, every
// callee of shade_quad but sqrtf and the cold blend_rgba was inlined already; now blend_rgba is
// too (cold). Measured with both: phong 1,783,047,621 Ir (-0.13%), vertex-flat icosphere:7 at
// 1280×720 3,478,323,934 (-0.12% against 3,482,616,350).
template <bool General, class V, class FS>
[[gnu::noinline, gnu::flatten]] void shade_quad(const SetupTriangle<V>& t, int x, int y, unsigned mask, FragmentOps& ops, const FS& fs,
                                  std::array<Fragment<V>, kQuadLanes>& quad) {
    shade_quad_as<General>(t, x, y, mask, ops, fs, quad);
}

#if defined(BARYVIZ_AVX2_RASTER_BUILD)
// shade_quad<false> built for AVX2 (instruction_set.hpp): the same function, compiled for that
// target. The default path only: the general one (stencil, late tests) keeps its baseline
// shade_quad in the AVX2 build too, since a second build of it would add compile time to every
// draw() instance for a path no measured scene takes.
template <class V, class FS>
[[gnu::noinline, gnu::flatten, gnu::target("avx2")]] void shade_quad_avx2(const SetupTriangle<V>& t, int x, int y, unsigned mask,
                                                                      FragmentOps& ops, const FS& fs,
                                                                      std::array<Fragment<V>, kQuadLanes>& quad) {
    shade_quad_as<false>(t, x, y, mask, ops, fs, quad);
}
#endif

// shade_quad of the raster stage's build: `Avx2` for the AVX2 build (its default path), else the
// baseline one.
template <bool General, bool Avx2, class V, class FS>
[[gnu::always_inline]] inline void shade_quad_of_build(const SetupTriangle<V>& t, int x, int y, unsigned mask, FragmentOps& ops,
                                                       const FS& fs, std::array<Fragment<V>, kQuadLanes>& quad) {
#if defined(BARYVIZ_AVX2_RASTER_BUILD)
    if constexpr (Avx2 && !General) {
        shade_quad_avx2(t, x, y, mask, ops, fs, quad);
        return;
    }
#endif
    shade_quad<General>(t, x, y, mask, ops, fs, quad);
}

// Coverage of the quad whose lane 0 is pixel (x, y), restricted to `r`: a lane mask.
inline unsigned quad_coverage(const TriangleEdges& t, int x, int y, const PixelRect& r) {
    const std::int64_t px = std::int64_t{x} << t.subpixel_bits, py = std::int64_t{y} << t.subpixel_bits;
    const std::int64_t one = std::int64_t{1} << t.subpixel_bits;
    unsigned mask = kAllLanes;
    for (const EdgeFunction& e : t.edge) {
        const std::int64_t e0 = e.at(px, py) + e.bias, dx = e.a * one, dy = e.b * one;
        mask &= (e0 >= 0 ? lane_bit(0) : 0u) | (e0 + dx >= 0 ? lane_bit(1) : 0u) | (e0 + dy >= 0 ? lane_bit(2) : 0u) |
                (e0 + dx + dy >= 0 ? lane_bit(3) : 0u);
    }
    if (x < r.x0) mask &= ~kLeftColumnLanes;
    if (x + 1 >= r.x1) mask &= ~kRightColumnLanes;
    if (y < r.y0) mask &= ~kBottomRowLanes;
    if (y + 1 >= r.y1) mask &= ~kTopRowLanes;
    return mask;
}

// Coverage of the quad whose lane 0 is pixel (x, y) from the exact spans of its two rows.
inline unsigned quad_coverage_from_spans(const Span& lower, const Span& upper, int x) {
    unsigned mask = 0;
    if (x >= lower.x0 && x < lower.x1) mask |= lane_bit(0);
    if (x + 1 >= lower.x0 && x + 1 < lower.x1) mask |= lane_bit(1);
    if (x >= upper.x0 && x < upper.x1) mask |= lane_bit(2);
    if (x + 1 >= upper.x0 && x + 1 < upper.x1) mask |= lane_bit(3);
    return mask;
}

// Rasterizes one triangle inside one tile: rows bottom to top, quads left to right. Small
// triangles test each quad of their bounding box directly; larger ones solve each row's span
// (raster.hpp). Both are the same exact integer test, so they cover the same pixels. A tiny
// triangle's quads come from setup (bin.hpp, tiny_quad_masks); in a full tile (`bin_entry` has
// bin.hpp's kBinFullTile: every centre of r covered) each quad's lanes are those in r, which is
// what either test gives there, in the same order. `General`: as for shade_quad_as,
// FragmentOps::general() of `ops`; `Avx2`: in the raster stage's AVX2 build.
template <bool General, bool Avx2, class V, class FS>
void rasterize_in_tile(const SetupTriangle<V>& t, const PixelRect& tile, std::uint32_t bin_entry, FragmentOps& ops,
                       const FS& fs, std::array<Fragment<V>, kQuadLanes>& quad) {
    if (t.quad_masks != 0) {
        // A tiny triangle (bin.hpp, tiny_quad_masks): its quads' lanes, found by setup, in the
        // order of the loops below; its bounds are r (they lie in this tile, its only one).
        const int x0 = quad_origin(t.edges.bounds.x0), y0 = quad_origin(t.edges.bounds.y0);
        for (int k = 0; k < 4; ++k) {
            const unsigned mask = (t.quad_masks >> (4 * k)) & kAllLanes;
            const int x = x0 + 2 * (k & 1), y = y0 + 2 * (k >> 1);
            if (mask != 0) shade_quad_of_build<General, Avx2>(t, x, y, mask, ops, fs, quad);
        }
        return;
    }
    const PixelRect r = intersect(t.edges.bounds, tile);
    if (r.empty()) return;
    if (bin_entry & kBinFullTile) {
        for (int y = quad_origin(r.y0); y < r.y1; y += 2) {
            const unsigned rows = (y >= r.y0 ? kBottomRowLanes : 0u) | (y + 1 < r.y1 ? kTopRowLanes : 0u);
            for (int x = quad_origin(r.x0); x < r.x1; x += 2) {
                const unsigned mask = rows & ((x >= r.x0 ? kLeftColumnLanes : 0u) | (x + 1 < r.x1 ? kRightColumnLanes : 0u));
                shade_quad_of_build<General, Avx2>(t, x, y, mask, ops, fs, quad);
            }
        }
        return;
    }
    if ((r.x1 - r.x0) <= kSmallTriangleMaxSide && (r.y1 - r.y0) <= kSmallTriangleMaxSide) {
        for (int y = quad_origin(r.y0); y < r.y1; y += 2) {
            for (int x = quad_origin(r.x0); x < r.x1; x += 2) {
                const unsigned mask = quad_coverage(t.edges, x, y, r);
                if (mask != 0) shade_quad_of_build<General, Avx2>(t, x, y, mask, ops, fs, quad);
            }
        }
        return;
    }
    constexpr Span kNoSpan{0, 0};
    for (int y = quad_origin(r.y0); y < r.y1; y += 2) {
        const Span lower = y >= r.y0 ? row_span(t.edges, y, r.x0, r.x1) : kNoSpan;
        const Span upper = y + 1 < r.y1 ? row_span(t.edges, y + 1, r.x0, r.x1) : kNoSpan;
        const bool lower_empty = lower.x0 >= lower.x1, upper_empty = upper.x0 >= upper.x1;
        if (lower_empty && upper_empty) continue;
        // The quads spanning the union of the two rows' spans (an empty span takes no part).
        const int start = quad_origin(std::min(lower_empty ? INT_MAX : lower.x0, upper_empty ? INT_MAX : upper.x0));
        const int end = std::max(lower_empty ? INT_MIN : lower.x1, upper_empty ? INT_MIN : upper.x1);
        for (int x = start; x < end; x += 2) {
            const unsigned mask = quad_coverage_from_spans(lower, upper, x);
            if (mask != 0) shade_quad_of_build<General, Avx2>(t, x, y, mask, ops, fs, quad);
        }
    }
}

// --- The multisample path ------------------------------------------------------------------------

// What a multisampled draw decides once (rasterize_tile_multisample): the sample offsets, whether
// the shader runs per sample (its traits or RenderState::min_sample_shading), alpha-to-coverage.
struct MultisampleShading {
    SampleOffsets so;
    std::uint32_t all = 1;       // every sample of a pixel: (1 << count) - 1
    bool per_sample = false;
    bool alpha_to_coverage = false;
    int subpixel_bits = 8;
};

// The alpha-to-coverage mask of alpha `a` at `count` samples (render_state.hpp,
// RenderState::alpha_to_coverage): bit s when a > s / count (exact in float for 1, 2, 4, 8, 16).
inline std::uint32_t alpha_to_coverage_mask(float a, int count) {
    std::uint32_t mask = 0;
    for (int s = 0; s < count; ++s) {
        if (a > static_cast<float>(s) / static_cast<float>(count)) mask |= 1u << s;
    }
    return mask;
}

// The sample whose position `centroid` interpolation uses for a lane covering `cover` (not all
// samples, not none): the covered sample of lowest index (shader.hpp, Interpolation).
inline int centroid_sample(std::uint32_t cover) { return __builtin_ctz(cover); }

// Fills lane `lane` of a quad at pixel (px, py): barycentrics and varyings from edge values `e`,
// gl_FragCoord = (fx, fy, z, 1/w).
template <class V>
void fill_multisample_fragment(const SetupTriangle<V>& t, const std::array<std::int64_t, 3>& e, float fx, float fy,
                               float z, Fragment<V>& f) {
    constexpr std::size_t ns = smooth_count_v<V>;
    constexpr std::size_t nn = float_count_v<typename V::NoPerspective>;
    const SampleBarycentrics b = barycentrics_from_edges(e, t.inv_twice_area, t.inv_w);
    if constexpr (ns > 0) {
        std::array<float, ns> values;
        interpolate_attributes(t.attributes, b.perspective[1], b.perspective[2], values.data(), 0, ns);
        std::memcpy(&f.smooth, values.data(), sizeof(values));
    }
    if constexpr (nn > 0) {
        std::array<float, nn> values;
        interpolate_attributes(t.attributes, b.screen[1], b.screen[2], values.data(), ns, nn);
        std::memcpy(&f.noperspective, values.data(), sizeof(values));
    }
    f.flat = t.flat;
    f.barycentric = glm::vec3(b.perspective[0], b.perspective[1], b.perspective[2]);
    f.barycentric_noperspective = glm::vec3(b.screen[0], b.screen[1], b.screen[2]);
    f.frag_coord = glm::vec4(fx, fy, z < 0.0f ? sample_depth(t, b.screen[1], b.screen[2]) : z, static_cast<float>(b.inv_w));
    f.front_facing = t.edges.counter_clockwise;
    f.primitive_id = t.primitive_id;
}

// Shades the quad whose lane 0 is pixel (x, y) on a multisampled framebuffer: cover[lane] holds
// the covered samples of each lane (bit s: sample s). The steps are shade_quad_as's, per sample:
// early tests on each covered sample's own depth; then, shaded per pixel, the shader once per
// lane with a sample that passed (or, with late tests, with any covered sample), at the centre or
// the centroid, its colour for every such sample; shaded per sample (ms.per_sample), once per
// sample s with a lane that passed, the four lanes at sample s; then the sample mask and
// alpha-to-coverage, the tests (late) and writes of the samples.
// Cold: optimized for size and never inlined, so the multisample instances weigh as little as
// possible in GCC's inlining of the single-sample ones.
template <class V, class FS>
[[gnu::noinline, gnu::cold]] void shade_quad_multisample(const SetupTriangle<V>& t, int x, int y,
                                              const std::array<std::uint32_t, kQuadLanes>& cover, FragmentOps& ops,
                                              const FS& fs, std::array<Fragment<V>, kQuadLanes>& quad,
                                              const MultisampleShading& ms) {
    constexpr bool derivatives = fragment_shader_uses_derivatives<FS>();
    constexpr Interpolation where = fragment_shader_interpolation<FS>();
    const SampleOffsets& so = ms.so;
    const bool early = ops.timing() == TestTiming::early;
    const bool late = ops.timing() == TestTiming::late;
    const bool facing = t.edges.counter_clockwise;
    // Each covered sample's depth: the depth plane at its position (§14.6.6).
    std::array<std::array<float, kMaxSamples>, kQuadLanes> z{};
    std::array<std::uint32_t, kQuadLanes> passed = cover;
    unsigned shaded = 0;
    std::uint32_t any_passed = 0;
    for (int lane = 0; lane < kQuadLanes; ++lane) {
        if (cover[lane] == 0) continue;
        const int px = x + lane_dx(lane), py = y + lane_dy(lane);
        for (int s = 0; s < so.count; ++s) {
            if (!(cover[lane] & (1u << s))) continue;
            const auto e = edge_values_at_sample(t.edges, px, py, so, s);
            z[lane][s] = sample_depth(t, static_cast<double>(e[1]) * t.inv_twice_area,
                                      static_cast<double>(e[2]) * t.inv_twice_area);
            if (early && !ops.sample_tests({px, py, s, z[lane][s], facing})) passed[lane] &= ~(1u << s);
        }
        if (passed[lane] != 0) shaded |= lane_bit(lane);
        any_passed |= passed[lane];
    }
    if (shaded == 0) return;
    // The tests (when late) and writes of lane `lane`'s samples in `write`, with the shader's
    // verdict, colour and depth.
    const auto finish = [&](int lane, std::uint32_t write, FragmentResult verdict, const fragment_color_t<FS>& color,
                            float frag_depth, std::uint32_t sample_mask) {
        const int px = x + lane_dx(lane), py = y + lane_dy(lane);
        std::uint32_t keep = write;
        if constexpr (fragment_shader_writes_sample_mask<FS>()) keep &= sample_mask;
        if (ms.alpha_to_coverage) keep &= alpha_to_coverage_mask(coverage_alpha(color), so.count);
        for (int s = 0; s < so.count; ++s) {
            if (!(write & (1u << s))) continue;
            if (verdict == FragmentResult::discard || !(keep & (1u << s))) {
                // layout(early_fragment_tests): the tests' updates stay (GL 4.6 §15.2.4).
                if (fragment_shader_early_fragment_tests<FS>() && early) {
                    ops.sample_write_depth_stencil({px, py, s, z[lane][s], facing});
                }
                continue;
            }
            SampleSite site{px, py, s, z[lane][s], facing};
            if (late) {
                if (fragment_shader_writes_depth<FS>()) site.z = clamp_frag_depth(frag_depth);
                if (!ops.sample_tests(site)) continue;
            }
            ops.sample_write(site, color);
            ops.sample_stencil_pass_update(site);
        }
    };
    // One pass per pixel, or one per sample that any lane passed (in sample order), each a quad
    // invocation: the lanes filled, then the shader on the lanes that run.
    const int passes = ms.per_sample ? so.count : 1;
    const float unit = 1.0f / static_cast<float>(std::int64_t{1} << ms.subpixel_bits);
    for (int pass = 0; pass < passes; ++pass) {
        const std::uint32_t bit = 1u << pass;
        if (ms.per_sample && !(any_passed & bit)) continue;
        // Per sample: the sample's position in the pixel, its snapped offset from the centre + 1/2.
        const glm::vec2 pos = ms.per_sample ? glm::vec2(0.5f + static_cast<float>(so.dx[pass]) * unit,
                                                        0.5f + static_cast<float>(so.dy[pass]) * unit)
                                            : glm::vec2(0.5f, 0.5f);
        // The samples each lane's invocation writes in this pass.
        std::array<std::uint32_t, kQuadLanes> runs{};
        for (int lane = 0; lane < kQuadLanes; ++lane) runs[lane] = ms.per_sample ? (passed[lane] & bit) : passed[lane];
        for (int lane = 0; lane < kQuadLanes; ++lane) {
            if (!derivatives && runs[lane] == 0) continue;
            const int px = x + lane_dx(lane), py = y + lane_dy(lane);
            Fragment<V>& f = quad[lane];
            if (ms.per_sample) {
                const bool covered = (cover[lane] & bit) != 0;
                fill_multisample_fragment(t, edge_values_at_sample(t.edges, px, py, so, pass), static_cast<float>(px) + pos.x,
                                          static_cast<float>(py) + pos.y, covered ? z[lane][pass] : -1.0f, f);
                f.helper = !covered;
                f.sample_mask_in = cover[lane] & bit;
                f.sample_id = pass;
            } else {
                const bool at_centroid = where == Interpolation::centroid && cover[lane] != 0 && cover[lane] != ms.all;
                const auto e = at_centroid ? edge_values_at_sample(t.edges, px, py, so, centroid_sample(cover[lane]))
                                           : edge_values_at_pixel(t.edges, px, py);
                fill_multisample_fragment(t, e, static_cast<float>(px) + 0.5f, static_cast<float>(py) + 0.5f, -1.0f, f);
                if (at_centroid) {
                    // gl_FragCoord stays at the centre.
                    const auto c = edge_values_at_pixel(t.edges, px, py);
                    f.frag_coord.z = sample_depth(t, static_cast<double>(c[1]) * t.inv_twice_area,
                                                  static_cast<double>(c[2]) * t.inv_twice_area);
                    f.frag_coord.w = static_cast<float>(barycentrics_from_edges(c, t.inv_twice_area, t.inv_w).inv_w);
                }
                f.helper = cover[lane] == 0;
                f.sample_mask_in = cover[lane];
                f.sample_id = 0;
            }
            f.sample_position = pos;
            f.lane = lane;
            f.quad = quad.data();
        }
        for (int lane = 0; lane < kQuadLanes; ++lane) {
            if (runs[lane] == 0) continue;
            const Fragment<V>& f = quad[lane];
            fragment_color_t<FS> color = initial_fragment_color<FS>();
            float frag_depth = fragment_shader_writes_depth<FS>() ? f.frag_coord.z : 0.0f;
            std::uint32_t sample_mask = ~0u;
            // ONE call site of the shader in this function (the per-pixel and per-sample
            // invocations share this loop), and for a shader that does not write gl_SampleMask the
            // same run_fragment_shader instance as the single-sample path's, written here: a second
            // call site, a wrapper (inline or not) or the five-parameter instance made GCC keep the
            // phong shader out of line in the single-sample shade_quad, flatten or not (phong
            // icosphere:2 at 1024², 1 thread: 1,778,626,379 -> 1,816,380,825 Ir, +2.1%, measured);
            // as written: 1,778,628,925 Ir (+0.0001% against 8eb7a03's tree), PNG byte-identical.
            FragmentResult verdict;
            if constexpr (fragment_shader_writes_sample_mask<FS>()) {
                verdict = run_fragment_shader(fs, f, color, frag_depth, sample_mask);
            } else {
                verdict = run_fragment_shader(fs, f, color, frag_depth);
            }
            // Per sample, alpha-to-coverage and the written mask count for this sample alone
            // (runs[lane] is its bit).
            finish(lane, runs[lane], verdict, color, frag_depth, sample_mask);
        }
    }
}

// Rasterizes one triangle inside one tile of a multisampled framebuffer: every quad of its
// bounds widened by a pixel (sample_bounds), each lane's samples tested (sample_coverage).
template <class V, class FS>
void rasterize_in_tile_multisample(const SetupTriangle<V>& t, const PixelRect& tile, FragmentOps& ops, const FS& fs,
                                   std::array<Fragment<V>, kQuadLanes>& quad, const MultisampleShading& ms) {
    const SampleOffsets& so = ms.so;
    const PixelRect r = intersect(sample_bounds(t.edges.bounds), tile);
    if (r.empty()) return;
    for (int y = quad_origin(r.y0); y < r.y1; y += 2) {
        for (int x = quad_origin(r.x0); x < r.x1; x += 2) {
            std::array<std::uint32_t, kQuadLanes> cover{};
            std::uint32_t any = 0;
            for (int lane = 0; lane < kQuadLanes; ++lane) {
                const int px = x + lane_dx(lane), py = y + lane_dy(lane);
                if (px < r.x0 || px >= r.x1 || py < r.y0 || py >= r.y1) continue;
                cover[lane] = sample_coverage(t.edges, px, py, so);
                any |= cover[lane];
            }
            if (any != 0) shade_quad_multisample(t, x, y, cover, ops, fs, quad, ms);
        }
    }
}

// The raster stage of one tile of a multisampled framebuffer for one batch.
template <class V, class FS>
[[gnu::noinline, gnu::cold]] void rasterize_tile_multisample(const PixelRect& tile, int tile_index, std::span<const ChunkScratch> batch,
                                                  Framebuffer& fb, const RenderState& state, const FS& fragment_shader) {
    FragmentOps ops(fb, state, ShaderTestTraits{fragment_shader_writes_depth<FS>(), fragment_shader_early_fragment_tests<FS>()});
    MultisampleShading ms;
    ms.so = sample_offsets(fb.sample_pattern(), state.subpixel_bits);
    ms.all = (ms.so.count >= 32 ? 0u : (1u << ms.so.count)) - 1u;
    ms.per_sample = fragment_shader_per_sample<FS>() || min_sample_shading_per_sample(state.min_sample_shading, ms.so.count);
    ms.alpha_to_coverage = state.alpha_to_coverage;
    ms.subpixel_bits = state.subpixel_bits;
    std::array<Fragment<V>, kQuadLanes> quad{};
    for_each_binned_triangle<V>(batch, tile_index, [&](const SetupTriangle<V>& t) {
        rasterize_in_tile_multisample(t, tile, ops, fragment_shader, quad, ms);
    });
}

// A lane-parallel shader seen without its lane operator(): RenderState::lane_shading = false.
template <class FS>
struct ScalarShading {
    const FS& fs;
    static constexpr bool uses_derivatives = fragment_shader_uses_derivatives<FS>();
    template <class Fragment, class Color>
    FragmentResult operator()(const Fragment& f, Color& color) const {
        return fs(f, color);
    }
};

// The raster stage of one tile for one batch: its binned triangles in submission order.
// `Avx2`: the AVX2 build's (rasterize_tile_avx2).
template <class V, bool Avx2 = false, class FS>
void rasterize_tile(const TileGrid& grid, int tile_index, std::span<const ChunkScratch> batch, Framebuffer& fb,
                    const RenderState& state, const FS& fragment_shader) {
    const PixelRect tile = intersect(grid.tile(tile_index), grid.scissor);
    if (tile.empty()) return;
    if (fb.multisampled()) [[unlikely]] {
        rasterize_tile_multisample<V>(tile, tile_index, batch, fb, state, fragment_shader);
        return;
    }
    if constexpr (lane_path_applies<FS>()) {
        if (!state.lane_shading) {
            // (In the baseline build: a testing path, not worth a second build of the shader.)
            rasterize_tile<V, false>(grid, tile_index, batch, fb, state, ScalarShading<FS>{fragment_shader});
            return;
        }
    }
    FragmentOps ops(fb, state, ShaderTestTraits{fragment_shader_writes_depth<FS>(), fragment_shader_early_fragment_tests<FS>()});
    std::array<Fragment<V>, kQuadLanes> quad{};
    // The raster path is chosen per triangle, so no quad of the default path tests it.
    for_each_binned_triangle<V>(batch, tile_index, [&](const SetupTriangle<V>& t, std::uint32_t bin_entry) {
        if (ops.general()) [[unlikely]] {
            rasterize_in_tile<true, Avx2>(t, tile, bin_entry, ops, fragment_shader, quad);
        } else {
            rasterize_in_tile<false, Avx2>(t, tile, bin_entry, ops, fragment_shader, quad);
        }
    });
}

#if defined(BARYVIZ_AVX2_RASTER_BUILD)
// rasterize_tile built for AVX2 (instruction_set.hpp): `flatten` inlines what it calls into this
// one function -- the walk of the bins and the coverage loops -- and the default path's quads go
// to shade_quad_avx2, itself flattened: the tile's work is compiled for the target. (Flattening
// is for speed, not safety: a callee left out of line keeps its own, baseline, target, so no
// AVX2 code is reached on a CPU without it.) What is out of line on purpose
// (raster.cpp's row_span, color_target.cpp's conversions, the general path's shade_quad, the
// cold multisample path, RenderState::lane_shading = false) runs its baseline code.
template <class V, class FS>
[[gnu::target("avx2"), gnu::flatten]] void rasterize_tile_avx2(const TileGrid& grid, int tile_index,
                                                               std::span<const ChunkScratch> batch, Framebuffer& fb,
                                                               const RenderState& state, const FS& fragment_shader) {
    rasterize_tile<V, true>(grid, tile_index, batch, fb, state, fragment_shader);
}
#endif

}  // namespace baryviz::detail
