#pragma once
// A user's own shader, as baryviz functors: an object-space checkerboard, lit by the view
// direction, with a rim light and an anti-aliased equator line whose width is constant on
// screen (fwidth). checkerboard.vert.glsl and checkerboard.frag.glsl are the same shader in
// GLSL, line for line; verify_gpu.cpp renders both and compares them.
#include <baryviz/pipeline/draw.hpp>

#include <cmath>

namespace checkerboard {

// layout(location = 0) in vec3 position; layout(location = 1) in vec3 normal;
struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
};

// out Varyings { vec3 object_position; vec3 normal; } (smooth: perspective-correct)
struct Varyings {
    glm::vec3 object_position;
    glm::vec3 normal;
};
using VertexOut = baryviz::ShaderVertex<Varyings>;

struct VertexShader {
    using Input = Vertex;
    using Output = VertexOut;
    glm::mat4 mvp;  // uniform mat4 mvp;

    Output operator()(const Input& in) const {
        Output out;
        out.position = mvp * glm::vec4(in.position, 1.0f);  // gl_Position
        out.smooth = {in.position, in.normal};
        return out;
    }
};

struct FragmentShader {
    glm::vec3 eye;                // uniform vec3 eye;      (object space)
    float squares_per_unit;       // uniform float squares_per_unit;
    float line_width_pixels;      // uniform float line_width_pixels;

    // fwidth() below needs the neighbouring fragments of the 2x2 quad, so helper lanes are
    // interpolated. A shader that takes no derivative declares
    //     static constexpr bool uses_derivatives = false;
    // and the pipeline then skips interpolating lanes it will not write.
    baryviz::FragmentResult operator()(const baryviz::Fragment<VertexOut>& f, glm::vec4& color) const {
        const glm::vec3 p = f.smooth.object_position;
        const glm::vec3 cell = glm::floor(p * squares_per_unit);
        const int parity = (static_cast<int>(cell.x) + static_cast<int>(cell.y) + static_cast<int>(cell.z)) & 1;
        const glm::vec3 base = parity == 1 ? glm::vec3(0.92f, 0.86f, 0.74f) : glm::vec3(0.18f, 0.32f, 0.52f);

        const glm::vec3 n = glm::normalize(f.smooth.normal);
        const glm::vec3 v = glm::normalize(eye - p);
        const float facing = std::abs(glm::dot(n, v));
        const float rim = (1.0f - facing) * (1.0f - facing);
        const glm::vec3 lit = base * (0.3f + 0.7f * facing) + rim * glm::vec3(0.45f, 0.55f, 0.8f);

        // Coverage of a line along y = 0, line_width_pixels wide whatever the distance.
        const float y_per_pixel = baryviz::fwidth(f, [](const baryviz::Fragment<VertexOut>& g) {
            return g.smooth.object_position.y;
        });
        const float distance_pixels = std::abs(p.y) / std::max(y_per_pixel, 1e-6f);
        const float line = glm::clamp(0.5f * line_width_pixels + 0.5f - distance_pixels, 0.0f, 1.0f);

        color = glm::vec4(glm::mix(lit, glm::vec3(0.05f, 0.05f, 0.08f), line), 1.0f);
        return baryviz::FragmentResult::keep;
    }
};

}  // namespace checkerboard
