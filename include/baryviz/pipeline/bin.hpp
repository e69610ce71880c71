#pragma once
// Binning: the screen's tile grid, the set-up triangle a bin refers to, and the two sides of
// the bins -- the primitive stage fills them, the raster stage reads them (the split of Mesa
// llvmpipe's lp_scene.h: who bins a command is kept apart from who walks a bin).
//
// Does:
//   * TileGrid -- square tiles over the framebuffer, and the rectangle a draw may write;
//   * SetupTriangle -- everything the raster stage needs of one triangle (exact edges,
//     attribute planes, flat block, primitive id), written once by setup, then only read;
//   * filling: begin_chunk, store_triangle, bin_triangle, finish_chunk (primitive stage);
//   * reading: for_each_binned_triangle, a tile's triangles across a batch in submission order
//     (raster stage).
// Does NOT:
//   * set triangles up or cull them (primitive.hpp), nor rasterize them (tile_raster.hpp);
//   * own memory: the triangles and bins live in a ChunkScratch (draw_scratch.hpp), reused
//     from draw to draw.
//
// Order: each chunk of kChunkTriangles consecutive triangles has its own bins, filled by one
// thread in submission order; a tile's reader walks the batch's chunks in chunk order. So every
// tile sees its triangles in submission order, with no lock and no merge.
//
// Limits: a triangle is binned into every tile its (scissored) bounding box touches, not only
// the tiles it covers: a long thin diagonal triangle is read by tiles it misses, which cost one
// empty rasterize_in_tile each (correct, only slower).
#include "baryviz/pipeline/draw_scratch.hpp"
#include "baryviz/pipeline/interpolation.hpp"
#include "baryviz/pipeline/render_state.hpp"
#include "baryviz/pipeline/setup.hpp"
#include "baryviz/pipeline/shader.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cstdint>
#include <span>

namespace baryviz::detail {

// The primitive stage's unit of parallel work: 1024 triangles are enough work per chunk to
// amortize a dynamic-schedule dispatch, and few enough that the last chunks balance the threads.
inline constexpr long long kChunkTriangles = 1024;
// Chunks per batch (64K triangles): stages 2 and 3 run batch after batch, so their memory is
// bounded by one batch whatever the mesh size (S1's 1.3M triangles: 379 -> 99 MiB; 2b55b1c).
inline constexpr long long kBatchChunks = 64;

template <class V>
inline constexpr std::size_t smooth_count_v = float_count_v<typename V::Smooth>;
template <class V>
inline constexpr std::size_t attribute_count_v = smooth_count_v<V> + float_count_v<typename V::NoPerspective>;

// A triangle ready for rasterization: exact edges plus what interpolation needs.
template <class V>
struct SetupTriangle {
    TriangleEdges edges;  // edges.bounds already clipped to the grid's scissor rectangle
    double inv_twice_area;  // 1 / (E_0 + E_1 + E_2)
    std::array<double, 3> inv_w;
    AttributePlane z;  // window depth
    std::array<AttributePlane, attribute_count_v<V>> attributes;  // smooth, then noperspective
    typename V::Flat flat;
    std::uint32_t primitive_id;
};

inline PixelRect intersect(const PixelRect& a, const PixelRect& b) {
    return {std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)};
}

struct TileGrid {
    int tile_size, columns, rows;
    // The pixels a draw may write: the viewport within the framebuffer, and within the scissor
    // rectangle when the scissor test is on. Setup clips every triangle's bounds to it, so
    // nothing outside it is binned or visited: the scissor test costs nothing per fragment.
    PixelRect scissor;

    int count() const { return columns * rows; }
    PixelRect tile(int index) const {
        const int tx = index % columns, ty = index / columns;
        return {tx * tile_size, ty * tile_size, (tx + 1) * tile_size, (ty + 1) * tile_size};
    }
};

inline TileGrid make_tile_grid(int width, int height, const RenderState& state) {
    TileGrid grid;
    grid.tile_size = state.tile_size;
    grid.columns = (width + state.tile_size - 1) / state.tile_size;
    grid.rows = (height + state.tile_size - 1) / state.tile_size;
    grid.scissor = intersect({state.viewport.x, state.viewport.y, state.viewport.x + state.viewport.width,
                              state.viewport.y + state.viewport.height},
                             {0, 0, width, height});
    if (state.scissor.enabled) {
        // In 64 bits: x + width may exceed INT_MAX (glScissor accepts any non-negative size).
        const auto end = [](int origin, int size) {
            return static_cast<int>(std::min<long long>(INT_MAX, static_cast<long long>(origin) + size));
        };
        grid.scissor = intersect(grid.scissor, {state.scissor.x, state.scissor.y, end(state.scissor.x, state.scissor.width),
                                                end(state.scissor.y, state.scissor.height)});
    }
    return grid;
}

// --- Filling the bins (primitive stage) -------------------------------------------------------

// Empties one chunk's triangles and bins before the chunk is set up again.
inline void begin_chunk(ChunkScratch& chunk) {
    chunk.triangles.clear();
    chunk.bins.clear();
}

// Appends a triangle to the chunk's store; `index` receives its chunk-local index for binning.
template <class V>
SetupTriangle<V>& store_triangle(ChunkScratch& chunk, std::uint32_t& index) {
    index = static_cast<std::uint32_t>(chunk.triangles.size());
    return chunk.triangles.emplace_back<SetupTriangle<V>>();
}

// Bins triangle `index` into every tile that `bounds` (already scissored, not empty) touches.
inline void bin_triangle(const TileGrid& grid, const PixelRect& bounds, std::uint32_t index, ChunkBins& bins) {
    const int ts = grid.tile_size;
    for (int ty = bounds.y0 / ts; ty <= (bounds.y1 - 1) / ts; ++ty) {
        for (int tx = bounds.x0 / ts; tx <= (bounds.x1 - 1) / ts; ++tx) {
            bins.add(static_cast<std::uint32_t>(ty * grid.columns + tx), index);
        }
    }
}

// After the chunk's last triangle: groups its bins by tile (a stable sort: submission order kept).
inline void finish_chunk(ChunkScratch& chunk, const TileGrid& grid) { chunk.bins.sort(grid.count()); }

// --- Reading the bins (raster stage) ----------------------------------------------------------

// Calls f(const SetupTriangle<V>&) for every triangle binned into `tile_index` by the batch's
// chunks, in submission order.
template <class V, class F>
void for_each_binned_triangle(std::span<const ChunkScratch> batch, int tile_index, F&& f) {
    for (const ChunkScratch& chunk : batch) {
        const SetupTriangle<V>* const triangles = chunk.triangles.data<SetupTriangle<V>>();
        const std::uint32_t* const bin = chunk.bins.triangles.data();
        for (std::uint32_t i = chunk.bins.offsets[tile_index]; i < chunk.bins.offsets[tile_index + 1]; ++i) {
            f(triangles[bin[i]]);
        }
    }
}

}  // namespace baryviz::detail
