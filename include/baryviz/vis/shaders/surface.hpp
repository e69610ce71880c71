#pragma once
// What the surface modes share: the vertex buffer layout, the world-space varyings, and the
// uniforms of the data modes (colour map, range, lighting, overlays).
//
// GLSL counterpart of the vertex layout:
//   layout (location = 0) in vec3 aPos;      // SurfaceVertex::position (model = identity)
//   layout (location = 1) in vec3 aNormal;   // SurfaceVertex::normal (angle-weighted vertex normal)
//   layout (location = 2) in float aValue;   // SurfaceVertex::value (vertex data; NaN = no data)
//   layout (location = 3) in vec3 aColor;    // SurfaceVertex::colour (per-vertex colours)
#include "baryviz/pipeline/shader.hpp"
#include "baryviz/vis/colormap.hpp"
#include "baryviz/vis/shaders/overlays.hpp"
#include "baryviz/vis/shaders/phong_model.hpp"
#include "baryviz/vis/value_range.hpp"

#include <array>
#include <cmath>
#include <span>

#include <glm/glm.hpp>

namespace baryviz::vis {

struct SurfaceVertex {
    glm::vec3 position{0.0f};
    glm::vec3 normal{0.0f};
    float value = 0.0f;
    glm::vec3 colour{0.0f};
};

// out vec3 world_position; out vec3 world_normal;
struct SurfaceVaryings {
    glm::vec3 world_position;
    glm::vec3 world_normal;
};

inline glm::vec4 clip_position(const glm::mat4& view_projection, const glm::vec3& p) {
    return view_projection * glm::vec4(p, 1.0f);
}

inline bool is_nan(float x) { return x != x; }

// Uniforms of every data mode's fragment shader.
struct DataUniforms {
    const ColorMap* map = nullptr;  // GLSL: the table as a 1D texture or const array
    ValueRange range;
    bool lit = true;
    PhongUniforms phong;
    OverlayUniforms overlay;

    // The colour map applied to a value (NaN: the no-data colour).
    glm::vec3 colour_of(float value) const { return map->map(value, range); }
    // Lighting modulation (lighting.hpp, data_floor) when lit.
    glm::vec3 shade(const glm::vec3& colour, const glm::vec3& p, const glm::vec3& n) const {
        return lit ? colour * data_modulation(phong, p, n) : colour;
    }
};

// The vertex shader of the lighting-free data modes with regions: position and normal through,
// the vertex's value as a per-vertex output for the geometry stage (GLSL: `out float value;`).
struct VertexPayload {
    glm::vec3 colour;  // listing 2's vertex_color (vertex-flat) or listing 5's (curvature colours)
    float value;       // the vertex's data value (NaN = no data)
};
using RegionInputVertex = ShaderVertex<SurfaceVaryings, None, VertexPayload>;

// Output of the region geometry stage (listing 3): the varyings, the corner's barycentric
// coordinate vector `coords`, and the triangle's three wedge values and colours as flat inputs.
struct RegionVaryings {
    glm::vec3 world_position;
    glm::vec3 world_normal;
    glm::vec3 coords;  // (1,0,0), (0,1,0), (0,0,1) at the corners, interpolated
};
struct Wedges {
    std::array<glm::vec3, 3> colour;  // listing 3's wedge_color[3]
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
    std::span<const glm::vec3> per_face;  // empty: take the values from the vertices
    void operator()(const std::array<RegionInputVertex, 3>& gl_in, std::uint32_t primitive_id,
                    Emitter<RegionVertex>& out) const {
        Wedges wedges;
        for (int i = 0; i < 3; ++i) wedges.colour[i] = gl_in[i].flat.colour;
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

// The finishing steps of a region mode's fragment: blend with the neighbouring region's colour
// across the border (antialias), light, then border lines and wireframe.
//   `border_px`   distance to the region border inside the triangle;
//   `edges_are_borders`  corner, halfedge and face data change at triangle edges too.
template <class V>
glm::vec3 finish_region(const Fragment<V>& f, const DataUniforms& u, glm::vec3 colour, const glm::vec3& neighbour,
                        float border_px, bool edges_are_borders) {
    if (u.overlay.antialias) colour = mix3(neighbour, colour, region_weight(border_px));
    colour = u.shade(colour, f.smooth.world_position, f.smooth.world_normal);
    if (u.overlay.borders) {
        float d = border_px;
        if (edges_are_borders) d = std::min(d, triangle_edge_distance(f));
        colour = mix3(colour, u.overlay.border_colour, line_coverage(d, u.overlay.border_width));
    }
    return apply_wireframe(f, u.overlay, colour);
}

}  // namespace baryviz::vis
