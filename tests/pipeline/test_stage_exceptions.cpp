// An exception a shader functor throws reaches draw's caller from the stage's parallel loop
// (util/parallel_for.hpp) -- the lowest vertex's, chunk's or tile's, the same for any thread
// count -- instead of ending the program in std::terminate (an exception cannot leave an OpenMP
// parallel region).
#include "window_triangles.hpp"

#include "baryviz/pipeline/draw_primitives.hpp"

#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

using namespace baryviz;

namespace {

constexpr int kSize = 128;

// 3,000 small triangles over the view: three chunks of the primitive stage, every tile touched.
std::vector<glm::vec3> grid_triangles(std::vector<std::uint32_t>& indices) {
    std::vector<glm::vec3> v;
    for (int t = 0; t < 3000; ++t) {
        const float x = static_cast<float>((t * 7) % (kSize - 4)), y = static_cast<float>((t * 13) % (kSize - 4));
        for (const glm::vec3& p : {glm::vec3(x, y, 0.5f), glm::vec3(x + 3, y, 0.5f), glm::vec3(x, y + 3, 0.5f)}) {
            indices.push_back(static_cast<std::uint32_t>(v.size()));
            v.push_back(p);
        }
    }
    return v;
}

struct ThrowingVertexShader {
    using Input = glm::vec3;
    using Output = ShaderVertex<>;
    std::uint32_t bad_vertex;
    Output operator()(const glm::vec3& p, const VertexBuiltins& b) const {
        if (b.vertex_id >= bad_vertex) throw std::runtime_error("vertex " + std::to_string(b.vertex_id));
        return test::WindowSpaceVertexShader{float(kSize), float(kSize)}(p);
    }
};

struct ThrowingGeometryShader {
    using Output = ShaderVertex<>;
    std::uint32_t bad_primitive;
    void operator()(const std::array<ShaderVertex<>, 3>& in, std::uint32_t id, Emitter<Output>& out) const {
        if (id >= bad_primitive) throw std::runtime_error("primitive " + std::to_string(id));
        for (const auto& v : in) out.emit_vertex(v);
    }
};

// Throws in every fragment at or right of column `bad_x`: the tile of the lowest index with
// such a fragment is the one reported, whatever tile a thread reaches first.
struct ThrowingFragmentShader {
    static constexpr bool uses_derivatives = false;
    int bad_x;
    FragmentResult operator()(const Fragment<ShaderVertex<>>& f, glm::vec4& color) const {
        if (f.frag_coord.x >= static_cast<float>(bad_x)) {
            throw std::runtime_error("tile row " + std::to_string(static_cast<int>(f.frag_coord.y) / 64));
        }
        color = glm::vec4(1.0f);
        return FragmentResult::keep;
    }
};

struct WhiteShader {
    static constexpr bool uses_derivatives = false;
    FragmentResult operator()(const Fragment<ShaderVertex<>>&, glm::vec4& color) const {
        color = glm::vec4(1.0f);
        return FragmentResult::keep;
    }
};

template <class Draw>
std::string message_of(Draw&& draw_call) {
    try {
        draw_call();
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("an exception thrown by a vertex, geometry or fragment shader reaches draw's caller, the lowest one for any thread count") {
    std::vector<std::uint32_t> indices;
    const std::vector<glm::vec3> vertices = grid_triangles(indices);
    const std::span<const glm::vec3> v(vertices);
    const std::span<const std::uint32_t> i(indices);
    const test::WindowSpaceVertexShader window{float(kSize), float(kSize)};
    for (const int threads : {1, 2, 3}) {
        CAPTURE(threads);
        RenderState state;
        state.viewport = {0, 0, kSize, kSize};
        state.depth_test = DepthTest::off;
        state.threads = threads;
        state.tile_size = 64;  // 2 × 2 tiles
        Framebuffer fb(kSize, kSize);
        CHECK(message_of([&] { draw(fb, state, ThrowingVertexShader{5000}, WhiteShader{}, v, i); }) == "vertex 5000");
        CHECK(message_of([&] { draw(fb, state, window, ThrowingGeometryShader{2500}, WhiteShader{}, v, i); }) == "primitive 2500");
        // Tiles in row-major order from the bottom: tile 1 (x >= 64, bottom row) is the lowest
        // with a fragment at x >= 100.
        CHECK(message_of([&] { draw(fb, state, window, ThrowingFragmentShader{100}, v, i); }) == "tile row 0");
        // Points: the same loops (line_point_draw.hpp).
        CHECK(message_of([&] {
                  draw_elements(fb, state, ThrowingVertexShader{4000}, WhiteShader{}, v, PrimitiveTopology::points, i);
              }) == "vertex 4000");
        CHECK(message_of([&] {
                  draw_elements(fb, state, window, ThrowingFragmentShader{100}, v, PrimitiveTopology::lines, i);
              }) == "tile row 0");
        // And a draw that throws nothing still draws: triangle 0 covers pixel (0, 0).
        Framebuffer clean(kSize, kSize);
        draw(clean, state, window, WhiteShader{}, v, i);
        CHECK(clean.color(0, 0) == glm::vec4(1.0f));
        CHECK(clean.color(kSize - 1, kSize - 1) == glm::vec4(0.0f));
    }
}
