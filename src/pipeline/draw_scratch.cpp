// The per-thread working memory of draw() (draw_scratch.hpp).
#include "baryviz/pipeline/draw_scratch.hpp"

namespace baryviz {

namespace {
thread_local DrawScratch scratch;
}  // namespace

DrawScratch& this_thread_draw_scratch() { return scratch; }

void release_draw_scratch() { scratch = DrawScratch{}; }

void ChunkBins::sort(int tile_count) {
    offsets.assign(static_cast<std::size_t>(tile_count) + 1, 0);
    const std::size_t n = pairs.size() / 2;
    for (std::size_t i = 0; i < n; ++i) ++offsets[pairs[2 * i] + 1];
    for (int t = 0; t < tile_count; ++t) offsets[t + 1] += offsets[t];
    triangles.resize(n);
    // Fill each tile's range front to back with a running cursor; offsets[t] ends as the end
    // of tile t, so shifting it back by one tile restores the starts.
    for (std::size_t i = 0; i < n; ++i) triangles[offsets[pairs[2 * i]]++] = pairs[2 * i + 1];
    for (int t = tile_count; t > 0; --t) offsets[t] = offsets[t - 1];
    offsets[0] = 0;
}

}  // namespace baryviz
