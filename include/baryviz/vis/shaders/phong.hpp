#pragma once
// Mode `phong` — the Phong lighting model of the thesis's §1.3 evaluated per fragment:
// emission, ambient, diffuse and specular with shininess k, summed over every light
// (phong_model.hpp), with the interpolated vertex normal renormalised per fragment. The vertex
// stage passes the world position and normal (SurfaceVertexShader<NoPayload>, surface.hpp).
#include "baryviz/vis/shaders/surface.hpp"

namespace baryviz::vis {

using PhongVertex = NoPayload::Output;

using PhongVertexShader = SurfaceVertexShader<NoPayload>;

struct PhongFragmentShader {
    PhongUniforms phong;
    OverlayUniforms overlay;
    FragmentResult operator()(const Fragment<PhongVertex>& f, glm::vec4& out) const {
        const glm::vec3 rgb = phong_intensity(phong, f.smooth.world_position, f.smooth.world_normal);
        out = glm::vec4(apply_wireframe(f, overlay, rgb), 1.0f);
        return FragmentResult::keep;
    }
};

}  // namespace baryviz::vis
