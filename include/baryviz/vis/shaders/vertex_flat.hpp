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
};
using VertexFlatVertexShader = SurfaceVertexShader<VertexFlatPayload>;

struct VertexFlatFragmentShader {
    OverlayUniforms overlay;
    FragmentResult operator()(const Fragment<RegionVertex>& f, glm::vec4& out) const {
        const glm::vec3& coords = f.smooth.coords;
        const int corner = max_diagram_corner(coords);  // listing 4
        glm::vec3 rgb = f.flat.color[corner];
        const int other = runner_up_corner(coords, corner);
        const float border = region_border_distance(f, corner, other);
        if (overlay.antialias) rgb = mix3(f.flat.color[other], rgb, region_weight(border));
        if (overlay.borders) rgb = mix3(rgb, overlay.border_color, line_coverage(border, overlay.border_width));
        out = glm::vec4(apply_wireframe(f, overlay, rgb), 1.0f);
        return FragmentResult::keep;
    }
};

}  // namespace baryviz::vis
