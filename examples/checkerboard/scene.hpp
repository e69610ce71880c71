#pragma once
// The scene both renderers draw: a built-in icosphere turned into the vertex and index arrays
// that baryviz::draw() and gl::draw_indexed() take, a camera, and the fixed-function state.
#include "checkerboard.hpp"

#include <baryviz/mesh/shapes.hpp>
#include <baryviz/pipeline/framebuffer.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

namespace checkerboard {

struct Scene {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    VertexShader vertex_shader;
    FragmentShader fragment_shader;
    baryviz::RenderState state;
    glm::vec4 background{0.1f, 0.1f, 0.12f, 1.0f};
    int width = 256, height = 256;
};

inline Scene make_scene(int width = 256, int height = 256) {
    Scene s;
    s.width = width;
    s.height = height;

    // A baryviz::Mesh is positions (double) and triangles (three indices): exactly what draw()
    // takes once the positions are floats in your own vertex struct. Any mesh works the same
    // way, e.g. baryviz::load_mesh("bunny.obj") (baryviz/mesh/load.hpp).
    const baryviz::Mesh mesh = baryviz::make_icosphere(4);  // unit sphere, 5120 triangles
    s.vertices.reserve(mesh.positions.size());
    for (const glm::dvec3& p : mesh.positions) {
        const glm::vec3 position(p);
        s.vertices.push_back({position, position});  // on a unit sphere the normal is the position
    }
    for (const baryviz::Triangle& t : mesh.triangles) s.indices.insert(s.indices.end(), t.begin(), t.end());

    // A 45° vertical field of view without tan(): tan(22.5°) = √2 − 1 (libm's tan may differ
    // in the last bit between CPUs; sqrt is exactly rounded everywhere).
    const float near = 1.0f, far = 10.0f, aspect = float(width) / float(height);
    const float top = near * (std::sqrt(2.0f) - 1.0f);
    const glm::mat4 projection = glm::frustum(-top * aspect, top * aspect, -top, top, near, far);
    const glm::vec3 eye(1.2f, 1.4f, 2.6f);
    const glm::mat4 view = glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));

    s.vertex_shader = {projection * view};  // the model matrix is the identity
    s.fragment_shader = {eye, 4.0f, 1.5f};
    s.state.viewport = {0, 0, width, height};
    s.state.cull = baryviz::CullMode::back;
    s.state.depth_test = baryviz::DepthTest::less;
    return s;
}

// The reference image: the functors through baryviz's pipeline, in PNG layout.
inline baryviz::ImageRGBA8 render_reference(const Scene& s) {
    baryviz::Framebuffer framebuffer(s.width, s.height);
    framebuffer.clear(s.background);
    baryviz::draw(framebuffer, s.state, s.vertex_shader, s.fragment_shader, s.vertices, s.indices);
    return framebuffer.read_rgba8();
}

}  // namespace checkerboard
