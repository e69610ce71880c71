#pragma once
// Scenes for the fixed-function state tests (blending, write masks, scissor, depth functions,
// polygon offset), shared by tests/pipeline/test_render_state_ops.cpp and, through the same
// vertices and state, tests/gl/test_state_vs_reference.cpp: window-space triangles drawn with a
// constant-colour fragment functor over a cleared framebuffer.
#include "window_triangles.hpp"

#include "baryviz/pipeline/draw.hpp"

#include <glm/glm.hpp>

#include <span>
#include <vector>

namespace baryviz::test {

// gl_FragColor = color.
struct ConstantColor {
    static constexpr bool uses_derivatives = false;
    glm::vec4 color;
    FragmentResult operator()(const Fragment<ShaderVertex<>>&, glm::vec4& out) const {
        out = color;
        return FragmentResult::keep;
    }
};

// Two triangles covering the whole width × height window at depth z (a full-screen pair).
inline std::vector<glm::vec3> full_screen_pair(int width, int height, float z) {
    const float w = static_cast<float>(width), h = static_cast<float>(height);
    return {{0, 0, z}, {w, 0, z}, {w, h, z}, {0, 0, z}, {w, h, z}, {0, h, z}};
}
inline const std::vector<std::uint32_t>& pair_indices() {
    static const std::vector<std::uint32_t> i = {0, 1, 2, 3, 4, 5};
    return i;
}

// One constant-colour draw of `vertices` (three a triangle, not indexed) under `state`.
inline void draw_constant(Framebuffer& fb, const RenderState& state, const std::vector<glm::vec3>& vertices,
                          const glm::vec4& color) {
    std::vector<std::uint32_t> indices(vertices.size());
    for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = static_cast<std::uint32_t>(i);
    draw(fb, state, WindowSpaceVertexShader{static_cast<float>(fb.width()), static_cast<float>(fb.height())},
         ConstantColor{color}, std::span<const glm::vec3>(vertices), std::span<const std::uint32_t>(indices));
}

// A default state over the whole framebuffer.
inline RenderState full_state(int width, int height) {
    RenderState s;
    s.viewport = {0, 0, width, height};
    return s;
}

// Every factor and equation, for loops.
inline constexpr BlendFactor kAllBlendFactors[] = {
    BlendFactor::zero,           BlendFactor::one,
    BlendFactor::src_color,      BlendFactor::one_minus_src_color,
    BlendFactor::dst_color,      BlendFactor::one_minus_dst_color,
    BlendFactor::src_alpha,      BlendFactor::one_minus_src_alpha,
    BlendFactor::dst_alpha,      BlendFactor::one_minus_dst_alpha,
    BlendFactor::constant_color, BlendFactor::one_minus_constant_color,
    BlendFactor::constant_alpha, BlendFactor::one_minus_constant_alpha,
    BlendFactor::src_alpha_saturate,
};
inline constexpr BlendEquation kAllBlendEquations[] = {BlendEquation::add, BlendEquation::subtract,
                                                       BlendEquation::reverse_subtract, BlendEquation::min,
                                                       BlendEquation::max};
inline constexpr DepthTest kAllDepthFunctions[] = {DepthTest::never,   DepthTest::less,      DepthTest::equal,
                                                   DepthTest::less_equal, DepthTest::greater, DepthTest::not_equal,
                                                   DepthTest::greater_equal, DepthTest::always};

inline const char* factor_name(BlendFactor f) {
    static const char* const names[] = {"ZERO", "ONE", "SRC_COLOR", "ONE_MINUS_SRC_COLOR", "DST_COLOR",
                                        "ONE_MINUS_DST_COLOR", "SRC_ALPHA", "ONE_MINUS_SRC_ALPHA", "DST_ALPHA",
                                        "ONE_MINUS_DST_ALPHA", "CONSTANT_COLOR", "ONE_MINUS_CONSTANT_COLOR",
                                        "CONSTANT_ALPHA", "ONE_MINUS_CONSTANT_ALPHA", "SRC_ALPHA_SATURATE"};
    return names[static_cast<int>(f)];
}
inline const char* equation_name(BlendEquation e) {
    static const char* const names[] = {"ADD", "SUBTRACT", "REVERSE_SUBTRACT", "MIN", "MAX"};
    return names[static_cast<int>(e)];
}
inline const char* depth_name(DepthTest t) {
    static const char* const names[] = {"off", "LESS", "LEQUAL", "ALWAYS", "NEVER", "EQUAL", "GREATER", "NOTEQUAL", "GEQUAL"};
    return names[static_cast<int>(t)];
}

}  // namespace baryviz::test
