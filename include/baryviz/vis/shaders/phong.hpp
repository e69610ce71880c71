#pragma once
// Mode `phong` — the Phong lighting model of the thesis's §1.3 evaluated per fragment:
// emission, ambient, diffuse and specular with shininess k, summed over every light
// (phong_model.hpp), with the interpolated vertex normal renormalised per fragment. The vertex
// stage passes the world position and normal (SurfaceVertexShader<NoPayload>, surface.hpp).
#include "baryviz/vis/shaders/surface.hpp"

namespace baryviz::vis {

using PhongVertex = NoPayload::Output;

using PhongVertexShader = SurfaceVertexShader<NoPayload>;

// Lane-parallel (fragment_lanes.hpp): the body is written once, over the fragment type, and runs
// on one fragment (GLSL's shader) or on the four lanes of a quad.
struct PhongFragmentShader {
    static constexpr bool lane_parallel = true;
    PhongUniforms phong;
    OverlayUniforms overlay;

    template <class F>
    vec3_t<fragment_value_t<F>> color(const F& f) const {
        const auto rgb = phong_intensity(phong, vec3_t<fragment_value_t<F>>(smooth_varying(f, &SurfaceVaryings::world_position)),
                                         vec3_t<fragment_value_t<F>>(smooth_varying(f, &SurfaceVaryings::world_normal)));
        return apply_wireframe(f, overlay, rgb);
    }
    FragmentResult operator()(const Fragment<PhongVertex>& f, glm::vec4& out) const {
        out = glm::vec4(color(f), 1.0f);
        return FragmentResult::keep;
    }
    unsigned operator()(const FragmentLanes<PhongVertex>& f, LaneVec4& out) const {
        const LaneVec3 rgb = color(f);
        out = {rgb.x, rgb.y, rgb.z, 1.0f};
        return 0xFu;
    }
};

}  // namespace baryviz::vis
