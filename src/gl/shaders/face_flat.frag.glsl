// vis::FaceFlatFragmentShader (face_flat.hpp): the face's value, mapped, lit with the interpolated
// normal, with borders (the triangle edges) and the wireframe.
#include "regions.glsl"

uniform DataUniforms u;

in Fragment { REGION_FRAGMENT } f;

out vec4 color;

void main() {
    vec3 rgb = shade(u, color_of(u, f.flat_varyings.value[0]), f.varyings.world_position, f.varyings.world_normal);
    if (u.overlay.borders) {
        rgb = mix3(rgb, u.overlay.border_color,
                   line_coverage(triangle_edge_distance(f.barycentric_noperspective), u.overlay.border_width));
    }
    color = vec4(apply_wireframe(u.overlay, f.barycentric_noperspective, rgb), 1.0);
}
