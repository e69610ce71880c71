#pragma once
// The Phong lighting model of the thesis, §1.3, as the GLSL function every lighting shader calls:
//
//   I = I_e + ρ_a·I_A + Σ_j (ρ_d·cos φ_j + ρ_s·cos^k α_j)·I_j
//
// with, at surface point p with unit normal n, for light j at l_j and the eye at v:
//   cos φ_j = <n, L>,  L = normalize(l_j − p)                 (zero when the light is behind)
//   r_j     = 2n<n, L> − L                                    (reflected light, §1.3)
//   cos α_j = <r_j, V>, V = normalize(v − p)                  (zero when negative)
// The specular term is dropped where cos φ_j ≤ 0 (a light behind the surface casts no highlight).
//
// Two-sided lighting: the normal is turned towards the eye first (GLSL: `if (!gl_FrontFacing)`),
// so open surfaces and meshes wound the wrong way (the horse) are lit on the side we see.
//
// Determinism: only +, −, ×, ÷, comparisons and std::sqrt (correctly rounded by IEEE 754) are
// used; cos^k is k-fold multiplication by squaring, not pow(). So the colours are bit-identical
// across compilers and optimisation levels (with the project's -ffp-contract=off).
#include "baryviz/pipeline/float_lanes.hpp"
#include "baryviz/vis/lighting.hpp"

#include <array>
#include <cmath>
#include <type_traits>
#include <utility>

#include <glm/glm.hpp>

namespace baryviz::vis {

// x^k for an integer k ≥ 0, by squaring (no pow()); T is float or FloatLanes.
template <class T>
T pow_int(T x, int k) {
    T result = 1.0f;
    while (k > 0) {
        if (k & 1) result *= x;
        x *= x;
        k >>= 1;
    }
    return result;
}

// normalize() with std::sqrt; the zero vector stays zero (GLSL would give NaN).
inline glm::vec3 safe_normalize(const glm::vec3& v) {
    const float length_squared = v.x * v.x + v.y * v.y + v.z * v.z;
    if (!(length_squared > 0.0f)) return glm::vec3(0.0f);
    return v / std::sqrt(length_squared);
}
inline LaneVec3 safe_normalize(const LaneVec3& v) {
    const FloatLanes length_squared = v.x * v.x + v.y * v.y + v.z * v.z;
    return select(length_squared > 0.0f, v / lane_sqrt(length_squared), LaneVec3(glm::vec3(0.0f)));
}

inline float dot3(const glm::vec3& a, const glm::vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline FloatLanes dot3(const LaneVec3& a, const LaneVec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// The component type of a vector type: float for glm::vec3, FloatLanes for LaneVec3.
template <class Vec3>
using component_t = std::remove_cvref_t<decltype(std::declval<const Vec3&>().x)>;

// The uniforms of the lighting shaders: material, lights in world space, eye.
struct PhongUniforms {
    glm::vec3 emission{0.0f}, ambient{0.0f}, ambient_intensity{0.0f}, diffuse{0.0f}, specular{0.0f};
    int shininess = 1;
    std::array<WorldLight, kMaxLights> lights{};
    int light_count = 0;
    glm::vec3 eye{0.0f};
    float data_floor = 0.6f;
    float total_intensity = 1.0f;  // Σ_j of the lights' mean intensity, for data_modulation
};

PhongUniforms make_phong_uniforms(const Lighting& lighting, const std::vector<WorldLight>& lights, const glm::vec3& eye);

// n turned to face the eye (two-sided lighting), unit length. Vec3 is glm::vec3 (one fragment or
// vertex) or LaneVec3 (four fragments: fragment_lanes.hpp); each lane computes what the glm::vec3
// instance computes.
template <class Vec3>
Vec3 facing_normal(const PhongUniforms& u, const Vec3& p, const Vec3& normal) {
    using T = component_t<Vec3>;
    const Vec3 n = safe_normalize(normal);
    const mask_t<T> away = dot3(n, uniform3<T>(u.eye) - p) < 0.0f;
    // One fragment: the branch, not select(), which computes −n always and copies both vectors
    // (callgrind, curvature-gouraud on the horse at 1024², 1 thread: +1.4% of the frame).
    if constexpr (std::is_same_v<T, float>) {
        return away ? -n : n;
    } else {
        return select(away, -n, n);
    }
}

// I at p with normal n (thesis §1.3), RGB, not clamped (the framebuffer clamps). A light behind
// the surface (cos φ_j ≤ 0, or NaN) adds nothing: the scalar instance skips it, a lane keeps its
// sum (select), so that lanes where it is in front are not held back.
template <class Vec3>
Vec3 phong_intensity(const PhongUniforms& u, const Vec3& p, const Vec3& normal) {
    using T = component_t<Vec3>;
    const Vec3 n = facing_normal(u, p, normal);
    const Vec3 view = safe_normalize(uniform3<T>(u.eye) - p);
    Vec3 intensity = uniform3<T>(u.emission + u.ambient * u.ambient_intensity);
    for (int j = 0; j < u.light_count; ++j) {
        const Vec3 to_light = safe_normalize(uniform3<T>(u.lights[j].position) - p);
        const T cos_phi = dot3(n, to_light);
        const mask_t<T> in_front = cos_phi > 0.0f;
        if (!any_lane(in_front)) continue;
        const Vec3 reflected = 2.0f * cos_phi * n - to_light;
        const T cos_alpha = lane_max(dot3(reflected, view), T(0.0f));
        const Vec3 term = (uniform3<T>(u.diffuse) * cos_phi + uniform3<T>(u.specular) * pow_int(cos_alpha, u.shininess)) *
                          uniform3<T>(u.lights[j].intensity);
        intensity = select(in_front, intensity + term, intensity);
    }
    return intensity;
}

// The factor a data colour is multiplied by in lit data modes (lighting.hpp, data_floor):
// m = floor + (1 − floor)·Σ_j cos φ_j·|I_j| / Σ_j |I_j|, with |I| the mean of the RGB intensity.
// Vec3: glm::vec3 or LaneVec3, as for phong_intensity (a light behind adds nothing: select).
template <class Vec3>
component_t<Vec3> data_modulation(const PhongUniforms& u, const Vec3& p, const Vec3& normal) {
    using T = component_t<Vec3>;
    const Vec3 n = facing_normal(u, p, normal);
    T diffuse = 0.0f;
    for (int j = 0; j < u.light_count; ++j) {
        const T cos_phi = dot3(n, safe_normalize(uniform3<T>(u.lights[j].position) - p));
        const glm::vec3& i = u.lights[j].intensity;
        diffuse = add_where(cos_phi > 0.0f, diffuse, [&] { return cos_phi * ((i.x + i.y + i.z) / 3.0f); });
    }
    const T d = u.total_intensity > 0.0f ? lane_min(diffuse / u.total_intensity, T(1.0f)) : T(1.0f);
    return u.data_floor + (1.0f - u.data_floor) * d;
}

}  // namespace baryviz::vis
