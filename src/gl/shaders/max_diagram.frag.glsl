// vis::MaxDiagramFragmentShader (max_diagram.hpp): listing 1's colour of the largest coordinate,
// then the shared region finish.
#include "max_diagram.glsl"

uniform DataUniforms u;

in Fragment { REGION_FRAGMENT } f;

out vec4 color;

void main() {
    vec3 coords = f.varyings.coords;
    int corner = listing1_corner(coords);
    int other = runner_up_corner(coords, corner);
    float border = region_border_distance(coords, corner, other);
    vec3 rgb = finish_region(u, f.varyings, f.barycentric_noperspective, max_diagram_color(corner),
                              max_diagram_color(other), border, true);
    color = vec4(rgb, 1.0);
}
