#pragma once
// Mode `face-flat` — face data constant over each triangle: flat shading's idea (thesis §1.5)
// applied to data given on the triangles, as the abstract asks ("data given at the edges or
// triangles" without first averaging it to the vertices). The region geometry stage fetches the
// face's value by gl_PrimitiveIDIn (all three wedges carry it); the fragment shader maps it,
// lights it with the interpolated normal, and draws borders (the triangle edges) and wireframe.
#include "baryviz/vis/shaders/regions.hpp"

namespace baryviz::vis {

struct FaceFlatFragmentShader {
    DataUniforms u;
    FragmentResult operator()(const Fragment<RegionVertex>& f, glm::vec4& out) const {
        glm::vec3 rgb = u.shade(u.color_of(f.flat.value[0]), f.smooth.world_position, f.smooth.world_normal);
        if (u.overlay.borders) {
            rgb = mix3(rgb, u.overlay.border_color, line_coverage(triangle_edge_distance(f), u.overlay.border_width));
        }
        out = glm::vec4(apply_wireframe(f, u.overlay, rgb), 1.0f);
        return FragmentResult::keep;
    }
};

}  // namespace baryviz::vis
