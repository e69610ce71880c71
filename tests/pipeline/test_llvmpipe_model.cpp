// Coverage against an independent model of Mesa llvmpipe's triangle setup, written in
// llvmpipe's own terms (Mesa 22.3: draw_llvm.c generate_viewport, lp_setup_tri.c,
// lp_rast_tri_tmp.h): its y-down "top-left" rule with bottom_edge_rule = 0 (what an FBO gets),
// vertices swapped to one orientation, planes (c, dcdx, dcdy), a +1 bias on inclusive edges and
// "covered iff e > 0". The model was checked pixel for pixel against llvmpipe itself by
// fuzzing (README, "Fill rule"); the real-llvmpipe comparison runs in the OpenGL tests.
#include "window_triangles.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <random>

using namespace baryviz;

namespace {

// Round to nearest, ties to even (cvtps2dq under the default MXCSR).
std::int64_t round_half_even(float f) {
    const double v = f;
    const double below = std::floor(v);
    auto r = static_cast<std::int64_t>(below);
    if (v - below > 0.5 || (v - below == 0.5 && (r & 1))) ++r;
    return r;
}

// Per-pixel id (triangle index + 1, later triangles on top), row 0 = GL y 0.
std::vector<int> llvmpipe_model(const std::vector<glm::vec4>& clip, int size) {
    std::vector<int> ids(static_cast<std::size_t>(size) * size, 0);
    const float scale = 0.5f * static_cast<float>(size), translate = scale;
    for (std::size_t t = 0; t * 3 < clip.size(); ++t) {
        std::int64_t x[3], y[3];
        for (int k = 0; k < 3; ++k) {
            const glm::vec4& c = clip[3 * t + k];
            const float rhw = 1.0f / c.w;
            const float xw = std::fma(c.x * rhw, scale, translate), yw = std::fma(c.y * rhw, scale, translate);
            x[k] = round_half_even((xw - 0.5f) * 256.0f);
            y[k] = round_half_even((yw - 0.5f) * 256.0f);
        }
        const std::int64_t area = (x[0] - x[1]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[0] - y[1]);
        if (area == 0) continue;
        if (area < 0) {
            std::swap(x[0], x[1]);
            std::swap(y[0], y[1]);
        }
        std::int64_t c[3], dcdx[3], dcdy[3];
        for (int i = 0; i < 3; ++i) {
            const int j = (i + 1) % 3;
            dcdx[i] = y[i] - y[j];
            dcdy[i] = x[i] - x[j];
            c[i] = dcdx[i] * x[i] - dcdy[i] * y[i];
            if (dcdx[i] < 0 || (dcdx[i] == 0 && dcdy[i] > 0)) c[i] += 1;  // top-left, y down
        }
        for (int py = 0; py < size; ++py) {
            for (int px = 0; px < size; ++px) {
                bool in = true;
                for (int i = 0; i < 3 && in; ++i) in = c[i] + dcdy[i] * (std::int64_t{py} << 8) - dcdx[i] * (std::int64_t{px} << 8) > 0;
                if (in) ids[static_cast<std::size_t>(py) * size + px] = static_cast<int>(t) + 1;
            }
        }
    }
    return ids;
}

struct ClipPassThrough {
    using Input = glm::vec4;
    using Output = ShaderVertex<>;
    Output operator()(const glm::vec4& p) const { return {p}; }
};

std::vector<int> ours(const std::vector<glm::vec4>& clip, int size) {
    std::vector<int> counts(static_cast<std::size_t>(size) * size, 0), ids(counts.size(), -1);
    Framebuffer fb(size, size);
    RenderState state;
    state.viewport = {0, 0, size, size};
    state.depth_test = DepthTest::off;
    state.tile_size = 16;
    std::vector<std::uint32_t> idx(clip.size());
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<std::uint32_t>(i);
    draw(fb, state, ClipPassThrough{}, test::CountingFragmentShader{size, &counts, &ids},
         std::span<const glm::vec4>(clip), std::span<const std::uint32_t>(idx));
    for (int& id : ids) id += 1;  // -1 (nothing) -> 0, index -> index + 1
    return ids;
}

void compare(const std::vector<glm::vec4>& clip, int size) {
    const auto a = ours(clip, size), b = llvmpipe_model(clip, size);
    for (std::size_t p = 0; p < a.size(); ++p) {
        CAPTURE(p);
        REQUIRE(a[p] == b[p]);
    }
}

}  // namespace

TEST_CASE("coverage equals the llvmpipe model: random triangles inside the clip volume, w = 1") {
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<float> d(-1.0f, 1.0f);
    for (int i = 0; i < 150; ++i) {
        std::vector<glm::vec4> clip;
        for (int k = 0; k < 3 * 4; ++k) clip.emplace_back(d(rng), d(rng), 0.0f, 1.0f);
        compare(clip, 64);
    }
}

TEST_CASE("coverage equals the llvmpipe model: perspective w, where the fused viewport transform matters") {
    std::mt19937_64 rng(6);
    std::uniform_real_distribution<float> d(-1.0f, 1.0f), w(0.3f, 7.0f);
    for (int i = 0; i < 150; ++i) {
        std::vector<glm::vec4> clip;
        for (int k = 0; k < 3 * 4; ++k) {
            const float ww = w(rng);
            clip.emplace_back(d(rng) * ww, d(rng) * ww, 0.0f, ww);
        }
        compare(clip, 100);  // not a power of two: window coordinates round
    }
}

TEST_CASE("coverage equals the llvmpipe model: vertices on ties and edges through pixel centres") {
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<int> g(0, 64 * 512);  // window coordinates on a 1/512 px grid
    for (int i = 0; i < 300; ++i) {
        std::vector<glm::vec4> clip;
        for (int k = 0; k < 3 * 3; ++k) {
            // Exact window position v/512 px -> clip (v/512)·2/64 − 1, exact in float.
            const float x = static_cast<float>(g(rng)) / 512.0f, y = static_cast<float>(g(rng)) / 512.0f;
            clip.emplace_back(x / 32.0f - 1.0f, y / 32.0f - 1.0f, 0.0f, 1.0f);
        }
        compare(clip, 64);
    }
}
