// vis::EdgeLinearFragmentShader (edge_linear.hpp): edge data interpolated through the edge
// midpoints, mapped per fragment, lit, with isolines and the wireframe.
#include "edge_linear.glsl"

uniform DataUniforms u;

in Fragment { REGION_FRAGMENT } f;

out vec4 color;

void main() {
    float value = crouzeix_raviart(f.flat_varyings.value, f.varyings.coords);
    vec3 colour = shade(u, colour_of(u, value), f.varyings.world_position, f.varyings.world_normal);
    float iso = isoline_coverage(u.overlay, value);
    colour = mix3(colour, u.overlay.isoline_colour, iso * u.overlay.isoline_opacity);
    color = vec4(apply_wireframe(u.overlay, f.barycentric_noperspective, colour), 1.0);
}
