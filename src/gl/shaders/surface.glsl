// What the surface modes share: the world-space varyings, the uniforms of the data modes, and
// the region (max-diagram) helpers -- the GLSL twin of include/baryviz/vis/shaders/surface.hpp.
// The vertex layout is in surface_vertex.glsl (vertex shaders only).
#include "colormap.glsl"
#include "overlays.glsl"
#include "phong_model.glsl"

vec4 clip_position(mat4 view_projection, vec3 p) {
    // glm's mat4 * vec4 order, (m0*x + m1*y) + (m2*z + m3*w) with w = 1, so that gl_Position is
    // bit-identical to the reference's clip position (coverage depends on it).
    return (view_projection[0] * p.x + view_projection[1] * p.y) + (view_projection[2] * p.z + view_projection[3]);
}

bool is_nan(float x) { return isnan(x); }

// out vec3 world_position; out vec3 world_normal;
struct SurfaceVaryings {
    vec3 world_position;
    vec3 world_normal;
};

// vis::DataUniforms, less the map (colormap.glsl holds it).
struct DataUniforms {
    ValueRange range;
    bool lit;
    PhongUniforms phong;
    OverlayUniforms overlay;
};

// The colour map applied to a value (NaN: the no-data colour).
vec3 colour_of(DataUniforms u, float value) { return colour_map(value, u.range); }

// Lighting modulation when lit.
vec3 shade(DataUniforms u, vec3 colour, vec3 p, vec3 n) { return u.lit ? colour * data_modulation(u.phong, p, n) : colour; }

// Per-vertex payload of the region modes for the geometry stage.
struct VertexPayload {
    vec3 colour;  // listing 2's vertex_color (vertex-flat) or listing 5's (curvature colours)
    float value;  // the vertex's data value (NaN = no data)
};

// Output of the region geometry stage (listing 3).
struct RegionVaryings {
    vec3 world_position;
    vec3 world_normal;
    vec3 coords;  // (1,0,0), (0,1,0), (0,0,1) at the corners, interpolated
};
struct Wedges {
    vec3 colour[3];  // listing 3's wedge_color[3]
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
vec3 finish_region(DataUniforms u, RegionVaryings v, vec3 barycentric_noperspective, vec3 colour, vec3 neighbour,
                   float border_px, bool edges_are_borders) {
    if (u.overlay.antialias) colour = mix3(neighbour, colour, region_weight(border_px));
    colour = shade(u, colour, v.world_position, v.world_normal);
    if (u.overlay.borders) {
        float d = border_px;
        if (edges_are_borders) d = min(d, triangle_edge_distance(barycentric_noperspective));
        colour = mix3(colour, u.overlay.border_colour, line_coverage(d, u.overlay.border_width));
    }
    return apply_wireframe(u.overlay, barycentric_noperspective, colour);
}

#endif  // BARYVIZ_FRAGMENT_STAGE
