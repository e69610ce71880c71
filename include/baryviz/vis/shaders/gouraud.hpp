#pragma once
// Mode `gouraud` — Gouraud shading (thesis §1.6): "the lighting is computed at p_i using normal
// n_i ... return the colour values c1, c2, c3. These colors are then linearly interpolated
// c = μ1 c1 + μ2 c2 + μ3 c3." The normals n_i are the angle-weighted vertex normals.
#include "baryviz/vis/shaders/surface.hpp"

namespace baryviz::vis {

struct GouraudVaryings {
    glm::vec3 colour;
};
using GouraudVertex = ShaderVertex<GouraudVaryings>;

struct GouraudVertexShader {
    using Input = SurfaceVertex;
    using Output = GouraudVertex;
    glm::mat4 view_projection;
    PhongUniforms phong;
    Output operator()(const SurfaceVertex& in) const {
        Output o;
        o.position = clip_position(view_projection, in.position);
        o.smooth.colour = phong_intensity(phong, in.position, in.normal);
        return o;
    }
};

struct GouraudFragmentShader {
    OverlayUniforms overlay;
    FragmentResult operator()(const Fragment<GouraudVertex>& f, glm::vec4& out) const {
        out = glm::vec4(apply_wireframe(f, overlay, f.smooth.colour), 1.0f);
        return FragmentResult::keep;
    }
};

}  // namespace baryviz::vis
