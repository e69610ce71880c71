#pragma once
// The working memory of draw(): kept between draws, so that a repeated frame allocates nothing.
//
// A draw needs memory proportional to its vertex count (shaded and projected vertices) and to
// one batch of triangles (setup triangles and bins; draw.hpp). Allocating it afresh every frame
// costs a page fault per 4 KiB touched, which on a virtual machine can cost more than the
// rasterization itself, and with two threads the faults serialize on the kernel's memory map
// lock. So, like a GL context's memory pools, the buffers live on: one DrawScratch per calling
// thread (each thread that calls draw() has its own; OpenMP workers only write into the
// caller's), grown as needed and never shrunk until release_draw_scratch().
//
// What it holds never changes a pixel: every buffer is fully written before it is read.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>
#include <vector>

namespace baryviz {

// Raw, reusable storage for an array of one trivially copyable type at a time.
class ScratchArray {
public:
    // Room for `count` objects of T, contents unspecified; the array's size becomes `count`.
    template <class T>
    T* resize(std::size_t count) {
        check<T>();
        reserve_bytes(count * sizeof(T));
        size_ = count;
        return data<T>();
    }
    // Appends one default-initialized T and returns it.
    template <class T>
    T& emplace_back() {
        check<T>();
        if ((size_ + 1) * sizeof(T) > capacity_bytes()) reserve_bytes(std::max<std::size_t>(2 * capacity_bytes(), 64 * sizeof(T)));
        return *::new (static_cast<void*>(data<T>() + size_++)) T;
    }
    template <class T>
    T* data() {
        return std::launder(reinterpret_cast<T*>(storage_.data()));
    }
    template <class T>
    const T* data() const {
        return std::launder(reinterpret_cast<const T*>(storage_.data()));
    }
    std::size_t size() const { return size_; }
    void clear() { size_ = 0; }
    // Drops the last object (size() > 0): the primitive stage's take-back of a triangle it
    // stored, then found to cover nothing.
    void pop_back() { --size_; }

private:
    template <class T>
    static constexpr void check() {
        static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                      "ScratchArray holds trivially copyable types only");
        static_assert(alignof(T) <= alignof(std::max_align_t), "over-aligned type");
    }
    std::size_t capacity_bytes() const { return storage_.size() * sizeof(std::max_align_t); }
    void reserve_bytes(std::size_t bytes) {  // keeps the contents (they are trivially copyable)
        const std::size_t blocks = (bytes + sizeof(std::max_align_t) - 1) / sizeof(std::max_align_t);
        if (blocks > storage_.size()) storage_.resize(blocks);
    }

    std::vector<std::max_align_t> storage_;
    std::size_t size_ = 0;
};

// The bins of one chunk of consecutive triangles (draw.hpp), by a counting sort: the triangles
// overlapping tile t are triangles[offsets[t] .. offsets[t + 1]), in submission order.
struct ChunkBins {
    std::vector<std::uint32_t> pairs;      // (tile, triangle) as appended during setup
    std::vector<std::uint32_t> offsets;    // tile count + 1
    std::vector<std::uint32_t> triangles;  // chunk-local triangle indices, grouped by tile

    void clear() { pairs.clear(); }
    void add(std::uint32_t tile, std::uint32_t triangle) {
        pairs.push_back(tile);
        pairs.push_back(triangle);
    }
    // Groups the pairs by tile, keeping their order within each tile (a stable counting sort).
    void sort(int tile_count);
};

// What binning did with the triangles of a chunk (bin.hpp, bin_triangle): one count per
// triangle whose bounds lie in one tile, one per tile of a larger bounding box, one per tiny
// triangle (bounds within 2 × 2 quads of one tile, single-sample: bin.hpp, tiny_quad_masks).
struct BinCounts {
    std::uint64_t single_tile = 0;  // triangles binned into the one tile their bounds touch, untested
    std::uint64_t outside = 0;      // tiles skipped: no pixel centre of the tile within the bounds is covered
    std::uint64_t partial = 0;      // tiles binned: a centre may be covered (not necessarily one is)
    std::uint64_t full = 0;         // tiles binned: every centre of the tile within the bounds is covered
    std::uint64_t tiny = 0;         // tiny triangles binned with their quads' coverage (some centre covered)
    std::uint64_t tiny_empty = 0;   // tiny triangles dropped before binning: no pixel centre covered

    BinCounts& operator+=(const BinCounts& o) {
        single_tile += o.single_tile;
        outside += o.outside;
        partial += o.partial;
        full += o.full;
        tiny += o.tiny;
        tiny_empty += o.tiny_empty;
        return *this;
    }
    bool operator==(const BinCounts&) const = default;
};

// One chunk's working memory: its setup triangles and their bins. Chunks are filled by
// different threads side by side (draw.hpp's primitive stage, dynamic schedule), and each
// appends to its own arrays and counts, so each chunk has cache lines of its own: packed, two
// neighbours' vector ends and counts shared a line, and S4's setup and binning took 2.5 times
// as much CPU time at 2 threads as at 1. 128 bytes, two lines: Intel's spatial prefetcher
// fetches lines in pairs.
struct alignas(128) ChunkScratch {
    ScratchArray triangles;
    ChunkBins bins;
    BinCounts bin_counts;  // accumulates across draws; not emptied by begin_chunk (bin.hpp)
};

struct DrawScratch {
    ScratchArray shaded;     // vertex shader outputs, one per vertex
    ScratchArray projected;  // clip codes and snapped positions, one per vertex
    std::vector<ChunkScratch> chunks;  // one batch's chunks
};

// The calling thread's scratch (created on first use).
DrawScratch& this_thread_draw_scratch();

// Frees the calling thread's scratch memory; the next draw allocates it again. Also sets the
// bin counts below back to zero.
void release_draw_scratch();

// The bin counts of every draw the calling thread made since reset_bin_counts() (or since its
// scratch was created or released), summed over the chunks (each chunk is filled by one
// OpenMP worker at a time, into the caller's scratch). Exact integers: the same for every
// thread count. For tests and measurements: reset, draw, read.
inline BinCounts this_thread_bin_counts() {
    BinCounts sum;
    for (const ChunkScratch& chunk : this_thread_draw_scratch().chunks) sum += chunk.bin_counts;
    return sum;
}
inline void reset_bin_counts() {
    for (ChunkScratch& chunk : this_thread_draw_scratch().chunks) chunk.bin_counts = BinCounts{};
}

}  // namespace baryviz
