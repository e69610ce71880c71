// Lane-parallel vertex shading (shader.hpp, vertex_shader_lane_parallel): the lit payloads'
// four-vertex form (gouraud, vertex-flat: Phong at the vertex in FloatLanes) gives, in every
// lane, the bits of the one-vertex form, on vertices of every class (back-facing, zero and NaN
// normals, a vertex at a light or at the eye, huge and tiny coordinates) under 0 to kMaxLights
// lights; and the vertex stage runs the four-vertex form on vertices 4k..4k+3 and the
// one-vertex form on the rest, giving the same image, bit for bit on a float target, for any
// vertex count, thread count and RenderState::lane_shading.
#include "baryviz/pipeline/draw.hpp"
#include "baryviz/vis/shaders/curvature_constant.hpp"
#include "baryviz/vis/shaders/gouraud.hpp"
#include "baryviz/vis/shaders/vertex_flat.hpp"

#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

using namespace baryviz;
using namespace baryviz::vis;

namespace {

static_assert(vertex_shader_lane_parallel<GouraudVertexShader>());
static_assert(vertex_shader_lane_parallel<VertexFlatVertexShader>());
static_assert(!vertex_shader_lane_parallel<CurvatureVertexShader>());  // a colour-map lookup, one vertex at a time

// The same bytes; an empty block (None: the byte of an empty struct is not a value) always is.
template <class T>
bool same_bytes(const T& a, const T& b) {
    if constexpr (std::is_empty_v<T>) {
        return true;
    } else {
        return std::memcmp(&a, &b, sizeof(T)) == 0;
    }
}

PhongUniforms test_uniforms(std::mt19937& rng, int light_count) {
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), coordinate(-4.0f, 4.0f);
    const auto colour = [&] { return glm::vec3(unit(rng), unit(rng), unit(rng)); };
    PhongUniforms u;
    u.emission = colour() * 0.1f;
    u.ambient = colour();
    u.ambient_intensity = colour() * 0.3f;
    u.diffuse = colour();
    u.specular = colour();
    u.shininess = 1 + static_cast<int>(rng() % 90u);
    u.light_count = light_count;
    for (int j = 0; j < light_count; ++j) {
        u.lights[static_cast<std::size_t>(j)] = {glm::vec3(coordinate(rng), coordinate(rng), coordinate(rng)), colour()};
    }
    u.eye = glm::vec3(coordinate(rng), coordinate(rng), coordinate(rng)) * 3.0f;
    return u;
}

// Random vertices, with every few one of the awkward classes.
std::vector<SurfaceVertex> test_vertices(std::mt19937& rng, const PhongUniforms& u, int count) {
    std::uniform_real_distribution<float> coordinate(-2.0f, 2.0f), unit(0.0f, 1.0f);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    std::vector<SurfaceVertex> v(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        SurfaceVertex& s = v[static_cast<std::size_t>(i)];
        s.position = glm::vec3(coordinate(rng), coordinate(rng), coordinate(rng));
        s.normal = glm::vec3(coordinate(rng), coordinate(rng), coordinate(rng));
        s.value = unit(rng);
        s.color = glm::vec3(unit(rng), unit(rng), unit(rng));
        switch (i % 11) {
            case 1: s.normal = glm::vec3(0.0f); break;
            case 2: s.normal.y = nan; break;
            case 3: s.position = u.eye; break;
            case 4: if (u.light_count > 0) s.position = u.lights[0].position; break;
            case 5: s.position *= 1e18f; break;
            case 6: s.normal *= 1e-30f; break;
            case 7: s.value = nan; break;
            case 8: s.normal = -s.normal; break;
            default: break;
        }
    }
    return v;
}

template <class VS>
void check_lane_form(const VS& vs, const std::vector<SurfaceVertex>& vertices) {
    using Output = typename VS::Output;
    for (std::size_t first = 0; first + kFloatLanes <= vertices.size(); first += kFloatLanes) {
        Output lanes[kFloatLanes];
        vs(std::span<const SurfaceVertex, kFloatLanes>(vertices.data() + first, kFloatLanes), std::span<Output, kFloatLanes>(lanes));
        for (int k = 0; k < kFloatLanes; ++k) {
            const Output one = vs(vertices[first + static_cast<std::size_t>(k)]);
            CAPTURE(first + static_cast<std::size_t>(k));
            CHECK(same_bytes(lanes[k].position, one.position));
            CHECK(same_bytes(lanes[k].smooth, one.smooth));
            CHECK(same_bytes(lanes[k].flat, one.flat));
        }
    }
}

// A lane-parallel vertex shader that counts which form the vertex stage called.
struct CountingGouraudShader {
    using Input = SurfaceVertex;
    using Output = GouraudVertexShader::Output;
    static constexpr bool lane_parallel = true;
    GouraudVertexShader shader;
    std::atomic<long long>* one_vertex_calls;
    std::atomic<long long>* four_vertex_calls;
    Output operator()(const SurfaceVertex& v) const {
        one_vertex_calls->fetch_add(1, std::memory_order_relaxed);
        return shader(v);
    }
    void operator()(std::span<const SurfaceVertex, kFloatLanes> in, std::span<Output, kFloatLanes> out) const {
        four_vertex_calls->fetch_add(1, std::memory_order_relaxed);
        shader(in, out);
    }
};

struct Drawn {
    std::vector<float> color;
    long long one_vertex_calls, four_vertex_calls;
};

// A fan of random triangles over `vertices` (a sphere seen from outside, lit), on a float target.
Drawn draw_gouraud(const std::vector<SurfaceVertex>& vertices, const PhongUniforms& phong, RenderState state) {
    constexpr int kSize = 96;
    Framebuffer fb(kSize, kSize, ColorFormat::rgba32f);
    state.viewport = {0, 0, kSize, kSize};
    std::vector<std::uint32_t> indices;
    for (std::uint32_t i = 0; i + 2 < vertices.size(); ++i) indices.insert(indices.end(), {i, i + 1, i + 2});
    std::atomic<long long> one{0}, four{0};
    const glm::mat4 view_projection(0.4f);  // w = 0.4: every vertex in front, most on screen
    draw(fb, state, CountingGouraudShader{GouraudVertexShader{view_projection, phong}, &one, &four}, GouraudFragmentShader{},
         std::span<const SurfaceVertex>(vertices), std::span<const std::uint32_t>(indices));
    const ImageRGBA32F c = fb.read_rgba32f(1);
    return {std::vector<float>(c.pixels.begin(), c.pixels.end()), one.load(), four.load()};
}

}  // namespace

TEST_CASE("lit payloads: the four-vertex form gives each lane the one-vertex form's bits") {
    std::mt19937 rng(2026);
    for (int lights = 0; lights <= kMaxLights; ++lights) {
        for (int trial = 0; trial < 6; ++trial) {
            CAPTURE(lights);
            CAPTURE(trial);
            const PhongUniforms u = test_uniforms(rng, lights);
            const std::vector<SurfaceVertex> vertices = test_vertices(rng, u, 4 * 33);
            const glm::mat4 vp(glm::vec4(0.9f, 0.1f, -0.2f, 0.05f), glm::vec4(-0.3f, 1.1f, 0.4f, 0.2f),
                               glm::vec4(0.2f, -0.5f, 0.7f, -0.9f), glm::vec4(0.1f, 0.3f, 2.0f, 4.0f));
            check_lane_form(GouraudVertexShader{vp, u}, vertices);
            check_lane_form(VertexFlatVertexShader{vp, u}, vertices);
        }
    }
}

TEST_CASE("the vertex stage shades four at a time where it can: the same float image for any count, threads and lane_shading") {
    std::mt19937 rng(7);
    const PhongUniforms phong = test_uniforms(rng, 3);
    std::uniform_real_distribution<float> coordinate(-2.0f, 2.0f);
    for (const int count : {3, 4, 5, 6, 7, 8, 9, 203}) {
        std::vector<SurfaceVertex> vertices(static_cast<std::size_t>(count));
        for (SurfaceVertex& v : vertices) {
            v.position = glm::vec3(coordinate(rng), coordinate(rng), coordinate(rng) * 0.1f);
            v.normal = glm::vec3(coordinate(rng), coordinate(rng), 1.0f);
            v.value = 0.0f;
            v.color = glm::vec3(0.0f);
        }
        RenderState state;
        state.threads = 1;
        state.lane_shading = false;
        const Drawn scalar = draw_gouraud(vertices, phong, state);
        CAPTURE(count);
        CHECK(scalar.one_vertex_calls == count);
        CHECK(scalar.four_vertex_calls == 0);
        long long lit = 0;
        for (std::size_t i = 0; i < scalar.color.size(); i += 4) lit += scalar.color[i] + scalar.color[i + 1] + scalar.color[i + 2] > 0.0f ? 1 : 0;
        CHECK(lit > 50);  // the fan covers pixels, and the lighting is not black
        state.lane_shading = true;
        for (const int threads : {1, 2, 3}) {
            CAPTURE(threads);
            state.threads = threads;
            const Drawn lanes = draw_gouraud(vertices, phong, state);
            CHECK(lanes.four_vertex_calls == count / kFloatLanes);
            CHECK(lanes.one_vertex_calls == count % kFloatLanes);
            CHECK(lanes.color.size() == scalar.color.size());
            CHECK(std::memcmp(lanes.color.data(), scalar.color.data(), scalar.color.size() * sizeof(float)) == 0);
        }
    }
}
