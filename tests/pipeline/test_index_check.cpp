// draw()'s index check (draw.hpp, check_indices): the FIRST index out of range is the one the
// InputError names, whatever the thread count and wherever it lies in its block of 256.
#include "window_triangles.hpp"

#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace baryviz;

namespace {

// The error message of drawing `indices` over 3 vertices at `threads` threads ("" if none).
std::string index_error(const std::vector<std::uint32_t>& indices, int threads) {
    const std::vector<glm::vec3> vertices = {{1.0f, 1.0f, 0.5f}, {5.0f, 1.0f, 0.5f}, {1.0f, 5.0f, 0.5f}};
    RenderState state;
    state.threads = threads;
    try {
        test::draw_window_triangles(16, 16, vertices, indices, state);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("the index check names the first index out of range at 1, 2 and 7 threads") {
    constexpr std::size_t kCount = 3 * 100001;  // not a multiple of 256: a partial last block
    for (const int threads : {1, 2, 7}) {
        CAPTURE(threads);
        std::vector<std::uint32_t> indices(kCount);
        for (std::size_t i = 0; i < kCount; ++i) indices[i] = static_cast<std::uint32_t>(i % 3);
        CHECK(index_error(indices, threads).empty());
        indices[kCount - 1] = 3;  // = the vertex count: the last index, alone in the last block
        CHECK(index_error(indices, threads) == "draw: index 3 at position 300002 is out of range (3 vertices)");
        indices[250001] = 7;
        indices[123457] = 4294967295u;
        CHECK(index_error(indices, threads) ==
              "draw: index 4294967295 at position 123457 is out of range (3 vertices)");
        indices[123456] = 5;  // the same block of 256, one before
        indices[77] = 9;      // the first block
        CHECK(index_error(indices, threads) == "draw: index 9 at position 77 is out of range (3 vertices)");
        indices[0] = 3;
        CHECK(index_error(indices, threads) == "draw: index 3 at position 0 is out of range (3 vertices)");
    }
}
