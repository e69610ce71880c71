#pragma once
// Mode `edge-regions` — edge data shown where it lives, the edge analogue of the max diagram
// (Polyscope's edge and halfedge quantities do the same): every pixel takes the value of the
// edge opposite its SMALLEST barycentric coordinate. The region of edge e in a face is
// the triangle (centroid, both ends of e), one third of the face; with the neighbouring face's
// third it forms a kite around the edge. Halfedge data use the same rule inside each face with
// the face's own value for its side (so the kite's two halves may differ).
//
// Stages: RegionVertexShader (regions.hpp); the region geometry stage with the three side
// values fetched per face (wedge i = the edge opposite corner i: topology face_edges[f][i], or
// halfedge 3f + i); this fragment shader: argmin of coords, the map per fragment, then the
// border blend, light and overlays.
#include "baryviz/vis/shaders/regions.hpp"

namespace baryviz::vis {

struct EdgeRegionsFragmentShader {
    DataUniforms u;
    bool per_halfedge_data = false;  // halfedge data: triangle edges are region borders too
    FragmentResult operator()(const Fragment<RegionVertex>& f, glm::vec4& out) const {
        const glm::vec3& coords = f.smooth.coords;
        const int side = min_coordinate_corner(coords);
        const int other = second_smallest_corner(coords, side);
        const glm::vec3 rgb = u.color_of(f.flat.value[side]);
        const glm::vec3 neighbour = u.color_of(f.flat.value[other]);
        // The border is where the two smallest coordinates are equal.
        const float border = region_border_distance(f, other, side);
        out = glm::vec4(finish_region(f, u, rgb, neighbour, border, per_halfedge_data), 1.0f);
        return FragmentResult::keep;
    }
};

}  // namespace baryviz::vis
