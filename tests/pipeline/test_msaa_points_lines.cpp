// Points and lines on multisampled framebuffers (pipeline/line_point_draw.hpp; point_raster.hpp's
// GL 4.6 §14.4.3 square, line_raster.hpp's §14.5.4 rectangle): per-sample coverage against answers
// worked out by hand from the standard 4x pattern -- samples at (0.375, 0.125), (0.875, 0.375),
// (0.125, 0.625), (0.625, 0.875) of the pixel --, the fill rule on samples lying exactly on a
// side or an end, the shader run once per pixel, and the same samples for any thread count and
// tile size.
#include "baryviz/pipeline/draw_primitives.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cstdint>
#include <random>
#include <vector>

using namespace baryviz;

namespace {

constexpr int kW = 32, kH = 32, kSamples = 4;

struct SizedFlat {
    float point_size;
};
using SizedVertex = ShaderVertex<None, None, SizedFlat>;
// Input: window x, y (pixels), size, z_ndc.
struct SizedVS {
    using Input = glm::vec4;
    using Output = SizedVertex;
    Output operator()(const glm::vec4& p) const {
        Output o;
        o.position = glm::vec4(p.x / 16.0f - 1.0f, p.y / 16.0f - 1.0f, p.w, 1.0f);
        o.flat.point_size = p.z;
        return o;
    }
};
struct White {
    int* invocations = nullptr;
    FragmentResult operator()(const Fragment<SizedVertex>&, glm::vec4& c) const {
        if (invocations != nullptr) ++*invocations;
        c = glm::vec4(1.0f);
        return FragmentResult::keep;
    }
};

// Bit s of covered(x, y): sample s of pixel (x, y) was written.
struct Samples {
    std::vector<ImageRGBA8> images;
    unsigned covered(int x, int y) const {
        unsigned m = 0;
        for (int s = 0; s < kSamples; ++s) m |= images[s].at(x, kH - 1 - y)[0] != 0 ? 1u << s : 0u;
        return m;
    }
    int total() const {
        int n = 0;
        for (int y = 0; y < kH; ++y) {
            for (int x = 0; x < kW; ++x) n += __builtin_popcount(covered(x, y));
        }
        return n;
    }
};

Samples draw_msaa(PrimitiveTopology topology, const std::vector<glm::vec4>& v, float line_width = 1.0f, int* invocations = nullptr,
                  int threads = 0, int tile = 64) {
    Framebuffer fb(kW, kH, ColorFormat::rgba8, kSamples);
    fb.clear(glm::vec4(0.0f));
    RenderState s;
    s.viewport = {0, 0, kW, kH};
    s.depth_test = DepthTest::off;
    s.threads = threads;
    s.tile_size = tile;
    draw_arrays(fb, s, SizedVS{}, White{invocations}, std::span<const glm::vec4>(v), topology, 0, v.size(), PointLineState{1.0f, line_width});
    Samples out;
    for (int k = 0; k < kSamples; ++k) out.images.push_back(fb.read_sample_rgba8(k));
    return out;
}

}  // namespace

TEST_CASE("msaa points: squares at a pixel corner cover exactly the standard samples inside them") {
    // Size 1 at the corner (16, 16): the square [15.5, 16.5)^2 holds, of pixel (15, 15), the
    // sample with x and y offsets >= 0.5 (sample 3); of (16, 15) x < 0.5, y >= 0.5 (sample 2); of
    // (15, 16) x >= 0.5, y < 0.5 (sample 1); of (16, 16) both < 0.5 (sample 0).
    int invocations = 0;
    const Samples one = draw_msaa(PrimitiveTopology::points, {{16.0f, 16.0f, 1.0f, 0.0f}}, 1.0f, &invocations);
    CHECK(one.covered(15, 15) == 0b1000u);
    CHECK(one.covered(16, 15) == 0b0100u);
    CHECK(one.covered(15, 16) == 0b0010u);
    CHECK(one.covered(16, 16) == 0b0001u);
    CHECK(one.total() == 4);
    CHECK(invocations == 4);  // once per pixel with a covered sample
    // Size 2: [15, 17)^2 holds all samples of the four pixels around the corner and none else.
    const Samples two = draw_msaa(PrimitiveTopology::points, {{16.0f, 16.0f, 2.0f, 0.0f}});
    for (int y = 15; y <= 16; ++y) {
        for (int x = 15; x <= 16; ++x) CHECK(two.covered(x, y) == 0b1111u);
    }
    CHECK(two.total() == 16);
    // Size 3: [14.5, 17.5)^2. Per axis, pixel 14 keeps the samples with offset >= 0.5 (x: 1, 3;
    // y: 2, 3), 15 and 16 all, 17 those < 0.5 (x: 0, 2; y: 0, 1); a sample is covered when it is
    // kept on both axes.
    const Samples three = draw_msaa(PrimitiveTopology::points, {{16.0f, 16.0f, 3.0f, 0.0f}});
    const unsigned along_x[4] = {0b1010u, 0b1111u, 0b1111u, 0b0101u}, along_y[4] = {0b1100u, 0b1111u, 0b1111u, 0b0011u};
    int expected_total = 0;
    for (int y = 14; y <= 17; ++y) {
        for (int x = 14; x <= 17; ++x) {
            const unsigned m = along_x[x - 14] & along_y[y - 14];
            CHECK(three.covered(x, y) == m);
            expected_total += __builtin_popcount(m);
        }
    }
    CHECK(three.total() == expected_total);  // 36 samples
    CHECK(expected_total == 36);
}

TEST_CASE("msaa lines: the rectangle from end to end and its ties by the fill rule") {
    // From (4, 10.5) to (12, 10.5), width 1: the rectangle [4, 12] x [10, 11] holds every sample
    // of pixels 4..11 of row 10 (all strictly inside) and nothing else.
    int invocations = 0;
    const Samples plain = draw_msaa(PrimitiveTopology::lines, {{4.0f, 10.5f, 1.0f, 0.0f}, {12.0f, 10.5f, 1.0f, 0.0f}}, 1.0f, &invocations);
    for (int x = 4; x < 12; ++x) CHECK(plain.covered(x, 10) == 0b1111u);
    CHECK(plain.total() == 32);
    CHECK(invocations == 8);
    // At y = 10.125: [9.625, 10.625]. Samples on the top side (y = 10.625, sample 2 of row 10) are
    // not covered, those on the bottom side (y = 9.625, sample 2 of row 9) are, as on a triangle's
    // top and bottom edges: row 9 holds samples 2 and 3, row 10 samples 0 and 1.
    const Samples sides = draw_msaa(PrimitiveTopology::lines, {{4.0f, 10.125f, 1.0f, 0.0f}, {12.0f, 10.125f, 1.0f, 0.0f}});
    for (int x = 4; x < 12; ++x) {
        CHECK(sides.covered(x, 9) == 0b1100u);
        CHECK(sides.covered(x, 10) == 0b0011u);
    }
    CHECK(sides.total() == 32);
    // From x = 4.375 to 12.375: sample 0 of pixel 4 lies on the start (inclusive: its inward normal
    // points to +x), sample 0 of pixel 12 on the end (exclusive). Pixel 4 keeps samples 0, 1, 3
    // (x offsets .375, .875, .625 >= .375), pixel 12 only sample 2 (x offset .125 < .375).
    const Samples ends = draw_msaa(PrimitiveTopology::lines, {{4.375f, 10.5f, 1.0f, 0.0f}, {12.375f, 10.5f, 1.0f, 0.0f}});
    CHECK(ends.covered(4, 10) == 0b1011u);
    CHECK(ends.covered(12, 10) == 0b0100u);
    for (int x = 5; x < 12; ++x) CHECK(ends.covered(x, 10) == 0b1111u);
    CHECK(ends.total() == 3 + 1 + 7 * 4);
    // Drawn the other way the tie rule is the same, as it follows the edges' inward normals, not
    // the direction: sample 0 of pixel 4 is now on the end (inward normal +x: inclusive), sample
    // 0 of pixel 12 on the start (inward normal -x: exclusive).
    const Samples reversed = draw_msaa(PrimitiveTopology::lines, {{12.375f, 10.5f, 1.0f, 0.0f}, {4.375f, 10.5f, 1.0f, 0.0f}});
    CHECK(reversed.covered(4, 10) == 0b1011u);
    CHECK(reversed.covered(12, 10) == 0b0100u);
    CHECK(reversed.total() == ends.total());
    // Width 2 (not rounded; a 3 would be): from (4, 10.5) to (12, 10.5), [4, 12] x [9.5, 11.5].
    const Samples wide = draw_msaa(PrimitiveTopology::lines, {{4.0f, 10.5f, 1.0f, 0.0f}, {12.0f, 10.5f, 1.0f, 0.0f}}, 2.0f);
    for (int x = 4; x < 12; ++x) {
        CHECK(wide.covered(x, 9) == 0b1100u);   // y offsets .625, .875 >= .5
        CHECK(wide.covered(x, 10) == 0b1111u);
        CHECK(wide.covered(x, 11) == 0b0011u);  // y offsets .125, .375 < .5 (11.5 itself excluded: top)
    }
    CHECK(wide.total() == 8 * 8);
    // A strip through x = 8.375: sample 0 of pixel 8 lies on the first segment's end (exclusive)
    // and the second's start (inclusive); the strip covers exactly the samples of one segment
    // from 4.375 to 12.375.
    const Samples strip = draw_msaa(PrimitiveTopology::line_strip,
                                    {{4.375f, 20.5f, 1.0f, 0.0f}, {8.375f, 20.5f, 1.0f, 0.0f}, {12.375f, 20.5f, 1.0f, 0.0f}});
    CHECK(strip.covered(8, 20) == 0b1111u);
    CHECK(strip.total() == 3 + 1 + 7 * 4);
}

TEST_CASE("msaa points and lines: the same samples for any thread count and tile size") {
    std::mt19937 rng(4242);
    std::uniform_real_distribution<float> pos(-2.0f, 34.0f), size(0.5f, 6.0f);
    std::vector<glm::vec4> points, lines;
    for (int i = 0; i < 200; ++i) points.emplace_back(pos(rng), pos(rng), size(rng), 0.0f);
    for (int i = 0; i < 120; ++i) lines.emplace_back(pos(rng), pos(rng), 1.0f, 0.0f);
    for (const bool is_points : {true, false}) {
        const auto& v = is_points ? points : lines;
        const PrimitiveTopology t = is_points ? PrimitiveTopology::points : PrimitiveTopology::line_strip;
        for (const float width : {1.0f, 2.5f}) {
            const Samples base = draw_msaa(t, v, width, nullptr, 1, 64);
            CHECK(base.total() > 400);
            for (const int threads : {2, 5}) {
                for (const int tile : {4, 16}) {
                    const Samples other = draw_msaa(t, v, width, nullptr, threads, tile);
                    for (int s = 0; s < kSamples; ++s) CHECK(other.images[s].pixels == base.images[s].pixels);
                }
            }
        }
    }
}
