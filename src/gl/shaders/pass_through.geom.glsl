// The reference pipeline's PassThroughGeometry (include/baryviz/pipeline/shader.hpp) plus its
// built-in fragment inputs. GLSL 3.30 has no built-in barycentric coordinates, so this geometry
// stage stands in for the rasterizer's: it passes each triangle through unchanged and emits
//   barycentric                 = e_i at corner i, `smooth`        (Fragment::barycentric)
//   barycentric_noperspective   = e_i at corner i, `noperspective` (Fragment::barycentric_noperspective)
// and gl_PrimitiveID = gl_PrimitiveIDIn (Fragment::primitive_id). The mode's own varyings are the
// struct named by the define VARYINGS (from "mode_varyings.glsl"), copied unchanged; without
// VARYINGS the mode has none (the debug modes).
#include "mode_varyings.glsl"

layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;

#ifdef VARYINGS
in Vertex { VARYINGS varyings; } gs_in[];
#endif

out Fragment {
#ifdef VARYINGS
    VARYINGS varyings;
#endif
    vec3 barycentric;
    noperspective vec3 barycentric_noperspective;
} gs_out;

void main() {
    for (int i = 0; i < 3; ++i) {
        gl_Position = gl_in[i].gl_Position;
#ifdef VARYINGS
        gs_out.varyings = gs_in[i].varyings;
#endif
        vec3 corner = vec3(i == 0 ? 1.0 : 0.0, i == 1 ? 1.0 : 0.0, i == 2 ? 1.0 : 0.0);
        gs_out.barycentric = corner;
        gs_out.barycentric_noperspective = corner;
        gl_PrimitiveID = gl_PrimitiveIDIn;
        EmitVertex();
    }
    EndPrimitive();
}
