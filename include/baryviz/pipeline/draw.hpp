#pragma once
// The reference pipeline: one indexed triangle draw, from vertex shading to pixels. draw() is
// one call per stage (as the Khronos CTS reference renderer's rrRenderer.cpp); each stage has
// its own header:
//
//   1. vertex stage    -- every vertex of the buffer shaded once, in parallel, and classified
//                          and snapped once (primitive.hpp's project_vertex);
//   2. primitive stage -- per triangle, in submission order: assembly, geometry stage,
//                          clipping (clipping.hpp), viewport transform and snapping
//                          (fixed_point.hpp), integer setup and culling (setup.hpp), all in
//                          primitive.hpp, then binning into screen tiles (bin.hpp). Triangles
//                          are processed in parallel chunks; each chunk keeps its own bins, so
//                          no lock is taken and the order within every bin is the submission
//                          order;
//   3. raster stage    -- tiles in parallel (OpenMP), tile_raster.hpp: within a tile the
//                          chunks' bins are walked in order, so triangles hit each pixel in
//                          submission order. Rows are walked bottom to top, each row's span
//                          solved exactly from the edge functions (raster.hpp), and fragments
//                          are shaded in 2×2 quads with helper lanes (shader.hpp), between the
//                          early tests and the writes of fragment_ops.hpp. On an x86-64
//                          CPU with AVX2 each tile runs the stage's AVX2 build, the same
//                          pixels (instruction_set.hpp).
//
// Stages 2 and 3 run once per batch of consecutive triangles (kBatchChunks chunks), batch after
// batch, so their memory is bounded by one batch whatever the mesh size (as llvmpipe flushes its
// scene when its bins fill up). All working memory is reused from draw to draw (draw_scratch.hpp).
//
// Stencil and depth: the tests run EARLY, before the fragment shader (an occluded fragment is
// never shaded), and depth, stencil and colour are written after it, only for fragments it keeps
// -- the same result as GL's late tests -- unless the shader writes gl_FragDepth or a failing
// fragment's stencil update writes; then they run LATE, after the shader (fragment_ops.hpp, "When
// the tests run"; the choice is made once per draw). A draw with the stencil test on allocates
// the framebuffer's stencil buffer first (Framebuffer::ensure_stencil).
//
// Bit-reproducibility: every pixel's value depends only on the triangles that cover it, in
// submission order, and on per-sample arithmetic that is the same whichever thread or tile
// runs it. The thread count and the tile size change nothing but the speed.
#include "baryviz/pipeline/bin.hpp"
#include "baryviz/pipeline/clipping.hpp"
#include "baryviz/pipeline/determinism.hpp"
#include "baryviz/pipeline/draw_scratch.hpp"
#include "baryviz/pipeline/fixed_point.hpp"
#include "baryviz/pipeline/float_lanes.hpp"
#include "baryviz/pipeline/fragment_ops.hpp"
#include "baryviz/pipeline/instruction_set.hpp"
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/pipeline/geometry_output.hpp"
#include "baryviz/pipeline/interpolation.hpp"
#include "baryviz/pipeline/primitive.hpp"
#include "baryviz/pipeline/raster.hpp"
#include "baryviz/pipeline/render_state.hpp"
#include "baryviz/pipeline/setup.hpp"
#include "baryviz/pipeline/shader.hpp"
#include "baryviz/pipeline/threads.hpp"
#include "baryviz/pipeline/tile_raster.hpp"
#include "baryviz/util/error.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cmath>
#include <cstring>
#include <exception>
#include <span>
#include <string>
#include <vector>


namespace baryviz {

namespace detail {

void validate_render_state(const RenderState& state, const Framebuffer& fb);  // throws InputError

// Throws InputError for an index count that is not a multiple of 3 or the first index out of
// range (a min reduction: the same index reported for every thread count).
inline void check_indices(std::span<const std::uint32_t> indices, std::size_t vertex_count, int threads) {
    if (indices.size() % 3 != 0) {
        throw InputError("draw: index count " + std::to_string(indices.size()) + " is not a multiple of 3");
    }
    if (vertex_count > UINT32_MAX) return;  // every 32-bit index is in range
    const auto limit = static_cast<std::uint32_t>(vertex_count);
    const long long index_count = static_cast<long long>(indices.size());
    // In blocks of 256: a branch-free OR over the block, which GCC vectorizes, and only in a
    // block with a bad index the search for its first (S1's 3.9M indices: 35.4M -> 9.4M Ir).
    constexpr long long kBlock = 256;
    const long long blocks = (index_count + kBlock - 1) / kBlock;
    long long first_bad = index_count;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(min : first_bad)
    for (long long b = 0; b < blocks; ++b) {
        const long long begin = b * kBlock, end = std::min(index_count, begin + kBlock);
        unsigned bad = 0;
        for (long long i = begin; i < end; ++i) bad |= indices[i] >= limit ? 1u : 0u;
        if (bad == 0) continue;
        for (long long i = begin; i < end; ++i) {
            if (indices[i] >= limit) {
                first_bad = std::min(first_bad, i);
                break;
            }
        }
    }
    if (first_bad < index_count) {
        throw InputError("draw: index " + std::to_string(indices[first_bad]) + " at position " +
                         std::to_string(first_bad) + " is out of range (" + std::to_string(vertex_count) +
                         " vertices)");
    }
}

// projected[i] from shaded vertex i's position (run_vertex_stage below).
template <class VOut>
inline void project_shaded_vertex(const VOut* shaded, long long i, const ClipPlanes& planes, const RenderState& state,
                                  ProjectedVertex* projected) {
    ::new (static_cast<void*>(projected + i)) ProjectedVertex(project_vertex(shaded[i].position, planes, state));
}

// Vertex i through the one-vertex form: shaded[i] and projected[i] (run_vertex_stage below).
template <class VS>
inline void shade_one_vertex(const VS& vertex_shader, const typename VS::Input& vertex, long long i,
                             const ClipPlanes& planes, const RenderState& state, typename VS::Output* shaded,
                             ProjectedVertex* projected) {
    using VOut = typename VS::Output;
    ::new (static_cast<void*>(shaded + i))
        VOut(run_vertex_shader(vertex_shader, vertex, VertexBuiltins{static_cast<std::uint32_t>(i), 0}));
    project_shaded_vertex(shaded, i, planes, state, projected);
}

// 1. Vertex stage: shaded[i] = vs(vertices[i]) -- with gl_VertexID i and gl_InstanceID 0 for
//    a shader that takes the built-ins (shader.hpp, run_vertex_shader; a one-parameter shader
//    is called exactly as before) --; projected[i] its classification and snapped position,
//    which the primitive stage reuses for every triangle vertex whose position the geometry
//    stage passed on unchanged (always, without a geometry stage). A lane-parallel shader
//    (shader.hpp, vertex_shader_lane_parallel) shades vertices 4k..4k+3 in one call and the
//    last count mod 4 one at a time: the same bits, so RenderState::lane_shading only picks
//    the speed.
template <class VS>
void run_vertex_stage(const VS& vertex_shader, std::span<const typename VS::Input> vertices,
                      const ClipPlanes& planes, const RenderState& state, int threads, typename VS::Output* shaded,
                      ProjectedVertex* projected) {
    using VOut = typename VS::Output;
    const long long vertex_count = static_cast<long long>(vertices.size());
    if constexpr (vertex_shader_lane_parallel<VS>()) {
        if (state.lane_shading) {
            using Input = typename VS::Input;
            const long long groups = vertex_count / kFloatLanes;
#pragma omp parallel for schedule(static) num_threads(threads)
            for (long long g = 0; g < groups; ++g) {
                const long long first = g * kFloatLanes;
                for (int k = 0; k < kFloatLanes; ++k) ::new (static_cast<void*>(shaded + first + k)) VOut;
                vertex_shader(std::span<const Input, kFloatLanes>(vertices.data() + first, kFloatLanes),
                              std::span<VOut, kFloatLanes>(shaded + first, kFloatLanes));
                for (long long i = first; i < first + kFloatLanes; ++i) project_shaded_vertex(shaded, i, planes, state, projected);
            }
            for (long long i = groups * kFloatLanes; i < vertex_count; ++i) {
                shade_one_vertex(vertex_shader, vertices[static_cast<std::size_t>(i)], i, planes, state, shaded, projected);
            }
            return;
        }
    }
#pragma omp parallel for schedule(static) num_threads(threads)
    for (long long i = 0; i < vertex_count; ++i) {
        shade_one_vertex(vertex_shader, vertices[static_cast<std::size_t>(i)], i, planes, state, shaded, projected);
    }
}

// Vertex shader `vs` drawn from vertex `first` of a longer array (draw_arrays passes draw() the
// span [first, first + count)): its gl_VertexID is first + i for the span's vertex i, as GL 4.6
// §11.1.3.9 gives for DrawArrays. A one-parameter shader is called as it is.
template <class VS>
struct FirstVertexShader {
    using Input = typename VS::Input;
    using Output = typename VS::Output;
    const VS* vertex_shader;
    std::uint32_t first;
    Output operator()(const Input& in, const VertexBuiltins& b) const {
        return run_vertex_shader(*vertex_shader, in, VertexBuiltins{first + b.vertex_id, b.instance_id});
    }
};

// 2. Primitive stage of one batch: its chunks in parallel, each into its own triangles and bins
//    (no lock). Chunk k of the batch holds triangles [(first_chunk + k) · kChunkTriangles, ...).
//    An exception thrown in a chunk (process_chunk's InputErrors, or the geometry stage's own)
//    cannot leave the parallel region (OpenMP would end the program): the lowest failing
//    chunk's is rethrown after it, the same error for any thread count. (A loop body, not a
//    lambda handed to parallel_for: Clang 14 laid out one lambda of this header's templates
//    differently in different test files, and the linker's pick crashed the others.)
template <class VOut, class GS>
void run_primitive_stage(const PrimitiveContext<typename GS::Output>& ctx, const GS& geometry_shader,
                         std::span<const std::uint32_t> indices, const VOut* shaded,
                         const ProjectedVertex* projected, long long first_chunk, std::span<ChunkScratch> batch,
                         int threads) {
    const long long triangle_count = static_cast<long long>(indices.size() / 3);
    const long long batch_chunks = static_cast<long long>(batch.size());
    std::exception_ptr failure;
    long long failed_chunk = batch_chunks;
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (long long k = 0; k < batch_chunks; ++k) {
        const long long begin = (first_chunk + k) * kChunkTriangles;
        const long long end = std::min(triangle_count, begin + kChunkTriangles);
        try {
            process_chunk(ctx, geometry_shader, indices, shaded, projected, begin, end, batch[k]);
        } catch (...) {
#pragma omp critical(baryviz_primitive_stage_failure)
            if (k < failed_chunk) {
                failed_chunk = k;
                failure = std::current_exception();
            }
        }
    }
    if (failure) std::rethrow_exception(failure);
}

// 3. Raster stage of one batch: tiles in parallel; within a tile, the batch's chunks in order.
template <class V, class FS>
void run_raster_stage(const TileGrid& grid, std::span<const ChunkScratch> batch, Framebuffer& fb,
                      const RenderState& state, const FS& fragment_shader, int threads) {
    const int tile_count = grid.count();
    [[maybe_unused]] const bool avx2 = raster_uses_avx2(state);  // the same pixels either way
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
    for (int tile_index = 0; tile_index < tile_count; ++tile_index) {
#if defined(BARYVIZ_AVX2_RASTER_BUILD)
        if (avx2) {
            rasterize_tile_avx2<V>(grid, tile_index, batch, fb, state, fragment_shader);
            continue;
        }
#endif
        rasterize_tile<V>(grid, tile_index, batch, fb, state, fragment_shader);
    }
}

}  // namespace detail

// Draws indexed triangles (three indices a triangle) through the vertex, geometry and
// fragment stages into `fb`. A vertex shader that takes VertexBuiltins gets gl_VertexID i for
// vertices[i] and gl_InstanceID 0 (instanced draws: draw_instanced.hpp). Throws InputError for
// an index out of range, an index count that is not a multiple of 3, or an invalid state (tile
// size, sub-pixel bits). The geometry stage emits triangle strips (a functor that declares
// `output = GeometryOutput::points` or `line_strip` is drawn by line_point_draw.hpp's overload).
template <class VS, class GS, class FS>
    requires VertexStage<VS> && TriangleGeometryStage<GS, typename VS::Output> && FragmentStage<FS, typename GS::Output>
void draw(Framebuffer& fb, const RenderState& state, const VS& vertex_shader, const GS& geometry_shader,
          const FS& fragment_shader, std::span<const typename VS::Input> vertices,
          std::span<const std::uint32_t> indices) {
    using VOut = typename VS::Output;
    using GOut = typename GS::Output;
    check_fp_contraction();  // this function's arithmetic is compiled with the caller's flags
    detail::validate_render_state(state, fb);
    detail::check_fragment_outputs<FS>(fb);
    const int threads = resolve_thread_count(state.threads);
    detail::check_indices(indices, vertices.size(), threads);

    if (state.stencil.enabled) fb.ensure_stencil(threads);

    const detail::TileGrid grid = detail::make_tile_grid(fb.width(), fb.height(), state, fb.multisampled());
    const ClipPlanes planes = make_clip_planes(state.viewport, state.subpixel_bits);
    const detail::PrimitiveContext<GOut> ctx{state, planes, grid, fb.depth_format() == DepthFormat::depth24_stencil8};
    DrawScratch& scratch = this_thread_draw_scratch();

    // 1. Vertex stage.
    VOut* const shaded = scratch.shaded.resize<VOut>(vertices.size());
    detail::ProjectedVertex* const projected = scratch.projected.resize<detail::ProjectedVertex>(vertices.size());
    detail::run_vertex_stage(vertex_shader, vertices, planes, state, threads, shaded, projected);

    // 2.-3. Primitive and raster stages, one batch of consecutive triangles at a time, so that
    // the setup triangles and bins in memory are bounded by one batch, whatever the mesh size.
    // Batches run in submission order and each is rasterized completely before the next, so
    // every pixel still sees its triangles in submission order.
    const long long triangle_count = static_cast<long long>(indices.size() / 3);
    const long long chunk_count = (triangle_count + detail::kChunkTriangles - 1) / detail::kChunkTriangles;
    if (scratch.chunks.size() < static_cast<std::size_t>(detail::kBatchChunks)) scratch.chunks.resize(detail::kBatchChunks);
    for (long long first_chunk = 0; first_chunk < chunk_count; first_chunk += detail::kBatchChunks) {
        const std::span<ChunkScratch> batch(scratch.chunks.data(),
                                            static_cast<std::size_t>(std::min(detail::kBatchChunks, chunk_count - first_chunk)));
        detail::run_primitive_stage(ctx, geometry_shader, indices, shaded, projected, first_chunk, batch, threads);
        detail::run_raster_stage<GOut>(grid, batch, fb, state, fragment_shader, threads);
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
