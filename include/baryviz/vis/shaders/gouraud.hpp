#pragma once
// Mode `gouraud` — Gouraud shading (thesis §1.6): "the lighting is computed at p_i using normal
// n_i ... return the colour values c1, c2, c3. These colors are then linearly interpolated
// c = μ1 c1 + μ2 c2 + μ3 c3." The normals n_i are the angle-weighted vertex normals.
#include "baryviz/vis/shaders/surface.hpp"

namespace baryviz::vis {

struct GouraudVaryings {
    glm::vec3 color;
};
using GouraudVertex = ShaderVertex<GouraudVaryings>;

// The Phong colour at the vertex with its normal; the varyings have no world position or normal.
struct GouraudPayload {
    using Output = GouraudVertex;
    PhongUniforms phong;
    void operator()(const SurfaceVertex& vertex, Output& o) const {
        o.smooth.color = phong_intensity(phong, vertex.position, vertex.normal);
    }
};
using GouraudVertexShader = SurfaceVertexShader<GouraudPayload>;

struct GouraudFragmentShader {
    OverlayUniforms overlay;
    FragmentResult operator()(const Fragment<GouraudVertex>& f, glm::vec4& out) const {
        out = glm::vec4(apply_wireframe(f, overlay, f.smooth.color), 1.0f);
        return FragmentResult::keep;
    }
};

}  // namespace baryviz::vis
