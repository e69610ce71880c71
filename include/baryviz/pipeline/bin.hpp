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
//   * tile classification (bin_triangle, classify_tile): a triangle whose bounds touch more
//     than one tile is binned only into the tiles where a pixel centre can be covered; each
//     tile of its bounding box is counted as outside (skipped), partial or full (binned) in
//     the chunk's BinCounts (draw_scratch.hpp; this_thread_bin_counts() sums them) -- the
//     trivial reject / trivial accept test of Mesa llvmpipe's lp_setup_bin_triangle
//     (lp_setup_tri.c), on pixel centres instead of tile corners;
//   * tiny triangles (tiny_triangle_tile, tiny_quad_masks): a triangle whose bounds lie within
//     2 × 2 quads of one tile has its up to 16 pixel centres tested once by setup -- dropped
//     when none is covered (counted as tiny_empty), else binned with its quads' lane masks
//     (SetupTriangle::quad_masks; counted as tiny), which the raster stage shades untested;
//   * full tiles (bin entries: kBinFullTile): a tile whose every pixel centre within the
//     triangle's bounds is covered is binned with that verdict, and the raster stage shades its
//     quads with the lanes in the tile and the bounds, testing no edge (rasterize_in_tile);
//   * reading: for_each_binned_triangle, a tile's triangles across a batch in submission order
//     (raster stage);
//   * multisampled framebuffers (TileGrid::sample_margin = 1): a triangle's bounds are widened
//     by a pixel (raster_bounds; a sample lies within half a pixel of its centre) and tiles are
//     classified on their samples (classify_tile_samples), so every tile with a covered sample
//     gets the triangle. With margin 0 (single-sample) both are the pixel-centre versions.
// Does NOT:
//   * set triangles up or cull them (primitive.hpp), nor rasterize them (tile_raster.hpp);
//   * own memory: the triangles and bins live in a ChunkScratch (draw_scratch.hpp), reused
//     from draw to draw;
//   * mark full tiles on a multisampled grid (the multisample raster path tests every sample);
//   * test a triangle that is not tiny and whose bounds lie in one tile: it is binned there
//     untested (the tile's rasterize_in_tile tests its quads anyway), counted as single_tile.
//
// Order: each chunk of kChunkTriangles consecutive triangles has its own bins, filled by one
// thread in submission order; a tile's reader walks the batch's chunks in chunk order. So every
// tile sees its triangles in submission order, with no lock and no merge.
//
// Limits: the test is exact per edge, not for the triangle: a tile is skipped only when one
// edge alone excludes all its pixel centres, so it never skips a tile with a covered centre,
// but a tile near a vertex, where two edges each exclude part of it, can be binned as partial
// and cover nothing (one empty rasterize_in_tile: correct, only slower). The corner values are
// the same 64-bit products as coverage's (the corners are pixels of the bounds), so they do
// not overflow where coverage does not.
#include "baryviz/pipeline/draw_scratch.hpp"
#include "baryviz/pipeline/interpolation.hpp"
#include "baryviz/pipeline/raster.hpp"
#include "baryviz/pipeline/render_state.hpp"
#include "baryviz/pipeline/setup.hpp"
#include "baryviz/pipeline/shader.hpp"
#include "baryviz/util/error.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <climits>
#include <cstdint>
#include <span>
#include <string>
#include <type_traits>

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
    // A tiny triangle's coverage (tiny_quad_masks), else 0: the raster stage shades these
    // quads, with these lanes, and tests nothing. Last, so that no other member moves.
    std::uint16_t quad_masks;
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
    // 1 for a multisampled framebuffer, else 0: the pixels a triangle may cover extend this far
    // beyond the pixel-centre bounds setup computes (a sample lies within half a pixel of its
    // centre; multisample.hpp). raster_bounds widens them, classify_tile_samples bins by it.
    int sample_margin = 0;

    // log2(tile_size) when it is a power of two (the default 64), else −1: tile_of shifts then.
    int tile_shift = -1;

    int count() const { return columns * rows; }
    // The tile column (or row) of pixel column (or row) v >= 0.
    int tile_of(int v) const { return tile_shift >= 0 ? v >> tile_shift : v / tile_size; }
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
    if ((state.tile_size & (state.tile_size - 1)) == 0) grid.tile_shift = std::countr_zero(static_cast<unsigned>(state.tile_size));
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

// The grid of a draw into a framebuffer that is `multisampled` (Framebuffer::multisampled).
inline TileGrid make_tile_grid(int width, int height, const RenderState& state, bool multisampled) {
    TileGrid grid = make_tile_grid(width, height, state);
    grid.sample_margin = multisampled ? 1 : 0;
    return grid;
}

// The pixels of a triangle whose centre bounds (setup.hpp) are `b` that the raster stage must
// visit on this grid: `b` itself, or widened by the sample margin (before the scissor clip).
inline PixelRect raster_bounds(const PixelRect& b, const TileGrid& grid) {
    if (grid.sample_margin == 0) [[likely]] return b;
    return {b.x0 - grid.sample_margin, b.y0 - grid.sample_margin, b.x1 + grid.sample_margin, b.y1 + grid.sample_margin};
}

// --- Filling the bins (primitive stage) -------------------------------------------------------

// Empties one chunk's triangles and bins before the chunk is set up again.
inline void begin_chunk(ChunkScratch& chunk) {
    chunk.triangles.clear();
    chunk.bins.clear();
}

// A bin entry (ChunkBins::triangles): the triangle's chunk-local index in bits 0-30, and in
// bit 31 the binner's verdict that the tile is FULL -- every pixel centre of the tile within the
// triangle's bounds is covered (classify_tile) -- so that the raster stage shades its quads
// without testing an edge (rasterize_in_tile). Set on single-sample grids only (the multisample
// raster path tests every sample, and reads the index alone).
inline constexpr std::uint32_t kBinFullTile = 1u << 31;
inline constexpr std::uint32_t kBinIndexMask = kBinFullTile - 1u;

// Appends a triangle to the chunk's store; `index` receives its chunk-local index for binning.
// The primitive stage keeps a chunk within 2^31 triangles (process_chunk: throw_chunk_overflow).
template <class V>
SetupTriangle<V>& store_triangle(ChunkScratch& chunk, std::uint32_t& index) {
    index = static_cast<std::uint32_t>(chunk.triangles.size());
    return chunk.triangles.emplace_back<SetupTriangle<V>>();
}

// A chunk's triangles past kBinIndexMask: a geometry stage emitting some two million triangles
// per input one (their store would need hundreds of GiB first). Out of line and cold: checked
// once per emitted triangle.
[[noreturn, gnu::noinline, gnu::cold]] inline void throw_chunk_overflow() {
    throw InputError("draw: more than 2^31 triangles in one chunk of " + std::to_string(kChunkTriangles) + " primitives");
}

enum class TileCoverage { outside, partial, full };

// Which pixel centres of `r` (non-empty; pixels x0 <= x < x1, y0 <= y < y1) the triangle
// covers, from each edge at two corners of r's centre grid. E_i = a·x + b·y + c is linear, so
// over the centres of r it is largest at the corner (x1 − 1 if a > 0 else x0, y1 − 1 if b > 0
// else y0) and smallest at the opposite one. Coverage is E_i + bias_i >= 0 for all i
// (setup.hpp, the fill rule; GL 4.6 §14.6.1): if the largest value fails it for some edge, no
// centre of r is covered (outside); if the smallest passes it for every edge, all are (full);
// else partial.
inline TileCoverage classify_tile(const TriangleEdges& t, const PixelRect& r) {
    const int bits = t.subpixel_bits;
    const std::int64_t lo_x = std::int64_t{r.x0} << bits, hi_x = std::int64_t{r.x1 - 1} << bits;
    const std::int64_t lo_y = std::int64_t{r.y0} << bits, hi_y = std::int64_t{r.y1 - 1} << bits;
    bool full = true;
    for (const EdgeFunction& e : t.edge) {
        const std::int64_t largest = e.at(e.a > 0 ? hi_x : lo_x, e.b > 0 ? hi_y : lo_y) + e.bias;
        if (largest < 0) return TileCoverage::outside;
        const std::int64_t smallest = e.at(e.a > 0 ? lo_x : hi_x, e.b > 0 ? lo_y : hi_y) + e.bias;
        full = full && smallest >= 0;
    }
    return full ? TileCoverage::full : TileCoverage::partial;
}

// classify_tile for the SAMPLES of the pixels of `r` on a multisampled grid, conservatively: a
// sample lies at most h = 2^(bits−1) sub-pixel units from its pixel's centre on each axis, so
// over the samples of r's pixels E_i is at most its largest centre value + (|a| + |b|)·h and at
// least its smallest − (|a| + |b|)·h. Outside only when no sample of r can be covered.
inline TileCoverage classify_tile_samples(const TriangleEdges& t, const PixelRect& r) {
    const int bits = t.subpixel_bits;
    const std::int64_t h = std::int64_t{1} << (bits - 1);
    const std::int64_t lo_x = std::int64_t{r.x0} << bits, hi_x = std::int64_t{r.x1 - 1} << bits;
    const std::int64_t lo_y = std::int64_t{r.y0} << bits, hi_y = std::int64_t{r.y1 - 1} << bits;
    bool full = true;
    for (const EdgeFunction& e : t.edge) {
        const std::int64_t slack = ((e.a < 0 ? -e.a : e.a) + (e.b < 0 ? -e.b : e.b)) * h;
        const std::int64_t largest = e.at(e.a > 0 ? hi_x : lo_x, e.b > 0 ? hi_y : lo_y) + e.bias + slack;
        if (largest < 0) return TileCoverage::outside;
        const std::int64_t smallest = e.at(e.a > 0 ? lo_x : hi_x, e.b > 0 ? lo_y : hi_y) + e.bias - slack;
        full = full && smallest >= 0;
    }
    return full ? TileCoverage::full : TileCoverage::partial;
}

// Bins triangle `index` of `chunk` (edges.bounds already scissored, not empty): into the one
// tile its bounds touch, or else into each tile of its bounding box that classify_tile does
// not find outside (within the bounds: the pixels the raster stage would test). Counts each
// outcome in chunk.bin_counts.
inline void bin_triangle(const TileGrid& grid, const TriangleEdges& edges, std::uint32_t index, ChunkScratch& chunk) {
    const PixelRect& bounds = edges.bounds;
    const int ts = grid.tile_size;
    const int tx0 = grid.tile_of(bounds.x0), tx1 = grid.tile_of(bounds.x1 - 1);
    const int ty0 = grid.tile_of(bounds.y0), ty1 = grid.tile_of(bounds.y1 - 1);
    if (tx0 == tx1 && ty0 == ty1) {
        chunk.bins.add(static_cast<std::uint32_t>(ty0 * grid.columns + tx0), index);
        ++chunk.bin_counts.single_tile;
        return;
    }
    BinCounts counts;
    for (int ty = ty0; ty <= ty1; ++ty) {
        for (int tx = tx0; tx <= tx1; ++tx) {
            const PixelRect r = intersect({tx * ts, ty * ts, (tx + 1) * ts, (ty + 1) * ts}, bounds);
            std::uint32_t entry = index;
            switch (grid.sample_margin == 0 ? classify_tile(edges, r) : classify_tile_samples(edges, r)) {
            case TileCoverage::outside: ++counts.outside; continue;
            case TileCoverage::partial: ++counts.partial; break;
            case TileCoverage::full:
                ++counts.full;
                if (grid.sample_margin == 0) entry |= kBinFullTile;
                break;
            }
            chunk.bins.add(static_cast<std::uint32_t>(ty * grid.columns + tx), entry);
        }
    }
    chunk.bin_counts += counts;
}

// Tiny triangles (a fast path of Mesa llvmpipe's kind, lp_setup_tri.c's small-triangle
// rasterization): on a single-sample grid, a triangle whose bounds (scissored, not empty) lie in
// one tile and within 2 × 2 quads -- quad origins quad_origin(x0) .. quad_origin(x1 − 1) at most
// 2 apart on each axis, at most 16 pixel centres -- has the coverage of those quads computed once
// by setup. Most of S1's 1.3M triangles are (1 to 2 pixels each). Returns the tile's index, or
// −1 for a triangle that is not tiny.
inline int tiny_triangle_tile(const TileGrid& grid, const PixelRect& b) {
    if (grid.sample_margin != 0) return -1;
    if ((((b.x1 - 1) & ~1) - (b.x0 & ~1)) > 2 || (((b.y1 - 1) & ~1) - (b.y0 & ~1)) > 2) return -1;
    const int tx = grid.tile_of(b.x0), ty = grid.tile_of(b.y0);
    if (grid.tile_of(b.x1 - 1) != tx || grid.tile_of(b.y1 - 1) != ty) return -1;
    return ty * grid.columns + tx;
}

// The covered lanes of a tiny triangle's (up to) four quads, 4 bits each, within its bounds r
// (the pixels of its tile it may cover): bits 4k .. 4k + 3 for the quad whose lane 0 is pixel
// (quad_origin(r.x0) + 2 (k & 1), quad_origin(r.y0) + 2 (k >> 1)), lane i of a quad its pixel
// (x + (i & 1), y + (i >> 1)) (shader.hpp, Fragment::quad), so that k runs over the quads in the
// raster stage's order (rows bottom to top, quads left to right); the lanes outside r are 0.
// 0 when no centre is covered: setup then drops the triangle before binning it. Each centre of
// r is tested once, by covers_pixel's test
// (E_i + bias_i >= 0 for all i, read as: the sign bit of the three values' OR is clear), the
// values stepped exactly from r's first pixel by a_i·2^bits per pixel right and b_i·2^bits per
// pixel up. Limits: 64-bit values at pixels of the bounds, exact as covers_pixel's.
inline std::uint16_t tiny_quad_masks(const TriangleEdges& t, const PixelRect& r) {
    const int bits = t.subpixel_bits;
    const std::int64_t px = std::int64_t{r.x0} << bits, py = std::int64_t{r.y0} << bits;
    std::array<std::int64_t, 3> row, step_x, step_y;
    for (int i = 0; i < 3; ++i) {
        const EdgeFunction& e = t.edge[i];
        row[i] = e.a * px + e.b * py + e.c + e.bias;
        step_x[i] = e.a * (std::int64_t{1} << bits);
        step_y[i] = e.b * (std::int64_t{1} << bits);
    }
    // Pixel (X, Y) of the 4 × 4 block from (quad_origin(r.x0), quad_origin(r.y0)) is bit
    // 4 (Y − y0) + (X − x0) here.
    unsigned pixels = 0;
    const int first = 4 * (r.y0 & 1) + (r.x0 & 1), width = r.x1 - r.x0, height = r.y1 - r.y0;
    for (int j = 0; j < height; ++j) {
        std::int64_t v0 = row[0], v1 = row[1], v2 = row[2];
        for (int i = 0; i < width; ++i) {
            pixels |= static_cast<unsigned>(static_cast<std::uint64_t>(~(v0 | v1 | v2)) >> 63) << (first + 4 * j + i);
            v0 += step_x[0];
            v1 += step_x[1];
            v2 += step_x[2];
        }
        row[0] += step_y[0];
        row[1] += step_y[1];
        row[2] += step_y[2];
    }
    // Rows of the block -> quads: bits 2-3 (row y0, quad 1) and 4-5 (row y0 + 1, quad 0) swap
    // places, and so do bits 10-11 and 12-13 (rows y0 + 2, y0 + 3).
    return static_cast<std::uint16_t>((pixels & 0xC3C3u) | ((pixels & 0x0C0Cu) << 2) | ((pixels & 0x3030u) >> 2));
}

// Bins a tiny triangle into its tile (tiny_triangle_tile).
inline void bin_tiny_triangle(int tile, std::uint32_t index, ChunkScratch& chunk) {
    chunk.bins.add(static_cast<std::uint32_t>(tile), index);
    ++chunk.bin_counts.tiny;
}

// After the chunk's last triangle: groups its bins by tile (a stable sort: submission order kept).
inline void finish_chunk(ChunkScratch& chunk, const TileGrid& grid) { chunk.bins.sort(grid.count()); }

// --- Reading the bins (raster stage) ----------------------------------------------------------

// Calls f(const SetupTriangle<V>&, std::uint32_t entry) -- or f(const SetupTriangle<V>&) when
// f takes one argument -- for every triangle binned into `tile_index` by the batch's chunks, in
// submission order; `entry` is its bin entry, whose kBinFullTile bit says the tile is full for
// it (passed whole: testing the bit where it is needed, after the tiny triangles, costs S1 one
// instruction a triangle less than a bool made here).
template <class V, class F>
void for_each_binned_triangle(std::span<const ChunkScratch> batch, int tile_index, F&& f) {
    for (const ChunkScratch& chunk : batch) {
        const SetupTriangle<V>* const triangles = chunk.triangles.data<SetupTriangle<V>>();
        const std::uint32_t* const bin = chunk.bins.triangles.data();
        for (std::uint32_t i = chunk.bins.offsets[tile_index]; i < chunk.bins.offsets[tile_index + 1]; ++i) {
            const std::uint32_t entry = bin[i];
            if constexpr (std::is_invocable_v<F&, const SetupTriangle<V>&, std::uint32_t>) {
                f(triangles[entry & kBinIndexMask], entry);
            } else {
                f(triangles[entry & kBinIndexMask]);
            }
        }
    }
}

}  // namespace baryviz::detail
