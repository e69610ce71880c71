#pragma once
// Test helpers: draw triangles given directly in window coordinates through the full
// pipeline, and record per-pixel coverage counts and the last primitive id.
#include "baryviz/pipeline/draw.hpp"

#include <glm/glm.hpp>
#include <vector>

namespace baryviz::test {

// Vertex shader for window-space input: x, y in pixels (origin bottom-left), z in [0, 1].
// Exact for coordinates on the 1/256 grid when the viewport sides are powers of two.
struct WindowSpaceVertexShader {
    using Input = glm::vec3;
    using Output = ShaderVertex<>;
    float width, height;
    Output operator()(const glm::vec3& p) const {
        Output o;
        o.position = glm::vec4(p.x * (2.0f / width) - 1.0f, p.y * (2.0f / height) - 1.0f, p.z * 2.0f - 1.0f, 1.0f);
        return o;
    }
};

// Counts, per pixel, how many fragments were shaded there; stores the last primitive id.
// Each pixel belongs to one tile, so the counters are never written by two threads at once.
struct CountingFragmentShader {
    static constexpr bool uses_derivatives = false;
    int width;
    std::vector<int>* counts;
    std::vector<int>* last_id;
    FragmentResult operator()(const Fragment<ShaderVertex<>>& f, glm::vec4& color) const {
        const int x = static_cast<int>(f.frag_coord.x), y = static_cast<int>(f.frag_coord.y);
        (*counts)[static_cast<std::size_t>(y) * width + x] += 1;
        (*last_id)[static_cast<std::size_t>(y) * width + x] = static_cast<int>(f.primitive_id);
        color = glm::vec4(1.0f);
        return FragmentResult::keep;
    }
};

struct CoverageResult {
    std::vector<int> counts;   // row 0 = bottom (GL window rows)
    std::vector<int> last_id;  // -1 where nothing was drawn
};

inline CoverageResult draw_window_triangles(int width, int height, const std::vector<glm::vec3>& vertices,
                                            const std::vector<std::uint32_t>& indices, RenderState state = {}) {
    CoverageResult r;
    r.counts.assign(static_cast<std::size_t>(width) * height, 0);
    r.last_id.assign(static_cast<std::size_t>(width) * height, -1);
    Framebuffer fb(width, height);
    state.viewport = {0, 0, width, height};
    state.depth_test = DepthTest::off;
    draw(fb, state, WindowSpaceVertexShader{static_cast<float>(width), static_cast<float>(height)},
         CountingFragmentShader{width, &r.counts, &r.last_id}, std::span<const glm::vec3>(vertices),
         std::span<const std::uint32_t>(indices));
    return r;
}

}  // namespace baryviz::test
