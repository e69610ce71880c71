// Mode `max-diagram` (thesis 3.1, listing 1): include/baryviz/vis/shaders/max_diagram.hpp.
#include "regions.glsl"

// Listing 1's three colours, indexed by corner: blue, green, red.
vec3 max_diagram_color(int corner) {
    const vec3 blue = vec3(0.0, 0.0, 1.0), green = vec3(0.0, 1.0, 0.0), red = vec3(1.0, 0.0, 0.0);
    return corner == 0 ? blue : corner == 1 ? green : red;
}

// Listing 1 literally.
int listing1_corner(vec3 coords) {
    if (coords.x > coords.y && coords.x > coords.z) return 0;  // blue
    if (coords.y > coords.x && coords.y > coords.z) return 1;  // green
    return 2;                                                   // red
}
