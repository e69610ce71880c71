#pragma once
// What the surface modes share: the vertex buffer layout, the world-space varyings, and the
// uniforms of the data modes (colour map, range, lighting, overlays).
//
// GLSL counterpart of the vertex layout:
//   layout (location = 0) in vec3 aPos;      // SurfaceVertex::position (model = identity)
//   layout (location = 1) in vec3 aNormal;   // SurfaceVertex::normal (angle-weighted vertex normal)
//   layout (location = 2) in float aValue;   // SurfaceVertex::value (vertex data; NaN = no data)
//   layout (location = 3) in vec3 aColor;    // SurfaceVertex::color (per-vertex colours)
#include "baryviz/pipeline/shader.hpp"
#include "baryviz/vis/colormap.hpp"
#include "baryviz/vis/shaders/overlays.hpp"
#include "baryviz/vis/shaders/phong_model.hpp"
#include "baryviz/vis/value_range.hpp"

#include <array>
#include <cmath>
#include <concepts>
#include <span>

#include <glm/glm.hpp>

#include <type_traits>
#include <utility>

namespace baryviz::vis {

// Trivial (no default member values), so that a buffer of them can be allocated without being
// written twice (ModeInputs::vertices); value-initialize it (SurfaceVertex{}) for zeros.
struct SurfaceVertex {
    glm::vec3 position;
    glm::vec3 normal;
    float value;
    glm::vec3 color;
};
static_assert(std::is_trivially_default_constructible_v<SurfaceVertex>);

// out vec3 world_position; out vec3 world_normal;
struct SurfaceVaryings {
    glm::vec3 world_position;
    glm::vec3 world_normal;
};

inline glm::vec4 clip_position(const glm::mat4& view_projection, const glm::vec3& p) {
    return view_projection * glm::vec4(p, 1.0f);
}

inline bool is_nan(float x) { return x != x; }

// A smooth block that carries SurfaceVaryings' two members: every surface mode's but gouraud's,
// whose vertex stage hands on only its colour (GLSL: its .vert.glsl defines NO_WORLD_VARYINGS).
template <class Smooth>
concept WorldVaryings = requires(Smooth& s) {
    { s.world_position } -> std::same_as<glm::vec3&>;
    { s.world_normal } -> std::same_as<glm::vec3&>;
};

// The vertex stage of every surface mode (GLSL: surface_vertex_shader.glsl): gl_Position, the
// world position and normal where the mode's smooth varyings have them, then the mode's payload
// fills in the rest of the output (its colour, value, known flag, ...):
//
//   struct MyPayload {                     // its members: the mode's vertex uniforms
//       using Output = ShaderVertex<...>;  // GLSL: the mode's `out Vertex { ... } vs_out;`
//       void operator()(const SurfaceVertex& vertex, Output& o) const;  // GLSL: void payload(SurfaceVertex vertex)
//   };
//   using MyVertexShader = SurfaceVertexShader<MyPayload>;
//
// A payload that also has a four-vertex form, `void operator()(std::span<const SurfaceVertex, 4>,
// std::span<Output, 4>) const` computing in FloatLanes what the one-vertex form computes
// (gouraud's and vertex-flat's Phong at the vertex), makes the shader lane-parallel (shader.hpp,
// vertex_shader_lane_parallel): four vertices per call, the same bits.
template <class Payload>
concept LaneParallelPayload = requires(const Payload& payload, std::span<const SurfaceVertex, kFloatLanes> vertices,
                                       std::span<typename Payload::Output, kFloatLanes> out) { payload(vertices, out); };

// Attribute `member` of four vertices, vertex i in lane i.
inline LaneVec3 vertex_lanes(std::span<const SurfaceVertex, kFloatLanes> vertices, glm::vec3 SurfaceVertex::*member) {
    return LaneVec3::of(vertices[0].*member, vertices[1].*member, vertices[2].*member, vertices[3].*member);
}

template <class Payload>
struct SurfaceVertexShader {
    using Input = SurfaceVertex;
    using Output = typename Payload::Output;
    glm::mat4 view_projection;
    [[no_unique_address]] Payload payload;

    SurfaceVertexShader() = default;
    // MyVertexShader{view_projection, MyPayload's members in their order}.
    template <class... PayloadMembers>
    SurfaceVertexShader(const glm::mat4& vp, PayloadMembers&&... members)
        : view_projection(vp), payload{std::forward<PayloadMembers>(members)...} {}

    Output operator()(const SurfaceVertex& vertex) const {
        Output o;
        o.position = clip_position(view_projection, vertex.position);
        if constexpr (WorldVaryings<typename Output::Smooth>) {
            o.smooth.world_position = vertex.position;
            o.smooth.world_normal = vertex.normal;
        }
        payload(vertex, o);
        return o;
    }

    // Four vertices: gl_Position and the world varyings as above, one vertex at a time (a few
    // operations each), then the payload's lane form (its lighting, the costly part). The first
    // lines are written out again, not shared with the form above through a helper that writes
    // into `o`: that helper cost curvature-constant's one-vertex stage 14.46M instructions
    // against 14.02M (S3-cc, callgrind, one thread).
    static constexpr bool lane_parallel = LaneParallelPayload<Payload>;
    void operator()(std::span<const SurfaceVertex, kFloatLanes> vertices, std::span<Output, kFloatLanes> out) const
        requires LaneParallelPayload<Payload>
    {
        for (int k = 0; k < kFloatLanes; ++k) {
            out[k].position = clip_position(view_projection, vertices[k].position);
            if constexpr (WorldVaryings<typename Output::Smooth>) {
                out[k].smooth.world_position = vertices[k].position;
                out[k].smooth.world_normal = vertices[k].normal;
            }
        }
        payload(vertices, out);
    }
};

// The payload of the modes whose vertex stage hands on the world position and normal only (flat,
// phong; GLSL: surface.vert.glsl).
struct NoPayload {
    using Output = ShaderVertex<SurfaceVaryings>;
    void operator()(const SurfaceVertex&, Output&) const {}
};

// Uniforms of every data mode's fragment shader.
struct DataUniforms {
    const ColorMap* map = nullptr;  // GLSL: the table as a 1D texture or const array
    ValueRange range;
    bool lit = true;
    PhongUniforms phong;
    OverlayUniforms overlay;

    // The colour map applied to a value (NaN: the no-data colour).
    glm::vec3 color_of(float value) const { return map->map(value, range); }
    // The colours of a triangle's three flat values (its wedges) for the corners whose bit is set
    // in `corners` (bit k: corner k), zeros for the others: a quad's lanes pick theirs from these
    // (regions.hpp, wedge_color), each value looked up once rather than once per lane.
    std::array<glm::vec3, 3> corner_colors(const glm::vec3& values, unsigned corners) const {
        std::array<glm::vec3, 3> c{};
        for (int k = 0; k < 3; ++k) {
            if (corners & (1u << k)) c[static_cast<std::size_t>(k)] = color_of(values[k]);
        }
        return c;
    }
    // Lighting modulation (lighting.hpp, data_floor) when lit; Vec3 is glm::vec3 or LaneVec3.
    template <class Vec3>
    Vec3 shade(const Vec3& color, const Vec3& p, const Vec3& n) const {
        return lit ? color * data_modulation(phong, p, n) : color;
    }
};

}  // namespace baryviz::vis
