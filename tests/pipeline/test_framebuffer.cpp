// Framebuffer storage: clearing on construction, and the two ways to read an RGBA8 image back.
#include "baryviz/pipeline/framebuffer.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

using namespace baryviz;

namespace {

// A framebuffer whose every pixel has its own colour: (x, y, x ^ y, 255) in GL rows.
Framebuffer numbered(int width, int height) {
    Framebuffer fb(width, height, glm::vec4(0.0f), 1.0f, 2);
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) fb.write_color(x, y, glm::vec4(x, y, x ^ y, 255) / 255.0f);
    }
    return fb;
}

}  // namespace

TEST_CASE("a framebuffer constructed with clear values holds them everywhere, for any thread count") {
    for (int threads : {1, 3}) {
        const Framebuffer fb(7, 5, glm::vec4(0.2f, 0.4f, 0.6f, 1.0f), 0.75f, threads);
        for (int y = 0; y < 5; ++y) {
            for (int x = 0; x < 7; ++x) {
                REQUIRE(fb.depth(x, y) == 0.75f);
                REQUIRE(fb.color(x, y) == glm::vec4(51, 102, 153, 255) / 255.0f);
            }
        }
    }
    const Framebuffer plain(3, 2);  // the old constructor: colour 0, depth 1
    CHECK(plain.color(2, 1) == glm::vec4(0.0f));
    CHECK(plain.depth(2, 1) == 1.0f);
}

TEST_CASE("take_rgba8 gives exactly read_rgba8's image (rows flipped), odd and even heights") {
    for (const auto& size : {std::pair{6, 5}, std::pair{4, 8}, std::pair{3, 1}}) {
        const int w = size.first, h = size.second;  // not a structured binding: Clang 14 cannot capture those
        CAPTURE(w);
        CAPTURE(h);
        const Framebuffer fb = numbered(w, h);
        const ImageRGBA8 read = fb.read_rgba8(1);
        CHECK(read.at(0, 0)[1] == h - 1);  // PNG row 0 is the top: GL row h - 1
        Framebuffer moved = numbered(w, h);
        const ImageRGBA8 taken = std::move(moved).take_rgba8(2);
        CHECK(taken.width == w);
        CHECK(taken.height == h);
        CHECK(taken.pixels == read.pixels);
    }
}

TEST_CASE("the four-channel unorm8 conversion equals the one-channel rule for every kind of float") {
    std::vector<float> values = {0.0f, -0.0f, 1.0f, -1.0f, 0.5f, 1.0f / 510.0f, 0.99999994f, 1.0000001f, 255.0f,
                                 std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(),
                                 std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                                 std::numeric_limits<float>::quiet_NaN(), -std::numeric_limits<float>::quiet_NaN()};
    for (int k = 0; k <= 255; ++k) {  // the rounding boundaries (k + 1/2) / 255 and their neighbours
        const float edge = (static_cast<float>(k) + 0.5f) / 255.0f;
        values.insert(values.end(), {edge, std::nextafter(edge, 0.0f), std::nextafter(edge, 1.0f)});
    }
    std::mt19937 rng(9);
    for (int i = 0; i < 20000; ++i) {  // random bit patterns: every exponent, NaN payloads included
        const std::uint32_t bits = rng();
        float f;
        std::memcpy(&f, &bits, sizeof f);
        values.push_back(f);
    }
    std::uniform_real_distribution<float> unit(-0.1f, 1.1f);
    for (int i = 0; i < 20000; ++i) values.push_back(unit(rng));
    for (std::size_t i = 0; i + 3 < values.size(); ++i) {
        const glm::vec4 c(values[i], values[i + 1], values[i + 2], values[i + 3]);
        std::uint8_t got[4];
        unorm8x4_from_float(c, got);
        for (int ch = 0; ch < 4; ++ch) {
            CAPTURE(c[ch]);
            REQUIRE(got[ch] == unorm8_from_float(c[ch]));
        }
    }
}
