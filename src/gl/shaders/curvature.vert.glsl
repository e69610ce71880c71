// vis::CurvatureVertexShader (curvature_constant.hpp), listing 5: the vertex's value and its
// colour from the colour map.
#include "regions.glsl"
#include "surface_vertex.glsl"

uniform mat4 view_projection;
uniform ValueRange range;

out Vertex {
    SurfaceVaryings varyings;
    flat VertexPayload flat_varyings;
} vs_out;

void main() {
    gl_Position = clip_position(view_projection, aPos);
    vs_out.varyings.world_position = aPos;
    vs_out.varyings.world_normal = aNormal;
    vs_out.flat_varyings.value = aValue;
    vs_out.flat_varyings.colour = colour_map(aValue, range);  // listing 5: vertex_color = get_result_color_gc()
}
