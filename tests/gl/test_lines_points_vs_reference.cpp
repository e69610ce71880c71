// Points, lines, line strips and loops (pipeline/line_point_draw.hpp) against llvmpipe through
// gl::draw_elements / gl::draw_arrays: random segments, strips, loops (indexed, with restart, and
// not) and points of sizes 1..5 and fractional ones. The colour encodes the provoking vertex
// (flat), gl_PrimitiveID and gl_FrontFacing, so a pixel differs when coverage, the provoking
// vertex or the primitive counter does; for points a second program writes gl_PointCoord.
// Measured (Mesa 22.3.6 llvmpipe): points' coverage, provoking vertex and primitive id are
// bit-identical; gl_PointCoord is within one 8-bit step (at the conversion's ties). Lines differ
// in about 1 pixel in 1000 to 3000, each one where the segment or its end lies on, or within a
// fraction of a sub-pixel step of, the boundary of that pixel's diamond: llvmpipe's own
// fixed-point line setup decides those, the reference the exact rule. The test asserts exactly
// that: every differing pixel is within 1/256 px of a diamond boundary, and fewer than 1 in 1000.
// Wide lines (GL 4.6 §14.5.2.1 in the reference, llvmpipe's parallelograms): identical at odd
// widths, about 1.3% of the pixels differ at even widths (the end pixels, see that test).
// At 4 samples (GL 4.6 §14.4.3's squares, §14.5.4's rectangles): points identical per sample,
// lines within a fraction of a sub-pixel step of a rectangle's boundary (under 0.2% of samples).
#include "gl_test_support.hpp"

#include "baryviz/gl/draw.hpp"
#include "baryviz/gl/offscreen_target.hpp"
#include "baryviz/gl/program.hpp"
#include "baryviz/pipeline/draw_primitives.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace baryviz;

namespace {

constexpr int kSize = 64;

struct LpVertex {
    glm::vec2 position;  // window pixels
    float id;            // the vertex's number / 255
    float size;          // gl_PointSize
};
struct LpFlat {
    float id;
    float point_size;
};
using LpOut = ShaderVertex<None, None, LpFlat>;
struct LpVertexShader {
    using Input = LpVertex;
    using Output = LpOut;
    Output operator()(const LpVertex& v) const {
        Output o;
        o.position = glm::vec4(v.position.x * (2.0f / kSize) - 1.0f, v.position.y * (2.0f / kSize) - 1.0f, 0.0f, 1.0f);
        o.flat.id = v.id;
        o.flat.point_size = v.size;
        return o;
    }
};
struct IdShader {
    static constexpr bool uses_derivatives = false;
    FragmentResult operator()(const Fragment<LpOut>& f, glm::vec4& color) const {
        color = glm::vec4(f.flat.id, static_cast<float>(f.primitive_id % 256) / 255.0f, f.front_facing ? 1.0f : 0.0f, 1.0f);
        return FragmentResult::keep;
    }
};
struct PointCoordShader {
    static constexpr bool uses_derivatives = false;
    FragmentResult operator()(const PointFragment<LpOut>& f, glm::vec4& color) const {
        color = glm::vec4(f.point_coord, f.flat.id, 1.0f);
        return FragmentResult::keep;
    }
};

const char* const kVertexGlsl = R"(#version 330 core
layout(location = 0) in vec2 position;
layout(location = 1) in float id;
layout(location = 2) in float size;
flat out float v_id;
void main() {
    gl_Position = vec4(position.x * (2.0 / 64.0) - 1.0, position.y * (2.0 / 64.0) - 1.0, 0.0, 1.0);
    gl_PointSize = size;
    v_id = id;
}
)";
const char* const kIdGlsl = R"(#version 330 core
flat in float v_id;
out vec4 frag_color;
void main() { frag_color = vec4(v_id, float(gl_PrimitiveID % 256) / 255.0, gl_FrontFacing ? 1.0 : 0.0, 1.0); }
)";
const char* const kPointCoordGlsl = R"(#version 330 core
flat in float v_id;
out vec4 frag_color;
void main() { frag_color = vec4(gl_PointCoord, v_id, 1.0); }
)";

// Varyings along lines: the vertex's `size` member as a smooth and a noperspective value (w = 1,
// so the two are equal), written as red and green.
struct LpValue {
    float value;
};
using ValueOut = ShaderVertex<LpValue, LpValue, None>;
struct ValueVertexShader {
    using Input = LpVertex;
    using Output = ValueOut;
    Output operator()(const LpVertex& v) const {
        Output o;
        o.position = glm::vec4(v.position.x * (2.0f / kSize) - 1.0f, v.position.y * (2.0f / kSize) - 1.0f, 0.0f, 1.0f);
        o.smooth.value = v.size;
        o.noperspective.value = v.size;
        return o;
    }
};
struct ValueShader {
    static constexpr bool uses_derivatives = false;
    FragmentResult operator()(const Fragment<ValueOut>& f, glm::vec4& color) const {
        color = glm::vec4(f.smooth.value, f.noperspective.value, 0.0f, 1.0f);
        return FragmentResult::keep;
    }
};
const char* const kValueVertexGlsl = R"(#version 330 core
layout(location = 0) in vec2 position;
layout(location = 2) in float size;
out float v_smooth;
noperspective out float v_linear;
void main() {
    gl_Position = vec4(position.x * (2.0 / 64.0) - 1.0, position.y * (2.0 / 64.0) - 1.0, 0.0, 1.0);
    v_smooth = size;
    v_linear = size;
}
)";
const char* const kValueGlsl = R"(#version 330 core
in float v_smooth;
noperspective in float v_linear;
out vec4 frag_color;
void main() { frag_color = vec4(v_smooth, v_linear, 0.0, 1.0); }
)";

struct Case {
    PrimitiveTopology topology;
    std::vector<LpVertex> vertices;
    std::vector<std::uint32_t> indices;  // empty: draw_arrays
    PrimitiveRestart restart;
};

std::pair<ImageRGBA8, ImageRGBA8> render_both(const Case& c, bool point_coord, float line_width = 1.0f) {
    RenderState state;
    state.viewport = {0, 0, kSize, kSize};
    state.depth_test = DepthTest::off;
    const glm::vec4 background(0.0f);
    Framebuffer fb(kSize, kSize);
    fb.clear(background);
    const std::span<const LpVertex> v(c.vertices);
    const auto reference = [&](const auto& fs) {
        const PointLineState raster{1.0f, line_width};
        if (c.indices.empty()) {
            draw_arrays(fb, state, LpVertexShader{}, fs, v, c.topology, 0, c.vertices.size(), raster);
        } else {
            draw_elements(fb, state, LpVertexShader{}, fs, v, c.topology, std::span<const std::uint32_t>(c.indices), c.restart,
                          raster);
        }
    };
    if (point_coord) {
        reference(PointCoordShader{});
    } else {
        reference(IdShader{});
    }
    const gl::OffscreenTarget target(kSize, kSize);
    target.bind();
    static const gl::Program* ids = new gl::Program(gl::ProgramText{kVertexGlsl, "", kIdGlsl});
    static const gl::Program* coords = new gl::Program(gl::ProgramText{kVertexGlsl, "", kPointCoordGlsl});
    (point_coord ? coords : ids)->use();
    gl::apply_render_state(state);
    gl::clear(background);
    const gl::VertexAttribute layout[] = {
        {0, 2, offsetof(LpVertex, position)}, {1, 1, offsetof(LpVertex, id)}, {2, 1, offsetof(LpVertex, size)}};
    const gl::PointLineDraw pl{{1.0f, line_width}, true};
    if (c.indices.empty()) {
        gl::draw_arrays(v, layout, c.topology, pl);
    } else {
        gl::draw_elements(v, layout, c.topology, std::span<const std::uint32_t>(c.indices), c.restart, pl);
    }
    return {fb.read_rgba8(), target.read_rgba8()};
}

struct Diff {
    int pixels = 0;        // any channel differs
    int coverage = 0;      // drawn in one image only
    int max_channel = 0;   // largest channel difference where both drew
    int drawn = 0;         // drawn by the reference
};
Diff compare(const ImageRGBA8& a, const ImageRGBA8& b) {
    Diff d;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        const bool da = a.pixels[i + 3] != 0, db = b.pixels[i + 3] != 0;
        d.drawn += da ? 1 : 0;
        if (std::memcmp(&a.pixels[i], &b.pixels[i], 4) != 0) ++d.pixels;
        if (da != db) {
            ++d.coverage;
        } else if (da) {
            for (int k = 0; k < 4; ++k) d.max_channel = std::max(d.max_channel, std::abs(int{a.pixels[i + k]} - int{b.pixels[i + k]}));
        }
    }
    return d;
}

// Random vertices on the 1/256 grid; `margin` pixels beyond the target on each side.
std::vector<LpVertex> random_vertices(std::mt19937& rng, int n, int margin, float size) {
    std::uniform_int_distribution<int> coord(-margin * 256, (kSize + margin) * 256);
    std::vector<LpVertex> v;
    for (int k = 0; k < n; ++k) v.push_back({{coord(rng) / 256.0f, coord(rng) / 256.0f}, static_cast<float>(k + 1) / 255.0f, size});
    return v;
}

Case random_line_case(std::mt19937& rng, PrimitiveTopology t, int variant, int margin) {
    Case c;
    c.topology = t;
    const int n = 2 + static_cast<int>(rng() % 12);
    c.vertices = random_vertices(rng, n, margin, 1.0f);
    if (variant == 0) return c;  // draw_arrays
    const bool restart = variant == 2;
    if (restart) c.restart = {true, 0xFFFFFFFFu};
    const int count = 2 + static_cast<int>(rng() % 16);
    for (int k = 0; k < count; ++k) c.indices.push_back(restart && rng() % 5 == 0 ? 0xFFFFFFFFu : static_cast<std::uint32_t>(rng() % n));
    return c;
}

// How close the draw's nearest segment passes to the boundary of pixel (x, y)'s diamond: the
// smallest | min_p (|p_x − x_f| + |p_y − y_f|) − 1/2 | over its segments, in pixels (the L1
// distance from the centre to a segment is smallest at an end or where the segment crosses the
// centre's row or column).
double diamond_margin(const Case& c, int x, int y) {
    const std::vector<std::uint32_t> list =
        c.indices.empty() ? assemble_primitive_list(c.topology, static_cast<std::uint32_t>(c.vertices.size()))
                          : assemble_primitive_list(c.topology, std::span<const std::uint32_t>(c.indices), c.restart);
    const double cx = x + 0.5, cy = y + 0.5;
    double best = 1e9;
    for (std::size_t i = 0; i + 1 < list.size(); i += 2) {
        const glm::dvec2 a(c.vertices[list[i]].position), b(c.vertices[list[i + 1]].position);
        const glm::dvec2 d = b - a;
        std::vector<double> ts = {0.0, 1.0};
        if (d.x != 0.0) ts.push_back((cx - a.x) / d.x);
        if (d.y != 0.0) ts.push_back((cy - a.y) / d.y);
        double l1 = 1e9;
        for (double t : ts) {
            t = std::clamp(t, 0.0, 1.0);
            const glm::dvec2 p = a + t * d;
            l1 = std::min(l1, std::abs(p.x - cx) + std::abs(p.y - cy));
        }
        best = std::min(best, std::abs(l1 - 0.5));
        // The end point's own diamond test: on the boundary counts as a tie too.
        best = std::min(best, std::abs(std::abs(b.x - cx) + std::abs(b.y - cy) - 0.5));
    }
    return best;
}

}  // namespace

TEST_CASE("lines and strips and loops: coverage and provoking vertex and primitive id against llvmpipe") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    std::mt19937 rng(20261217);
    for (const int margin : {0, 32}) {
        Diff total;
        int draws = 0, identical = 0, ties = 0, near = 0;
        double worst_margin = 0.0;
        for (PrimitiveTopology t : {PrimitiveTopology::lines, PrimitiveTopology::line_strip, PrimitiveTopology::line_loop}) {
            for (int variant = 0; variant < 3; ++variant) {
                for (int repeat = 0; repeat < 20; ++repeat) {
                    const Case c = random_line_case(rng, t, variant, margin);
                    const auto [reference, gpu] = render_both(c, false);
                    const Diff d = compare(reference, gpu);
                    for (int y = 0; y < kSize && d.pixels != 0; ++y) {
                        for (int x = 0; x < kSize; ++x) {
                            if (std::memcmp(reference.at(x, kSize - 1 - y), gpu.at(x, kSize - 1 - y), 4) == 0) continue;
                            const double m = diamond_margin(c, x, y);
                            worst_margin = std::max(worst_margin, m);
                            (m == 0.0 ? ties : near) += 1;
                        }
                    }
                    total.pixels += d.pixels;
                    total.coverage += d.coverage;
                    total.drawn += d.drawn;
                    total.max_channel = std::max(total.max_channel, d.max_channel);
                    identical += d.pixels == 0 ? 1 : 0;
                    ++draws;
                }
            }
        }
        MESSAGE("lines, vertices up to " << margin << " px outside: " << draws << " draws, " << identical
                                         << " identical; " << total.drawn << " reference pixels, " << total.pixels
                                         << " differ (" << total.coverage << " in coverage, largest channel difference "
                                         << total.max_channel << "); of those " << ties
                                         << " where a segment or its end lies exactly on the diamond's boundary, " << near
                                         << " within " << worst_margin * 256.0 << " / 256 px of it");
        CHECK(total.drawn > draws * 20);
        // llvmpipe follows the diamond-exit rule except at ties and where a segment passes within
        // a sub-pixel step of a diamond's boundary (its own fixed-point line setup): every
        // differing pixel must be such a one, and they are rare.
        CHECK(worst_margin < 1.0 / 256.0);
        CHECK(total.pixels * 1000 < total.drawn);
    }
}

TEST_CASE("line varyings: smooth and noperspective along random segments against llvmpipe") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    int drawn = 0, differ = 0, beyond = 0, largest = 0;
    double worst_ratio = 0.0;
    for (int repeat = 0; repeat < 60; ++repeat) {
        Case c;
        c.topology = PrimitiveTopology::lines;
        do {
            c.vertices = random_vertices(rng, 2, 0, 1.0f);
        } while (glm::length(c.vertices[1].position - c.vertices[0].position) < 3.0f);
        for (LpVertex& v : c.vertices) v.size = value(rng);
        RenderState state;
        state.viewport = {0, 0, kSize, kSize};
        state.depth_test = DepthTest::off;
        Framebuffer fb(kSize, kSize);
        fb.clear(glm::vec4(0.0f));
        draw_arrays(fb, state, ValueVertexShader{}, ValueShader{}, std::span<const LpVertex>(c.vertices), c.topology, 0, 2);
        const gl::OffscreenTarget target(kSize, kSize);
        target.bind();
        static const gl::Program* program = new gl::Program(gl::ProgramText{kValueVertexGlsl, "", kValueGlsl});
        program->use();
        gl::apply_render_state(state);
        gl::clear(glm::vec4(0.0f));
        const gl::VertexAttribute layout[] = {{0, 2, offsetof(LpVertex, position)}, {2, 1, offsetof(LpVertex, size)}};
        gl::draw_arrays(std::span<const LpVertex>(c.vertices), layout, c.topology);
        const ImageRGBA8 reference = fb.read_rgba8(), gpu = target.read_rgba8();
        // GL's t is the centre's projection onto the segment, llvmpipe's its position along the
        // major axis only: t_GL − t_llvmpipe = Δminor · e / |d|², e the centre's distance from the
        // line along the minor axis, below 1/2 for a fragment -- so the values differ by at most
        // |Δvalue| · |Δminor| / (2 |d|²), plus one 8-bit step for the two roundings.
        const glm::vec2 d = c.vertices[1].position - c.vertices[0].position;
        const double minor = std::min(std::abs(d.x), std::abs(d.y));
        const double bound = 255.0 * std::abs(c.vertices[1].size - c.vertices[0].size) * minor / (2.0 * glm::dot(d, d)) + 1.0;
        for (std::size_t i = 0; i < reference.pixels.size(); i += 4) {
            if (reference.pixels[i + 3] == 0 || gpu.pixels[i + 3] == 0) continue;
            ++drawn;
            for (int k = 0; k < 2; ++k) {
                const int diff = std::abs(int{reference.pixels[i + k]} - int{gpu.pixels[i + k]});
                largest = std::max(largest, diff);
                if (diff != 0) ++differ;
                if (diff > bound + 1e-9) ++beyond;
                if (diff > 1) worst_ratio = std::max(worst_ratio, diff / bound);
            }
        }
    }
    MESSAGE("line varyings: " << drawn << " pixels drawn by both, " << differ << " values differ, largest by " << largest
                              << " / 255, at most " << worst_ratio << " of the projection-vs-major-axis bound; " << beyond
                              << " beyond it");
    CHECK(drawn > 60 * 3);
    CHECK(beyond == 0);
}

TEST_CASE("wide lines (widths 2 to 4): GL's replicated runs against llvmpipe's parallelograms") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    std::mt19937 rng(41);
    for (const float width : {2.0f, 3.0f, 4.0f}) {
        Diff total;
        int draws = 0, identical = 0;
        for (PrimitiveTopology t : {PrimitiveTopology::lines, PrimitiveTopology::line_strip, PrimitiveTopology::line_loop}) {
            for (int repeat = 0; repeat < 20; ++repeat) {
                const Case c = random_line_case(rng, t, repeat % 3, 0);
                const auto [reference, gpu] = render_both(c, false, width);
                const Diff d = compare(reference, gpu);
                total.pixels += d.pixels;
                total.coverage += d.coverage;
                total.drawn += d.drawn;
                identical += d.pixels == 0 ? 1 : 0;
                ++draws;
            }
        }
        MESSAGE("wide lines, width " << width << ": " << draws << " draws, " << identical << " identical; " << total.drawn
                                     << " reference pixels, " << total.pixels << " differ (" << total.coverage
                                     << " in coverage)");
        CHECK(total.drawn > draws * 20);
        // Odd widths: GL's rule moves the segment by a whole number of pixels, so its end pixels
        // are decided as llvmpipe decides them on the segment itself: identical (measured 0 of
        // 21 323 at width 3). Even widths: GL decides the ends on the segment moved by a half
        // pixel, llvmpipe on the segment: measured 173 of 14 207 (width 2) and 392 of 28 035
        // (width 4) pixels differ, about 1.2% and 1.4%; bounded at 2%.
        if (static_cast<int>(width) % 2 == 1) {
            CHECK(total.pixels == 0);
        } else {
            CHECK(total.pixels * 50 < total.drawn);
        }
    }
}

TEST_CASE("points of sizes 1..5 and fractional: coverage and gl_PointCoord against llvmpipe") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    std::mt19937 rng(7);
    for (const float size : {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 1.5f, 2.5f, 3.75f}) {
        for (const int grid : {0, 1, 2}) {  // positions at pixel centres, at pixel corners, anywhere on 1/256
            Case c;
            c.topology = PrimitiveTopology::points;
            std::uniform_int_distribution<int> cell(0, kSize - 1);
            for (int k = 0; k < 40; ++k) {
                glm::vec2 p;
                if (grid == 0) {
                    p = glm::vec2(cell(rng) + 0.5f, cell(rng) + 0.5f);
                } else if (grid == 1) {
                    p = glm::vec2(static_cast<float>(cell(rng)), static_cast<float>(cell(rng)));
                } else {
                    p = glm::vec2(static_cast<float>(rng() % (kSize * 256)) / 256.0f, static_cast<float>(rng() % (kSize * 256)) / 256.0f);
                }
                c.vertices.push_back({p, static_cast<float>(k + 1) / 255.0f, size});
            }
            for (const bool coords : {false, true}) {
                CAPTURE(size);
                CAPTURE(grid);
                CAPTURE(coords);
                const auto [reference, gpu] = render_both(c, coords);
                const Diff d = compare(reference, gpu);
                MESSAGE("points size " << size << std::string(grid == 0 ? " at centres" : grid == 1 ? " at corners" : " anywhere")
                                       << std::string(coords ? ", gl_PointCoord" : ", ids") << ": " << d.drawn << " pixels, "
                                       << d.pixels << " differ (" << d.coverage << " coverage, max channel "
                                       << d.max_channel << ")");
                // Coverage, ids and primitive ids bit for bit. gl_PointCoord: llvmpipe's float
                // arithmetic is an ulp or so off the exact value, which shows only where that value
                // is a tie of the 8-bit conversion, (k + 1/2) / 255 (t = 1/2 or 5/6 for size 3, say):
                // one step there, as measured.
                CHECK(d.coverage == 0);
                CHECK(d.max_channel <= (coords ? 1 : 0));
                if (!coords) CHECK(d.pixels == 0);
            }
        }
    }
}

namespace {

// The same draw at 4 samples (llvmpipe's only count) into a multisampled Framebuffer and a
// multisampled OffscreenTarget: every sample of both, sample by sample.
std::pair<std::vector<ImageRGBA8>, std::vector<ImageRGBA8>> render_both_msaa(const Case& c, float line_width) {
    constexpr int samples = 4;
    RenderState state;
    state.viewport = {0, 0, kSize, kSize};
    state.depth_test = DepthTest::off;
    Framebuffer fb(kSize, kSize, ColorFormat::rgba8, samples);
    fb.clear(glm::vec4(0.0f));
    const std::span<const LpVertex> v(c.vertices);
    const PointLineState raster{1.0f, line_width};
    if (c.indices.empty()) {
        draw_arrays(fb, state, LpVertexShader{}, IdShader{}, v, c.topology, 0, c.vertices.size(), raster);
    } else {
        draw_elements(fb, state, LpVertexShader{}, IdShader{}, v, c.topology, std::span<const std::uint32_t>(c.indices), c.restart, raster);
    }
    const gl::OffscreenTarget target(kSize, kSize, samples);
    target.bind();
    static const gl::Program* ids = new gl::Program(gl::ProgramText{kVertexGlsl, "", kIdGlsl});
    ids->use();
    gl::apply_render_state(state);
    gl::clear(glm::vec4(0.0f));
    const gl::VertexAttribute layout[] = {
        {0, 2, offsetof(LpVertex, position)}, {1, 1, offsetof(LpVertex, id)}, {2, 1, offsetof(LpVertex, size)}};
    const gl::PointLineDraw pl{{1.0f, line_width}, true};
    if (c.indices.empty()) {
        gl::draw_arrays(v, layout, c.topology, pl);
    } else {
        gl::draw_elements(v, layout, c.topology, std::span<const std::uint32_t>(c.indices), c.restart, pl);
    }
    std::pair<std::vector<ImageRGBA8>, std::vector<ImageRGBA8>> out;
    for (int s = 0; s < samples; ++s) {
        out.first.push_back(fb.read_sample_rgba8(s));
        out.second.push_back(target.read_sample_rgba8(s));
    }
    return out;
}

// How far sample point p (window pixels) lies from the boundary of the nearest primitive's
// region: a point's square of side `size`, or a segment's rectangle of width w (GL 4.6 §14.4.3,
// §14.5.4), |signed distance|, the box distance max(...) of the region's half-planes.
double region_margin(const Case& c, const glm::dvec2& p, double w) {
    const std::vector<std::uint32_t> list =
        c.indices.empty() ? assemble_primitive_list(c.topology, static_cast<std::uint32_t>(c.vertices.size()))
                          : assemble_primitive_list(c.topology, std::span<const std::uint32_t>(c.indices), c.restart);
    double best = 1e9;
    if (c.topology == PrimitiveTopology::points) {
        for (const std::uint32_t i : list) {
            const glm::dvec2 q(c.vertices[i].position);
            const double half = 0.5 * c.vertices[i].size;
            best = std::min(best, std::abs(std::max(std::abs(p.x - q.x), std::abs(p.y - q.y)) - half));
        }
        return best;
    }
    for (std::size_t i = 0; i + 1 < list.size(); i += 2) {
        const glm::dvec2 a(c.vertices[list[i]].position), b(c.vertices[list[i + 1]].position);
        const glm::dvec2 d = b - a;
        const double len = std::sqrt(glm::dot(d, d));
        if (len == 0.0) continue;
        const double u = glm::dot(p - a, d) / len, across = (d.x * (p.y - a.y) - d.y * (p.x - a.x)) / len;
        best = std::min(best, std::abs(std::max({-u, u - len, std::abs(across) - 0.5 * w})));
    }
    return best;
}

struct MsaaDiff {
    long long samples = 0, drawn = 0, differ = 0, coverage = 0;
    double worst = 0.0;  // largest region_margin of a sample that differs
};

MsaaDiff compare_msaa(const Case& c, double w, const std::vector<ImageRGBA8>& reference, const std::vector<ImageRGBA8>& gpu) {
    MsaaDiff d;
    const SamplePattern pattern = standard_sample_pattern(4);
    for (int s = 0; s < 4; ++s) {
        for (int y = 0; y < kSize; ++y) {
            for (int x = 0; x < kSize; ++x) {
                const std::uint8_t* a = reference[s].at(x, kSize - 1 - y);
                const std::uint8_t* b = gpu[s].at(x, kSize - 1 - y);
                ++d.samples;
                d.drawn += a[3] != 0 ? 1 : 0;
                if (std::memcmp(a, b, 4) == 0) continue;
                ++d.differ;
                if ((a[3] != 0) != (b[3] != 0)) ++d.coverage;
                // Coverage, or which of two primitives wrote last: either way a sample near a boundary.
                const glm::dvec2 p(x + pattern.position[s].x, y + pattern.position[s].y);
                d.worst = std::max(d.worst, region_margin(c, p, w));
            }
        }
    }
    return d;
}

}  // namespace

TEST_CASE("points and lines at 4 samples: coverage per sample against llvmpipe") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    std::mt19937 rng(1404);
    // Points of sizes 1..5 and fractional, anywhere on the 1/256 grid.
    {
        MsaaDiff total;
        for (const float size : {1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 1.5f, 2.5f, 3.75f}) {
            Case c;
            c.topology = PrimitiveTopology::points;
            c.vertices = random_vertices(rng, 40, 0, size);
            const auto [reference, gpu] = render_both_msaa(c, 1.0f);
            const MsaaDiff d = compare_msaa(c, 1.0, reference, gpu);
            total.samples += d.samples, total.drawn += d.drawn, total.differ += d.differ, total.coverage += d.coverage;
            total.worst = std::max(total.worst, d.worst);
        }
        MESSAGE("msaa points: " << total.drawn << " reference samples drawn, " << total.differ << " differ (" << total.coverage
                                << " in coverage, each within " << total.worst * 256.0 << " / 256 px of a square's side)");
        // Measured: identical (0 of 11 188 samples): llvmpipe's point squares at 4x are GL's.
        CHECK(total.drawn > 8 * 40 * 4);
        CHECK(total.differ == 0);
    }
    // Lines, strips and loops, widths 1, 2 and 3.
    for (const float width : {1.0f, 2.0f, 3.0f}) {
        MsaaDiff total;
        for (PrimitiveTopology t : {PrimitiveTopology::lines, PrimitiveTopology::line_strip, PrimitiveTopology::line_loop}) {
            for (int repeat = 0; repeat < 10; ++repeat) {
                const Case c = random_line_case(rng, t, repeat % 3, 0);
                const auto [reference, gpu] = render_both_msaa(c, width);
                const MsaaDiff d = compare_msaa(c, width, reference, gpu);
                total.samples += d.samples, total.drawn += d.drawn, total.differ += d.differ, total.coverage += d.coverage;
                total.worst = std::max(total.worst, d.worst);
            }
        }
        MESSAGE("msaa lines, width " << width << ": " << total.drawn << " reference samples drawn, " << total.differ << " differ ("
                                     << total.coverage << " in coverage, each within " << total.worst * 256.0
                                     << " / 256 px of a rectangle's boundary)");
        // llvmpipe draws multisampled lines as the same rectangles (GL 4.6 §14.5.4) through its
        // triangle setup, in its own sub-pixel precision: the samples within a fraction of a
        // sub-pixel step of a side or an end differ (measured 29 of 18 646 at width 1, 25 of
        // 30 035 at 2, 35 of 53 029 at 3, all within 0.44 / 256 px); bounded at 1 in 200.
        CHECK(total.drawn > 30 * 40);
        CHECK(total.worst < 1.0 / 256.0);
        CHECK(total.differ * 200 < total.drawn);
    }
}
