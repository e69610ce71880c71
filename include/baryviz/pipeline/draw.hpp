#pragma once
// The reference pipeline: one indexed triangle draw, from vertex shading to pixels.
//
//   1. vertex stage    -- every vertex of the buffer shaded once, in parallel;
//   2. primitive stage -- per triangle, in submission order: assembly, geometry stage,
//                          clipping (clipping.hpp), viewport transform and snapping
//                          (fixed_point.hpp), integer setup and culling (setup.hpp), binning
//                          into screen tiles. Triangles are processed in parallel chunks; each
//                          chunk keeps its own bins, so no lock is taken and the order within
//                          every bin is the submission order;
//   3. raster stage    -- tiles in parallel (OpenMP); within a tile the chunks' bins are
//                          walked in order, so triangles hit each pixel in submission order.
//                          Rows are walked bottom to top, each row's span solved exactly from
//                          the edge functions (raster.hpp), and fragments are shaded in 2×2
//                          quads with helper lanes (shader.hpp).
//
// Stages 2 and 3 run once per batch of consecutive triangles (kBatchChunks chunks), batch after
// batch, so their memory is bounded by one batch whatever the mesh size (as llvmpipe flushes its
// scene when its bins fill up). All working memory is reused from draw to draw (draw_scratch.hpp).
//
// Depth: fragment shaders here cannot write depth, so the depth test always runs EARLY, before
// the fragment shader (an occluded fragment is never shaded); depth and colour are written
// after the shader, only for fragments it keeps -- the same result as GL's late test.
//
// Bit-reproducibility: every pixel's value depends only on the triangles that cover it, in
// submission order, and on per-sample arithmetic that is the same whichever thread or tile
// runs it. The thread count and the tile size change nothing but the speed.
#include "baryviz/pipeline/clipping.hpp"
#include "baryviz/pipeline/determinism.hpp"
#include "baryviz/pipeline/draw_scratch.hpp"
#include "baryviz/pipeline/fixed_point.hpp"
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/pipeline/interpolation.hpp"
#include "baryviz/pipeline/raster.hpp"
#include "baryviz/pipeline/render_state.hpp"
#include "baryviz/pipeline/setup.hpp"
#include "baryviz/pipeline/shader.hpp"
#include "baryviz/pipeline/threads.hpp"
#include "baryviz/util/error.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <span>
#include <string>
#include <vector>


namespace baryviz {

namespace detail {

template <class V>
inline constexpr std::size_t smooth_count_v = float_count_v<typename V::Smooth>;
template <class V>
inline constexpr std::size_t attribute_count_v = smooth_count_v<V> + float_count_v<typename V::NoPerspective>;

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

// A triangle ready for rasterization: exact edges plus what interpolation needs.
template <class V>
struct SetupTriangle {
    TriangleEdges edges;  // edges.bounds already clipped to the scissor rectangle
    double inv_twice_area;  // 1 / (E_0 + E_1 + E_2)
    std::array<double, 3> inv_w;
    AttributePlane z;  // window depth
    std::array<AttributePlane, attribute_count_v<V>> attributes;  // smooth, then noperspective
    typename V::Flat flat;
    std::uint32_t primitive_id;
};

// The primitive stage's unit of parallel work, and how many of them make one batch.
inline constexpr long long kChunkTriangles = 1024;
inline constexpr long long kBatchChunks = 64;

struct TileGrid {
    int tile_size, columns, rows;
    PixelRect scissor;

    int count() const { return columns * rows; }
    PixelRect tile(int index) const {
        const int tx = index % columns, ty = index / columns;
        return {tx * tile_size, ty * tile_size, (tx + 1) * tile_size, (ty + 1) * tile_size};
    }
};

inline PixelRect intersect(const PixelRect& a, const PixelRect& b) {
    return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

template <class V>
struct PrimitiveContext {
    const RenderState& state;
    const ClipPlanes& planes;
    const TileGrid& grid;
};

// A vertex classified against the clip planes and, when inside all of them, projected and
// snapped. Done once per vertex of the buffer when there is no geometry stage (a vertex is
// shared by about six triangles), else once per vertex of each assembled triangle.
// Only what setup reads is kept (20 bytes: this array is as long as the vertex buffer).
struct ProjectedVertex {
    unsigned outcode;  // bit i: outside clip plane i; kNeedsClipping: see below
    float z, inv_w;    // window depth and 1 / w_clip
    std::int32_t x, y;  // snapped; |x|, |y| <= kSnappedLimit < 2^31 inside the clip planes

    SnappedVertex snapped() const { return {x, y}; }
};
static_assert(kSnappedLimit < (std::int64_t{1} << 31));

inline ProjectedVertex project_window_vertex(const WindowVertex& w, int subpixel_bits) {
    ProjectedVertex p{};
    p.z = w.z;
    p.inv_w = w.inv_w;
    p.x = static_cast<std::int32_t>(snap_to_subpixel(w.x, subpixel_bits));
    p.y = static_cast<std::int32_t>(snap_to_subpixel(w.y, subpixel_bits));
    return p;
}
// Set for a vertex inside every plane but with w <= 0 (only the clip-space origin): it takes
// the clipping path, whose setup rejects it.
inline constexpr unsigned kNeedsClipping = 1u << 6;
// Set for NaN or infinite positions: the triangle draws nothing.
inline constexpr unsigned kNonFinite = 1u << 7;

inline ProjectedVertex project_vertex(const glm::vec4& clip, const ClipPlanes& planes, const RenderState& state) {
    ProjectedVertex p{};
    if (!std::isfinite(clip.x) || !std::isfinite(clip.y) || !std::isfinite(clip.z) || !std::isfinite(clip.w)) {
        p.outcode = kNonFinite;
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

// Setup, culling and binning of one triangle whose vertices are projected and snapped.
template <class V>
void setup_and_bin(const PrimitiveContext<V>& ctx, const std::array<const ProjectedVertex*, 3>& v,
                   const std::array<std::array<float, attribute_count_v<V>>, 3>& attributes,
                   const typename V::Flat& flat, std::uint32_t primitive_id, ChunkScratch& out) {
    const auto edges = setup_triangle({v[0]->snapped(), v[1]->snapped(), v[2]->snapped()}, ctx.state.subpixel_bits);
    if (!edges) return;  // zero area after snapping
    // Front faces are counter-clockwise (glFrontFace(GL_CCW)): back culling drops clockwise ones.
    if (ctx.state.cull == CullMode::back && !edges->counter_clockwise) return;
    if (ctx.state.cull == CullMode::front && edges->counter_clockwise) return;
    PixelRect bounds = intersect(edges->bounds, ctx.grid.scissor);
    if (bounds.empty()) return;

    const std::uint32_t index = static_cast<std::uint32_t>(out.triangles.size());
    SetupTriangle<V>& t = out.triangles.emplace_back<SetupTriangle<V>>();
    t.edges = *edges;
    t.edges.bounds = bounds;
    t.inv_twice_area = 1.0 / static_cast<double>(t.edges.twice_area);
    for (int i = 0; i < 3; ++i) t.inv_w[i] = v[i]->inv_w;
    t.z = attribute_plane(v[0]->z, v[1]->z, v[2]->z);
    for (std::size_t k = 0; k < attribute_count_v<V>; ++k) {
        t.attributes[k] = attribute_plane(attributes[0][k], attributes[1][k], attributes[2][k]);
    }
    t.flat = flat;
    t.primitive_id = primitive_id;

    const int ts = ctx.grid.tile_size;
    for (int ty = bounds.y0 / ts; ty <= (bounds.y1 - 1) / ts; ++ty) {
        for (int tx = bounds.x0 / ts; tx <= (bounds.x1 - 1) / ts; ++tx) {
            out.bins.add(static_cast<std::uint32_t>(ty * ctx.grid.columns + tx), index);
        }
    }
}

// Clips one assembled (post-geometry-stage) triangle and hands the pieces to setup.
// `projected` holds its vertices' classification when the vertex stage computed it already.
template <class V>
void clip_and_setup(const PrimitiveContext<V>& ctx, const std::array<V, 3>& tri, std::uint32_t primitive_id,
                    ChunkScratch& out, std::array<const ProjectedVertex*, 3> projected = {}) {
    constexpr std::size_t N = attribute_count_v<V>;
    std::array<ProjectedVertex, 3> local;
    std::array<std::array<float, N>, 3> attributes;
    for (int i = 0; i < 3; ++i) {
        if (projected[i] == nullptr) {
            local[i] = project_vertex(tri[i].position, ctx.planes, ctx.state);
            projected[i] = &local[i];
        }
        if (projected[i]->outcode & kNonFinite) return;  // a NaN or infinite position draws nothing
        attributes[i] = pack_attributes(tri[i]);
    }
    const typename V::Flat& flat = tri[2].flat;  // provoking vertex: the last one
    const unsigned all = projected[0]->outcode | projected[1]->outcode | projected[2]->outcode;
    if (projected[0]->outcode & projected[1]->outcode & projected[2]->outcode & 0x3Fu) return;  // outside one plane
    if (all == 0) {
        setup_and_bin(ctx, projected, attributes, flat, primitive_id, out);
        return;
    }
    ClipPolygon<N> polygon;
    polygon.count = 3;
    for (int i = 0; i < 3; ++i) polygon.vertex[i] = {glm::dvec4(tri[i].position), attributes[i]};
    clip_polygon(polygon, ctx.planes, all & 0x3Fu);
    for (int i = 1; i + 1 < polygon.count; ++i) {  // fan around vertex 0 keeps the winding
        const std::array<int, 3> k = {0, i, i + 1};
        std::array<ProjectedVertex, 3> piece;
        std::array<std::array<float, N>, 3> piece_attributes;
        bool usable = true;
        for (int j = 0; j < 3; ++j) {
            const glm::vec4 clip(polygon.vertex[k[j]].position);
            if (!(clip.w > 0.0f)) usable = false;  // only a degenerate remnant of clipping at w = 0
            piece[j] = project_window_vertex(window_from_clip(clip, ctx.state.viewport), ctx.state.subpixel_bits);
            piece_attributes[j] = polygon.vertex[k[j]].attributes;
        }
        if (usable) setup_and_bin(ctx, {&piece[0], &piece[1], &piece[2]}, piece_attributes, flat, primitive_id, out);
    }
}

// Window depth at a sample from its screen-space barycentrics, clamped to [0, 1].
template <class V>
float sample_depth(const SetupTriangle<V>& t, double lambda1, double lambda2) {
    return std::clamp(evaluate(t.z, lambda1, lambda2), 0.0f, 1.0f);
}

inline bool depth_passes(DepthTest test, float z, float stored) {
    return test == DepthTest::always || test == DepthTest::off || (test == DepthTest::less && z < stored) ||
           (test == DepthTest::less_equal && z <= stored);
}

// Shades the covered lanes (bits of `mask`) of the quad whose lane 0 is pixel (x, y).
//
// The early depth test comes first and needs only the window depth, so a quad whose covered
// lanes all fail it ends before anything is interpolated (an occluded quad costs a few
// multiplications per lane, not a full interpolation). Nothing is written between that test and
// the writes at the end, so testing once is the same as testing just before the write.
template <class V, class FS>
void shade_quad(const SetupTriangle<V>& t, int x, int y, unsigned mask, Framebuffer& fb, const RenderState& state,
                const FS& fs, std::array<Fragment<V>, 4>& quad) {
    constexpr bool derivatives = fragment_shader_uses_derivatives<FS>();
    constexpr std::size_t ns = smooth_count_v<V>;
    constexpr std::size_t nn = float_count_v<typename V::NoPerspective>;
    std::array<float, 4> depth{};
    unsigned passed = mask;
    if (state.depth_test != DepthTest::off) {
        passed = 0;
        for (int lane = 0; lane < 4; ++lane) {
            if (!((mask >> lane) & 1u)) continue;
            const int px = x + (lane & 1), py = y + (lane >> 1);
            const auto e = edge_values_at_pixel(t.edges, px, py);
            // The same products as barycentrics_from_edges' screen-space λ_1, λ_2.
            depth[lane] = sample_depth(t, static_cast<double>(e[1]) * t.inv_twice_area,
                                       static_cast<double>(e[2]) * t.inv_twice_area);
            if (depth_passes(state.depth_test, depth[lane], fb.depth(px, py))) passed |= 1u << lane;
        }
        if (passed == 0) return;
    }
    for (int lane = 0; lane < 4; ++lane) {
        const bool covered = (mask >> lane) & 1u;
        if (!derivatives && !((passed >> lane) & 1u)) continue;
        const int px = x + (lane & 1), py = y + (lane >> 1);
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
        const float z = (covered && state.depth_test != DepthTest::off) ? depth[lane] : sample_depth(t, b.screen[1], b.screen[2]);
        f.frag_coord = glm::vec4(static_cast<float>(px) + 0.5f, static_cast<float>(py) + 0.5f, z,
                                 static_cast<float>(b.inv_w));
        f.front_facing = t.edges.counter_clockwise;
        f.helper = !covered;
        f.primitive_id = t.primitive_id;
        f.lane = lane;
        f.quad = quad.data();
    }
    for (int lane = 0; lane < 4; ++lane) {
        if (!((passed >> lane) & 1u)) continue;
        const Fragment<V>& f = quad[lane];
        const int px = x + (lane & 1), py = y + (lane >> 1);
        glm::vec4 color(0.0f);
        if (fs(f, color) == FragmentResult::discard) continue;
        if (state.depth_test != DepthTest::off && state.depth_write) fb.set_depth(px, py, f.frag_coord.z);
        fb.write_color(px, py, color);
    }
}

// Coverage of the quad whose lane 0 is pixel (x, y), restricted to `r`: bit i = lane i.
inline unsigned quad_coverage(const TriangleEdges& t, int x, int y, const PixelRect& r) {
    const std::int64_t px = std::int64_t{x} << t.subpixel_bits, py = std::int64_t{y} << t.subpixel_bits;
    const std::int64_t one = std::int64_t{1} << t.subpixel_bits;
    unsigned mask = 0xFu;
    for (const EdgeFunction& e : t.edge) {
        const std::int64_t e0 = e.at(px, py) + e.bias, dx = e.a * one, dy = e.b * one;
        mask &= (e0 >= 0 ? 1u : 0u) | (e0 + dx >= 0 ? 2u : 0u) | (e0 + dy >= 0 ? 4u : 0u) | (e0 + dx + dy >= 0 ? 8u : 0u);
    }
    if (x < r.x0) mask &= ~5u;
    if (x + 1 >= r.x1) mask &= ~10u;
    if (y < r.y0) mask &= ~3u;
    if (y + 1 >= r.y1) mask &= ~12u;
    return mask;
}

// Rasterizes one triangle inside one tile: rows bottom to top, quads left to right. Small
// triangles test each quad of their bounding box directly; larger ones solve each row's span
// (raster.hpp). Both are the same exact integer test, so they cover the same pixels.
template <class V, class FS>
void rasterize_in_tile(const SetupTriangle<V>& t, const PixelRect& tile, Framebuffer& fb, const RenderState& state,
                       const FS& fs, std::array<Fragment<V>, 4>& quad) {
    const PixelRect r = intersect(t.edges.bounds, tile);
    if (r.empty()) return;
    if ((r.x1 - r.x0) <= 8 && (r.y1 - r.y0) <= 8) {
        for (int y = r.y0 & ~1; y < r.y1; y += 2) {
            for (int x = r.x0 & ~1; x < r.x1; x += 2) {
                const unsigned mask = quad_coverage(t.edges, x, y, r);
                if (mask != 0) shade_quad(t, x, y, mask, fb, state, fs, quad);
            }
        }
        return;
    }
    for (int y = r.y0 & ~1; y < r.y1; y += 2) {
        const Span lower = y >= r.y0 ? row_span(t.edges, y, r.x0, r.x1) : Span{0, 0};
        const Span upper = y + 1 < r.y1 ? row_span(t.edges, y + 1, r.x0, r.x1) : Span{0, 0};
        const bool lower_empty = lower.x0 >= lower.x1, upper_empty = upper.x0 >= upper.x1;
        if (lower_empty && upper_empty) continue;
        const int start = std::min(lower_empty ? INT_MAX : lower.x0, upper_empty ? INT_MAX : upper.x0) & ~1;
        const int end = std::max(lower_empty ? INT_MIN : lower.x1, upper_empty ? INT_MIN : upper.x1);
        for (int x = start; x < end; x += 2) {
            unsigned mask = 0;
            if (x >= lower.x0 && x < lower.x1) mask |= 1u;
            if (x + 1 >= lower.x0 && x + 1 < lower.x1) mask |= 2u;
            if (x >= upper.x0 && x < upper.x1) mask |= 4u;
            if (x + 1 >= upper.x0 && x + 1 < upper.x1) mask |= 8u;
            if (mask != 0) shade_quad(t, x, y, mask, fb, state, fs, quad);
        }
    }
}

void validate_render_state(const RenderState& state, const Framebuffer& fb);  // throws InputError

}  // namespace detail

// Draws indexed triangles (three indices a triangle) through the vertex, geometry and
// fragment stages into `fb`. Throws InputError for an index out of range, an index count
// that is not a multiple of 3, or an invalid state (tile size, sub-pixel bits).
template <class VS, class GS, class FS>
    requires VertexStage<VS> && GeometryStage<GS, typename VS::Output> && FragmentStage<FS, typename GS::Output>
void draw(Framebuffer& fb, const RenderState& state, const VS& vertex_shader, const GS& geometry_shader,
          const FS& fragment_shader, std::span<const typename VS::Input> vertices,
          std::span<const std::uint32_t> indices) {
    using VOut = typename VS::Output;
    using GOut = typename GS::Output;
    check_fp_contraction();  // this function's arithmetic is compiled with the caller's flags
    detail::validate_render_state(state, fb);
    if (indices.size() % 3 != 0) {
        throw InputError("draw: index count " + std::to_string(indices.size()) + " is not a multiple of 3");
    }
    const int threads = resolve_thread_count(state.threads);
    // The first index out of range, if any (a min reduction: the same for every thread count).
    const long long index_count = static_cast<long long>(indices.size());
    long long first_bad = index_count;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(min : first_bad)
    for (long long i = 0; i < index_count; ++i) {
        if (indices[i] >= vertices.size()) first_bad = std::min(first_bad, i);
    }
    if (first_bad < index_count) {
        throw InputError("draw: index " + std::to_string(indices[first_bad]) + " at position " +
                         std::to_string(first_bad) + " is out of range (" + std::to_string(vertices.size()) +
                         " vertices)");
    }

    detail::TileGrid grid;
    grid.tile_size = state.tile_size;
    grid.columns = (fb.width() + state.tile_size - 1) / state.tile_size;
    grid.rows = (fb.height() + state.tile_size - 1) / state.tile_size;
    grid.scissor = detail::intersect(
        {state.viewport.x, state.viewport.y, state.viewport.x + state.viewport.width,
         state.viewport.y + state.viewport.height},
        {0, 0, fb.width(), fb.height()});
    const ClipPlanes planes = make_clip_planes(state.viewport, state.subpixel_bits);
    const detail::PrimitiveContext<GOut> ctx{state, planes, grid};

    // 1. Vertex stage. Vertices are also classified and snapped here, once per vertex: the
    //    primitive stage reuses that for every triangle vertex whose position the geometry
    //    stage passed on unchanged (always, without a geometry stage).
    constexpr bool pass_through = std::is_same_v<GS, PassThroughGeometry<VOut>>;
    DrawScratch& scratch = this_thread_draw_scratch();
    VOut* const shaded = scratch.shaded.resize<VOut>(vertices.size());
    detail::ProjectedVertex* const projected = scratch.projected.resize<detail::ProjectedVertex>(vertices.size());
    const long long vertex_count = static_cast<long long>(vertices.size());
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long long i = 0; i < vertex_count; ++i) {
        ::new (static_cast<void*>(shaded + i)) VOut(vertex_shader(vertices[i]));
        ::new (static_cast<void*>(projected + i))
            detail::ProjectedVertex(detail::project_vertex(shaded[i].position, planes, state));
    }

    // 2.–3. Primitive and raster stages, one batch of consecutive triangles at a time, so that
    // the setup triangles and bins in memory are bounded by one batch, whatever the mesh size.
    // Batches run in submission order and each is rasterized completely before the next, so
    // every pixel still sees its triangles in submission order.
    const long long triangle_count = static_cast<long long>(indices.size() / 3);
    const long long chunk_count = (triangle_count + detail::kChunkTriangles - 1) / detail::kChunkTriangles;
    const int tile_count = grid.count();
    if (scratch.chunks.size() < static_cast<std::size_t>(detail::kBatchChunks)) scratch.chunks.resize(detail::kBatchChunks);
    for (long long first_chunk = 0; first_chunk < chunk_count; first_chunk += detail::kBatchChunks) {
        const long long batch_chunks = std::min<long long>(detail::kBatchChunks, chunk_count - first_chunk);

        // 2. Primitive stage: chunks in parallel, each with its own triangles and bins (no lock).
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
        for (long long k = 0; k < batch_chunks; ++k) {
            ChunkScratch& chunk = scratch.chunks[k];
            chunk.triangles.clear();
            chunk.bins.clear();
            Emitter<GOut> emitter;
            const long long begin = (first_chunk + k) * detail::kChunkTriangles;
            const long long end = std::min(triangle_count, begin + detail::kChunkTriangles);
            for (long long p = begin; p < end; ++p) {
                const std::uint32_t* const tri_indices = &indices[3 * p];
                const std::array<VOut, 3> tri = {shaded[tri_indices[0]], shaded[tri_indices[1]], shaded[tri_indices[2]]};
                if constexpr (pass_through) {
                    detail::clip_and_setup(ctx, tri, static_cast<std::uint32_t>(p), chunk,
                                           {&projected[tri_indices[0]], &projected[tri_indices[1]],
                                            &projected[tri_indices[2]]});
                } else {
                    emitter.reset();
                    geometry_shader(tri, static_cast<std::uint32_t>(p), emitter);
                    for (const auto& out : emitter.triangles()) {
                        std::array<const detail::ProjectedVertex*, 3> known{};
                        for (int j = 0; j < 3; ++j) {
                            for (int i = 0; i < 3; ++i) {
                                if (detail::same_bits(out[j].position, tri[i].position)) known[j] = &projected[tri_indices[i]];
                            }
                        }
                        detail::clip_and_setup(ctx, out, static_cast<std::uint32_t>(p), chunk, known);
                    }
                }
            }
            chunk.bins.sort(tile_count);
        }

        // 3. Raster stage: tiles in parallel; within a tile, the batch's chunks in order.
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
        for (int tile_index = 0; tile_index < tile_count; ++tile_index) {
            const PixelRect tile = detail::intersect(grid.tile(tile_index), grid.scissor);
            if (tile.empty()) continue;
            std::array<Fragment<GOut>, 4> quad{};
            for (long long k = 0; k < batch_chunks; ++k) {
                const ChunkScratch& chunk = scratch.chunks[k];
                const auto* const triangles = chunk.triangles.data<detail::SetupTriangle<GOut>>();
                const std::uint32_t* const bin = chunk.bins.triangles.data();
                for (std::uint32_t i = chunk.bins.offsets[tile_index]; i < chunk.bins.offsets[tile_index + 1]; ++i) {
                    detail::rasterize_in_tile(triangles[bin[i]], tile, fb, state, fragment_shader, quad);
                }
            }
        }
    }
}

// The same draw without a geometry stage.
template <class VS, class FS>
    requires VertexStage<VS> && FragmentStage<FS, typename VS::Output>
void draw(Framebuffer& fb, const RenderState& state, const VS& vertex_shader, const FS& fragment_shader,
          std::span<const typename VS::Input> vertices, std::span<const std::uint32_t> indices) {
    draw(fb, state, vertex_shader, PassThroughGeometry<typename VS::Output>{}, fragment_shader, vertices, indices);
}

}  // namespace baryviz
