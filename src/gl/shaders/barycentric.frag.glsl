// vis::BarycentricFragmentShader (debug.hpp): RGB = the perspective-correct barycentric coordinates.
in Fragment {
    vec3 barycentric;
    noperspective vec3 barycentric_noperspective;
} f;

out vec4 color;

void main() { color = vec4(f.barycentric, 1.0); }
