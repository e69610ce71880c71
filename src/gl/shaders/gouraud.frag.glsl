// vis::GouraudFragmentShader (gouraud.hpp): the interpolated colour, plus the wireframe.
#include "gouraud.glsl"

uniform OverlayUniforms overlay;

in Fragment {
    GouraudVaryings varyings;
    vec3 barycentric;
    noperspective vec3 barycentric_noperspective;
} f;

out vec4 color;

void main() { color = vec4(apply_wireframe(overlay, f.barycentric_noperspective, f.varyings.color), 1.0); }
