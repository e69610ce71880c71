#pragma once
// Mode `vertex-flat` — flat shading per vertex (thesis §3.2, listings 2–4): "compute the color
// per vertex but instead of linearly interpolating it in each triangle (as Gouraud shading does)
// we color regions around a vertex with that constant color (using ... max diagram 3.1)".
//
//   vertex shader   listing 2: the Phong colour at the vertex with its normal (phong_model.hpp)
//                   as `vertex_color`;
//   geometry shader listing 3: coords = (1,0,0), (0,1,0), (0,0,1) and the three wedge colours as
//                   flat outputs (WedgeGeometryShader, regions.hpp);
//   fragment shader listing 4: the wedge colour of the largest coordinate, ties broken as the
//                   listing does; then the border blend and overlays (no further lighting: the
//                   colour is already lit).
#include "baryviz/vis/shaders/regions.hpp"

namespace baryviz::vis {

// Listing 2: besides the world position and normal, the Phong colour at the vertex and its value.
struct VertexFlatPayload {
    using Output = RegionInputVertex;
    PhongUniforms phong;
    void operator()(const SurfaceVertex& vertex, Output& o) const {
        o.flat.color = phong_intensity(phong, vertex.position, vertex.normal);  // vertex_color = get_result_color_lighting(...)
        o.flat.value = vertex.value;
    }
    // The same, four vertices in the lanes (surface.hpp, LaneParallelPayload).
    void operator()(std::span<const SurfaceVertex, kFloatLanes> vertices, std::span<Output, kFloatLanes> out) const {
        const LaneVec3 rgb = phong_intensity(phong, vertex_lanes(vertices, &SurfaceVertex::position),
                                             vertex_lanes(vertices, &SurfaceVertex::normal));
        for (int k = 0; k < kFloatLanes; ++k) {
            out[k].flat.color = rgb.lane(k);
            out[k].flat.value = vertices[k].value;
        }
    }
};
using VertexFlatVertexShader = SurfaceVertexShader<VertexFlatPayload>;

// Lane-parallel (fragment_lanes.hpp): one body over the fragment type, for one fragment or a quad.
struct VertexFlatFragmentShader {
    static constexpr bool lane_parallel = true;
    OverlayUniforms overlay;

    template <class F>
    vec3_t<fragment_value_t<F>> color(const F& f) const {
        using T = fragment_value_t<F>;
        const vec3_t<T> coords = vec3_t<T>(smooth_varying(f, &RegionVaryings::coords));
        const auto corner = max_diagram_corner(coords);  // listing 4
        vec3_t<T> rgb = wedge_color(f.flat.color, corner);
        const auto other = runner_up_corner(coords, corner);
        const T border = region_border_distance(f, corner, other);
        if (overlay.antialias) rgb = mix3(vec3_t<T>(wedge_color(f.flat.color, other)), rgb, region_weight(border));
        if (overlay.borders) rgb = mix3(rgb, uniform3<T>(overlay.border_color), line_coverage(border, overlay.border_width));
        return apply_wireframe(f, overlay, rgb);
    }
    FragmentResult operator()(const Fragment<RegionVertex>& f, glm::vec4& out) const {
        out = glm::vec4(color(f), 1.0f);
        return FragmentResult::keep;
    }
    unsigned operator()(const FragmentLanes<RegionVertex>& f, LaneVec4& out) const {
        const LaneVec3 rgb = color(f);
        out = {rgb.x, rgb.y, rgb.z, 1.0f};
        return 0xFu;
    }
};

}  // namespace baryviz::vis
