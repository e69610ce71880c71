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
    vec3 colour = wedges.colour[corner];
    int other = runner_up_corner(coords, corner);
    float border = region_border_distance(coords, corner, other);
    if (overlay.antialias) colour = mix3(wedges.colour[other], colour, region_weight(border));
    if (overlay.borders) colour = mix3(colour, overlay.border_colour, line_coverage(border, overlay.border_width));
    color = vec4(apply_wireframe(overlay, f.barycentric_noperspective, colour), 1.0);
}
