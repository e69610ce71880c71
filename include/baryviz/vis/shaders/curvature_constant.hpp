#pragma once
// Mode `curvature-constant` — constant Gaussian curvature per vertex (thesis §3.4, listing 5):
// "After having calculated the Gaussian curvature per vertex, this value is mapped into a color
// range ... using the technique explained above of max-diagram (See section 3.1) the final
// resulting constant color is returned." With `--data gaussian|mean|k1|k2` (or any vertex data),
// and also for corner data: then each corner's max-diagram region in its face shows that
// corner's own value (the thesis's per-triangle "wedge").
//
//   vertex shader   listing 5: the vertex's value, and its colour from the colour map (the
//                   listing's get_result_color_gc(), see colormap.hpp for what is kept of it);
//   geometry shader listing 3 (WedgeGeometryShader): coords and the three wedge values — from
//                   the vertices, or fetched per face for corner data;
//   fragment shader listing 4's max diagram picks the wedge; its value is mapped per fragment
//                   (the same colour listing 5 would give), then border blend, light, overlays.
// Boundary and invalid vertices have no value (builtin_data.hpp): their regions are no-data grey.
#include "baryviz/vis/shaders/regions.hpp"

namespace baryviz::vis {

// Listing 5: besides the world position and normal, the vertex's value and its map colour.
struct CurvaturePayload {
    using Output = RegionInputVertex;
    const ColorMap* map = nullptr;
    ValueRange range;
    void operator()(const SurfaceVertex& vertex, Output& o) const {
        o.flat.value = vertex.value;
        o.flat.color = map->map(vertex.value, range);  // listing 5: vertex_color = get_result_color_gc()
    }
};
using CurvatureVertexShader = SurfaceVertexShader<CurvaturePayload>;

struct CurvatureConstantFragmentShader {
    DataUniforms u;
    bool per_corner_data = false;  // corner data: triangle edges are region borders too
    FragmentResult operator()(const Fragment<RegionVertex>& f, glm::vec4& out) const {
        const glm::vec3& coords = f.smooth.coords;
        const int corner = max_diagram_corner(coords);  // listing 4
        const int other = runner_up_corner(coords, corner);
        const glm::vec3 rgb = u.color_of(f.flat.value[corner]);
        const glm::vec3 neighbour = u.color_of(f.flat.value[other]);
        out = glm::vec4(finish_region(f, u, rgb, neighbour, region_border_distance(f, corner, other), per_corner_data),
                        1.0f);
        return FragmentResult::keep;
    }
};

}  // namespace baryviz::vis
