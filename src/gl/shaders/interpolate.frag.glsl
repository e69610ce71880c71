// vis::InterpolateFragmentShader (interpolate.hpp); also curvature-gouraud's.
#include "interpolate.glsl"

uniform DataUniforms u;
uniform int source;

in Fragment {
    InterpolateVaryings varyings;
    vec3 barycentric;
    noperspective vec3 barycentric_noperspective;
} f;

out vec4 color;

void main() {
    float value = interpolated_value(f.varyings);
    vec3 colour = source == kSourceValue ? colour_of(u, value) : f.varyings.colour;
    colour = shade(u, colour, f.varyings.world_position, f.varyings.world_normal);
    if (source != kSourceBufferColour) {
        float iso = isoline_coverage(u.overlay, value);
        colour = mix3(colour, u.overlay.isoline_colour, iso * u.overlay.isoline_opacity);
    }
    color = vec4(apply_wireframe(u.overlay, f.barycentric_noperspective, colour), 1.0);
}
