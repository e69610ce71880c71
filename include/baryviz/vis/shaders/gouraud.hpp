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
    // The same, four vertices in the lanes (surface.hpp, LaneParallelPayload).
    void operator()(std::span<const SurfaceVertex, kFloatLanes> vertices, std::span<Output, kFloatLanes> out) const {
        const LaneVec3 rgb = phong_intensity(phong, vertex_lanes(vertices, &SurfaceVertex::position),
                                             vertex_lanes(vertices, &SurfaceVertex::normal));
        for (int k = 0; k < kFloatLanes; ++k) out[k].smooth.color = rgb.lane(k);
    }
};
using GouraudVertexShader = SurfaceVertexShader<GouraudPayload>;

// Lane-parallel (fragment_lanes.hpp): one body over the fragment type, for one fragment or a quad.
struct GouraudFragmentShader {
    static constexpr bool lane_parallel = true;
    OverlayUniforms overlay;

    template <class F>
    vec3_t<fragment_value_t<F>> color(const F& f) const {
        return apply_wireframe(f, overlay, vec3_t<fragment_value_t<F>>(smooth_varying(f, &GouraudVaryings::color)));
    }
    FragmentResult operator()(const Fragment<GouraudVertex>& f, glm::vec4& out) const {
        out = glm::vec4(color(f), 1.0f);
        return FragmentResult::keep;
    }
    unsigned operator()(const FragmentLanes<GouraudVertex>& f, LaneVec4& out) const {
        const LaneVec3 rgb = color(f);
        out = {rgb.x, rgb.y, rgb.z, 1.0f};
        return 0xFu;
    }
};

}  // namespace baryviz::vis
