// vis::VertexFlatVertexShader (vertex_flat.hpp), listing 2: the Phong colour at the vertex.
#include "regions.glsl"
#include "surface_vertex.glsl"

uniform mat4 view_projection;
uniform PhongUniforms phong;

out Vertex {
    SurfaceVaryings varyings;
    flat VertexPayload flat_varyings;
} vs_out;

void main() {
    gl_Position = clip_position(view_projection, aPos);
    vs_out.varyings.world_position = aPos;
    vs_out.varyings.world_normal = aNormal;
    vs_out.flat_varyings.colour = phong_intensity(phong, aPos, aNormal);  // vertex_color = get_result_color_lighting(...)
    vs_out.flat_varyings.value = aValue;
}
