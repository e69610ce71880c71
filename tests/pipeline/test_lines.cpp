// Lines of width 1 (pipeline/line_point_draw.hpp, line_raster.hpp): GL 4.6 §14.5.1's
// diamond-exit rule on known answers worked out by hand from the specification's text
// (including its (ε, ε²) perturbation for endpoints and segments on diamond boundaries), strips
// and loops that draw no pixel twice, clipping, interpolation along the line, derivatives, and
// the same pixels for any thread count and tile size.
#include "window_triangles.hpp"

#include "baryviz/pipeline/draw_primitives.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>

using namespace baryviz;
using namespace baryviz::test;

namespace {

constexpr int kW = 32, kH = 32;
using Pixels = std::set<std::pair<int, int>>;

// Pixels drawn (count > 0) by a draw_arrays of `v` (window coordinates) with `t`.
std::vector<int> line_counts(const std::vector<glm::vec3>& v, PrimitiveTopology t, RenderState state = {}) {
    std::vector<int> counts(static_cast<std::size_t>(kW) * kH, 0), last(counts.size(), -1);
    Framebuffer fb(kW, kH);
    state.viewport = {0, 0, kW, kH};
    state.depth_test = DepthTest::off;
    draw_arrays(fb, state, WindowSpaceVertexShader{kW, kH}, CountingFragmentShader{kW, &counts, &last},
                std::span<const glm::vec3>(v), t, 0, v.size());
    return counts;
}

Pixels drawn(const std::vector<int>& counts) {
    Pixels p;
    for (int y = 0; y < kH; ++y) {
        for (int x = 0; x < kW; ++x) {
            if (counts[static_cast<std::size_t>(y) * kW + x] > 0) p.insert({x, y});
        }
    }
    return p;
}

Pixels segment(glm::vec2 a, glm::vec2 b) {
    return drawn(line_counts({{a, 0.5f}, {b, 0.5f}}, PrimitiveTopology::lines));
}

Pixels row(int y, int x0, int x1) {  // x0 .. x1 - 1
    Pixels p;
    for (int x = x0; x < x1; ++x) p.insert({x, y});
    return p;
}
Pixels column(int x, int y0, int y1) {
    Pixels p;
    for (int y = y0; y < y1; ++y) p.insert({x, y});
    return p;
}

}  // namespace

TEST_CASE("lines: horizontal and vertical and diagonal segments between pixel centres draw all but the end pixel") {
    CHECK(segment({1.5f, 2.5f}, {5.5f, 2.5f}) == row(2, 1, 5));
    CHECK(segment({5.5f, 2.5f}, {1.5f, 2.5f}) == row(2, 2, 6));  // reversed: the other end is left out
    CHECK(segment({3.5f, 1.5f}, {3.5f, 6.5f}) == column(3, 1, 6));
    CHECK(segment({0.5f, 0.5f}, {4.5f, 4.5f}) == Pixels{{0, 0}, {1, 1}, {2, 2}, {3, 3}});
    // Through pixel corners: the corners lie in no diamond, each centre on the way is crossed.
    CHECK(segment({1.0f, 1.0f}, {4.0f, 4.0f}) == Pixels{{1, 1}, {2, 2}, {3, 3}});
}

TEST_CASE("lines: the diamond-exit rule at the ends (start inside or outside a diamond and end inside or outside)") {
    // Length 3 from 1.2: starts outside pixel 0's diamond (0, 1), ends inside pixel 4's: 1, 2, 3.
    CHECK(segment({1.2f, 2.5f}, {4.2f, 2.5f}) == row(2, 1, 4));
    // From 0.8: starts inside pixel 0's diamond and exits it; ends inside pixel 3's: 0, 1, 2.
    CHECK(segment({0.8f, 2.5f}, {3.8f, 2.5f}) == row(2, 0, 3));
    // Inside one diamond throughout: nothing.
    CHECK(segment({2.3f, 2.5f}, {2.7f, 2.5f}).empty());
    // Exits pixel 2's diamond and ends inside pixel 3's: only 2.
    CHECK(segment({2.3f, 2.5f}, {3.2f, 2.5f}) == row(2, 2, 3));
    // A segment that ends in the gap between diamonds (near a pixel corner) keeps its last pixel.
    CHECK(segment({0.5f, 2.5f}, {3.0f, 2.9f}) == row(2, 0, 3));
    // No length after snapping: nothing.
    CHECK(segment({2.5f, 2.5f}, {2.5f, 2.5f}).empty());
}

TEST_CASE("lines: on a diamond boundary the (epsilon epsilon^2) perturbation decides") {
    // A horizontal line on a row boundary goes to the row below (the diamonds move up by ε²).
    CHECK(segment({1.5f, 2.0f}, {5.5f, 2.0f}) == row(1, 1, 5));
    // A vertical line on a column boundary goes to the column on the left (diamonds move right by
    // ε); its end (3, 6.5) lies on the right corner of pixel (2, 6)'s diamond, which the
    // perturbation puts inside: not drawn.
    CHECK(segment({3.0f, 1.5f}, {3.0f, 6.5f}) == column(2, 1, 6));
    // Slope 1/2 through centres: at odd columns the line passes exactly between two diamonds; the
    // perturbed segment passes ε/2 − ε² higher, so the upper one is drawn.
    CHECK(segment({0.5f, 0.5f}, {8.5f, 4.5f}) == Pixels{{0, 0}, {1, 1}, {2, 1}, {3, 2}, {4, 2}, {5, 3}, {6, 3}, {7, 4}});
    // Slope −1/2: the perturbed line passes lower, so the lower one.
    CHECK(segment({0.5f, 4.5f}, {8.5f, 0.5f}) == Pixels{{0, 4}, {1, 3}, {2, 3}, {3, 2}, {4, 2}, {5, 1}, {6, 1}, {7, 0}});
    // An end point on the corner (3, 2.5) shared by pixel 2's and pixel 3's diamonds is
    // perturbed into pixel 2's (to the left): from the right, pixel 3's diamond is crossed and
    // drawn, pixel 2's holds the end point and is not; from the left, pixel 2's holds the end
    // point and pixel 3's is never reached.
    CHECK(segment({6.5f, 2.5f}, {3.0f, 2.5f}) == row(2, 3, 7));
    CHECK(segment({0.5f, 2.5f}, {3.0f, 2.5f}) == row(2, 0, 2));
}

TEST_CASE("lines: strips and loops draw no pixel twice at their shared vertices and draw the union of their segments") {
    // Vertices at pixel centres, changing direction at every vertex.
    const std::vector<glm::vec3> v = {{2.5f, 2.5f, 0.5f}, {12.5f, 4.5f, 0.5f}, {14.5f, 15.5f, 0.5f},
                                      {3.5f, 13.5f, 0.5f}, {8.5f, 7.5f, 0.5f}};
    const std::vector<int> strip = line_counts(v, PrimitiveTopology::line_strip);
    const std::vector<int> loop = line_counts(v, PrimitiveTopology::line_loop);
    CHECK(*std::max_element(strip.begin(), strip.end()) == 1);
    CHECK(*std::max_element(loop.begin(), loop.end()) == 1);
    Pixels segments, closed;
    for (std::size_t i = 0; i + 1 < v.size(); ++i) {
        const Pixels s = segment(glm::vec2(v[i]), glm::vec2(v[i + 1]));
        segments.insert(s.begin(), s.end());
    }
    CHECK(drawn(strip) == segments);
    closed = segments;
    const Pixels last = segment(glm::vec2(v.back()), glm::vec2(v.front()));
    closed.insert(last.begin(), last.end());
    CHECK(drawn(loop) == closed);
    // The strip leaves out only its last vertex's pixel; the loop draws every vertex's pixel once.
    CHECK(drawn(strip).count({8, 7}) == 0);
    for (const glm::vec3& p : v) CHECK(loop[static_cast<std::size_t>(p.y) * kW + static_cast<std::size_t>(p.x)] == 1);
    // Collinear continuation through a vertex that is in no diamond (a pixel corner): once each.
    const std::vector<int> straight = line_counts({{1.0f, 1.0f, 0.5f}, {5.0f, 5.0f, 0.5f}, {9.0f, 9.0f, 0.5f}},
                                                  PrimitiveTopology::line_strip);
    CHECK(*std::max_element(straight.begin(), straight.end()) == 1);
    CHECK(drawn(straight).size() == 8);
}

TEST_CASE("lines: indexed strips and loops with restart counted with a stencil increment") {
    const std::vector<glm::vec3> v = {{2.5f, 2.5f, 0.5f}, {20.5f, 2.5f, 0.5f}, {20.5f, 20.5f, 0.5f}, {2.5f, 20.5f, 0.5f}};
    const std::vector<std::uint16_t> idx = {0, 1, 2, 3, 0xFFFF, 3, 1};
    Framebuffer fb(kW, kH);
    fb.clear(glm::vec4(0.0f), 1.0f, 0, 1);
    RenderState s;
    s.viewport = {0, 0, kW, kH};
    s.depth_test = DepthTest::off;
    s.stencil.enabled = true;
    s.stencil.front.dppass = StencilOp::incr;
    s.stencil.back.dppass = StencilOp::decr;  // lines are front-facing: never used
    struct White {
        FragmentResult operator()(const Fragment<ShaderVertex<>>&, glm::vec4& c) const {
            c = glm::vec4(1.0f);
            return FragmentResult::keep;
        }
    };
    draw_elements(fb, s, WindowSpaceVertexShader{kW, kH}, White{}, std::span<const glm::vec3>(v), PrimitiveTopology::line_loop,
                  std::span<const std::uint16_t>(idx), fixed_restart_index<std::uint16_t>());
    int total = 0, twice = 0;
    for (int y = 0; y < kH; ++y) {
        for (int x = 0; x < kW; ++x) {
            const int c = *fb.stencil_at(x, y);
            total += c;
            if (c > 1) ++twice;
            if (c > 1) CHECK(x + y == 22);  // on the diagonal
        }
    }
    // Loop 0-1-2-3-0: 4 sides of 18 pixels, each vertex once: 72. Loop 3-1 (two vertices): the
    // diagonal both ways, 18 + 18. The diagonal's pixels lie on the square's sides only at its
    // ends, which each direction leaves out at one end.
    CHECK(total == 72 + 36);
    CHECK(twice == 19);  // the diagonal's 17 inner pixels both ways, and its ends (2, 20), (20, 2) also by the square
}

TEST_CASE("lines: clipped at the near plane in clip space -- out-of-viewport parts visit nothing") {
    struct ClipVS {
        using Input = glm::vec4;
        using Output = ShaderVertex<>;
        Output operator()(const glm::vec4& p) const { return Output{p}; }
    };
    // Window x = (x_ndc + 1) · 16: from 0.5 to 20.5 on row 5; z_clip from −3 to 1 crosses z = −w at t = 1/2.
    const auto ndc = [](float x) { return x / 16.0f - 1.0f; };
    const float y = ndc(5.5f);
    const std::vector<glm::vec4> v = {{ndc(0.5f), y, -3.0f, 1.0f}, {ndc(20.5f), y, 1.0f, 1.0f}};
    std::vector<int> counts(static_cast<std::size_t>(kW) * kH, 0), last(counts.size(), -1);
    struct Count {
        std::vector<int>* counts;
        FragmentResult operator()(const Fragment<ShaderVertex<>>& f, glm::vec4& c) const {
            (*counts)[static_cast<std::size_t>(f.frag_coord.y) * kW + static_cast<std::size_t>(f.frag_coord.x)] += 1;
            c = glm::vec4(1.0f);
            return FragmentResult::keep;
        }
    };
    Framebuffer fb(kW, kH);
    RenderState s;
    s.viewport = {0, 0, kW, kH};
    s.depth_test = DepthTest::off;
    draw_arrays(fb, s, ClipVS{}, Count{&counts}, std::span<const glm::vec4>(v), PrimitiveTopology::lines, 0, 2);
    CHECK(drawn(counts) == row(5, 10, 20));
    // A line leaving the viewport: only its pixels inside are visited, the same as the part inside.
    CHECK(segment({-40.5f, 3.5f}, {10.5f, 3.5f}) == row(3, 0, 10));
    CHECK(segment({10.5f, 3.5f}, {100.5f, 3.5f}) == row(3, 10, kW));
}

namespace {
struct Ramp {
    float value;
};
using RampVertex = ShaderVertex<Ramp, Ramp, Ramp>;  // the same ramp smooth, noperspective and flat
struct RampVS {
    using Input = glm::vec4;  // x, y window pixels, w, value
    using Output = RampVertex;
    Output operator()(const glm::vec4& p) const {
        Output o;
        o.position = glm::vec4((p.x / 16.0f - 1.0f) * p.z, (p.y / 16.0f - 1.0f) * p.z, 0.0f, p.z);
        o.smooth.value = p.w;
        o.noperspective.value = p.w;
        o.flat.value = p.w;
        return o;
    }
};
struct RampCapture {
    std::vector<glm::vec4>* out;  // smooth, noperspective, flat, dFdx(noperspective); per pixel
    std::vector<float>* dy;
    FragmentResult operator()(const Fragment<RampVertex>& f, glm::vec4& c) const {
        const std::size_t i = static_cast<std::size_t>(f.frag_coord.y) * kW + static_cast<std::size_t>(f.frag_coord.x);
        const auto np = [](const Fragment<RampVertex>& g) { return g.noperspective.value; };
        (*out)[i] = glm::vec4(f.smooth.value, f.noperspective.value, f.flat.value, dFdx(f, np));
        (*dy)[i] = dFdy(f, np);
        c = glm::vec4(1.0f);
        return FragmentResult::keep;
    }
};
}  // namespace

TEST_CASE("lines: t from the centre's projection -- perspective-correct smooth and linear noperspective -- flat from the last vertex") {
    // From x = 0.5 (w = 1, value 0) to x = 8.5 (w = 2, value 1) on row 3: pixel k has t = k / 8.
    const std::vector<glm::vec4> v = {{0.5f, 3.5f, 1.0f, 0.0f}, {8.5f, 3.5f, 2.0f, 1.0f}};
    std::vector<glm::vec4> out(static_cast<std::size_t>(kW) * kH, glm::vec4(-1.0f));
    std::vector<float> dy(out.size(), -1.0f);
    Framebuffer fb(kW, kH);
    RenderState s;
    s.viewport = {0, 0, kW, kH};
    s.depth_test = DepthTest::off;
    draw_arrays(fb, s, RampVS{}, RampCapture{&out, &dy}, std::span<const glm::vec4>(v), PrimitiveTopology::line_strip, 0, 2);
    for (int k = 0; k < 8; ++k) {
        const glm::vec4 p = out[static_cast<std::size_t>(3) * kW + k];
        const double t = k / 8.0;
        CHECK(p.y == doctest::Approx(t).epsilon(1e-7));
        CHECK(p.x == doctest::Approx((t / 2.0) / ((1.0 - t) + t / 2.0)).epsilon(1e-6));  // (u·0/1 + t·1/2) / (u/1 + t/2)
        CHECK(p.z == 1.0f);                                                               // the last vertex's
        CHECK(p.w == doctest::Approx(1.0 / 8.0).epsilon(1e-6));  // helper lanes extrapolate: dFdx works
        CHECK(dy[static_cast<std::size_t>(3) * kW + k] == doctest::Approx(0.0).epsilon(1e-7));  // t depends on x only
    }
    CHECK(out[static_cast<std::size_t>(3) * kW + 8].x == -1.0f);  // the end pixel
}

TEST_CASE("lines: the same pixels for 1 and 4 threads and any tile size -- blending in submission order") {
    std::mt19937 rng(13);
    std::uniform_real_distribution<float> coord(-8.0f, 72.0f);
    std::vector<glm::vec3> v;
    for (int i = 0; i < 400; ++i) v.push_back({std::round(coord(rng) * 256.0f) / 256.0f, std::round(coord(rng) * 256.0f) / 256.0f, 0.5f});
    struct ById {
        FragmentResult operator()(const Fragment<ShaderVertex<>>& f, glm::vec4& c) const {
            const float id = static_cast<float>(f.primitive_id);
            c = glm::vec4(std::fmod(id * 0.37f, 1.0f), std::fmod(id * 0.11f, 1.0f), f.frag_coord.x / 64.0f, 0.5f);
            return FragmentResult::keep;
        }
    };
    const auto render = [&](int threads, int tile) {
        Framebuffer fb(64, 64);
        fb.clear(glm::vec4(0.0f), 1.0f, 0, 1);
        RenderState s;
        s.viewport = {0, 0, 64, 64};
        s.depth_test = DepthTest::off;
        s.blend.enabled = true;
        s.blend.src_rgb = s.blend.src_alpha = BlendFactor::src_alpha;
        s.blend.dst_rgb = s.blend.dst_alpha = BlendFactor::one_minus_src_alpha;
        s.threads = threads;
        s.tile_size = tile;
        draw_arrays(fb, s, WindowSpaceVertexShader{64, 64}, ById{}, std::span<const glm::vec3>(v), PrimitiveTopology::line_strip,
                    0, v.size());
        return fb.read_rgba8(1);
    };
    const ImageRGBA8 one = render(1, 64);
    CHECK(one.pixels == render(4, 64).pixels);
    CHECK(one.pixels == render(4, 8).pixels);
    CHECK(one.pixels == render(3, 2).pixels);
    CHECK(std::count(one.pixels.begin(), one.pixels.end(), 0) < static_cast<long>(one.pixels.size()) / 2);  // lines drawn
}

namespace {
Pixels wide_segment(glm::vec2 a, glm::vec2 b, float width) {
    std::vector<int> counts(static_cast<std::size_t>(kW) * kH, 0), last(counts.size(), -1);
    Framebuffer fb(kW, kH);
    RenderState s;
    s.viewport = {0, 0, kW, kH};
    s.depth_test = DepthTest::off;
    const std::vector<glm::vec3> v = {{a, 0.5f}, {b, 0.5f}};
    draw_arrays(fb, s, WindowSpaceVertexShader{kW, kH}, CountingFragmentShader{kW, &counts, &last}, std::span<const glm::vec3>(v),
                PrimitiveTopology::lines, 0, 2, PointLineState{1.0f, width});
    CHECK(*std::max_element(counts.begin(), counts.end()) <= 1);  // each pixel once
    return drawn(counts);
}
Pixels rect(int x0, int y0, int x1, int y1) {
    Pixels p;
    for (int y = y0; y < y1; ++y) {
        for (int x = x0; x < x1; ++x) p.insert({x, y});
    }
    return p;
}
}  // namespace

TEST_CASE("wide lines: GL 4.6 14.5.2.1 -- the width-1 fragments of the segment moved down (left) by (w - 1)/2 and replicated w times") {
    // Width 3, x-major on row 5: moved to row 4, each fragment a column of 3: rows 4..6.
    CHECK(wide_segment({1.5f, 5.5f}, {5.5f, 5.5f}, 3.0f) == rect(1, 4, 5, 7));
    // Width 2: moved by 1/2 onto the row boundary y = 5, which goes to row 4 (as for width 1): rows 4, 5.
    CHECK(wide_segment({1.5f, 5.5f}, {5.5f, 5.5f}, 2.0f) == rect(1, 4, 5, 6));
    // y-major, width 2: moved left onto x = 5, which goes to column 4: columns 4, 5.
    CHECK(wide_segment({5.5f, 1.5f}, {5.5f, 5.5f}, 2.0f) == rect(4, 1, 6, 5));
    // y-major, width 4: moved left by 3/2 onto x = 4.0: column 3, then 3..6.
    CHECK(wide_segment({5.5f, 1.5f}, {5.5f, 5.5f}, 4.0f) == rect(3, 1, 7, 5));
    // The width is rounded to the nearest integer, halves up: 2.5 is 3, 2.4 is 2, 0.3 is 1.
    CHECK(wide_segment({1.5f, 5.5f}, {5.5f, 5.5f}, 2.5f) == rect(1, 4, 5, 7));
    CHECK(wide_segment({1.5f, 5.5f}, {5.5f, 5.5f}, 2.4f) == rect(1, 4, 5, 6));
    CHECK(wide_segment({1.5f, 5.5f}, {5.5f, 5.5f}, 0.3f) == row(5, 1, 5));
    // A steep wide line across a tile boundary: the same pixels for every tile size (binning
    // covers the replicated runs).
    const Pixels diagonal = wide_segment({3.25f, 1.5f}, {9.75f, 29.5f}, 5.0f);
    CHECK(diagonal.size() == 5 * 28);  // y-major: one width-1 fragment per row 1..28, each a run of 5
}

TEST_CASE("lines: bad input is an InputError") {
    const std::vector<glm::vec3> v = {{1.5f, 1.5f, 0.5f}, {5.5f, 1.5f, 0.5f}};
    std::vector<int> counts(static_cast<std::size_t>(kW) * kH, 0), last(counts.size(), -1);
    Framebuffer fb(kW, kH);
    RenderState s;
    s.viewport = {0, 0, kW, kH};
    const WindowSpaceVertexShader vs{kW, kH};
    const CountingFragmentShader fs{kW, &counts, &last};
    CHECK_THROWS_AS(draw_arrays(fb, s, vs, fs, std::span<const glm::vec3>(v), PrimitiveTopology::lines, 0, 2, PointLineState{1.0f, 0.0f}),
                    InputError);  // GL: INVALID_VALUE
    CHECK_THROWS_AS(draw_arrays(fb, s, vs, fs, std::span<const glm::vec3>(v), PrimitiveTopology::lines, 0, 2,
                                PointLineState{1.0f, std::nanf("")}),
                    InputError);
    CHECK_THROWS_AS(draw_elements(fb, s, vs, fs, std::span<const glm::vec3>(v), PrimitiveTopology::line_strip,
                                  std::span<const std::uint8_t>(std::vector<std::uint8_t>{0, 2})),
                    InputError);
    CHECK_THROWS_AS(draw_arrays(fb, s, vs, fs, std::span<const glm::vec3>(v), static_cast<PrimitiveTopology>(42), 0, 2), InputError);
    CHECK_THROWS_AS(draw_points_lines(fb, s, vs, fs, std::span<const glm::vec3>(v), PrimitiveTopology::lines,
                                      std::span<const std::uint32_t>(std::vector<std::uint32_t>{0})),
                    InputError);  // odd count
    // A multisampled framebuffer is drawn per sample (test_msaa_points_lines.cpp), no longer refused.
    Framebuffer msaa(kW, kH, ColorFormat::rgba8, 4);
    CHECK_NOTHROW(draw_arrays(msaa, s, vs, fs, std::span<const glm::vec3>(v), PrimitiveTopology::lines, 0, 2));
    // Line lists: an odd last vertex draws nothing; a strip of one vertex nothing.
    CHECK(assemble_primitive_list(PrimitiveTopology::lines, 5) == std::vector<std::uint32_t>{0, 1, 2, 3});
    CHECK(assemble_primitive_list(PrimitiveTopology::line_strip, 1).empty());
    CHECK(assemble_primitive_list(PrimitiveTopology::line_loop, 3) == std::vector<std::uint32_t>{0, 1, 1, 2, 2, 0});
    CHECK(assemble_primitive_list(PrimitiveTopology::line_loop, 1).empty());
}
