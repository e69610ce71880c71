#pragma once
// What the region modes share (max-diagram, vertex-flat, curvature-constant, edge-regions,
// edge-linear, face-flat): the geometry stage of the thesis's listing 3, which hands the fragment
// shader barycentric `coords` and the triangle's three wedges as flat inputs; the max-diagram
// and edge-region rules; and the finishing steps of a region fragment (border blend, light,
// border lines, wireframe).
#include "baryviz/vis/shaders/surface.hpp"

namespace baryviz::vis {

// What a region mode's vertex shader hands the geometry stage per vertex, besides the varyings
// (GLSL: `out vec4 vertex_color; out float value;`, read there as arrays of three).
struct VertexPayload {
    glm::vec3 color;  // listing 2's vertex_color (vertex-flat) or listing 5's (curvature colours)
    float value;       // the vertex's data value (NaN = no data)
};
using RegionInputVertex = ShaderVertex<SurfaceVaryings, None, VertexPayload>;  // GLSL: REGION_INPUT_VERTEX

// The vertex stage of the region modes without per-vertex lighting (max-diagram, edge-regions,
// edge-linear, face-flat): besides the world position and normal, the buffer's colour and value
// as the per-vertex payload.
struct RegionPayload {
    using Output = RegionInputVertex;
    void operator()(const SurfaceVertex& vertex, Output& o) const {
        o.flat.color = vertex.color;
        o.flat.value = vertex.value;
    }
};
using RegionVertexShader = SurfaceVertexShader<RegionPayload>;

// Output of the region geometry stage (listing 3): the varyings, the corner's barycentric
// coordinate vector `coords`, and the triangle's three wedge values and colours as flat inputs.
struct RegionVaryings {
    glm::vec3 world_position;
    glm::vec3 world_normal;
    glm::vec3 coords;  // (1,0,0), (0,1,0), (0,0,1) at the corners, interpolated
};
struct Wedges {
    std::array<glm::vec3, 3> color;  // listing 3's wedge_color[3]
    glm::vec3 value;                  // the three wedge values (vertex, corner, edge or face data)
};
using RegionVertex = ShaderVertex<RegionVaryings, None, Wedges>;

// The region geometry stage (listing 3), shared by every region mode: emits the triangle
// unchanged with coords = e_i at corner i and the wedges as flat attributes. The wedge values
// come from the vertices (vertex data, listing 3's `in vertex_color[3]`) or, when `per_face` is
// set, are fetched by gl_PrimitiveIDIn from a per-face buffer of three values in corner order
// (GLSL: texelFetch on a buffer texture): corner data, the edges opposite the corners, the
// face's halfedges, or the face's value three times.
struct WedgeGeometryShader {
    using Output = RegionVertex;
    // Corner i is emitted at gl_in[i]'s position: culled triangles are rejected before it runs
    // (shader.hpp, geometry_shader_keeps_positions).
    static constexpr bool keeps_positions = true;
    std::span<const glm::vec3> per_face;  // empty: take the values from the vertices
    void operator()(const std::array<RegionInputVertex, 3>& gl_in, std::uint32_t primitive_id,
                    Emitter<RegionVertex>& out) const {
        Wedges wedges;
        for (int i = 0; i < 3; ++i) wedges.color[i] = gl_in[i].flat.color;
        wedges.value = per_face.empty() ? glm::vec3(gl_in[0].flat.value, gl_in[1].flat.value, gl_in[2].flat.value)
                                        : per_face[primitive_id];
        for (int i = 0; i < 3; ++i) {
            RegionVertex v;
            v.position = gl_in[i].position;
            v.smooth.world_position = gl_in[i].smooth.world_position;
            v.smooth.world_normal = gl_in[i].smooth.world_normal;
            v.smooth.coords = glm::vec3(i == 0 ? 1.0f : 0.0f, i == 1 ? 1.0f : 0.0f, i == 2 ? 1.0f : 0.0f);
            v.flat = wedges;
            out.emit_vertex(v);
        }
        out.end_primitive();
    }
};

// Listing 4's max diagram: the index of the largest coordinate, ties as the listing breaks them
// (x > y ? (x > z ? 0 : 2) : (y > z ? 1 : 2)). Listing 1 breaks ties the same way.
inline int max_diagram_corner(const glm::vec3& c) {
    if (c[0] > c[1]) return c[0] > c[2] ? 0 : 2;
    return c[1] > c[2] ? 1 : 2;
}

// The corner with the second largest coordinate (the neighbouring region across the nearest
// max-diagram border).
inline int runner_up_corner(const glm::vec3& c, int winner) {
    const int a = (winner + 1) % 3, b = (winner + 2) % 3;
    return c[a] >= c[b] ? a : b;
}

// The edge-region rule: the index of the smallest coordinate (the region of the edge opposite
// that corner), ties to the lower index; and the second smallest.
inline int min_coordinate_corner(const glm::vec3& c) {
    if (c[0] <= c[1]) return c[0] <= c[2] ? 0 : 2;
    return c[1] <= c[2] ? 1 : 2;
}
inline int second_smallest_corner(const glm::vec3& c, int winner) {
    const int a = (winner + 1) % 3, b = (winner + 2) % 3;
    return c[a] <= c[b] ? a : b;
}

// The border between regions `winner` and `other` is where coords[winner] = coords[other];
// returns the pixel distance to it (difference over its fwidth).
template <class V>
float region_border_distance(const Fragment<V>& f, int winner, int other) {
    auto gap = [winner, other](const Fragment<V>& q) { return q.smooth.coords[winner] - q.smooth.coords[other]; };
    return pixel_distance(gap(f), fwidth(f, gap));
}

// --- The lane forms (fragment_lanes.hpp) of the max-diagram rules above ---------------------------
// A corner index per lane (0, 1 or 2 in each 32-bit lane); each function computes in every lane
// what its scalar form above computes for that fragment.
using CornerLanes = LaneMask::Raw;

inline CornerLanes select_corner(LaneMask m, CornerLanes a, CornerLanes b) { return (m.v & a) | (~m.v & b); }
inline CornerLanes corner_lanes(int c) { return CornerLanes{c, c, c, c}; }
inline LaneMask is_corner(CornerLanes k, int c) { return {k == corner_lanes(c)}; }

// c[k] per lane.
inline FloatLanes component(const LaneVec3& c, CornerLanes k) { return select(is_corner(k, 0), c.x, select(is_corner(k, 1), c.y, c.z)); }
inline float component(const glm::vec3& c, int k) { return c[k]; }
// A triangle's wedge colour of corner k per lane (the scalar form: colors[k]).
inline LaneVec3 wedge_color(const std::array<glm::vec3, 3>& colors, CornerLanes k) {
    return select(is_corner(k, 0), LaneVec3(colors[0]), select(is_corner(k, 1), LaneVec3(colors[1]), LaneVec3(colors[2])));
}
inline const glm::vec3& wedge_color(const std::array<glm::vec3, 3>& colors, int k) { return colors[k]; }
// The corners that the lanes in `lanes` (bit i: lane i) hold in k, as bits (bit c: corner c).
inline unsigned corners_in(CornerLanes k, unsigned lanes) {
    unsigned corners = 0;
    for (int lane = 0; lane < 4; ++lane) {
        if (lanes & (1u << lane)) corners |= 1u << k[lane];
    }
    return corners;
}

inline CornerLanes max_diagram_corner(const LaneVec3& c) {
    return select_corner(c.x > c.y, select_corner(c.x > c.z, corner_lanes(0), corner_lanes(2)),
                         select_corner(c.y > c.z, corner_lanes(1), corner_lanes(2)));
}
inline CornerLanes runner_up_corner(const LaneVec3& c, CornerLanes winner) {
    // (winner + 1) % 3 and (winner + 2) % 3.
    const CornerLanes a = select_corner(is_corner(winner, 0), corner_lanes(1), select_corner(is_corner(winner, 1), corner_lanes(2), corner_lanes(0)));
    const CornerLanes b = select_corner(is_corner(winner, 0), corner_lanes(2), select_corner(is_corner(winner, 1), corner_lanes(0), corner_lanes(1)));
    return select_corner(component(c, a) >= component(c, b), a, b);
}

// region_border_distance per lane: lane i's gap coords[w_i] − coords[o_i] and its derivatives,
// which take lane i's OWN corners at the neighbouring lanes (as the scalar quad evaluates f's gap
// lambda on its neighbours): dFdx = gap_i(lane (i & 2) | 1) − gap_i(lane i & 2), and likewise dFdy.
template <class V>
FloatLanes region_border_distance(const FragmentLanes<V>& f, CornerLanes winner, CornerLanes other) {
    const LaneVec3 c = smooth_varying(f, &RegionVaryings::coords);
    const auto shuffled = [&](auto pick) { return LaneVec3(pick(c.x), pick(c.y), pick(c.z)); };
    const auto gap = [&](const LaneVec3& q) { return component(q, winner) - component(q, other); };
    const LaneVec3 right = shuffled([](FloatLanes v) { return row_right(v); });
    const LaneVec3 left = shuffled([](FloatLanes v) { return row_left(v); });
    const LaneVec3 top = shuffled([](FloatLanes v) { return column_top(v); });
    const LaneVec3 bottom = shuffled([](FloatLanes v) { return column_bottom(v); });
    const FloatLanes width = lane_abs(gap(right) - gap(left)) + lane_abs(gap(top) - gap(bottom));
    return pixel_distance(gap(c), width);
}

inline FloatLanes region_weight(FloatLanes distance_px) { return select(distance_px >= 0.0f, saturate(0.5f + distance_px), 0.5f); }

// The finishing steps of a region mode's fragment: blend with the neighbouring region's colour
// across the border (antialias), light, then border lines and wireframe.
//   `border_px`   distance to the region border inside the triangle;
//   `edges_are_borders`  corner, halfedge and face data change at triangle edges too.
// F is a Fragment (Vec3 glm::vec3, T float) or a FragmentLanes (LaneVec3, FloatLanes).
template <class F, class Vec3, class T>
Vec3 finish_region(const F& f, const DataUniforms& u, Vec3 color, const Vec3& neighbour, T border_px, bool edges_are_borders) {
    if (u.overlay.antialias) color = mix3(neighbour, color, region_weight(border_px));
    color = u.shade(color, Vec3(smooth_varying(f, &RegionVaryings::world_position)),
                    Vec3(smooth_varying(f, &RegionVaryings::world_normal)));
    if (u.overlay.borders) {
        T d = border_px;
        if (edges_are_borders) d = lane_min(d, triangle_edge_distance(f));
        color = mix3(color, uniform3<T>(u.overlay.border_color), line_coverage(d, u.overlay.border_width));
    }
    return apply_wireframe(f, u.overlay, color);
}

}  // namespace baryviz::vis
