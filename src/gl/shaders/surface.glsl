// What the surface modes share: the world-space varyings and the uniforms of the data modes --
// the GLSL twin of include/baryviz/vis/shaders/surface.hpp. The vertex layout is in
// surface_vertex.glsl (vertex shaders only), the region modes' parts in regions.glsl.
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
vec3 color_of(DataUniforms u, float value) { return color_map(value, u.range); }

// Lighting modulation when lit.
vec3 shade(DataUniforms u, vec3 color, vec3 p, vec3 n) { return u.lit ? color * data_modulation(u.phong, p, n) : color; }
