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

// Lane-parallel (fragment_lanes.hpp): one body over the fragment type, for one fragment or a quad
// (the colour map looked up once per corner a written lane needs).
struct CurvatureConstantFragmentShader {
    static constexpr bool lane_parallel = true;
    DataUniforms u;
    bool per_corner_data = false;  // corner data: triangle edges are region borders too

    template <class F>
    vec3_t<fragment_value_t<F>> color(const F& f) const {
        using T = fragment_value_t<F>;
        const vec3_t<T> coords = vec3_t<T>(smooth_varying(f, &RegionVaryings::coords));
        const auto corner = max_diagram_corner(coords);  // listing 4
        const auto other = runner_up_corner(coords, corner);
        vec3_t<T> rgb, neighbour;
        if constexpr (std::is_same_v<T, float>) {
            rgb = u.color_of(f.flat.value[corner]);
            neighbour = u.color_of(f.flat.value[other]);
        } else {
            // A quad's lanes pick their colours from those of the triangle's three values, each
            // needed one looked up once (per lane it was two lookups a lane: S3-cc, see README);
            // the written lanes get the bits of the scalar form's lookups, helpers may get zeros.
            const unsigned active = active_lanes(f);
            const unsigned needed = corners_in(corner, active) | (u.overlay.antialias ? corners_in(other, active) : 0u);
            const std::array<glm::vec3, 3> colors = u.corner_colors(f.flat.value, needed);
            rgb = wedge_color(colors, corner);
            neighbour = wedge_color(colors, other);
        }
        return finish_region(f, u, rgb, neighbour, region_border_distance(f, corner, other), per_corner_data);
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
