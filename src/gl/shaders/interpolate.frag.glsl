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
    vec3 rgb = source == kSourceValue ? color_of(u, value) : f.varyings.color;
    rgb = shade(u, rgb, f.varyings.world_position, f.varyings.world_normal);
    if (source != kSourceBufferColor) {
        float iso = isoline_coverage(u.overlay, value);
        rgb = mix3(rgb, u.overlay.isoline_color, iso * u.overlay.isoline_opacity);
    }
    color = vec4(apply_wireframe(u.overlay, f.barycentric_noperspective, rgb), 1.0);
}
