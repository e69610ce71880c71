// vis::FaceFlatFragmentShader (face_flat.hpp): the face's value, mapped, lit with the interpolated
// normal, with borders (the triangle edges) and the wireframe.
#include "regions.glsl"

uniform DataUniforms u;

in Fragment { REGION_FRAGMENT } f;

out vec4 color;

void main() {
    vec3 colour = shade(u, colour_of(u, f.flat_varyings.value[0]), f.varyings.world_position, f.varyings.world_normal);
    if (u.overlay.borders) {
        colour = mix3(colour, u.overlay.border_colour,
                      line_coverage(triangle_edge_distance(f.barycentric_noperspective), u.overlay.border_width));
    }
    color = vec4(apply_wireframe(u.overlay, f.barycentric_noperspective, colour), 1.0);
}
