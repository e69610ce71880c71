#pragma once
// Barycentric coordinates and attribute interpolation at one sample.
//
// From the three exact edge values E_i at a pixel centre (setup.hpp):
//   window-space       λ_i = E_i / (E_0 + E_1 + E_2)                 (GLSL `noperspective`)
//   perspective-correct μ_i = (λ_i / w_i) / Σ_j (λ_j / w_j)          (GLSL `smooth`)
// evaluated in double as E_i · (1 / 2A), with 1 / 2A computed once per triangle, and
// q_i · (1 / Σ q_j): within an ulp or two of the exact quotients, and the same on every
// platform (every step is one IEEE-754 operation in a fixed order).
// (Heckbert & Moreton, "Interpolation for polygon texture mapping and shading", 1991.)
// When Σ λ_j / w_j is not positive -- only possible for helper lanes extrapolated outside a
// triangle that almost touches w = 0 -- μ falls back to λ, so no NaN can appear.
//
// Attributes use the base-plus-delta form a = a_0 + μ_1 (a_1 − a_0) + μ_2 (a_2 − a_0), in
// double, rounded once to float: a constant attribute comes out exactly constant, which the
// weighted sum Σ μ_i a_i does not guarantee (see NOTES.md, "Known traps").
#include <array>
#include <cstddef>
#include <cstdint>

namespace baryviz {

struct SampleBarycentrics {
    std::array<double, 3> screen;       // λ
    std::array<double, 3> perspective;  // μ
    double inv_w;                       // Σ λ_i / w_i: 1/w at the sample (gl_FragCoord.w)
};

inline SampleBarycentrics barycentrics_from_edges(const std::array<std::int64_t, 3>& e, double inv_twice_area,
                                                  const std::array<double, 3>& inv_w) {
    SampleBarycentrics b;
    for (int i = 0; i < 3; ++i) b.screen[i] = static_cast<double>(e[i]) * inv_twice_area;
    const std::array<double, 3> q = {b.screen[0] * inv_w[0], b.screen[1] * inv_w[1], b.screen[2] * inv_w[2]};
    const double d = q[0] + q[1] + q[2];
    b.inv_w = d;
    if (d > 0.0) {
        const double inv_d = 1.0 / d;
        for (int i = 0; i < 3; ++i) b.perspective[i] = q[i] * inv_d;
    } else {
        b.perspective = b.screen;
    }
    return b;
}

// One attribute over a triangle in base-plus-delta form: a_0 and the differences a_1 − a_0,
// a_2 − a_0, in double. Setup computes them once per triangle; every sample then evaluates
// the same expression, operation for operation, as interpolate_base_plus_delta.
struct AttributePlane {
    double base, delta1, delta2;
};

inline AttributePlane attribute_plane(float a0, float a1, float a2) {
    const double base = a0;
    return {base, static_cast<double>(a1) - base, static_cast<double>(a2) - base};
}

// base + w_1·delta1 + w_2·delta2, left to right, rounded once to float.
inline float evaluate(const AttributePlane& p, double w1, double w2) {
    return static_cast<float>(p.base + w1 * p.delta1 + w2 * p.delta2);
}

// a_0 + w_1 (a_1 − a_0) + w_2 (a_2 − a_0), in double, rounded to float.
inline float interpolate_base_plus_delta(float a0, float a1, float a2, double w1, double w2) {
    return evaluate(attribute_plane(a0, a1, a2), w1, w2);
}

// out[k] = planes[first + k] at (w1, w2), for k < count.
template <std::size_t N>
void interpolate_attributes(const std::array<AttributePlane, N>& planes, double w1, double w2, float* out,
                            std::size_t first, std::size_t count) {
    for (std::size_t k = 0; k < count; ++k) out[k] = evaluate(planes[first + k], w1, w2);
}

}  // namespace baryviz
