// What the region modes share (max-diagram, vertex-flat, curvature-constant, edge-regions,
// edge-linear, face-flat): the varyings of listing 3's geometry stage, the max-diagram and
// edge-region rules, and the finishing steps of a region fragment -- the GLSL twin of
// include/baryviz/vis/shaders/regions.hpp (its RegionVertexShader is region.vert.glsl, its
// WedgeGeometryShader wedge.geom.glsl).
#include "surface.glsl"

// What a region mode's vertex shader hands the geometry stage per vertex, besides the varyings.
struct VertexPayload {
    vec3 color;  // listing 2's vertex_color (vertex-flat) or listing 5's (curvature colours)
    float value;  // the vertex's data value (NaN = no data)
};

// A region mode's vertex output, the reference's RegionInputVertex: `out Vertex { REGION_INPUT_VERTEX }
// vs_out;` in the vertex stage, `in Vertex { REGION_INPUT_VERTEX } gs_in[];` in the geometry stage.
#define REGION_INPUT_VERTEX SurfaceVaryings varyings; flat VertexPayload flat_varyings;

// Output of the region geometry stage (listing 3).
struct RegionVaryings {
    vec3 world_position;
    vec3 world_normal;
    vec3 coords;  // (1,0,0), (0,1,0), (0,0,1) at the corners, interpolated
};
struct Wedges {
    vec3 color[3];  // listing 3's wedge_color[3]
    vec3 value;      // the three wedge values
};

// The interface between the region geometry stage and the region fragment shaders (the
// reference's Fragment<RegionVertex>): `in Fragment { REGION_FRAGMENT } f;`.
#define REGION_FRAGMENT RegionVaryings varyings; flat Wedges flat_varyings; vec3 barycentric; noperspective vec3 barycentric_noperspective;

// Listing 4's max diagram: the index of the largest coordinate, ties as the listing breaks them.
int max_diagram_corner(vec3 c) {
    if (c[0] > c[1]) return c[0] > c[2] ? 0 : 2;
    return c[1] > c[2] ? 1 : 2;
}

// The corner with the second largest coordinate.
int runner_up_corner(vec3 c, int winner) {
    int a = (winner + 1) % 3, b = (winner + 2) % 3;
    return c[a] >= c[b] ? a : b;
}

// The edge-region rule: the smallest coordinate, ties to the lower index; and the second smallest.
int min_coordinate_corner(vec3 c) {
    if (c[0] <= c[1]) return c[0] <= c[2] ? 0 : 2;
    return c[1] <= c[2] ? 1 : 2;
}
int second_smallest_corner(vec3 c, int winner) {
    int a = (winner + 1) % 3, b = (winner + 2) % 3;
    return c[a] <= c[b] ? a : b;
}

#ifdef BARYVIZ_FRAGMENT_STAGE  // derivatives: fragment shaders only

// The pixel distance to the border where coords[winner] = coords[other]. The reference
// differentiates gap = coords[winner] - coords[other] with THIS fragment's winner and other on
// the quad's neighbours; in GLSL the neighbours pick their own, so the derivative of the
// difference is taken as the difference of the coordinates' derivatives (the same linear map).
float region_border_distance(vec3 coords, int winner, int other) {
    vec3 dx = dFdx(coords);
    vec3 dy = dFdy(coords);
    float gap = coords[winner] - coords[other];
    float width = abs(dx[winner] - dx[other]) + abs(dy[winner] - dy[other]);
    return pixel_distance(gap, width);
}

// The finishing steps of a region mode's fragment: border blend, light, border lines, wireframe.
vec3 finish_region(DataUniforms u, RegionVaryings v, vec3 barycentric_noperspective, vec3 color, vec3 neighbour,
                   float border_px, bool edges_are_borders) {
    if (u.overlay.antialias) color = mix3(neighbour, color, region_weight(border_px));
    color = shade(u, color, v.world_position, v.world_normal);
    if (u.overlay.borders) {
        float d = border_px;
        if (edges_are_borders) d = min(d, triangle_edge_distance(barycentric_noperspective));
        color = mix3(color, u.overlay.border_color, line_coverage(d, u.overlay.border_width));
    }
    return apply_wireframe(u.overlay, barycentric_noperspective, color);
}

#endif  // BARYVIZ_FRAGMENT_STAGE
