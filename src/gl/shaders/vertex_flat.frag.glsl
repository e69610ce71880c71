// vis::VertexFlatFragmentShader (vertex_flat.hpp), listing 4: the wedge colour of the largest
// coordinate, the border blend and the overlays (no further lighting: the colour is lit).
#include "regions.glsl"

uniform OverlayUniforms overlay;

in Fragment { REGION_FRAGMENT } f;

out vec4 color;

void main() {
    vec3 coords = f.varyings.coords;
    Wedges wedges = f.flat_varyings;
    int corner = max_diagram_corner(coords);  // listing 4
    vec3 rgb = wedges.color[corner];
    int other = runner_up_corner(coords, corner);
    float border = region_border_distance(coords, corner, other);
    if (overlay.antialias) rgb = mix3(wedges.color[other], rgb, region_weight(border));
    if (overlay.borders) rgb = mix3(rgb, overlay.border_color, line_coverage(border, overlay.border_width));
    color = vec4(apply_wireframe(overlay, f.barycentric_noperspective, rgb), 1.0);
}
