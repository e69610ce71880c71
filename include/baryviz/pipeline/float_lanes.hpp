#pragma once
// Four float lanes, one per fragment of a 2×2 quad: the value type of lane-parallel fragment
// shading (shader.hpp, "Lane-parallel shading"; tile_raster.hpp, shade_quad_lanes).
//
// Does:
//   * FloatLanes: +, −, ×, ÷, unary −, comparisons (giving a LaneMask), select, sqrt, abs, and
//     min / max with std::min / std::max's exact semantics, each lane's result the IEEE-754
//     single-precision operation of that lane alone. Written with the GCC / Clang vector
//     extensions, which compile to SSE2 on x86-64 and to NEON on aarch64; the square root is the
//     correctly rounded instruction (sqrtps, fsqrt.4s). So a shader written once over T -- float
//     or FloatLanes -- computes in each lane the very bits its scalar instantiation computes.
//   * LaneVec3 / LaneVec4: a GLM-like vector of FloatLanes, with the component-wise operations in
//     GLM's order (v * s is (v.x * s, v.y * s, v.z * s)).
//   * lanes_t / vec3_t: float and glm::vec3 for a scalar shader, FloatLanes and LaneVec3 for a
//     lane shader, so one template serves both (vis/shaders/phong_model.hpp).
// Does NOT:
//   * contract a·b + c into an FMA (-ffp-contract=off covers vector code; CMakeLists.txt), use an
//     approximate reciprocal or square root (rcpps, rsqrtps), or reassociate;
//   * short-circuit: a lane computation evaluates both sides of a select, so it must not rely on a
//     branch to avoid a division by zero or a NaN -- a masked-off lane's value is discarded, never
//     trapped on (the project never enables floating-point traps).
//
// Limits: the select of two values keeps each lane's bits exactly (a bitwise blend), so −0.0 and
// NaN payloads survive it as they survive a scalar `?:`.
#include <cmath>
#include <cstdint>
#include <type_traits>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#if defined(__SSE2__)
#include <emmintrin.h>
#elif defined(__ARM_NEON) && defined(__aarch64__)
#include <arm_neon.h>
#endif

namespace baryviz {

inline constexpr int kFloatLanes = 4;

// One boolean per lane: all ones (true) or all zeros (false) in each 32-bit lane.
struct LaneMask {
    using Raw = std::int32_t __attribute__((vector_size(16)));
    Raw v;

    // Bit i set when lane i is true.
    unsigned bits() const {
#if defined(__SSE2__)
        return static_cast<unsigned>(_mm_movemask_ps(reinterpret_cast<__m128>(v)));
#else
        return (v[0] ? 1u : 0u) | (v[1] ? 2u : 0u) | (v[2] ? 4u : 0u) | (v[3] ? 8u : 0u);
#endif
    }
    friend LaneMask operator&(LaneMask a, LaneMask b) { return {a.v & b.v}; }
    friend LaneMask operator|(LaneMask a, LaneMask b) { return {a.v | b.v}; }
    friend LaneMask operator!(LaneMask a) { return {~a.v}; }
};

struct FloatLanes {
    using Raw = float __attribute__((vector_size(16)));
    Raw v;

    FloatLanes() = default;
    // A uniform in a lane expression: the same value in every lane (as GLSL mixes them).
    FloatLanes(float s) : v{s, s, s, s} {}
    explicit FloatLanes(Raw r) : v(r) {}
    static FloatLanes of(float l0, float l1, float l2, float l3) { return FloatLanes(Raw{l0, l1, l2, l3}); }

    float operator[](int lane) const { return v[lane]; }

    friend FloatLanes operator+(FloatLanes a, FloatLanes b) { return FloatLanes(a.v + b.v); }
    friend FloatLanes operator-(FloatLanes a, FloatLanes b) { return FloatLanes(a.v - b.v); }
    friend FloatLanes operator*(FloatLanes a, FloatLanes b) { return FloatLanes(a.v * b.v); }
    friend FloatLanes operator/(FloatLanes a, FloatLanes b) { return FloatLanes(a.v / b.v); }
    friend FloatLanes operator-(FloatLanes a) { return FloatLanes(-a.v); }
    FloatLanes& operator+=(FloatLanes b) { v += b.v; return *this; }
    FloatLanes& operator-=(FloatLanes b) { v -= b.v; return *this; }
    FloatLanes& operator*=(FloatLanes b) { v *= b.v; return *this; }

    friend LaneMask operator<(FloatLanes a, FloatLanes b) { return {a.v < b.v}; }
    friend LaneMask operator>(FloatLanes a, FloatLanes b) { return {a.v > b.v}; }
    friend LaneMask operator<=(FloatLanes a, FloatLanes b) { return {a.v <= b.v}; }
    friend LaneMask operator>=(FloatLanes a, FloatLanes b) { return {a.v >= b.v}; }
    friend LaneMask operator==(FloatLanes a, FloatLanes b) { return {a.v == b.v}; }
    friend LaneMask operator!=(FloatLanes a, FloatLanes b) { return {a.v != b.v}; }
};

// --- The scalar and lane forms of the same operation --------------------------------------------
// `m ? a : b` per lane.
inline float select(bool m, float a, float b) { return m ? a : b; }
inline FloatLanes select(LaneMask m, FloatLanes a, FloatLanes b) {
    using Bits = LaneMask::Raw;
    const Bits blended = (m.v & reinterpret_cast<Bits>(a.v)) | (~m.v & reinterpret_cast<Bits>(b.v));
    return FloatLanes(reinterpret_cast<FloatLanes::Raw>(blended));
}

// The correctly rounded square root (IEEE 754 §5.4.1).
inline float lane_sqrt(float x) { return std::sqrt(x); }
inline FloatLanes lane_sqrt(FloatLanes x) {
#if defined(__SSE2__)
    return FloatLanes(reinterpret_cast<FloatLanes::Raw>(_mm_sqrt_ps(reinterpret_cast<__m128>(x.v))));
#elif defined(__ARM_NEON) && defined(__aarch64__)
    return FloatLanes(reinterpret_cast<FloatLanes::Raw>(vsqrtq_f32(reinterpret_cast<float32x4_t>(x.v))));
#else
    return FloatLanes::of(std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3]));
#endif
}

// std::fabs: the sign bit cleared.
inline float lane_abs(float x) { return std::fabs(x); }
inline FloatLanes lane_abs(FloatLanes x) {
    using Bits = LaneMask::Raw;
    const Bits magnitude = reinterpret_cast<Bits>(x.v) & Bits{0x7fffffff, 0x7fffffff, 0x7fffffff, 0x7fffffff};
    return FloatLanes(reinterpret_cast<FloatLanes::Raw>(magnitude));
}

// std::min(a, b) is (b < a) ? b : a; std::max(a, b) is (a < b) ? b : a (a NaN `a` is kept).
inline float lane_min(float a, float b) { return (b < a) ? b : a; }
inline FloatLanes lane_min(FloatLanes a, FloatLanes b) { return select(b < a, b, a); }
inline float lane_max(float a, float b) { return (a < b) ? b : a; }
inline FloatLanes lane_max(FloatLanes a, FloatLanes b) { return select(a < b, b, a); }

// sum + term() where m, else sum: for one value a branch (term() runs only when it is taken, as
// in the scalar code it mirrors), for lanes a select of the sum computed in every lane.
template <class Term>
float add_where(bool m, float sum, Term&& term) {
    return m ? sum + term() : sum;
}
template <class Term>
FloatLanes add_where(LaneMask m, FloatLanes sum, Term&& term) {
    return select(m, sum + term(), sum);
}

// Whether any lane is true.
inline bool any_lane(bool m) { return m; }
inline bool any_lane(LaneMask m) { return m.bits() != 0; }

// --- Vectors of lanes ----------------------------------------------------------------------------
struct LaneVec3 {
    FloatLanes x, y, z;

    LaneVec3() = default;
    LaneVec3(FloatLanes x_, FloatLanes y_, FloatLanes z_) : x(x_), y(y_), z(z_) {}
    // A uniform vector in every lane.
    explicit LaneVec3(const glm::vec3& u) : x(u.x), y(u.y), z(u.z) {}
    // Vector v_i in lane i (four vertices' attributes gathered, shader.hpp's lane vertex form).
    static LaneVec3 of(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2, const glm::vec3& v3) {
        return {FloatLanes::of(v0.x, v1.x, v2.x, v3.x), FloatLanes::of(v0.y, v1.y, v2.y, v3.y),
                FloatLanes::of(v0.z, v1.z, v2.z, v3.z)};
    }
    // Lane `i` as a glm::vec3.
    glm::vec3 lane(int i) const { return glm::vec3(x[i], y[i], z[i]); }

    friend LaneVec3 operator+(const LaneVec3& a, const LaneVec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
    friend LaneVec3 operator-(const LaneVec3& a, const LaneVec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
    friend LaneVec3 operator*(const LaneVec3& a, const LaneVec3& b) { return {a.x * b.x, a.y * b.y, a.z * b.z}; }
    friend LaneVec3 operator*(const LaneVec3& a, FloatLanes s) { return {a.x * s, a.y * s, a.z * s}; }
    friend LaneVec3 operator*(FloatLanes s, const LaneVec3& a) { return {s * a.x, s * a.y, s * a.z}; }
    friend LaneVec3 operator/(const LaneVec3& a, FloatLanes s) { return {a.x / s, a.y / s, a.z / s}; }
    friend LaneVec3 operator-(const LaneVec3& a) { return {-a.x, -a.y, -a.z}; }
    LaneVec3& operator+=(const LaneVec3& b) { x += b.x; y += b.y; z += b.z; return *this; }
};

inline LaneVec3 select(LaneMask m, const LaneVec3& a, const LaneVec3& b) {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}
inline glm::vec3 select(bool m, const glm::vec3& a, const glm::vec3& b) { return m ? a : b; }

struct LaneVec4 {
    FloatLanes x, y, z, w;

    // Lane `lane` as a glm::vec4.
    glm::vec4 lane(int i) const { return glm::vec4(x[i], y[i], z[i], w[i]); }
};

// The lane types of a shader computing in T: float (one fragment) or FloatLanes (four).
template <class T>
struct lane_types;
template <>
struct lane_types<float> {
    using vec3 = glm::vec3;
    using mask = bool;
};
template <>
struct lane_types<FloatLanes> {
    using vec3 = LaneVec3;
    using mask = LaneMask;
};
template <class T>
using vec3_t = typename lane_types<T>::vec3;
template <class T>
using mask_t = typename lane_types<T>::mask;

// A uniform vector in T's vector type.
template <class T>
vec3_t<T> uniform3(const glm::vec3& u) {
    if constexpr (std::is_same_v<T, float>) {
        return u;
    } else {
        return LaneVec3(u);
    }
}

}  // namespace baryviz
