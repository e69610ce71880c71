// The Phong lighting model of the thesis, section 1.3: the GLSL twin of
// include/baryviz/vis/shaders/phong_model.hpp, function for function and in the same operation
// order (see that header for the model and the two-sided lighting rule).
//
//   I = I_e + rho_a*I_A + sum_j (rho_d*cos(phi_j) + rho_s*cos(alpha_j)^k) * I_j
//
// cos^k is pow_int (multiplication by squaring), not pow(): pow() is exp2(k*log2(x)) on most
// GPUs and would differ from the reference in the last bits and at x = 0.

const int kMaxLights = 4;  // vis::kMaxLights

// vis::WorldLight
struct WorldLight {
    vec3 position;   // world space
    vec3 intensity;  // I_j, RGB
};

// vis::PhongUniforms
struct PhongUniforms {
    vec3 emission;
    vec3 ambient;
    vec3 ambient_intensity;
    vec3 diffuse;
    vec3 specular;
    int shininess;
    WorldLight lights[kMaxLights];
    int light_count;
    vec3 eye;
    float data_floor;
    float total_intensity;
};

// x^k for an integer k >= 0, by squaring.
float pow_int(float x, int k) {
    float result = 1.0;
    while (k > 0) {
        if ((k & 1) != 0) result *= x;
        x *= x;
        k >>= 1;
    }
    return result;
}

// normalize() with sqrt; the zero vector stays zero (GLSL's normalize would give NaN).
vec3 safe_normalize(vec3 v) {
    float length_squared = v.x * v.x + v.y * v.y + v.z * v.z;
    if (!(length_squared > 0.0)) return vec3(0.0);
    return v / sqrt(length_squared);
}

float dot3(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// n turned to face the eye (two-sided lighting), unit length.
vec3 facing_normal(PhongUniforms u, vec3 p, vec3 normal) {
    vec3 n = safe_normalize(normal);
    return dot3(n, u.eye - p) < 0.0 ? -n : n;
}

// I at p with normal n, RGB, not clamped (the framebuffer clamps).
vec3 phong_intensity(PhongUniforms u, vec3 p, vec3 normal) {
    vec3 n = facing_normal(u, p, normal);
    vec3 view = safe_normalize(u.eye - p);
    vec3 intensity = u.emission + u.ambient * u.ambient_intensity;
    for (int j = 0; j < u.light_count; ++j) {
        vec3 to_light = safe_normalize(u.lights[j].position - p);
        float cos_phi = dot3(n, to_light);
        if (!(cos_phi > 0.0)) continue;
        vec3 reflected = 2.0 * cos_phi * n - to_light;
        float cos_alpha = max(dot3(reflected, view), 0.0);
        intensity += (u.diffuse * cos_phi + u.specular * pow_int(cos_alpha, u.shininess)) * u.lights[j].intensity;
    }
    return intensity;
}

// The factor a data colour is multiplied by in lit data modes:
// m = floor + (1 - floor) * sum_j cos(phi_j)*|I_j| / sum_j |I_j|.
float data_modulation(PhongUniforms u, vec3 p, vec3 normal) {
    vec3 n = facing_normal(u, p, normal);
    float diffuse = 0.0;
    for (int j = 0; j < u.light_count; ++j) {
        float cos_phi = dot3(n, safe_normalize(u.lights[j].position - p));
        vec3 i = u.lights[j].intensity;
        if (cos_phi > 0.0) diffuse += cos_phi * ((i.x + i.y + i.z) / 3.0);
    }
    float d = u.total_intensity > 0.0 ? min(diffuse / u.total_intensity, 1.0) : 1.0;
    return u.data_floor + (1.0 - u.data_floor) * d;
}
