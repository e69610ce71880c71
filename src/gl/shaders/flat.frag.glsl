// vis::FlatFragmentShader (flat.hpp): the triangle's colour, plus the wireframe.
#include "flat.glsl"

uniform OverlayUniforms overlay;

in Fragment {
    SurfaceVaryings varyings;
    flat FlatColor flat_varyings;
    vec3 barycentric;
    noperspective vec3 barycentric_noperspective;
} f;

out vec4 color;

void main() { color = vec4(apply_wireframe(overlay, f.barycentric_noperspective, f.flat_varyings.color), 1.0); }
