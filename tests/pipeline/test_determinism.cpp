// Bit-reproducibility: the same bytes for 1, 2 and 7 threads and tile sizes 8, 64 and 128.
#include "window_triangles.hpp"

#include <doctest/doctest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <random>

using namespace baryviz;

namespace {

struct Shade {
    glm::vec3 color;
    glm::vec2 uv;
};
using ShadedVertex = ShaderVertex<Shade>;

struct SceneVertexShader {
    struct Input {
        glm::vec3 position;
        glm::vec3 color;
    };
    using Output = ShadedVertex;
    glm::mat4 mvp;
    Output operator()(const Input& in) const {
        Output o;
        o.position = mvp * glm::vec4(in.position, 1.0f);
        o.smooth.color = in.color;
        o.smooth.uv = glm::vec2(in.position.x, in.position.y);
        return o;
    }
};

// Uses derivatives (a wireframe-like darkening near edges) so helper lanes matter too.
struct SceneFragmentShader {
    FragmentResult operator()(const Fragment<ShadedVertex>& f, glm::vec4& color) const {
        auto bary = [](const Fragment<ShadedVertex>& g) { return g.barycentric; };
        const glm::vec3 width = fwidth(f, bary);
        const glm::vec3 edge = f.barycentric / glm::max(width, glm::vec3(1e-6f));
        const float line = glm::clamp(std::min({edge.x, edge.y, edge.z}), 0.0f, 1.0f);
        color = glm::vec4(f.smooth.color * line, 1.0f) + glm::vec4(f.smooth.uv.x * 0.01f, 0.0f, 0.0f, 0.0f);
        return FragmentResult::keep;
    }
};

struct RandomScene {
    std::vector<SceneVertexShader::Input> vertices;
    std::vector<std::uint32_t> indices;
};

RandomScene make_scene() {
    std::mt19937_64 rng(31337);
    std::uniform_real_distribution<float> pos(-1.5f, 1.5f), depth(-6.0f, -2.0f), col(0.0f, 1.0f), small(-0.4f, 0.4f);
    RandomScene s;
    for (int t = 0; t < 3000; ++t) {
        const glm::vec3 c(pos(rng), pos(rng), depth(rng));
        for (int k = 0; k < 3; ++k) {
            s.vertices.push_back({c + glm::vec3(small(rng), small(rng), small(rng)), glm::vec3(col(rng), col(rng), col(rng))});
            s.indices.push_back(static_cast<std::uint32_t>(s.vertices.size() - 1));
        }
    }
    // A few huge triangles crossing the near plane.
    for (int t = 0; t < 8; ++t) {
        for (int k = 0; k < 3; ++k) {
            s.vertices.push_back({glm::vec3(pos(rng) * 40.0f, pos(rng) * 40.0f, pos(rng) * 10.0f), glm::vec3(col(rng), col(rng), col(rng))});
            s.indices.push_back(static_cast<std::uint32_t>(s.vertices.size() - 1));
        }
    }
    return s;
}

ImageRGBA8 render_scene(const RandomScene& s, int threads, int tile) {
    Framebuffer fb(203, 157);  // odd sizes: partial tiles and quads at the border
    fb.clear(glm::vec4(0.1f, 0.2f, 0.3f, 1.0f), 1.0f);
    RenderState state;
    state.viewport = {0, 0, 203, 157};
    state.threads = threads;
    state.tile_size = tile;
    const glm::mat4 proj = glm::perspective(glm::radians(50.0f), 203.0f / 157.0f, 0.5f, 50.0f);
    draw(fb, state, SceneVertexShader{proj}, SceneFragmentShader{}, std::span<const SceneVertexShader::Input>(s.vertices),
         std::span<const std::uint32_t>(s.indices));
    return fb.read_rgba8();
}

}  // namespace

TEST_CASE("images are byte-identical for 1, 2 and 7 threads and tile sizes 8, 64 and 128") {
    const RandomScene s = make_scene();
    const ImageRGBA8 reference = render_scene(s, 1, 64);
    std::size_t non_background = 0;
    for (std::size_t i = 0; i < reference.pixels.size(); i += 4) non_background += reference.pixels[i + 2] != 77;
    CHECK(non_background > reference.pixels.size() / 8);  // the scene is not empty
    for (int threads : {1, 2, 7}) {
        for (int tile : {8, 64, 128}) {
            CAPTURE(threads);
            CAPTURE(tile);
            CHECK(render_scene(s, threads, tile).pixels == reference.pixels);
        }
    }
}

TEST_CASE("rendering the same scene twice gives the same bytes") {
    const RandomScene s = make_scene();
    CHECK(render_scene(s, 2, 32).pixels == render_scene(s, 2, 32).pixels);
}
