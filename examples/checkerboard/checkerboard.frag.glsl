#version 450 core
// The GLSL twin of checkerboard::FragmentShader (checkerboard.hpp).
in Varyings {
    vec3 object_position;
    vec3 normal;
} v;

uniform vec3 eye;
uniform float squares_per_unit;
uniform float line_width_pixels;

layout(location = 0) out vec4 color;

void main() {
    vec3 p = v.object_position;
    vec3 cell = floor(p * squares_per_unit);
    int parity = (int(cell.x) + int(cell.y) + int(cell.z)) & 1;
    vec3 base = parity == 1 ? vec3(0.92, 0.86, 0.74) : vec3(0.18, 0.32, 0.52);

    vec3 n = normalize(v.normal);
    vec3 view = normalize(eye - p);
    float facing = abs(dot(n, view));
    float rim = (1.0 - facing) * (1.0 - facing);
    vec3 lit = base * (0.3 + 0.7 * facing) + rim * vec3(0.45, 0.55, 0.8);

    float y_per_pixel = fwidth(p.y);
    float distance_pixels = abs(p.y) / max(y_per_pixel, 1e-6);
    float line = clamp(0.5 * line_width_pixels + 0.5 - distance_pixels, 0.0, 1.0);

    color = vec4(mix(lit, vec3(0.05, 0.05, 0.08), line), 1.0);
}
