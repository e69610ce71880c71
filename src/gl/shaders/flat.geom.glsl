// vis::FlatGeometryShader (flat.hpp): the face normal (p2 - p1) x (p3 - p1) and the Phong colour
// at the centroid, once per triangle, as a flat output (plus the built-in barycentrics, see
// pass_through.geom.glsl).
#include "flat.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

uniform PhongUniforms phong;

in Vertex { SurfaceVaryings varyings; } gs_in[];

out Fragment {
    SurfaceVaryings varyings;
    flat FlatColor flat_varyings;
    vec3 barycentric;
    noperspective vec3 barycentric_noperspective;
} gs_out;

void main() {
    vec3 p1 = gs_in[0].varyings.world_position;
    vec3 p2 = gs_in[1].varyings.world_position;
    vec3 p3 = gs_in[2].varyings.world_position;
    vec3 normal = cross(p2 - p1, p3 - p1);  // normalised by phong_intensity
    vec3 centre = (p1 + p2 + p3) / 3.0;  // the C++ `centroid` (a GLSL keyword)
    FlatColor color = FlatColor(phong_intensity(phong, centre, normal));
    for (int i = 0; i < 3; ++i) {
        gl_Position = gl_in[i].gl_Position;
        gs_out.varyings = gs_in[i].varyings;
        gs_out.flat_varyings = color;
        vec3 corner = vec3(i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0);
        gs_out.barycentric = corner;
        gs_out.barycentric_noperspective = corner;
        gl_PrimitiveID = gl_PrimitiveIDIn;
        EmitVertex();
    }
    EndPrimitive();
}
