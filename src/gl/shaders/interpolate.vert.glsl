// vis::InterpolateVertexShader (interpolate.hpp); also curvature-gouraud's.
#include "interpolate.glsl"
#include "surface_vertex.glsl"

uniform mat4 view_projection;
uniform int source;
uniform ValueRange range;  // for the colour route

out Vertex { InterpolateVaryings varyings; } vs_out;

void main() {
    gl_Position = clip_position(view_projection, aPos);
    InterpolateVaryings o;
    o.world_position = aPos;
    o.world_normal = aNormal;
    bool known = !is_nan(aValue);
    o.known_value = known ? aValue : 0.0;
    o.known = known ? 1.0 : 0.0;
    if (source == kSourceVertexColour) {
        o.colour = colour_map(aValue, range);  // listing 5: vertex_color = get_result_color_gc()
    } else {
        o.colour = aColor;
    }
    vs_out.varyings = o;
}
