// vis::EdgeRegionsFragmentShader (edge_regions.hpp): the value of the edge opposite the smallest
// coordinate, mapped per fragment, then the region finish.
#include "regions.glsl"

uniform DataUniforms u;
uniform bool per_halfedge_data;  // halfedge data: triangle edges are region borders too

in Fragment { REGION_FRAGMENT } f;

out vec4 color;

void main() {
    vec3 coords = f.varyings.coords;
    Wedges wedges = f.flat_varyings;
    int side = min_coordinate_corner(coords);
    int other = second_smallest_corner(coords, side);
    vec3 rgb = color_of(u, wedges.value[side]);
    vec3 neighbour = color_of(u, wedges.value[other]);
    // The border is where the two smallest coordinates are equal.
    float border = region_border_distance(coords, other, side);
    color = vec4(finish_region(u, f.varyings, f.barycentric_noperspective, rgb, neighbour, border, per_halfedge_data), 1.0);
}
