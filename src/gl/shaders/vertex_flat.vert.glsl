// vis::VertexFlatVertexShader = SurfaceVertexShader<VertexFlatPayload> (vertex_flat.hpp),
// listing 2: the Phong colour at the vertex, and its value.
#include "regions.glsl"

out Vertex { REGION_INPUT_VERTEX } vs_out;  // VertexFlatPayload::Output
#include "surface_vertex_shader.glsl"

uniform PhongUniforms phong;

void payload(SurfaceVertex vertex) {
    vs_out.flat_varyings.color = phong_intensity(phong, vertex.position, vertex.normal);  // vertex_color = get_result_color_lighting(...)
    vs_out.flat_varyings.value = vertex.value;
}
