// Geometry stages that output points and line strips (pipeline/geometry_output.hpp, drawn by
// line_point_draw.hpp's draw() overload): the emitters' assembly; points emitted at known pixel
// centres light exactly those pixels, with the input triangle's gl_PrimitiveID, in submission
// and emit order; a two-vertex strip is the same line draw_elements draws, pixel for pixel and
// varying for varying (bit for bit, RGBA32F); end_primitive() splits a strip; and the images of
// a whole mesh's "normals as lines" and "vertices as points" are the same for any thread count
// and tile size.
#include "baryviz/pipeline/draw_primitives.hpp"
#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

using namespace baryviz;

namespace {

constexpr int kW = 32, kH = 32;

// --- The emitters alone ---------------------------------------------------------------------

using Bare = ShaderVertex<>;
Bare at_x(float x) {
    Bare v;
    v.position = glm::vec4(x, 0.0f, 0.0f, 1.0f);
    return v;
}

// --- Points at pixel centres ----------------------------------------------------------------

struct IdFlat {
    float id;  // a value per emitted point
};
using IdVertex = ShaderVertex<None, None, IdFlat>;
// Input: window position (pixels) in x, y; z_ndc in z; w_clip in w.
struct WindowVS {
    using Input = glm::vec4;
    using Output = IdVertex;
    Output operator()(const glm::vec4& p) const {
        Output o;
        const float w = p.w;
        o.position = glm::vec4((p.x / 16.0f - 1.0f) * w, (p.y / 16.0f - 1.0f) * w, p.z * w, w);
        o.flat.id = 0.0f;
        return o;
    }
};
// Emits each input vertex as a point, with flat id = 10 * primitive + emit number.
struct VerticesAsPoints {
    static constexpr GeometryOutput output = GeometryOutput::points;
    using Output = IdVertex;
    void operator()(const std::array<IdVertex, 3>& in, std::uint32_t primitive_id, PointEmitter<IdVertex>& out) const {
        for (int i = 0; i < 3; ++i) {
            IdVertex v = in[i];
            v.flat.id = static_cast<float>(10 * primitive_id + static_cast<std::uint32_t>(i));
            out.emit_vertex(v);
            out.end_primitive();  // changes nothing for points
        }
    }
};
struct PointRecord {
    int count = 0;
    float id = -1.0f;
    std::uint32_t primitive = 0xFFFFFFFFu;
};
struct RecordPoints {
    std::vector<PointRecord>* records;
    FragmentResult operator()(const PointFragment<IdVertex>& f, glm::vec4& c) const {
        PointRecord& r = (*records)[static_cast<std::size_t>(f.frag_coord.y) * kW + static_cast<std::size_t>(f.frag_coord.x)];
        r.count += 1;
        r.id = f.flat.id;
        r.primitive = f.primitive_id;
        c = glm::vec4(1.0f);
        return FragmentResult::keep;
    }
};

RenderState flat_state() {
    RenderState s;
    s.viewport = {0, 0, kW, kH};
    s.depth_test = DepthTest::off;
    return s;
}

// --- Lines: a strip from the geometry stage against draw_elements' lines ---------------------

struct LineSmooth {
    float a, b;
};
struct LineLinear {
    float c;
};
struct LineFlat {
    float id;
};
using LineVertex = ShaderVertex<LineSmooth, LineLinear, LineFlat>;
struct LineInput {
    glm::vec4 clip;
    float a, b, c, id;
};
struct LineVS {
    using Input = LineInput;
    using Output = LineVertex;
    Output operator()(const LineInput& in) const {
        Output o;
        o.position = in.clip;
        o.smooth = {in.a, in.b};
        o.noperspective = {in.c};
        o.flat = {in.id};
        return o;
    }
};
// The varyings as the colour (RGBA32F: every bit kept), alpha = 1000 · flat + gl_PrimitiveID + 1
// (or 1000 · flat + 1 without the primitive id), exact in float for these small integers.
struct LineColour {
    bool with_primitive = true;
    FragmentResult operator()(const Fragment<LineVertex>& f, glm::vec4& c) const {
        const float id = with_primitive ? static_cast<float>(f.primitive_id) : 0.0f;
        c = glm::vec4(f.smooth.a, f.smooth.b, f.noperspective.c, 1000.0f * f.flat.id + id + 1.0f);
        return FragmentResult::keep;
    }
};
// Emits (v0, v1): one segment per triangle.
struct FirstEdgeAsLine {
    static constexpr GeometryOutput output = GeometryOutput::line_strip;
    using Output = LineVertex;
    void operator()(const std::array<LineVertex, 3>& in, std::uint32_t, LineStripEmitter<LineVertex>& out) const {
        out.emit_vertex(in[0]);
        out.emit_vertex(in[1]);
    }
};
// Emits v0, v1, [end_primitive], v2, v0: with `split`, segments (v0, v1) and (v2, v0); without,
// the closed outline (v0, v1), (v1, v2), (v2, v0).
struct Outline {
    static constexpr GeometryOutput output = GeometryOutput::line_strip;
    using Output = LineVertex;
    bool split = false;
    void operator()(const std::array<LineVertex, 3>& in, std::uint32_t, LineStripEmitter<LineVertex>& out) const {
        out.emit_vertex(in[0]);
        out.emit_vertex(in[1]);
        if (split) out.end_primitive();
        out.emit_vertex(in[2]);
        out.emit_vertex(in[0]);
        out.end_primitive();
    }
};

std::vector<LineInput> random_line_inputs(std::mt19937& rng, int count) {
    std::uniform_real_distribution<float> pos(-1.2f, 1.2f), w(0.5f, 3.0f), z(-0.9f, 0.9f), val(-4.0f, 4.0f);
    std::vector<LineInput> v;
    for (int i = 0; i < count; ++i) {
        const float ww = w(rng);
        v.push_back({glm::vec4(pos(rng) * ww, pos(rng) * ww, z(rng) * ww, ww), val(rng), val(rng), val(rng), static_cast<float>(i)});
    }
    return v;
}

ImageRGBA32F draw_lines_reference(const std::vector<LineInput>& v, const std::vector<std::uint32_t>& elements,
                                  PrimitiveTopology topology, LineColour fs = {}) {
    Framebuffer fb(kW, kH, ColorFormat::rgba32f);
    fb.clear(glm::vec4(0.0f));
    draw_elements(fb, flat_state(), LineVS{}, fs, std::span<const LineInput>(v), topology, std::span<const std::uint32_t>(elements));
    return fb.read_rgba32f();
}
template <class GS>
ImageRGBA32F draw_lines_gs(const std::vector<LineInput>& v, const std::vector<std::uint32_t>& triangles, const GS& gs,
                           LineColour fs = {}) {
    Framebuffer fb(kW, kH, ColorFormat::rgba32f);
    fb.clear(glm::vec4(0.0f));
    draw(fb, flat_state(), LineVS{}, gs, fs, std::span<const LineInput>(v), std::span<const std::uint32_t>(triangles));
    return fb.read_rgba32f();
}
bool same_bits(const ImageRGBA32F& a, const ImageRGBA32F& b) {
    return a.pixels.size() == b.pixels.size() && std::memcmp(a.pixels.data(), b.pixels.data(), a.pixels.size() * sizeof(float)) == 0;
}
int drawn_pixels(const ImageRGBA32F& a) {
    int n = 0;
    for (std::size_t i = 3; i < a.pixels.size(); i += 4) n += a.pixels[i] != 0.0f ? 1 : 0;
    return n;
}

// --- A mesh: normals as lines, vertices as points --------------------------------------------

struct MeshSmooth {
    glm::vec3 colour;
};
struct MeshFlat {
    float point_size;
};
using MeshVertex = ShaderVertex<MeshSmooth, None, MeshFlat>;
struct MeshVS {
    using Input = glm::vec4;  // clip-space position
    using Output = MeshVertex;
    Output operator()(const glm::vec4& p) const {
        Output o;
        o.position = p;
        o.smooth.colour = glm::vec3(p.x * 0.5f + 0.5f, p.y * 0.5f + 0.5f, p.z * 0.5f + 0.5f);
        o.flat.point_size = 1.0f + std::floor((p.x + 1.0f) * 2.0f);  // sizes 1..5
        return o;
    }
};
// Each triangle's normal (in clip space, xyz of the cross product) drawn from its centroid.
struct NormalsAsLines {
    static constexpr GeometryOutput output = GeometryOutput::line_strip;
    using Output = MeshVertex;
    void operator()(const std::array<MeshVertex, 3>& in, std::uint32_t, LineStripEmitter<MeshVertex>& out) const {
        const glm::vec3 a(in[0].position), b(in[1].position), c(in[2].position);
        glm::vec3 n = glm::cross(b - a, c - a);
        const float len = std::sqrt(glm::dot(n, n));
        if (!(len > 0.0f)) return;
        n = n * (0.3f / len);
        MeshVertex from = in[2];
        from.position = (in[0].position + in[1].position + in[2].position) / 3.0f;
        MeshVertex to = from;
        to.position += glm::vec4(n, 0.0f);
        to.smooth.colour = glm::vec3(1.0f) - from.smooth.colour;
        out.emit_vertex(from);
        out.emit_vertex(to);
        out.end_primitive();
    }
};
struct MeshPoints {
    static constexpr GeometryOutput output = GeometryOutput::points;
    using Output = MeshVertex;
    void operator()(const std::array<MeshVertex, 3>& in, std::uint32_t, PointEmitter<MeshVertex>& out) const {
        for (const auto& v : in) out.emit_vertex(v);
    }
};
struct MeshColour {
    FragmentResult operator()(const Fragment<MeshVertex>& f, glm::vec4& c) const {
        // Derivatives too, so that helper lanes matter.
        const float d = dFdx(f, [](const Fragment<MeshVertex>& g) { return g.smooth.colour.x; });
        c = glm::vec4(f.smooth.colour, std::clamp(0.5f + d, 0.0f, 1.0f));
        c.w = 1.0f - 0.25f * static_cast<float>(f.primitive_id % 4);
        return FragmentResult::keep;
    }
};

}  // namespace

TEST_CASE("geometry output emitters: points one per emit and line strips split by end_primitive") {
    PointEmitter<Bare> points;
    points.emit_vertex(at_x(1.0f));
    points.end_primitive();
    points.end_primitive();
    points.emit_vertex(at_x(2.0f));
    REQUIRE(points.points().size() == 2);
    CHECK(points.points()[1].position.x == 2.0f);
    points.reset();
    CHECK(points.points().empty());

    LineStripEmitter<Bare> lines;
    for (float x : {1.0f, 2.0f, 3.0f}) lines.emit_vertex(at_x(x));
    lines.end_primitive();
    lines.emit_vertex(at_x(4.0f));  // a strip of one vertex: nothing
    lines.end_primitive();
    lines.emit_vertex(at_x(5.0f));
    lines.emit_vertex(at_x(6.0f));
    const std::vector<std::array<float, 2>> expected = {{1.0f, 2.0f}, {2.0f, 3.0f}, {5.0f, 6.0f}};
    REQUIRE(lines.segments().size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        CHECK(lines.segments()[i][0].position.x == expected[i][0]);
        CHECK(lines.segments()[i][1].position.x == expected[i][1]);  // the provoking vertex, last
    }
    lines.reset();
    lines.emit_vertex(at_x(7.0f));  // reset also forgets the open strip
    CHECK(lines.segments().empty());

    static_assert(geometry_output_v<VerticesAsPoints> == GeometryOutput::points);
    static_assert(geometry_output_v<PassThroughGeometry<IdVertex>> == GeometryOutput::triangle_strip);
    static_assert(PointGeometryStage<VerticesAsPoints, IdVertex> && !LineStripGeometryStage<VerticesAsPoints, IdVertex>);
    static_assert(!TriangleGeometryStage<VerticesAsPoints, IdVertex>);
    static_assert(LineStripGeometryStage<Outline, LineVertex> && TriangleGeometryStage<PassThroughGeometry<LineVertex>, LineVertex>);
}

TEST_CASE("gs points of size 1 at pixel centres light exactly those pixels with the input primitive id") {
    // Triangle 0's vertices at the centres of pixels (3, 4), (20, 7), (11, 25); triangle 1's at
    // (5, 5), (20, 7) again, (30, 1). Depth test off: at (20, 7) triangle 1's point comes later.
    const std::vector<glm::vec4> v = {{3.5f, 4.5f, 0.0f, 1.0f},  {20.5f, 7.5f, 0.0f, 1.0f}, {11.5f, 25.5f, 0.0f, 2.0f},
                                      {5.5f, 5.5f, 0.0f, 0.5f},  {30.5f, 1.5f, 0.0f, 1.0f}};
    const std::vector<std::uint32_t> triangles = {0, 1, 2, 3, 1, 4};
    for (const int threads : {1, 4}) {
        std::vector<PointRecord> records(static_cast<std::size_t>(kW) * kH);
        Framebuffer fb(kW, kH);
        RenderState s = flat_state();
        s.threads = threads;
        draw(fb, s, WindowVS{}, VerticesAsPoints{}, RecordPoints{&records}, std::span<const glm::vec4>(v),
             std::span<const std::uint32_t>(triangles));
        struct Expected {
            int x, y, count;
            float id;
            std::uint32_t primitive;
        };
        const Expected expected[] = {{3, 4, 1, 0.0f, 0}, {20, 7, 2, 11.0f, 1}, {11, 25, 1, 2.0f, 0},
                                     {5, 5, 1, 10.0f, 1}, {30, 1, 1, 12.0f, 1}};
        int lit = 0;
        for (const PointRecord& r : records) lit += r.count > 0 ? 1 : 0;
        CHECK(lit == 5);
        for (const Expected& e : expected) {
            const PointRecord& r = records[static_cast<std::size_t>(e.y) * kW + e.x];
            CHECK(r.count == e.count);
            CHECK(r.id == e.id);  // the last point shaded there: primitive 1's, emit 1
            CHECK(r.primitive == e.primitive);
        }
    }
    // Through draw_elements on a triangle strip: strip triangles (0,1,2), (2,1,3) -- the second
    // is triangle 1 and emits vertex 2 first, then 1, then 3.
    std::vector<PointRecord> records(static_cast<std::size_t>(kW) * kH);
    Framebuffer fb(kW, kH);
    const std::vector<std::uint32_t> strip = {0, 1, 2, 3};
    draw_elements(fb, flat_state(), WindowVS{}, VerticesAsPoints{}, RecordPoints{&records}, std::span<const glm::vec4>(v),
                  PrimitiveTopology::triangle_strip, std::span<const std::uint32_t>(strip));
    CHECK(records[static_cast<std::size_t>(25) * kW + 11].id == 10.0f);  // triangle 1's first emit (its vertex 2)
    CHECK(records[static_cast<std::size_t>(25) * kW + 11].count == 2);
    CHECK(records[static_cast<std::size_t>(7) * kW + 20].id == 11.0f);
    CHECK(records[static_cast<std::size_t>(5) * kW + 5].primitive == 1);
    CHECK(records[static_cast<std::size_t>(4) * kW + 3].primitive == 0);
}

TEST_CASE("gs line strip of two vertices equals the draw_elements line bit for bit") {
    std::mt19937 rng(1317);
    for (int repeat = 0; repeat < 20; ++repeat) {
        const std::vector<LineInput> v = random_line_inputs(rng, 3 * 6);
        std::vector<std::uint32_t> triangles, lines;
        for (std::uint32_t k = 0; k < 6; ++k) {
            triangles.insert(triangles.end(), {3 * k, 3 * k + 1, 3 * k + 2});
            lines.insert(lines.end(), {3 * k, 3 * k + 1});
        }
        const ImageRGBA32F reference = draw_lines_reference(v, lines, PrimitiveTopology::lines);
        const ImageRGBA32F gs = draw_lines_gs(v, triangles, FirstEdgeAsLine{});
        CHECK(same_bits(reference, gs));
        CHECK(drawn_pixels(reference) > 0);
    }
    // One line's smooth varying against the hand-made one: a horizontal segment at w = 1 from the
    // centre of pixel (2, 10) to that of (12, 10) with a = 0 .. 10: pixel x has a = x - 2.
    const std::vector<LineInput> v = {{glm::vec4(2.5f / 16.0f - 1.0f, 10.5f / 16.0f - 1.0f, 0.0f, 1.0f), 0.0f, 0.0f, 0.0f, 7.0f},
                                      {glm::vec4(12.5f / 16.0f - 1.0f, 10.5f / 16.0f - 1.0f, 0.0f, 1.0f), 10.0f, 0.0f, 0.0f, 8.0f},
                                      {glm::vec4(0.0f, 0.0f, 0.0f, 1.0f), 0.0f, 0.0f, 0.0f, 9.0f}};
    const ImageRGBA32F gs = draw_lines_gs(v, {0, 1, 2}, FirstEdgeAsLine{});
    // Diamond exit: pixels 2..11 of row 10 (the end's own pixel is not exited).
    CHECK(drawn_pixels(gs) == 10);
    for (int x = 2; x < 12; ++x) {
        const float* p = gs.at(x, kH - 1 - 10);
        CHECK(p[0] == doctest::Approx(static_cast<float>(x - 2)).epsilon(1e-6));
        CHECK(p[3] == 8001.0f);  // flat 8 from the provoking vertex (the strip's last), gl_PrimitiveID 0
    }
}

TEST_CASE("gs end_primitive splits a line strip") {
    std::mt19937 rng(2026);
    for (int repeat = 0; repeat < 20; ++repeat) {
        const std::vector<LineInput> v = random_line_inputs(rng, 3);
        const std::vector<std::uint32_t> triangle = {0, 1, 2};
        // (gl_PrimitiveID left out: the reference's segments count 0, 1, 2, the strip's are all 0.)
        const ImageRGBA32F split = draw_lines_gs(v, triangle, Outline{true}, LineColour{false});
        const ImageRGBA32F closed = draw_lines_gs(v, triangle, Outline{false}, LineColour{false});
        CHECK(same_bits(split, draw_lines_reference(v, {0, 1, 2, 0}, PrimitiveTopology::lines, LineColour{false})));
        CHECK(same_bits(closed, draw_lines_reference(v, {0, 1, 2}, PrimitiveTopology::line_loop, LineColour{false})));
        CHECK(drawn_pixels(split) < drawn_pixels(closed));
    }
    // A hand-made one: (v1, v2) is the only vertical edge, so the split outline lacks its pixels.
    const auto at = [](float x, float y) { return glm::vec4(x / 16.0f - 1.0f, y / 16.0f - 1.0f, 0.0f, 1.0f); };
    const std::vector<LineInput> v = {{at(4.5f, 4.5f), 1, 1, 1, 1}, {at(20.5f, 4.5f), 1, 1, 1, 1}, {at(20.5f, 24.5f), 1, 1, 1, 1}};
    const ImageRGBA32F split = draw_lines_gs(v, {0, 1, 2}, Outline{true});
    const ImageRGBA32F closed = draw_lines_gs(v, {0, 1, 2}, Outline{false});
    const auto lit = [](const ImageRGBA32F& img, int x, int y) { return img.at(x, kH - 1 - y)[3] != 0.0f; };
    for (int y = 8; y < 20; ++y) {
        CHECK(lit(closed, 20, y));
        CHECK(!lit(split, 20, y));
    }
    CHECK(drawn_pixels(closed) - drawn_pixels(split) == 20);  // the 20 pixels of column 20, rows 4..23
}

TEST_CASE("gs points and lines of a mesh are identical for any thread count and tile size") {
    std::mt19937 rng(99);
    std::uniform_real_distribution<float> pos(-1.1f, 1.1f), z(-0.95f, 0.95f);
    std::vector<glm::vec4> v;
    for (int i = 0; i < 300; ++i) v.emplace_back(pos(rng), pos(rng), z(rng), 1.0f);
    std::vector<std::uint32_t> triangles;
    for (int i = 0; i < 600; ++i) triangles.push_back(static_cast<std::uint32_t>(rng() % v.size()));
    const auto render = [&](int threads, int tile, bool points) {
        Framebuffer fb(96, 80);
        fb.clear(glm::vec4(0.0f), 1.0f);
        RenderState s;
        s.viewport = {0, 0, 96, 80};
        s.depth_test = DepthTest::less_equal;
        s.threads = threads;
        s.tile_size = tile;
        if (points) {
            draw(fb, s, MeshVS{}, MeshPoints{}, MeshColour{}, std::span<const glm::vec4>(v), std::span<const std::uint32_t>(triangles));
        } else {
            draw(fb, s, MeshVS{}, NormalsAsLines{}, MeshColour{}, std::span<const glm::vec4>(v), std::span<const std::uint32_t>(triangles),
                 PointLineState{1.0f, 2.0f});
        }
        return fb.read_rgba8();
    };
    for (const bool points : {true, false}) {
        const ImageRGBA8 base = render(1, 64, points);
        int drawn = 0;
        for (std::size_t i = 3; i < base.pixels.size(); i += 4) drawn += base.pixels[i] != 0 ? 1 : 0;
        CHECK(drawn > 500);
        for (const int threads : {2, 5}) {
            for (const int tile : {8, 16, 64}) {
                const ImageRGBA8 other = render(threads, tile, points);
                CHECK_MESSAGE(other.pixels == base.pixels, (points ? "points" : "lines") << ", threads " << threads << ", tile " << tile);
            }
        }
    }
}

TEST_CASE("gs points and lines refuse what draw_points_lines refuses") {
    const std::vector<glm::vec4> v = {{1, 1, 0, 1}, {2, 2, 0, 1}, {3, 1, 0, 1}};
    const std::vector<std::uint32_t> tri = {0, 1, 2};
    std::vector<PointRecord> records(static_cast<std::size_t>(kW) * kH);
    Framebuffer fb(kW, kH);
    CHECK_THROWS_AS(draw(fb, flat_state(), WindowVS{}, VerticesAsPoints{}, RecordPoints{&records}, std::span<const glm::vec4>(v),
                         std::span<const std::uint32_t>(tri), PointLineState{0.0f, 1.0f}),
                    InputError);
    const std::vector<std::uint32_t> bad = {0, 1, 3};
    CHECK_THROWS_AS(draw(fb, flat_state(), WindowVS{}, VerticesAsPoints{}, RecordPoints{&records}, std::span<const glm::vec4>(v),
                         std::span<const std::uint32_t>(bad)),
                    InputError);
    const std::vector<std::uint32_t> two = {0, 1};
    CHECK_THROWS_AS(draw(fb, flat_state(), WindowVS{}, VerticesAsPoints{}, RecordPoints{&records}, std::span<const glm::vec4>(v),
                         std::span<const std::uint32_t>(two)),
                    InputError);
    for (const PointRecord& r : records) CHECK(r.count == 0);
}
