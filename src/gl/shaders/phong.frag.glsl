// vis::PhongFragmentShader (phong.hpp): the full Phong model per fragment, plus the wireframe.
#include "surface.glsl"

uniform PhongUniforms phong;
uniform OverlayUniforms overlay;

in Fragment {
    SurfaceVaryings varyings;
    vec3 barycentric;
    noperspective vec3 barycentric_noperspective;
} f;

out vec4 color;

void main() {
    vec3 rgb = phong_intensity(phong, f.varyings.world_position, f.varyings.world_normal);
    color = vec4(apply_wireframe(overlay, f.barycentric_noperspective, rgb), 1.0);
}
