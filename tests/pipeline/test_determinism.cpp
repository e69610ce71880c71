// Bit-reproducibility: the same bytes for 1, 2 and 7 threads and tile sizes 8, 64 and 128, and
// for the raster stage's baseline and AVX2 builds (instruction_set.hpp).
#include "window_triangles.hpp"

#include "baryviz/pipeline/instruction_set.hpp"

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

ImageRGBA8 render_scene(const RandomScene& s, int threads, int tile, const RenderState& base = RenderState{}) {
    Framebuffer fb(203, 157);  // odd sizes: partial tiles and quads at the border
    fb.clear(glm::vec4(0.1f, 0.2f, 0.3f, 1.0f), 1.0f);
    RenderState state = base;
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

// The AVX2 build of the raster stage against the baseline build, on the paths a user's scalar
// shader takes: the default fragment operations, blending with the depth test off (every
// fragment reaches the blend), and the stencil test (the general path: the AVX2 build walks its
// tiles, the baseline shade_quad shades its quads). The reference images'
// lane-parallel shaders are compared in tests/vis/test_reference_images.cpp.
TEST_CASE("the raster stage's AVX2 build gives the baseline build's bytes") {
    if (!raster_uses_avx2(RenderState{})) {
        MESSAGE("this CPU (or build) has no AVX2 raster build: both renders below take the baseline build");
    }
    const RandomScene s = make_scene();
    RenderState blending;
    blending.depth_test = DepthTest::off;
    blending.blend.enabled = true;
    // dst · (1 − src) + src: the destination counts wherever triangles overlap (the shader's alpha is 1).
    blending.blend.src_rgb = BlendFactor::one;
    blending.blend.dst_rgb = BlendFactor::one_minus_src_color;
    RenderState stencil;
    stencil.stencil.enabled = true;
    // ref > stencil, incremented on a pass: at most the first two fragments of each pixel pass.
    stencil.stencil.front.function = stencil.stencil.back.function = StencilFunction::greater;
    stencil.stencil.front.ref = stencil.stencil.back.ref = 2;
    stencil.stencil.front.dppass = stencil.stencil.back.dppass = StencilOp::incr;
    int path = 0;
    for (RenderState state : {RenderState{}, blending, stencil}) {
        CAPTURE(path);
        state.instruction_set_dispatch = false;
        const ImageRGBA8 baseline = render_scene(s, 2, 64, state);
        std::size_t drawn = 0;  // pixels off the background's blue (77)
        for (std::size_t i = 0; i < baseline.pixels.size(); i += 4) drawn += baseline.pixels[i + 2] != 77;
        CHECK(drawn > baseline.pixels.size() / 8);
        state.instruction_set_dispatch = true;
        CHECK(render_scene(s, 2, 64, state).pixels == baseline.pixels);
        ++path;
    }
}
