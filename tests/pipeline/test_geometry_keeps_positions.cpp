// A geometry stage that keeps positions (shader.hpp, geometry_shader_keeps_positions): culled
// and zero-area triangles are rejected before it runs, with the pixels of running it; a stage
// that breaks the promise, or throws, is an exception at draw's caller for any thread count.
#include "window_triangles.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <random>
#include <stdexcept>
#include <string>

using namespace baryviz;

namespace {

constexpr int kSize = 128;

struct PrimitiveColor {
    glm::vec4 color;
};
using ColoredVertex = ShaderVertex<None, None, PrimitiveColor>;

// Emits its input unchanged with a colour made from its primitive id, and counts its invocations.
// `Keeps` is the trait; `moved_corner` >= 0 breaks the promise at that corner of every triangle.
template <bool Keeps>
struct ColoringGeometryShader {
    static constexpr bool keeps_positions = Keeps;
    using Output = ColoredVertex;
    std::atomic<long long>* invocations;
    int moved_corner = -1;
    void operator()(const std::array<ShaderVertex<>, 3>& in, std::uint32_t id, Emitter<Output>& out) const {
        invocations->fetch_add(1, std::memory_order_relaxed);
        const glm::vec4 color(static_cast<float>(id % 7u) / 7.0f, static_cast<float>(id % 11u) / 11.0f,
                              static_cast<float>(id % 13u) / 13.0f, 1.0f);
        for (int i = 0; i < 3; ++i) {
            Output o{in[i].position, {}, {}, {color}};
            if (i == moved_corner) o.position.x += 1.0f / 64.0f;
            out.emit_vertex(o);
        }
        out.end_primitive();
    }
};

struct WhiteShader {
    static constexpr bool uses_derivatives = false;
    FragmentResult operator()(const Fragment<ShaderVertex<>>&, glm::vec4& color) const {
        color = glm::vec4(1.0f);
        return FragmentResult::keep;
    }
};

struct FlatColorShader {
    static constexpr bool uses_derivatives = false;
    FragmentResult operator()(const Fragment<ColoredVertex>& f, glm::vec4& color) const {
        color = f.flat.color;
        return FragmentResult::keep;
    }
};

// Window-space triangles on the pixel grid (snapping is exact, so the faces and the zero areas
// are known from the integers): both windings, a zero-area one in every seven, with random
// depths; one in ten wholly beyond the far plane, one in ten across it (clipped: left to setup
// whatever its face or area). (Not the x or y planes: those are the guard band's, far outside
// the view, fixed_point.hpp.) 3,000 triangles: three chunks of the primitive stage.
enum class Kind { outside, clipped, zero_area, front, back };

struct Scene {
    std::vector<glm::vec3> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<Kind> kinds;  // per triangle
    long long count(Kind k) const { return std::count(kinds.begin(), kinds.end(), k); }
};

Scene make_scene() {
    Scene s;
    std::mt19937 rng(20261218u);
    const auto coord = [&](int lo, int hi) { return static_cast<float>(lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo))); };
    for (int t = 0; t < 3000; ++t) {
        const int placement = t % 10;  // 0: beyond the far plane, 1: across it, else inside
        std::array<glm::vec3, 3> v;
        for (glm::vec3& p : v) p = {coord(0, kSize), coord(0, kSize), static_cast<float>(rng() % 256u) / 256.0f};
        if (placement == 0) {
            for (glm::vec3& p : v) p.z += 1.25f;  // window z > 1: clip z > w
        } else if (placement == 1) {
            v[t % 3].z = 1.5f;
        }
        if (t % 7 == 3) v[2] = glm::vec3(v[1].x, v[1].y, v[2].z);  // zero area
        const int beyond = (v[0].z > 1.0f) + (v[1].z > 1.0f) + (v[2].z > 1.0f);
        const float area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[2].x - v[0].x) * (v[1].y - v[0].y);
        s.kinds.push_back(beyond == 3  ? Kind::outside
                          : beyond > 0 ? Kind::clipped
                          : area == 0  ? Kind::zero_area
                          : area > 0   ? Kind::front
                                       : Kind::back);
        for (const glm::vec3& p : v) {
            s.indices.push_back(static_cast<std::uint32_t>(s.vertices.size()));
            s.vertices.push_back(p);
        }
    }
    return s;
}

struct Result {
    std::vector<glm::vec4> color;
    std::vector<float> depth;
    long long invocations = 0;
};

template <bool Keeps>
Result render(const Scene& scene, CullMode cull, int threads) {
    Framebuffer fb(kSize, kSize);
    fb.clear(glm::vec4(0.0f), 1.0f);
    RenderState state;
    state.viewport = {0, 0, kSize, kSize};
    state.cull = cull;
    state.threads = threads;
    std::atomic<long long> invocations{0};
    draw(fb, state, test::WindowSpaceVertexShader{float(kSize), float(kSize)}, ColoringGeometryShader<Keeps>{&invocations},
         FlatColorShader{}, std::span<const glm::vec3>(scene.vertices), std::span<const std::uint32_t>(scene.indices));
    Result r;
    r.invocations = invocations.load();
    for (int y = 0; y < kSize; ++y) {
        for (int x = 0; x < kSize; ++x) {
            r.color.push_back(fb.color(x, y));
            r.depth.push_back(fb.depth(x, y));
        }
    }
    return r;
}

}  // namespace

TEST_CASE("a geometry stage that keeps positions runs only on triangles its face and area do not reject, with the same pixels") {
    const Scene scene = make_scene();
    REQUIRE(scene.count(Kind::front) > 1000);
    REQUIRE(scene.count(Kind::back) > 1000);
    REQUIRE(scene.count(Kind::zero_area) > 300);
    REQUIRE(scene.count(Kind::clipped) > 250);
    REQUIRE(scene.count(Kind::outside) > 200);
    const long long all = static_cast<long long>(scene.indices.size() / 3);
    for (const int threads : {1, 2}) {
        CAPTURE(threads);
        const Result none = render<false>(scene, CullMode::none, threads);
        CHECK(none.invocations == all);
        // Without culling nothing is rejected before the stage: it runs on every triangle.
        CHECK(render<true>(scene, CullMode::none, threads).invocations == all);
        for (const CullMode cull : {CullMode::back, CullMode::front}) {
            CAPTURE(static_cast<int>(cull));
            const Result plain = render<false>(scene, cull, threads);
            const Result keeping = render<true>(scene, cull, threads);
            CHECK(plain.invocations == all);
            const Kind kept_face = cull == CullMode::back ? Kind::front : Kind::back;
            CHECK(keeping.invocations == scene.count(kept_face) + scene.count(Kind::clipped));
            CHECK(keeping.color == plain.color);
            CHECK(keeping.depth == plain.depth);
            CHECK(keeping.color != none.color);  // culling removed something visible
        }
    }
}

TEST_CASE("a geometry stage that moves a corner it promised to keep is an InputError naming it, for any thread count") {
    const Scene scene = make_scene();
    for (const CullMode cull : {CullMode::none, CullMode::back}) {
        for (const int threads : {1, 2}) {
            CAPTURE(threads);
            Framebuffer fb(kSize, kSize);
            RenderState state;
            state.viewport = {0, 0, kSize, kSize};
            state.cull = cull;
            state.threads = threads;
            std::atomic<long long> invocations{0};
            std::string message;
            try {
                draw(fb, state, test::WindowSpaceVertexShader{float(kSize), float(kSize)},
                     ColoringGeometryShader<true>{&invocations, 1}, FlatColorShader{},
                     std::span<const glm::vec3>(scene.vertices), std::span<const std::uint32_t>(scene.indices));
            } catch (const InputError& e) {
                message = e.what();
            }
            // The first triangle the stage runs on: primitive 0 without culling, else the first
            // front-facing or clipped one; every later chunk's error is not the one reported.
            long long first = 0;
            if (cull == CullMode::back) {
                while (scene.kinds[first] != Kind::front && scene.kinds[first] != Kind::clipped) ++first;
            }
            CHECK(message == "draw: the geometry stage declares keeps_positions but moved corner 1 of primitive " +
                                 std::to_string(first));
        }
    }
}

TEST_CASE("an exception thrown by the geometry stage reaches draw's caller from the parallel primitive stage, the lowest chunk's") {
    struct ThrowingGeometryShader {
        using Output = ShaderVertex<>;
        void operator()(const std::array<ShaderVertex<>, 3>& in, std::uint32_t id, Emitter<Output>& out) const {
            if (id >= 1500) throw std::runtime_error("geometry stage failed at " + std::to_string(id));
            for (const auto& v : in) out.emit_vertex(v);
        }
    };
    const Scene scene = make_scene();
    for (const int threads : {1, 2, 3}) {
        CAPTURE(threads);
        Framebuffer fb(kSize, kSize);
        RenderState state;
        state.viewport = {0, 0, kSize, kSize};
        state.threads = threads;
        // Chunks of 1,024 triangles: chunk 1 (from 1,024) fails at 1,500 first, chunk 2 at 2,048.
        CHECK_THROWS_WITH_AS(draw(fb, state, test::WindowSpaceVertexShader{float(kSize), float(kSize)}, ThrowingGeometryShader{},
                                  WhiteShader{}, std::span<const glm::vec3>(scene.vertices),
                                  std::span<const std::uint32_t>(scene.indices)),
                             "geometry stage failed at 1500", std::runtime_error);
    }
}
