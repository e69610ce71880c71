// vis::CurvatureVertexShader = SurfaceVertexShader<CurvaturePayload> (curvature_constant.hpp),
// listing 5: the vertex's value and its colour from the colour map.
#include "regions.glsl"

out Vertex { REGION_INPUT_VERTEX } vs_out;  // CurvaturePayload::Output
#include "surface_vertex_shader.glsl"

uniform ValueRange range;

void payload(SurfaceVertex vertex) {
    vs_out.flat_varyings.value = vertex.value;
    vs_out.flat_varyings.color = color_map(vertex.value, range);  // listing 5: vertex_color = get_result_color_gc()
}
