#pragma once
// Debug modes for checking a GPU's rasterization against the reference, pixel by pixel.
// Each is a vertex/fragment functor pair; the GLSL twins (the OpenGL backend) live in src/gl/shaders/.
//
//   barycentric  -- RGB = the perspective-correct barycentric coordinates (λ0, λ1, λ2)
//   primitive-id -- RGB = (id + 1) as a 24-bit number, R the lowest byte; id is the index of
//                   the triangle in the mesh (in the file's order); background (0, 0, 0)
//   depth        -- window depth as grey
#include "baryviz/pipeline/shader.hpp"

#include <glm/glm.hpp>

namespace baryviz::vis {

// Positions in, clip space out: gl_Position = view_projection · vec4(position, 1).
struct PositionVertexShader {
    using Input = glm::vec3;
    using Output = ShaderVertex<>;
    glm::mat4 view_projection;
    Output operator()(const glm::vec3& p) const {
        Output o;
        o.position = view_projection * glm::vec4(p, 1.0f);
        return o;
    }
};

struct BarycentricFragmentShader {
    static constexpr bool uses_derivatives = false;
    FragmentResult operator()(const Fragment<ShaderVertex<>>& f, glm::vec4& color) const {
        color = glm::vec4(f.barycentric, 1.0f);
        return FragmentResult::keep;
    }
};

// (id + 1) split into bytes; byte / 255 converts back to the same byte exactly under the
// unorm8 rule (framebuffer.hpp).
inline glm::vec4 encode_primitive_id(std::uint32_t id) {
    const std::uint32_t v = id + 1;
    return glm::vec4(static_cast<float>(v & 0xFFu) / 255.0f, static_cast<float>((v >> 8) & 0xFFu) / 255.0f,
                     static_cast<float>((v >> 16) & 0xFFu) / 255.0f, 1.0f);
}

struct PrimitiveIdFragmentShader {
    static constexpr bool uses_derivatives = false;
    FragmentResult operator()(const Fragment<ShaderVertex<>>& f, glm::vec4& color) const {
        color = encode_primitive_id(f.primitive_id);
        return FragmentResult::keep;
    }
};

struct DepthFragmentShader {
    static constexpr bool uses_derivatives = false;
    FragmentResult operator()(const Fragment<ShaderVertex<>>& f, glm::vec4& color) const {
        color = glm::vec4(glm::vec3(f.frag_coord.z), 1.0f);
        return FragmentResult::keep;
    }
};

}  // namespace baryviz::vis
