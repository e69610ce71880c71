#pragma once
// The primitive stage: from shaded vertices to binned, set-up triangles (Mesa llvmpipe's
// lp_setup; the Khronos CTS reference renderer's primitive assembly and clipping).
//
// Does, per triangle, in submission order within a chunk:
//   * assembly from the index buffer, and the geometry stage when there is one -- for a stage
//     that keeps positions (shader.hpp) with face culling on, only after the rejections that
//     depend on positions alone (rejected_by_position: culled, zero area, outside one plane);
//   * classification against the clip planes (outcodes), once per vertex of the buffer when the
//     geometry stage passes positions through (project_vertex, also run by the vertex stage);
//   * trivial rejection, and clipping of what crosses a plane (clipping.hpp), fanned back into
//     triangles;
//   * the viewport transform and snapping (fixed_point.hpp), integer edge setup (setup.hpp),
//     face culling, clipping of the bounds to the grid's scissor rectangle (viewport and
//     scissor test), the tiny-triangle test (bin.hpp: a triangle within 2 × 2 quads of one
//     tile that covers no pixel centre is dropped here), attribute planes, the polygon offset
//     of the depth plane;
//   * handing each surviving triangle to the binner (bin.hpp).
// Does NOT:
//   * run the vertex shader (draw.hpp's vertex stage);
//   * decide which pixels are covered, interpolate, shade or write (tile_raster.hpp,
//     fragment_ops.hpp).
//
// Limits: snapped positions are 32-bit (|x|, |y| <= kSnappedLimit), which the guard-band
// planes guarantee for every vertex that reaches setup; a NaN or infinite position makes its
// whole triangle draw nothing (GL leaves that undefined).
#include "baryviz/pipeline/bin.hpp"
#include "baryviz/pipeline/clipping.hpp"
#include "baryviz/pipeline/fixed_point.hpp"
#include "baryviz/pipeline/render_state.hpp"
#include "baryviz/pipeline/setup.hpp"
#include "baryviz/pipeline/shader.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>

namespace baryviz::detail {

// The smooth block's floats followed by the noperspective block's.
template <class V>
std::array<float, attribute_count_v<V>> pack_attributes(const V& v) {
    std::array<float, attribute_count_v<V>> out{};
    if constexpr (smooth_count_v<V> > 0) std::memcpy(out.data(), &v.smooth, smooth_count_v<V> * sizeof(float));
    if constexpr (float_count_v<typename V::NoPerspective> > 0) {
        std::memcpy(out.data() + smooth_count_v<V>, &v.noperspective,
                    float_count_v<typename V::NoPerspective> * sizeof(float));
    }
    return out;
}

template <class V>
struct PrimitiveContext {
    const RenderState& state;
    const ClipPlanes& planes;
    const TileGrid& grid;
    bool depth24 = false;  // the framebuffer's depth is depth24_stencil8 (polygon offset's r)
};

// A vertex classified against the clip planes and, when inside all of them, projected and
// snapped. Done once per vertex of the buffer when there is no geometry stage (a vertex is
// shared by about six triangles), else once per vertex of each assembled triangle.
// Only what setup reads is kept (20 bytes: this array is as long as the vertex buffer).
struct ProjectedVertex {
    unsigned outcode;  // bits 0-5: outside clip plane i (kAllClipPlanes); kNeedsClipping, kUnprojectable
    float z, inv_w;    // window depth and 1 / w_clip
    std::int32_t x, y;  // snapped; |x|, |y| <= kSnappedLimit < 2^31 inside the clip planes

    SnappedVertex snapped() const { return {x, y}; }
};
static_assert(kSnappedLimit < (std::int64_t{1} << 31));

// Outcode flags above the six plane bits, so that `outcode & kAllClipPlanes` stays the planes.
// kNeedsClipping: a vertex inside every plane but with w <= 0 (only the clip-space origin): it
// takes the clipping path, whose setup rejects it.
inline constexpr unsigned kNeedsClipping = 1u << kClipPlaneCount;
// kUnprojectable: no window position can be snapped (project_window_vertex): the triangle, or
// the piece of a clipped one, draws nothing.
inline constexpr unsigned kUnprojectable = 1u << (kClipPlaneCount + 1);
static_assert(kNeedsClipping == 1u << 6 && kUnprojectable == 1u << 7 &&
              (kAllClipPlanes & (kNeedsClipping | kUnprojectable)) == 0);

// A vertex is kUnprojectable when its window position is not finite (a NaN or infinite clip
// position; 1/w beyond float's range, w below about 2.9e-39) or lies beyond the snapped range
// (|x|, |y| > kSnappedLimit sub-pixel units). Inside the clip planes the guard band keeps a
// vertex within half that range, so the second case is only a vertex made by clipping whose
// clip-space position lost every significant bit to cancellation (a w of ~1e30 clipped to
// ~1e-7, say). What a GPU draws there is undefined; here the triangle draws nothing, and no
// infinity or NaN is snapped or stored as depth, and no edge function can overflow.
inline ProjectedVertex project_window_vertex(const WindowVertex& w, int subpixel_bits) {
    ProjectedVertex p{};
    if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z) || !std::isfinite(w.inv_w)) {
        p.outcode = kUnprojectable;
        return p;
    }
    // |v| <= kSnappedLimit / 2^bits exactly when |snap(v)| <= kSnappedLimit (both sides exact in double).
    const double limit = static_cast<double>(kSnappedLimit) / static_cast<double>(1 << subpixel_bits);
    if (!(std::fabs(static_cast<double>(w.x)) <= limit && std::fabs(static_cast<double>(w.y)) <= limit)) {
        p.outcode = kUnprojectable;
        return p;
    }
    p.z = w.z;
    p.inv_w = w.inv_w;
    p.x = static_cast<std::int32_t>(snap_to_subpixel(w.x, subpixel_bits));
    p.y = static_cast<std::int32_t>(snap_to_subpixel(w.y, subpixel_bits));
    return p;
}

inline ProjectedVertex project_vertex(const glm::vec4& clip, const ClipPlanes& planes, const RenderState& state) {
    ProjectedVertex p{};
    if (!std::isfinite(clip.x) || !std::isfinite(clip.y) || !std::isfinite(clip.z) || !std::isfinite(clip.w)) {
        p.outcode = kUnprojectable;
        return p;
    }
    p.outcode = outcode(planes, glm::dvec4(clip));
    if (p.outcode != 0) return p;
    if (!(clip.w > 0.0f)) {
        p.outcode = kNeedsClipping;
        return p;
    }
    return project_window_vertex(window_from_clip(clip, state.viewport), state.subpixel_bits);
}

// Bitwise equality (so -0 != +0 and NaN == the same NaN): the projection of equal bits is equal.
inline bool same_bits(const glm::vec4& a, const glm::vec4& b) { return std::memcmp(&a, &b, sizeof(glm::vec4)) == 0; }

// The polygon offset o = factor · DZ + r · units of a set-up triangle (GL 4.6 §14.6.5;
// RenderState::polygon_offset), added to its depth plane's base so that every sample's depth is
// z + o, rounded once to float and clamped to [0, 1] (tile_raster.hpp, sample_depth). In double,
// in this order:
//   * the slopes in window pixels from the snapped setup: z = z_0 + λ_1·(z_1 − z_0) +
//     λ_2·(z_2 − z_0) with λ_i = E_i / 2A, so ∂z/∂x = (A_1·(z_1 − z_0) + A_2·(z_2 − z_0)) ·
//     (2^bits / 2A), ∂z/∂y with the B_i; DZ = max(|∂z/∂x|, |∂z/∂y|);
//   * r = 2^(e − 23), e = ilogb(max(|z_0|, |z_1|, |z_2|)), at least −126 (also for all-zero depths)
//     -- on a depth24_stencil8 buffer r = 2^-23 instead, two steps of the 24-bit buffer (GL
//     leaves r "implementation-dependent" for fixed-point buffers; this is llvmpipe's, measured
//     by tests/gl/test_render_targets_vs_reference.cpp: its implied r is within 0.1% of 2^-23);
//   * o = factor · DZ + r · units.
// llvmpipe computes the same quantities in float from its own (unsnapped) setup, so a sloped
// triangle's offset may differ in the last bits; with factor = 0 on a triangle of constant depth
// both are exactly z + units · r.
inline double polygon_offset(const PolygonOffset& offset, const TriangleEdges& edges, double inv_twice_area,
                             const AttributePlane& z, float z0, float z1, float z2, bool depth24 = false) {
    const double per_pixel = static_cast<double>(std::int64_t{1} << edges.subpixel_bits) * inv_twice_area;
    const double dzdx = (static_cast<double>(edges.edge[1].a) * z.delta1 + static_cast<double>(edges.edge[2].a) * z.delta2) * per_pixel;
    const double dzdy = (static_cast<double>(edges.edge[1].b) * z.delta1 + static_cast<double>(edges.edge[2].b) * z.delta2) * per_pixel;
    const double dz = std::max(std::fabs(dzdx), std::fabs(dzdy));
    const float zmax = std::max({std::fabs(z0), std::fabs(z1), std::fabs(z2)});
    const int e = zmax > 0.0f ? std::max(std::ilogb(zmax), -126) : -126;
    const double r = depth24 ? 0x1p-23 : std::ldexp(1.0, e - 23);
    const double a = static_cast<double>(offset.factor) * dz, b = r * static_cast<double>(offset.units);
    return a + b;
}

// Setup, culling and binning of one triangle whose vertices are projected and snapped: the
// steps of setup_triangle (setup.hpp) one by one, each rejection as early as it can be made
// (zero area, the face, empty bounds; then a tiny triangle that covers no pixel centre: bin.hpp,
// tiny_quad_masks), the edges written straight into the stored triangle.
template <class V>
void setup_and_bin(const PrimitiveContext<V>& ctx, const std::array<const ProjectedVertex*, 3>& v,
                   const std::array<std::array<float, attribute_count_v<V>>, 3>& attributes,
                   const typename V::Flat& flat, std::uint32_t primitive_id, ChunkScratch& out) {
    const int bits = ctx.state.subpixel_bits;
    const std::array<SnappedVertex, 3> s = to_centre_grid({v[0]->snapped(), v[1]->snapped(), v[2]->snapped()}, bits);
    const std::int64_t twice_area = twice_signed_area(s);
    if (twice_area == 0) return;  // zero area after snapping
    const bool counter_clockwise = twice_area > 0;
    // Front faces are counter-clockwise (glFrontFace(GL_CCW)): back culling drops clockwise ones.
    if (ctx.state.cull == CullMode::back && !counter_clockwise) return;
    if (ctx.state.cull == CullMode::front && counter_clockwise) return;
    const PixelRect bounds = intersect(raster_bounds(centre_bounds(s, bits), ctx.grid), ctx.grid.scissor);
    if (bounds.empty()) return;

    std::uint32_t index;
    SetupTriangle<V>& t = store_triangle<V>(out, index);
    set_edge_functions(s, counter_clockwise, t.edges);
    t.edges.twice_area = counter_clockwise ? twice_area : -twice_area;
    t.edges.counter_clockwise = counter_clockwise;
    t.edges.bounds = bounds;
    t.edges.subpixel_bits = bits;
    const int tiny_tile = tiny_triangle_tile(ctx.grid, bounds);
    const bool tiny = tiny_tile >= 0;
    t.quad_masks = tiny ? tiny_quad_masks(t.edges, bounds) : 0;
    if (tiny && t.quad_masks == 0) {
        out.triangles.pop_back();
        ++out.bin_counts.tiny_empty;
        return;
    }
    t.inv_twice_area = 1.0 / static_cast<double>(t.edges.twice_area);
    for (int i = 0; i < 3; ++i) t.inv_w[i] = v[i]->inv_w;
    t.z = attribute_plane(v[0]->z, v[1]->z, v[2]->z);
    if (ctx.state.polygon_offset.fill) {
        t.z.base += polygon_offset(ctx.state.polygon_offset, t.edges, t.inv_twice_area, t.z, v[0]->z, v[1]->z, v[2]->z,
                                   ctx.depth24);
    }
    for (std::size_t k = 0; k < attribute_count_v<V>; ++k) {
        t.attributes[k] = attribute_plane(attributes[0][k], attributes[1][k], attributes[2][k]);
    }
    t.flat = flat;
    t.primitive_id = primitive_id;

    if (tiny) {
        bin_tiny_triangle(tiny_tile, index, out);
    } else {
        bin_triangle(ctx.grid, t.edges, index, out);
    }
}

// Clips one assembled (post-geometry-stage) triangle and hands the pieces to setup.
// `projected` holds its vertices' classification when the vertex stage computed it already.
template <class V>
void clip_and_setup(const PrimitiveContext<V>& ctx, const std::array<const V*, 3>& tri, std::uint32_t primitive_id,
                    ChunkScratch& out, std::array<const ProjectedVertex*, 3> projected = {}) {
    constexpr std::size_t N = attribute_count_v<V>;
    std::array<ProjectedVertex, 3> local;
    std::array<std::array<float, N>, 3> attributes;
    for (int i = 0; i < 3; ++i) {
        if (projected[i] == nullptr) {
            local[i] = project_vertex(tri[i]->position, ctx.planes, ctx.state);
            projected[i] = &local[i];
        }
        if (projected[i]->outcode & kUnprojectable) return;  // e.g. a NaN or infinite position: nothing drawn
        attributes[i] = pack_attributes(*tri[i]);
    }
    const typename V::Flat& flat = tri[2]->flat;  // provoking vertex: the last one
    const unsigned all = projected[0]->outcode | projected[1]->outcode | projected[2]->outcode;
    // All three outside one same plane: nothing of the triangle is inside.
    if (projected[0]->outcode & projected[1]->outcode & projected[2]->outcode & kAllClipPlanes) return;
    if (all == 0) {
        setup_and_bin(ctx, projected, attributes, flat, primitive_id, out);
        return;
    }
    ClipPolygon<N> polygon;
    polygon.count = 3;
    for (int i = 0; i < 3; ++i) polygon.vertex[i] = {glm::dvec4(tri[i]->position), attributes[i]};
    clip_polygon(polygon, ctx.planes, all & kAllClipPlanes);
    for (int i = 1; i + 1 < polygon.count; ++i) {  // fan around vertex 0 keeps the winding
        const std::array<int, 3> k = {0, i, i + 1};
        std::array<ProjectedVertex, 3> piece;
        std::array<std::array<float, N>, 3> piece_attributes;
        bool usable = true;
        for (int j = 0; j < 3; ++j) {
            const glm::vec4 clip(polygon.vertex[k[j]].position);
            if (!(clip.w > 0.0f)) usable = false;  // only a degenerate remnant of clipping at w = 0
            piece[j] = project_window_vertex(window_from_clip(clip, ctx.state.viewport), ctx.state.subpixel_bits);
            if (piece[j].outcode & kUnprojectable) usable = false;  // 1/w overflowed, or all precision lost
            piece_attributes[j] = polygon.vertex[k[j]].attributes;
        }
        if (usable) setup_and_bin(ctx, {&piece[0], &piece[1], &piece[2]}, piece_attributes, flat, primitive_id, out);
    }
}

// Whether a triangle whose corners are projected as `v` draws nothing for its positions alone:
// outside one same clip plane, unprojectable, of zero area after snapping, or culled by its
// face -- the rejections clip_and_setup and setup_and_bin make first, on the same values (the
// same functions for the area; the face test is written out again: as one helper shared with
// setup_and_bin it cost S1's setup_and_bin 679.6M instructions against 668.8M, callgrind). A
// triangle that needs clipping is left to them (its pieces are set up one by one). For a
// geometry stage that keeps positions (geometry_shader_keeps_positions), whose emitted
// triangles would all be rejected the same way.
inline bool rejected_by_position(const RenderState& state, const std::array<const ProjectedVertex*, 3>& v) {
    const unsigned any = v[0]->outcode | v[1]->outcode | v[2]->outcode;
    if (any & kUnprojectable) return true;
    if (v[0]->outcode & v[1]->outcode & v[2]->outcode & kAllClipPlanes) return true;
    if (any != 0) return false;
    const std::int64_t twice_area =
        twice_signed_area(to_centre_grid({v[0]->snapped(), v[1]->snapped(), v[2]->snapped()}, state.subpixel_bits));
    if (twice_area == 0) return true;
    return (state.cull == CullMode::back && twice_area < 0) || (state.cull == CullMode::front && twice_area > 0);
}

// A geometry stage that declared keeps_positions emitted corner `corner` of a triangle of input
// primitive `primitive` at another position. Out of line and cold: checked per emitted corner.
[[noreturn, gnu::noinline, gnu::cold]] inline void throw_position_changed(long long primitive, int corner) {
    throw InputError("draw: the geometry stage declares keeps_positions but moved corner " + std::to_string(corner) +
                     " of primitive " + std::to_string(primitive));
}

// The primitive stage of one chunk: triangles [begin, end) of the index buffer assembled,
// through the geometry stage, clipped, set up and binned into `chunk`, in submission order.
// `shaded` and `projected` are the vertex stage's outputs, one per vertex of the buffer.
template <class VOut, class GS>
void process_chunk(const PrimitiveContext<typename GS::Output>& ctx, const GS& geometry_shader,
                   std::span<const std::uint32_t> indices, const VOut* shaded, const ProjectedVertex* projected,
                   long long begin, long long end, ChunkScratch& chunk) {
    using GOut = typename GS::Output;
    // Without a geometry stage a chunk stores at most kMaxClipPolygonVertices − 2 triangles per
    // primitive, which its bin entries can index (bin.hpp, kBinIndexMask).
    static_assert(kChunkTriangles * (kMaxClipPolygonVertices - 2) <= kBinIndexMask);
    // Without a geometry stage every position is the vertex stage's, already classified.
    constexpr bool pass_through = std::is_same_v<GS, PassThroughGeometry<VOut>>;
    constexpr bool keeps_positions = geometry_shader_keeps_positions<GS>();
    // With culling on, half of a closed mesh is culled: for a stage that keeps positions that
    // half is rejected before the stage runs (S4 with back-face culling: see README).
    const bool reject_first = keeps_positions && ctx.state.cull != CullMode::none;
    begin_chunk(chunk);
    Emitter<GOut> emitter;
    for (long long p = begin; p < end; ++p) {
        const std::uint32_t* const tri_indices = &indices[3 * p];
        if constexpr (pass_through) {
            clip_and_setup(ctx, {&shaded[tri_indices[0]], &shaded[tri_indices[1]], &shaded[tri_indices[2]]},
                           static_cast<std::uint32_t>(p), chunk,
                           {&projected[tri_indices[0]], &projected[tri_indices[1]], &projected[tri_indices[2]]});
        } else {
            if (reject_first &&
                rejected_by_position(ctx.state, {&projected[tri_indices[0]], &projected[tri_indices[1]], &projected[tri_indices[2]]})) {
                continue;
            }
            const std::array<VOut, 3> tri = {shaded[tri_indices[0]], shaded[tri_indices[1]], shaded[tri_indices[2]]};
            emitter.reset();
            geometry_shader(tri, static_cast<std::uint32_t>(p), emitter);
            for (std::size_t e = 0; e < emitter.triangle_count(); ++e) {
                const std::array<const GOut*, 3> out = emitter.triangle(e);
                // Room for every piece clipping may make of it (bin.hpp: kBinIndexMask).
                if (chunk.triangles.size() > kBinIndexMask - kMaxClipPolygonVertices) [[unlikely]] throw_chunk_overflow();
                // An emitted vertex whose position is bit for bit an input's reuses its
                // classification (equal bits project equally). A stage that keeps positions has
                // corner j at input j, and is held to it; for any other the first match will do
                // (corner j is tried first, where a geometry shader usually keeps it).
                std::array<const ProjectedVertex*, 3> known{};
                for (int j = 0; j < 3; ++j) {
                    if constexpr (keeps_positions) {
                        if (!same_bits(out[j]->position, tri[j].position)) [[unlikely]] throw_position_changed(p, j);
                        known[j] = &projected[tri_indices[j]];
                    } else {
                        for (int n = 0; n < 3; ++n) {
                            const int i = (j + n) % 3;
                            if (same_bits(out[j]->position, tri[i].position)) {
                                known[j] = &projected[tri_indices[i]];
                                break;
                            }
                        }
                    }
                }
                clip_and_setup(ctx, out, static_cast<std::uint32_t>(p), chunk, known);
            }
        }
    }
    finish_chunk(chunk, ctx.grid);
}

}  // namespace baryviz::detail
