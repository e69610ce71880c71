// The geometry stage (EmitVertex/EndPrimitive), quad derivatives, and the depth test.
#include "window_triangles.hpp"

#include <doctest/doctest.h>

using namespace baryviz;

namespace {

const std::vector<glm::vec3> kTriangle = {{4.0f, 4.0f, 0.5f}, {60.0f, 8.0f, 0.5f}, {20.0f, 58.0f, 0.5f}};

// Emits `copies` triangles per input triangle, copy k shifted right by k·dx pixels.
struct CopyingGeometryShader {
    using Output = ShaderVertex<>;
    int copies;
    float dx_clip;
    void operator()(const std::array<ShaderVertex<>, 3>& in, std::uint32_t, Emitter<Output>& out) const {
        for (int k = 0; k < copies; ++k) {
            for (const auto& v : in) {
                Output o = v;
                o.position.x += static_cast<float>(k) * dx_clip;
                out.emit_vertex(o);
            }
            out.end_primitive();
        }
    }
};

std::vector<int> draw_with_copies(int copies) {
    const int size = 64;
    std::vector<int> counts(size * size, 0), ids(size * size, -1);
    Framebuffer fb(size, size);
    RenderState state;
    state.viewport = {0, 0, size, size};
    state.depth_test = DepthTest::off;
    draw(fb, state, test::WindowSpaceVertexShader{float(size), float(size)}, CopyingGeometryShader{copies, 0.25f},
         test::CountingFragmentShader{size, &counts, &ids}, std::span<const glm::vec3>(kTriangle),
         std::span<const std::uint32_t>(std::vector<std::uint32_t>{0, 1, 2}));
    return counts;
}

// The thesis's listing 3 (geometry shader) and listing 4 (max-diagram fragment shader).
struct ColorVarying {
    glm::vec4 color;
};
using ColoredVertex = ShaderVertex<ColorVarying>;
struct WedgeVaryings {
    glm::vec3 coords;
};
struct WedgeColors {
    std::array<glm::vec4, 3> wedge_color;
};
using WedgeVertex = ShaderVertex<WedgeVaryings, None, WedgeColors>;

struct ColoredWindowVertexShader {
    struct Input {
        glm::vec3 position;
        glm::vec4 color;
    };
    using Output = ColoredVertex;
    float size;
    Output operator()(const Input& in) const {
        Output o;
        o.position = glm::vec4(in.position.x * (2.0f / size) - 1.0f, in.position.y * (2.0f / size) - 1.0f, 0.0f, 1.0f);
        o.smooth.color = in.color;
        return o;
    }
};

struct WedgeGeometryShader {  // listing 3
    using Output = WedgeVertex;
    void operator()(const std::array<ColoredVertex, 3>& in, std::uint32_t, Emitter<Output>& out) const {
        const WedgeColors wedge{{in[0].smooth.color, in[1].smooth.color, in[2].smooth.color}};
        const glm::vec3 corner[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        for (int i = 0; i < 3; ++i) out.emit_vertex({in[i].position, {corner[i]}, {}, wedge});
        out.end_primitive();
    }
};

struct MaxDiagramFragmentShader {  // listing 4
    static constexpr bool uses_derivatives = false;
    FragmentResult operator()(const Fragment<WedgeVertex>& f, glm::vec4& color) const {
        const glm::vec3& c = f.smooth.coords;
        const auto& w = f.flat.wedge_color;
        if (c[0] > c[1]) {
            color = c[0] > c[2] ? w[0] : w[2];
        } else {
            color = c[1] > c[2] ? w[1] : w[2];
        }
        return FragmentResult::keep;
    }
};

// A linear function of window position as a noperspective varying, and its derivatives.
struct Linear {
    float f;
};
using LinearVertex = ShaderVertex<None, Linear>;
struct LinearVertexShader {
    using Input = glm::vec3;
    using Output = LinearVertex;
    float size;
    Output operator()(const glm::vec3& p) const {
        Output o;
        o.position = glm::vec4(p.x * (2.0f / size) - 1.0f, p.y * (2.0f / size) - 1.0f, 0.0f, 1.0f);
        o.noperspective.f = 2.0f * p.x + 3.0f * p.y;  // exact for these vertices
        return o;
    }
};
struct DerivativeCapture {
    int width;
    std::vector<glm::vec4>* out;  // (dFdx, dFdy, dFdxCoarse, dFdyCoarse)
    std::vector<float>* value;
    FragmentResult operator()(const Fragment<LinearVertex>& f, glm::vec4& color) const {
        auto v = [](const Fragment<LinearVertex>& g) { return g.noperspective.f; };
        const std::size_t i = static_cast<std::size_t>(f.frag_coord.y) * width + static_cast<std::size_t>(f.frag_coord.x);
        (*out)[i] = glm::vec4(dFdx(f, v), dFdy(f, v), dFdxCoarse(f, v), dFdyCoarse(f, v));
        (*value)[i] = f.noperspective.f;
        color = glm::vec4(fwidth(f, v) / 5.0f);
        return FragmentResult::keep;
    }
};

struct ConstantColorShader {
    static constexpr bool uses_derivatives = false;
    glm::vec4 color;
    FragmentResult operator()(const Fragment<ShaderVertex<>>&, glm::vec4& out) const {
        out = color;
        return FragmentResult::keep;
    }
};

}  // namespace

TEST_CASE("the geometry stage can emit zero, one or two triangles per input triangle") {
    const auto none = draw_with_copies(0), one = draw_with_copies(1), two = draw_with_copies(2);
    int n1 = 0, n2 = 0, overlap = 0;
    for (std::size_t p = 0; p < none.size(); ++p) {
        REQUIRE(none[p] == 0);
        n1 += one[p];
        n2 += two[p];
        overlap += two[p] == 2;
    }
    CHECK(n1 > 1000);
    CHECK(n2 > n1);            // the shifted copy adds pixels...
    CHECK(overlap > n1 / 2);   // ...and overlaps the first where they share ground
    CHECK(n2 < 2 * n1);        // the copy is partly clipped by the viewport's right edge
}

TEST_CASE("the emitter assembles strips as GL does: odd strip triangles swap their first two vertices, each strip on its own") {
    // Vertices tagged by their x: strip A = 0..4, strip B = 10..13, then a strip of two (no triangle).
    Emitter<ShaderVertex<>> emitter;
    const auto emit = [&](float tag) {
        ShaderVertex<> v;
        v.position = {tag, 0.0f, 0.0f, 1.0f};
        emitter.emit_vertex(v);
    };
    for (int i = 0; i < 5; ++i) emit(float(i));
    emitter.end_primitive();
    for (int i = 10; i < 14; ++i) emit(float(i));
    emitter.end_primitive();
    emit(20.0f);
    emit(21.0f);
    const std::vector<std::array<float, 3>> expected = {{0, 1, 2}, {2, 1, 3}, {2, 3, 4}, {10, 11, 12}, {12, 11, 13}};
    REQUIRE(emitter.triangle_count() == expected.size());
    for (std::size_t t = 0; t < expected.size(); ++t) {
        const auto vertices = emitter.triangle(t);
        for (int j = 0; j < 3; ++j) CHECK(vertices[j]->position.x == expected[t][j]);
    }
    emitter.reset();
    CHECK(emitter.triangle_count() == 0);
    emit(1.0f);
    emit(2.0f);
    emit(3.0f);  // a new strip after reset starts at its first vertex
    REQUIRE(emitter.triangle_count() == 1);
    CHECK(emitter.triangle(0)[0]->position.x == 1.0f);
}

TEST_CASE("listing 3 and 4 of the thesis: wedge colours through the geometry stage give a max diagram") {
    const int size = 64;
    const glm::vec4 red(1, 0, 0, 1), green(0, 1, 0, 1), blue(0, 0, 1, 1);
    const std::vector<ColoredWindowVertexShader::Input> v = {
        {kTriangle[0], red}, {kTriangle[1], green}, {kTriangle[2], blue}};
    Framebuffer fb(size, size);
    fb.clear(glm::vec4(0.0f));
    RenderState state;
    state.viewport = {0, 0, size, size};
    draw(fb, state, ColoredWindowVertexShader{float(size)}, WedgeGeometryShader{}, MaxDiagramFragmentShader{},
         std::span<const ColoredWindowVertexShader::Input>(v), std::span<const std::uint32_t>(std::vector<std::uint32_t>{0, 1, 2}));
    // Each pixel shows the colour of the vertex whose barycentric coordinate is largest.
    int counted[3] = {0, 0, 0};
    auto cross = [](glm::dvec2 a, glm::dvec2 b, glm::dvec2 p) { return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x); };
    const glm::dvec2 a(kTriangle[0]), b(kTriangle[1]), c(kTriangle[2]);
    const double area = cross(a, b, c);
    for (int y = 0; y < size; ++y) {
        for (int x = 0; x < size; ++x) {
            const glm::vec4 got = fb.color(x, y);
            if (got.a == 0.0f) continue;
            const glm::dvec2 p(x + 0.5, y + 0.5);
            const double l[3] = {cross(b, c, p) / area, cross(c, a, p) / area, cross(a, b, p) / area};
            const int winner = (l[0] > l[1] && l[0] > l[2]) ? 0 : (l[1] > l[2] ? 1 : 2);
            // Only judge pixels that are clearly in one region (ties are a float coin toss).
            const double second = std::max({winner == 0 ? -1.0 : l[0], winner == 1 ? -1.0 : l[1], winner == 2 ? -1.0 : l[2]});
            if (l[winner] - second < 1e-4) continue;
            const glm::vec4 expected = winner == 0 ? red : (winner == 1 ? green : blue);
            REQUIRE(got == expected);
            ++counted[winner];
        }
    }
    CHECK(counted[0] > 100);
    CHECK(counted[1] > 100);
    CHECK(counted[2] > 100);
}

TEST_CASE("quad derivatives of a linear function are exact, on helper lanes too") {
    const int size = 64;
    std::vector<glm::vec4> d(size * size, glm::vec4(-99.0f));
    std::vector<float> value(size * size, 0.0f);
    Framebuffer fb(size, size);
    RenderState state;
    state.viewport = {0, 0, size, size};
    draw(fb, state, LinearVertexShader{float(size)}, DerivativeCapture{size, &d, &value},
         std::span<const glm::vec3>(kTriangle), std::span<const std::uint32_t>(std::vector<std::uint32_t>{0, 1, 2}));
    int checked = 0;
    for (int p = 0; p < size * size; ++p) {
        if (d[p].x == -99.0f) continue;
        const int x = p % size, y = p / size;
        CHECK(value[p] == 2.0f * (x + 0.5f) + 3.0f * (y + 0.5f));
        CHECK(d[p] == glm::vec4(2.0f, 3.0f, 2.0f, 3.0f));
        ++checked;
    }
    CHECK(checked > 1000);
}

TEST_CASE("derivatives stay exact beside covered pixels of the same quad that fail the depth test") {
    // Near strips over every odd column: in each quad of the triangle, lanes 1 and 3 are covered
    // but occluded. They must still be interpolated for their neighbours' derivatives.
    const int size = 64;
    std::vector<glm::vec3> strips;
    std::vector<std::uint32_t> strip_indices;
    for (int x = 1; x < size; x += 2) {
        const auto base = static_cast<std::uint32_t>(strips.size());
        const float x0 = float(x), x1 = float(x + 1);
        strips.insert(strips.end(), {{x0, 0.0f, 0.25f}, {x1, 0.0f, 0.25f}, {x1, float(size), 0.25f}, {x0, float(size), 0.25f}});
        strip_indices.insert(strip_indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
    Framebuffer fb(size, size);
    RenderState state;
    state.viewport = {0, 0, size, size};
    draw(fb, state, test::WindowSpaceVertexShader{float(size), float(size)}, ConstantColorShader{glm::vec4(1.0f)},
         std::span<const glm::vec3>(strips), std::span<const std::uint32_t>(strip_indices));
    std::vector<glm::vec4> d(size * size, glm::vec4(-99.0f));
    std::vector<float> value(size * size, 0.0f);
    draw(fb, state, LinearVertexShader{float(size)}, DerivativeCapture{size, &d, &value},  // window depth 0.5
         std::span<const glm::vec3>(kTriangle), std::span<const std::uint32_t>(std::vector<std::uint32_t>{0, 1, 2}));
    int shaded = 0;
    for (int p = 0; p < size * size; ++p) {
        if (d[p].x == -99.0f) continue;
        const int x = p % size, y = p / size;
        REQUIRE(x % 2 == 0);  // the occluded columns were not shaded
        CHECK(value[p] == 2.0f * (x + 0.5f) + 3.0f * (y + 0.5f));
        CHECK(d[p] == glm::vec4(2.0f, 3.0f, 2.0f, 3.0f));
        ++shaded;
    }
    CHECK(shaded > 500);
}

TEST_CASE("depth test: less keeps the nearer fragment in either order, always and off keep the last") {
    const int size = 16;
    const std::vector<glm::vec3> v = {{0, 0, 0.25f}, {16, 0, 0.25f}, {0, 16, 0.25f},   // near, red
                                      {0, 0, 0.75f}, {16, 0, 0.75f}, {0, 16, 0.75f}};  // far, green
    auto run = [&](DepthTest test, bool near_first) {
        Framebuffer fb(size, size);
        fb.clear(glm::vec4(0.0f), 1.0f);
        RenderState state;
        state.viewport = {0, 0, size, size};
        state.depth_test = test;
        const test::WindowSpaceVertexShader vs{float(size), float(size)};
        const std::vector<std::uint32_t> near_tri = {0, 1, 2}, far_tri = {3, 4, 5};
        const auto& first = near_first ? near_tri : far_tri;
        const auto& second = near_first ? far_tri : near_tri;
        draw(fb, state, vs, ConstantColorShader{near_first ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 1, 0, 1)},
             std::span<const glm::vec3>(v), std::span<const std::uint32_t>(first));
        draw(fb, state, vs, ConstantColorShader{near_first ? glm::vec4(0, 1, 0, 1) : glm::vec4(1, 0, 0, 1)},
             std::span<const glm::vec3>(v), std::span<const std::uint32_t>(second));
        return std::pair{fb.color(2, 2), fb.depth(2, 2)};
    };
    const glm::vec4 red(1, 0, 0, 1), green(0, 1, 0, 1);
    CHECK(run(DepthTest::less, true).first == red);
    CHECK(run(DepthTest::less, false).first == red);
    CHECK(run(DepthTest::less, false).second == 0.25f);
    CHECK(run(DepthTest::less_equal, true).first == red);
    CHECK(run(DepthTest::always, true).first == green);
    CHECK(run(DepthTest::always, true).second == 0.75f);
    CHECK(run(DepthTest::off, true).first == green);
    CHECK(run(DepthTest::off, true).second == 1.0f);  // off: no depth writes
}

TEST_CASE("less versus less-equal on equal depth: the first or the last triangle wins") {
    const int size = 8;
    const std::vector<glm::vec3> v = {{0, 0, 0.5f}, {8, 0, 0.5f}, {0, 8, 0.5f}};
    const std::vector<std::uint32_t> idx = {0, 1, 2};
    for (DepthTest test : {DepthTest::less, DepthTest::less_equal}) {
        Framebuffer fb(size, size);
        fb.clear(glm::vec4(0.0f), 1.0f);
        RenderState state;
        state.viewport = {0, 0, size, size};
        state.depth_test = test;
        const test::WindowSpaceVertexShader vs{float(size), float(size)};
        draw(fb, state, vs, ConstantColorShader{glm::vec4(1, 0, 0, 1)}, std::span<const glm::vec3>(v), std::span<const std::uint32_t>(idx));
        draw(fb, state, vs, ConstantColorShader{glm::vec4(0, 0, 1, 1)}, std::span<const glm::vec3>(v), std::span<const std::uint32_t>(idx));
        CHECK(fb.color(1, 1) == (test == DepthTest::less ? glm::vec4(1, 0, 0, 1) : glm::vec4(0, 0, 1, 1)));
    }
}

TEST_CASE("unorm8 conversion clamps, rounds to nearest and maps NaN to 0 -- the float target keeps raw values") {
    CHECK(unorm8_from_float(-0.5f) == 0);
    CHECK(unorm8_from_float(0.0f) == 0);
    CHECK(unorm8_from_float(1.0f / 255.0f) == 1);
    CHECK(unorm8_from_float(0.5f) == 128);
    CHECK(unorm8_from_float(0.499f) == 127);
    CHECK(unorm8_from_float(1.0f) == 255);
    CHECK(unorm8_from_float(7.0f) == 255);
    CHECK(unorm8_from_float(std::numeric_limits<float>::quiet_NaN()) == 0);
    for (int i = 0; i < 256; ++i) CHECK(unorm8_from_float(static_cast<float>(i) / 255.0f) == i);
    Framebuffer f(2, 2, ColorFormat::rgba32f);
    f.write_color(1, 0, glm::vec4(-3.5f, 0.25f, 1e6f, 2.0f));
    CHECK(f.color(1, 0) == glm::vec4(-3.5f, 0.25f, 1e6f, 2.0f));
    const auto raw = f.read_float();
    CHECK(raw[1 * 2 + 1] == glm::vec4(-3.5f, 0.25f, 1e6f, 2.0f));  // bottom row is the last row read back
}

namespace {

struct FacingCapture {
    static constexpr bool uses_derivatives = false;
    int* front;
    int* back;
    FragmentResult operator()(const Fragment<ShaderVertex<>>& f, glm::vec4& color) const {
        (f.front_facing ? *front : *back) += 1;
        color = glm::vec4(1.0f);
        return FragmentResult::keep;
    }
};

// Counts invocations and discards every fragment whose x is odd.
struct DiscardingShader {
    static constexpr bool uses_derivatives = false;
    int* invocations;
    FragmentResult operator()(const Fragment<ShaderVertex<>>& f, glm::vec4& color) const {
        *invocations += 1;
        color = glm::vec4(0, 0, 1, 1);
        if (static_cast<int>(f.frag_coord.x) % 2 != 0) return FragmentResult::discard;
        return FragmentResult::keep;
    }
};

}  // namespace

TEST_CASE("face culling: counter-clockwise is front -- back and front culling drop the right triangles") {
    const int size = 16;
    const std::vector<glm::vec3> v = {{1, 1, 0.5f}, {15, 1, 0.5f}, {1, 15, 0.5f}};  // counter-clockwise
    const std::vector<std::uint32_t> ccw = {0, 1, 2}, cw = {0, 2, 1};
    for (CullMode cull : {CullMode::none, CullMode::back, CullMode::front}) {
        for (bool counter_clockwise : {true, false}) {
            int front = 0, back = 0;
            Framebuffer fb(size, size);
            RenderState state;
            state.viewport = {0, 0, size, size};
            state.cull = cull;
            state.threads = 1;  // the counters are shared by all pixels
            draw(fb, state, test::WindowSpaceVertexShader{float(size), float(size)}, FacingCapture{&front, &back},
                 std::span<const glm::vec3>(v), std::span<const std::uint32_t>(counter_clockwise ? ccw : cw));
            // glFrontFace(GL_CCW): counter-clockwise is front, so back culling drops clockwise.
            const bool culled = (cull == CullMode::back && !counter_clockwise) || (cull == CullMode::front && counter_clockwise);
            CAPTURE(static_cast<int>(cull));
            CAPTURE(counter_clockwise);
            CHECK((front + back == 0) == culled);
            if (!culled) CHECK((counter_clockwise ? front : back) > 50);
            CHECK((counter_clockwise ? back : front) == 0);
        }
    }
}

TEST_CASE("early depth test: occluded fragments are not shaded, and discarded ones write neither colour nor depth") {
    const int size = 16;
    const std::vector<glm::vec3> v = {{0, 0, 0.25f}, {16, 0, 0.25f}, {0, 16, 0.25f},   // near
                                      {0, 0, 0.75f}, {16, 0, 0.75f}, {0, 16, 0.75f}};  // far
    Framebuffer fb(size, size);
    fb.clear(glm::vec4(0.0f), 1.0f);
    RenderState state;
    state.viewport = {0, 0, size, size};
    state.threads = 1;
    const test::WindowSpaceVertexShader vs{float(size), float(size)};
    int near_invocations = 0, far_invocations = 0;
    draw(fb, state, vs, DiscardingShader{&near_invocations}, std::span<const glm::vec3>(v),
         std::span<const std::uint32_t>(std::vector<std::uint32_t>{0, 1, 2}));
    draw(fb, state, vs, DiscardingShader{&far_invocations}, std::span<const glm::vec3>(v),
         std::span<const std::uint32_t>(std::vector<std::uint32_t>{3, 4, 5}));
    CHECK(near_invocations > 100);
    // Only the pixels where the near triangle discarded (odd x) reach the far one's shader.
    CHECK(far_invocations > near_invocations / 3);
    CHECK(far_invocations < near_invocations * 2 / 3);
    CHECK(fb.depth(2, 2) == 0.25f);  // kept: even x
    CHECK(fb.depth(3, 2) == 1.0f);   // discarded by both triangles: cleared value stays
    CHECK(fb.color(3, 2) == glm::vec4(0.0f));
}

TEST_CASE("back-face culling leaves a closed, outward-facing mesh looking the same -- front culling shows its inside") {
    // An octahedron around the origin, counter-clockwise seen from outside, seen from +z.
    const std::vector<glm::vec3> p = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const std::vector<std::uint32_t> idx = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
    struct Ortho {
        using Input = glm::vec3;
        using Output = ShaderVertex<>;
        Output operator()(const glm::vec3& v) const { return {glm::vec4(v.x * 0.8f, v.y * 0.8f, -v.z * 0.5f, 1.0f)}; }
    };
    auto render = [&](CullMode cull) {
        Framebuffer fb(32, 32);
        fb.clear(glm::vec4(0.0f), 1.0f);
        RenderState state;
        state.viewport = {0, 0, 32, 32};
        state.cull = cull;
        draw(fb, state, Ortho{}, ConstantColorShader{glm::vec4(1.0f)}, std::span<const glm::vec3>(p),
             std::span<const std::uint32_t>(idx));
        std::vector<float> depth;
        for (int y = 0; y < 32; ++y) {
            for (int x = 0; x < 32; ++x) depth.push_back(fb.depth(x, y));
        }
        return depth;
    };
    const auto none = render(CullMode::none), back = render(CullMode::back), front = render(CullMode::front);
    CHECK(back == none);              // the visible faces are the front faces
    CHECK(front != none);             // with them culled, the far side shows
    CHECK(front[16 * 32 + 16] > none[16 * 32 + 16]);  // and it is farther away
}
