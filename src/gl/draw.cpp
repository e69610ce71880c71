// The OpenGL twin of baryviz::draw() for user programs (draw.hpp).
#include "baryviz/gl/draw.hpp"

#include "baryviz/util/error.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace baryviz::gl {

void apply_render_state(const RenderState& s) {
    glViewport(s.viewport.x, s.viewport.y, s.viewport.width, s.viewport.height);
    glDisable(GL_BLEND);
    glDisable(GL_DITHER);
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_MULTISAMPLE);
    glDisable(GL_FRAMEBUFFER_SRGB);
    glDisable(GL_STENCIL_TEST);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glProvokingVertex(GL_LAST_VERTEX_CONVENTION);
    glFrontFace(GL_CCW);
    if (s.cull == CullMode::none) {
        glDisable(GL_CULL_FACE);
    } else {
        glEnable(GL_CULL_FACE);
        glCullFace(s.cull == CullMode::back ? GL_BACK : GL_FRONT);
    }
    if (s.depth_test == DepthTest::off) {
        glDisable(GL_DEPTH_TEST);  // as the reference: no test and no depth write
    } else {
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(s.depth_test == DepthTest::less         ? GL_LESS
                    : s.depth_test == DepthTest::less_equal ? GL_LEQUAL
                                                            : GL_ALWAYS);
    }
    glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
}

void clear(const glm::vec4& color, float depth) {
    glClearColor(color.r, color.g, color.b, color.a);
    glClearDepth(depth);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void draw_indexed(const void* vertices, std::size_t vertex_size, std::size_t vertex_count,
                  std::span<const VertexAttribute> layout, std::span<const std::uint32_t> indices) {
    if (indices.size() % 3 != 0) {
        throw InputError("gl::draw_indexed: index count " + std::to_string(indices.size()) + " is not a multiple of 3");
    }
    const auto bad = std::find_if(indices.begin(), indices.end(), [&](std::uint32_t i) { return i >= vertex_count; });
    if (bad != indices.end()) {
        throw InputError("gl::draw_indexed: index " + std::to_string(*bad) + " at position " +
                         std::to_string(bad - indices.begin()) + " is out of range (" + std::to_string(vertex_count) +
                         " vertices)");
    }
    for (const VertexAttribute& a : layout) {
        if (a.components < 1 || a.components > 4 || a.offset + a.components * sizeof(float) > vertex_size) {
            throw InputError("gl::draw_indexed: attribute at location " + std::to_string(a.location) +
                             " does not fit in a vertex of " + std::to_string(vertex_size) + " bytes");
        }
    }
    if (indices.empty()) return;

    GLuint vertex_array = 0, buffers[2] = {0, 0};
    glGenVertexArrays(1, &vertex_array);
    glGenBuffers(2, buffers);
    glBindVertexArray(vertex_array);
    glBindBuffer(GL_ARRAY_BUFFER, buffers[0]);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertex_size * vertex_count), vertices, GL_STREAM_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers[1]);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size_bytes()), indices.data(), GL_STREAM_DRAW);
    for (const VertexAttribute& a : layout) {
        glEnableVertexAttribArray(a.location);
        glVertexAttribPointer(a.location, a.components, GL_FLOAT, GL_FALSE, static_cast<GLsizei>(vertex_size),
                              reinterpret_cast<const void*>(a.offset));
    }
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(indices.size()), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    glDeleteBuffers(2, buffers);
    glDeleteVertexArrays(1, &vertex_array);
    if (const GLenum error = glGetError(); error != GL_NO_ERROR) {
        throw std::runtime_error("gl::draw_indexed: OpenGL error " + std::to_string(error));
    }
}

}  // namespace baryviz::gl
