// vis::WedgeGeometryShader (regions.hpp), listing 3: emits the triangle unchanged with
// coords = e_i at corner i and the three wedges as flat outputs. The wedge values come from the
// vertices or, with has_per_face, from a buffer of three values per face fetched by
// gl_PrimitiveIDIn (corner data, the edges opposite the corners, the face's halfedges, or the
// face's value three times). Also emits the built-in barycentrics (see pass_through.geom.glsl).
#include "regions.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

uniform bool has_per_face;      // WedgeGeometryShader::per_face is not empty
uniform samplerBuffer per_face;  // RGBA32F, texel f = the three values of face f (alpha unused)

in Vertex { REGION_INPUT_VERTEX } gs_in[];

out Fragment { REGION_FRAGMENT } gs_out;

void main() {
    Wedges wedges;
    for (int i = 0; i < 3; ++i) wedges.color[i] = gs_in[i].flat_varyings.color;
    if (has_per_face) {
        wedges.value = texelFetch(per_face, gl_PrimitiveIDIn).xyz;
    } else {
        wedges.value = vec3(gs_in[0].flat_varyings.value, gs_in[1].flat_varyings.value, gs_in[2].flat_varyings.value);
    }
    for (int i = 0; i < 3; ++i) {
        gl_Position = gl_in[i].gl_Position;
        vec3 corner = vec3(i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0);
        gs_out.varyings.world_position = gs_in[i].varyings.world_position;
        gs_out.varyings.world_normal = gs_in[i].varyings.world_normal;
        gs_out.varyings.coords = corner;
        gs_out.flat_varyings = wedges;
        gs_out.barycentric = corner;
        gs_out.barycentric_noperspective = corner;
        gl_PrimitiveID = gl_PrimitiveIDIn;
        EmitVertex();
    }
    EndPrimitive();
}
