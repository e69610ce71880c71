// vis::CurvatureConstantFragmentShader (curvature_constant.hpp), listing 5 with listing 4's
// max diagram: the value of the wedge with the largest coordinate, mapped per fragment.
#include "regions.glsl"

uniform DataUniforms u;
uniform bool per_corner_data;  // corner data: triangle edges are region borders too

in Fragment { REGION_FRAGMENT } f;

out vec4 color;

void main() {
    vec3 coords = f.varyings.coords;
    Wedges wedges = f.flat_varyings;
    int corner = max_diagram_corner(coords);  // listing 4
    int other = runner_up_corner(coords, corner);
    vec3 rgb = color_of(u, wedges.value[corner]);
    vec3 neighbour = color_of(u, wedges.value[other]);
    float border = region_border_distance(coords, corner, other);
    color = vec4(finish_region(u, f.varyings, f.barycentric_noperspective, rgb, neighbour, border, per_corner_data), 1.0);
}
