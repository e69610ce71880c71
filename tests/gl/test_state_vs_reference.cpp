// The fixed-function state of issue 12 through the OpenGL backend (gl::apply_render_state) on
// llvmpipe, against the reference, scene for scene: scissor, the eight depth functions with the
// depth mask, colour write masks and polygon offset of coplanar triangles are bit-exact;
// blending, which llvmpipe does in 8-bit fixed point on an RGBA8 target, is within 2 of 255 per
// channel (the largest difference per equation and per factor is printed: fragment_ops.hpp).
#include "gl_test_support.hpp"

#include "pipeline/state_scenes.hpp"

#include "baryviz/gl/draw.hpp"
#include "baryviz/gl/offscreen_target.hpp"
#include "baryviz/gl/program.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdlib>
#include <map>
#include <random>
#include <sstream>
#include <string>

using namespace baryviz;
using namespace baryviz::test;

namespace {

// A window-space vertex with a flat colour (the provoking, last, vertex's): many constant
// colours in one draw.
struct ColoredVertex {
    glm::vec3 position;
    glm::vec4 color;
};
struct FlatColor {
    glm::vec4 color;
};
using FlatVertex = ShaderVertex<None, None, FlatColor>;

struct FlatVertexShader {
    using Input = ColoredVertex;
    using Output = FlatVertex;
    glm::vec2 scale;  // 2 / width, 2 / height
    Output operator()(const ColoredVertex& v) const {
        Output o;
        o.position = glm::vec4(v.position.x * scale.x - 1.0f, v.position.y * scale.y - 1.0f, v.position.z * 2.0f - 1.0f, 1.0f);
        o.flat.color = v.color;
        return o;
    }
};
struct FlatFragmentShader {
    static constexpr bool uses_derivatives = false;
    FragmentResult operator()(const Fragment<FlatVertex>& f, glm::vec4& color) const {
        color = f.flat.color;
        return FragmentResult::keep;
    }
};

// The same shaders in GLSL: the same float operations in the same order (llvmpipe fuses none).
const char* const kVertexGlsl = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec4 color;
uniform vec2 scale;
flat out vec4 v_color;
void main() {
    gl_Position = vec4(position.x * scale.x - 1.0, position.y * scale.y - 1.0, position.z * 2.0 - 1.0, 1.0);
    v_color = color;
}
)";
const char* const kFragmentGlsl = R"(#version 330 core
flat in vec4 v_color;
out vec4 frag_color;
void main() { frag_color = v_color; }
)";

// One draw: triangles (three vertices each, not indexed) under a state.
struct Pass {
    RenderState state;
    std::vector<ColoredVertex> vertices;
};

std::vector<std::uint32_t> sequence(std::size_t n) {
    std::vector<std::uint32_t> i(n);
    for (std::size_t k = 0; k < n; ++k) i[k] = static_cast<std::uint32_t>(k);
    return i;
}

struct Images {
    ImageRGBA8 reference, gl;
};

// The passes over a w × h target cleared to `background` (depth 1), by both backends.
Images render_both(int w, int h, const glm::vec4& background, const std::vector<Pass>& passes) {
    Images out;
    Framebuffer fb(w, h);
    fb.clear(background, 1.0f);
    const glm::vec2 scale(2.0f / static_cast<float>(w), 2.0f / static_cast<float>(h));
    for (const Pass& p : passes) {
        const std::vector<std::uint32_t> idx = sequence(p.vertices.size());
        draw(fb, p.state, FlatVertexShader{scale}, FlatFragmentShader{}, std::span<const ColoredVertex>(p.vertices),
             std::span<const std::uint32_t>(idx));
    }
    out.reference = fb.read_rgba8();

    const gl::OffscreenTarget target(w, h);
    target.bind();
    static const gl::Program* program = new gl::Program(gl::ProgramText{kVertexGlsl, "", kFragmentGlsl});
    program->use();
    program->set("scale", scale);
    gl::apply_render_state(RenderState{});
    gl::clear(background);
    const gl::VertexAttribute layout[] = {{0, 3, offsetof(ColoredVertex, position)}, {1, 4, offsetof(ColoredVertex, color)}};
    for (const Pass& p : passes) {
        gl::apply_render_state(p.state);
        const std::vector<std::uint32_t> idx = sequence(p.vertices.size());
        gl::draw_indexed(std::span<const ColoredVertex>(p.vertices), layout, idx);
    }
    out.gl = target.read_rgba8();
    return out;
}

// The largest channel difference, and the number of pixels that differ at all.
std::pair<int, int> difference(const ImageRGBA8& a, const ImageRGBA8& b) {
    int worst = 0, pixels = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4) {
        int here = 0;
        for (int c = 0; c < 4; ++c) here = std::max(here, std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])));
        worst = std::max(worst, here);
        pixels += here > 0 ? 1 : 0;
    }
    return {worst, pixels};
}

std::vector<ColoredVertex> rect(float x0, float y0, float x1, float y1, float z, const glm::vec4& color) {
    return {{{x0, y0, z}, color}, {{x1, y0, z}, color}, {{x1, y1, z}, color},
            {{x0, y0, z}, color}, {{x1, y1, z}, color}, {{x0, y1, z}, color}};
}

// llvmpipe rounds the source to unorm8 and each product x·y/255 to an integer before the sum;
// the reference rounds once, at the end: up to 2 apart where both products round the other way.
constexpr int kBlendTolerance = 2;

RenderState state_for(int w, int h) {
    RenderState s;
    s.viewport = {0, 0, w, h};
    return s;
}

}  // namespace

TEST_CASE("scissor, depth functions, the depth mask and write masks: llvmpipe and the reference are bit-identical") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    const int w = 64, h = 48;
    const glm::vec4 background = glm::vec4(10, 20, 30, 255) / 255.0f;
    const glm::vec4 red(1, 0, 0, 1), green(0, 1, 0, 1), blue(0, 0, 1, 1);
    SUBCASE("scissor") {
        for (const Scissor s : {Scissor{true, 5, 7, 20, 13}, Scissor{true, -10, 40, 30, 100}, Scissor{true, 3, 3, 0, 9},
                                Scissor{true, 63, 0, 1, 48}, Scissor{false, 5, 7, 1, 1}}) {
            CAPTURE(s.x);
            CAPTURE(s.width);
            Pass p{state_for(w, h), {}};
            p.state.scissor = s;
            // Triangles with edges through pixel centres and off them, inside the viewport (llvmpipe
            // clips at the viewport's edges, the reference does not: README, "Known difference").
            for (int i = 0; i < 12; ++i) {
                const float x = 2.5f * static_cast<float>(i), y = 1.5f * static_cast<float>(i);
                const glm::vec4 c = glm::vec4(20 * i, 255 - 20 * i, 128, 255) / 255.0f;
                p.vertices.insert(p.vertices.end(), {{{x, y, 0.5f}, c}, {{x + 30.0f, y + 5.5f, 0.5f}, c}, {{x + 2.0f, y + 28.0f, 0.5f}, c}});
            }
            const Images im = render_both(w, h, background, {p});
            CHECK(difference(im.reference, im.gl).first == 0);
        }
    }
    SUBCASE("the eight depth functions, depth writes on and off") {
        std::ostringstream summary;
        for (const DepthTest f : kAllDepthFunctions) {
            for (const float zb : {0.25f, 0.5f, 0.75f, 1.0f}) {
                for (const bool write : {true, false}) {
                    const std::string function = depth_name(f);
                    CAPTURE(function);
                    CAPTURE(zb);
                    CAPTURE(write);
                    // A (red, depth 0.5, LESS) under part of B (green, depth zb, the function under
                    // test); then C (blue, depth 0.6, LESS) over everything shows the depth buffer.
                    Pass a{state_for(w, h), rect(0, 0, 40, 30, 0.5f, red)};
                    Pass b{state_for(w, h), rect(20, 10, 64, 48, zb, green)};
                    b.state.depth_test = f;
                    b.state.depth_write = write;
                    Pass c{state_for(w, h), rect(0, 0, 64, 24, 0.6f, blue)};
                    const Images im = render_both(w, h, background, {a, b, c});
                    CHECK(difference(im.reference, im.gl).first == 0);
                }
            }
        }
    }
    SUBCASE("colour write masks, blending off") {
        for (int bits = 0; bits < 16; ++bits) {
            CAPTURE(bits);
            Pass p{state_for(w, h), rect(4, 4, 50, 40, 0.5f, glm::vec4(200, 150, 100, 50) / 255.0f)};
            p.state.blend.write_mask = {(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0};
            const Images im = render_both(w, h, background, {p});
            CHECK(difference(im.reference, im.gl).first == 0);
        }
    }
    SUBCASE("polygon offset: coplanar triangles, the decal wins on both") {
        // Sloped coplanar triangles of different tessellations; the second pulled forward.
        const auto z = [](float x, float y) { return 0.3f + x / 128.0f + y / 256.0f; };
        Pass first{state_for(w, h), {}}, second{state_for(w, h), {}};
        const float W = static_cast<float>(w), H = static_cast<float>(h);
        first.vertices = {{{0, 0, z(0, 0)}, red}, {{W, 0, z(W, 0)}, red}, {{W, H, z(W, H)}, red},
                          {{0, 0, z(0, 0)}, red}, {{W, H, z(W, H)}, red}, {{0, H, z(0, H)}, red}};
        second.vertices = {{{0, 0, z(0, 0)}, green}, {{W, 0, z(W, 0)}, green}, {{0, H, z(0, H)}, green},
                           {{W, 0, z(W, 0)}, green}, {{W, H, z(W, H)}, green}, {{0, H, z(0, H)}, green}};
        second.state.polygon_offset = {true, -1.0f, -1.0f};
        const Images im = render_both(w, h, background, {first, second});
        CHECK(difference(im.reference, im.gl).first == 0);
        bool all_green = true;
        for (std::size_t i = 0; i < im.gl.pixels.size(); i += 4) all_green = all_green && im.gl.pixels[i + 1] == 255 && im.gl.pixels[i] == 0;
        CHECK(all_green);
    }
}

TEST_CASE("blending on llvmpipe: every equation and factor within 2 of 255 of the reference (measured per group)") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    (void)renderer;
    BARYVIZ_REQUIRE_FMA();
    // 8 × 8 cells of 8 × 8 pixels: destination k/255 (exact on both), random sources (some
    // outside [0, 1], some on k/255), a random constant per configuration.
    const int cells = 8, cell = 8, side = cells * cell;
    std::mt19937 rng(12);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f), wide(-0.25f, 1.25f);
    std::uniform_int_distribution<int> byte(0, 255);
    const auto dst_pass = [&] {
        Pass p{state_for(side, side), {}};
        for (int j = 0; j < cells; ++j) {
            for (int i = 0; i < cells; ++i) {
                const glm::vec4 c = glm::vec4(byte(rng), byte(rng), byte(rng), byte(rng)) / 255.0f;
                const auto r = rect(float(i * cell), float(j * cell), float((i + 1) * cell), float((j + 1) * cell), 0.5f, c);
                p.vertices.insert(p.vertices.end(), r.begin(), r.end());
            }
        }
        p.state.depth_test = DepthTest::off;
        return p;
    };
    const auto src_vertices = [&] {
        std::vector<ColoredVertex> v;
        for (int j = 0; j < cells; ++j) {
            for (int i = 0; i < cells; ++i) {
                const int kind = (i + j) % 3;
                glm::vec4 c = kind == 0   ? glm::vec4(unit(rng), unit(rng), unit(rng), unit(rng))
                              : kind == 1 ? glm::vec4(wide(rng), wide(rng), wide(rng), wide(rng))
                                          : glm::vec4(byte(rng), byte(rng), byte(rng), byte(rng)) / 255.0f;
                const auto r = rect(float(i * cell), float(j * cell), float((i + 1) * cell), float((j + 1) * cell), 0.5f, c);
                v.insert(v.end(), r.begin(), r.end());
            }
        }
        return v;
    };
    std::map<std::string, int> worst;  // per equation and per factor
    int overall = 0;
    long long differing = 0, compared = 0;
    const auto run = [&](const BlendState& blend) {
        Pass dst = dst_pass();
        Pass src{state_for(side, side), src_vertices()};
        src.state.depth_test = DepthTest::off;
        src.state.blend = blend;
        src.state.blend_constant = glm::vec4(wide(rng), unit(rng), unit(rng), unit(rng));
        const Images im = render_both(side, side, glm::vec4(0.0f), {dst, src});
        const auto [d, n] = difference(im.reference, im.gl);
        differing += n;
        compared += side * side;
        overall = std::max(overall, d);
        for (const std::string& key :
             {std::string("equation ") + equation_name(blend.equation_rgb), std::string("factor ") + factor_name(blend.src_rgb),
              std::string("factor ") + factor_name(blend.dst_rgb)}) {
            worst[key] = std::max(worst[key], d);
        }
        return d;
    };
    for (const BlendEquation e : {BlendEquation::add, BlendEquation::subtract, BlendEquation::reverse_subtract}) {
        for (const BlendFactor s : kAllBlendFactors) {
            for (const BlendFactor d : kAllBlendFactors) {
                BlendState b;
                b.enabled = true;
                b.equation_rgb = b.equation_alpha = e;
                b.src_rgb = b.src_alpha = s;
                b.dst_rgb = b.dst_alpha = d;
                const std::string what = std::string(equation_name(e)) + " " + factor_name(s) + " " + factor_name(d);
                CAPTURE(what);
                CHECK(run(b) <= kBlendTolerance);
            }
        }
    }
    for (const BlendEquation e : {BlendEquation::min, BlendEquation::max}) {
        BlendState b;
        b.enabled = true;
        b.equation_rgb = b.equation_alpha = e;
        const std::string what = equation_name(e);
        CAPTURE(what);
        CHECK(run(b) <= kBlendTolerance);
    }
    // Separate RGB and alpha state, with write masks.
    {
        BlendState b;
        b.enabled = true;
        b.equation_rgb = BlendEquation::add;
        b.equation_alpha = BlendEquation::reverse_subtract;
        b.src_rgb = BlendFactor::src_alpha;
        b.dst_rgb = BlendFactor::one_minus_src_alpha;
        b.src_alpha = BlendFactor::one;
        b.dst_alpha = BlendFactor::constant_alpha;
        for (int bits = 0; bits < 16; ++bits) {
            b.write_mask = {(bits & 1) != 0, (bits & 2) != 0, (bits & 4) != 0, (bits & 8) != 0};
            CAPTURE(bits);
            CHECK(run(b) <= kBlendTolerance);
        }
    }
    std::ostringstream report;
    report << "blending, llvmpipe vs reference (max channel difference): overall " << overall << "; pixels differing "
           << differing << " of " << compared;
    for (const auto& [key, d] : worst) report << "; " << key << " " << d;
    MESSAGE(report.str());
}
