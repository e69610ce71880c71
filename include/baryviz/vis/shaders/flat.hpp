#pragma once
// Mode `flat` — flat shading per triangle (thesis §1.5): "the lighting is computed using the
// normal n at p = (p1 + p2 + p3)/3. This colour is used then for all pixels", with
// n̂ = (p2 − p1) × (p3 − p1), normalised (footnote 1).
//
// GLSL structure: the vertex shader passes the world position (SurfaceVertexShader<NoPayload>,
// surface.hpp, as phong's does); the geometry shader sees the whole triangle, computes n̂ and the
// Phong colour at the centroid (phong_model.hpp) once and emits it as a `flat` output; the
// fragment shader writes it (plus the wireframe).
#include "baryviz/vis/shaders/surface.hpp"

namespace baryviz::vis {

struct FlatColor {
    glm::vec3 color;
};
using FlatInputVertex = NoPayload::Output;
using FlatVertex = ShaderVertex<SurfaceVaryings, None, FlatColor>;

using FlatVertexShader = SurfaceVertexShader<NoPayload>;

struct FlatGeometryShader {
    using Output = FlatVertex;
    PhongUniforms phong;
    void operator()(const std::array<FlatInputVertex, 3>& gl_in, std::uint32_t, Emitter<FlatVertex>& out) const {
        const glm::vec3& p1 = gl_in[0].smooth.world_position;
        const glm::vec3& p2 = gl_in[1].smooth.world_position;
        const glm::vec3& p3 = gl_in[2].smooth.world_position;
        const glm::vec3 normal = glm::cross(p2 - p1, p3 - p1);  // normalised by phong_intensity
        const glm::vec3 centroid = (p1 + p2 + p3) / 3.0f;
        FlatColor color{phong_intensity(phong, centroid, normal)};
        for (int i = 0; i < 3; ++i) {
            FlatVertex v;
            v.position = gl_in[i].position;
            v.smooth = gl_in[i].smooth;
            v.flat = color;
            out.emit_vertex(v);
        }
        out.end_primitive();
    }
};

struct FlatFragmentShader {
    OverlayUniforms overlay;
    FragmentResult operator()(const Fragment<FlatVertex>& f, glm::vec4& out) const {
        out = glm::vec4(apply_wireframe(f, overlay, f.flat.color), 1.0f);
        return FragmentResult::keep;
    }
};

}  // namespace baryviz::vis
