#pragma once
// Mode `max-diagram` — the max diagram, vertex-based areas (thesis §3.1, listing 1): every pixel
// takes the colour of the corner whose barycentric coordinate is largest, blue for the first
// corner, green for the second, red for the third, exactly as listing 1 writes them (ties go to
// the else branch, red, as there). The regions are the cells vertex–edge midpoint–centroid–edge
// midpoint, one third of the triangle's area each.
//
// Stages: RegionVertexShader (position and normal through); the region geometry stage of listing 3
// (regions.hpp, WedgeGeometryShader) that emits `coords`; the fragment shader of listing 1,
// followed by the shared region finish (border blend, lighting, border lines, wireframe).
#include "baryviz/vis/shaders/regions.hpp"

namespace baryviz::vis {

// Listing 1's three colours, indexed by corner.
inline glm::vec3 max_diagram_color(int corner) {
    constexpr glm::vec3 blue(0.0f, 0.0f, 1.0f), green(0.0f, 1.0f, 0.0f), red(1.0f, 0.0f, 0.0f);
    return corner == 0 ? blue : corner == 1 ? green : red;
}

// Listing 1 literally: the same decision as max_diagram_corner, written as the listing does.
inline int listing1_corner(const glm::vec3& coords) {
    if (coords.x > coords.y && coords.x > coords.z) return 0;  // blue
    if (coords.y > coords.x && coords.y > coords.z) return 1;  // green
    return 2;                                                   // red
}

struct MaxDiagramFragmentShader {
    DataUniforms u;
    FragmentResult operator()(const Fragment<RegionVertex>& f, glm::vec4& out) const {
        const glm::vec3& coords = f.smooth.coords;
        const int corner = listing1_corner(coords);
        const int other = runner_up_corner(coords, corner);
        const float border = region_border_distance(f, corner, other);
        const glm::vec3 rgb =
            finish_region(f, u, max_diagram_color(corner), max_diagram_color(other), border, true);
        out = glm::vec4(rgb, 1.0f);
        return FragmentResult::keep;
    }
};

}  // namespace baryviz::vis
