#pragma once
// Barycentrics and interpolation of the four pixels of a 2×2 quad at once, for lane-parallel
// shading (fragment_lanes.hpp): interpolation.hpp's formulas, the same IEEE-754 double operations
// in the same order, with four lanes per operation (vector extensions: two SSE2 / NEON
// instructions per four doubles).
//
// Per lane, exactly as barycentrics_from_edges and evaluate compute for one pixel:
//   E_i             the edge value at the pixel centre, in 64-bit integers: the quad's lane 0
//                   value plus the exact steps a·2^bits and b·2^bits (setup.hpp);
//   λ_i = E_i · (1 / 2A),  q_i = λ_i · (1 / w_i),  d = (q_0 + q_1) + q_2,
//   μ_i = q_i · (1 / d) where d > 0, else λ_i;
//   a   = float(a_0 + μ_1 (a_1 − a_0) + μ_2 (a_2 − a_0));  z = clamp(float(z plane at λ), 0, 1).
// Does NOT: test coverage or run any test (tile_raster.hpp does), or skip lanes: all four are
// computed, helpers included.
#include "baryviz/pipeline/bin.hpp"
#include "baryviz/pipeline/float_lanes.hpp"
#include "baryviz/pipeline/fragment_lanes.hpp"

#include <array>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace baryviz::detail {

using DoubleLanes = double __attribute__((vector_size(32)));
using Int64Lanes = std::int64_t __attribute__((vector_size(32)));

// (The 32-byte vectors are passed by reference and returned through parameters: by value they
// would depend on whether AVX is enabled, which GCC warns about, -Wpsabi.)

inline FloatLanes to_float_lanes(const DoubleLanes& d) { return FloatLanes(__builtin_convertvector(d, FloatLanes::Raw)); }

// out = m ? a : b per double lane (a bitwise blend).
inline void select_double(const Int64Lanes& m, const DoubleLanes& a, const DoubleLanes& b, DoubleLanes& out) {
    const Int64Lanes blended = (m & reinterpret_cast<Int64Lanes>(a)) | (~m & reinterpret_cast<Int64Lanes>(b));
    out = reinterpret_cast<DoubleLanes>(blended);
}

// Whether every lane of d is > 0 (false for a NaN lane).
inline bool all_positive(const DoubleLanes& d) {
#if defined(__SSE2__)
    __m128d half[2];
    std::memcpy(half, &d, sizeof(half));
    const __m128d zero = _mm_setzero_pd();
    return (_mm_movemask_pd(_mm_cmpgt_pd(half[0], zero)) & _mm_movemask_pd(_mm_cmpgt_pd(half[1], zero))) == 3;
#else
    return d[0] > 0.0 && d[1] > 0.0 && d[2] > 0.0 && d[3] > 0.0;
#endif
}

// Edge function e at the centres of the quad whose lane 0 is pixel (x, y) (edge_values_at_pixel),
// each lane's 64-bit value converted to double as barycentrics_from_edges converts it (one
// rounding to nearest, exact below 2^53): the conversion, not a sum of converted steps.
inline void quad_edge_values(const EdgeFunction& e, int x, int y, int bits, DoubleLanes& out) {
    const std::int64_t px = std::int64_t{x} << bits, py = std::int64_t{y} << bits;
    const std::int64_t one = std::int64_t{1} << bits;
    const std::int64_t e0 = e.at(px, py), dx = e.a * one, dy = e.b * one;
    out = __builtin_convertvector((Int64Lanes{e0, e0 + dx, e0 + dy, e0 + dx + dy}), DoubleLanes);
}

// The window-space barycentrics λ_i of the quad, and its window depth.
struct QuadScreen {
    std::array<DoubleLanes, 3> lambda;
    FloatLanes z;
};

// (Both functions are always inlined: shade_quad_lanes is their one caller, and GCC's flatten
// left them out of line in shade_quad_avx2, instruction_set.hpp: S2 1,453.9M instructions
// against 1,164.3M inlined, callgrind, one thread.)
template <class V>
[[gnu::always_inline]] inline QuadScreen quad_screen(const SetupTriangle<V>& t, int x, int y) {
    QuadScreen s;
    for (int i = 0; i < 3; ++i) {
        quad_edge_values(t.edges.edge[i], x, y, t.edges.subpixel_bits, s.lambda[i]);
        s.lambda[i] *= t.inv_twice_area;
    }
    // sample_depth: std::clamp(v, 0, 1) is v < 0 ? 0 : (1 < v ? 1 : v).
    const FloatLanes v = to_float_lanes(t.z.base + s.lambda[1] * t.z.delta1 + s.lambda[2] * t.z.delta2);
    s.z = select(v < 0.0f, 0.0f, select(1.0f < v, 1.0f, v));
    return s;
}

// Fills f with the quad's varyings, barycentrics and built-ins; `written` holds the lanes whose
// output is written (covered and passed the early tests), the others are helpers.
template <class V>
[[gnu::always_inline]] inline void interpolate_quad(const SetupTriangle<V>& t, int x, int y, unsigned written, const QuadScreen& s,
                                                    FragmentLanes<V>& f) {
    constexpr std::size_t ns = smooth_count_v<V>;
    constexpr std::size_t nn = float_count_v<typename V::NoPerspective>;
    const std::array<DoubleLanes, 3>& l = s.lambda;
    const std::array<DoubleLanes, 3> q = {l[0] * t.inv_w[0], l[1] * t.inv_w[1], l[2] * t.inv_w[2]};
    const DoubleLanes d = q[0] + q[1] + q[2];
    const DoubleLanes inv_d = 1.0 / d;
    std::array<DoubleLanes, 3> mu;
    for (int i = 0; i < 3; ++i) mu[i] = q[i] * inv_d;
    // The fallback to λ (interpolation.hpp) happens only in helper lanes near w = 0: blended in
    // only then (every lane's blend cost the phong frame 5% of its instructions).
    if (!all_positive(d)) [[unlikely]] {
        const Int64Lanes positive = d > 0.0;
        for (int i = 0; i < 3; ++i) select_double(positive, mu[i], l[i], mu[i]);
    }
    for (std::size_t k = 0; k < ns; ++k) {
        const AttributePlane& p = t.attributes[k];
        f.smooth[k] = to_float_lanes(p.base + mu[1] * p.delta1 + mu[2] * p.delta2);
    }
    for (std::size_t k = 0; k < nn; ++k) {
        const AttributePlane& p = t.attributes[ns + k];
        f.noperspective[k] = to_float_lanes(p.base + l[1] * p.delta1 + l[2] * p.delta2);
    }
    f.flat = t.flat;
    f.barycentric = LaneVec3(to_float_lanes(mu[0]), to_float_lanes(mu[1]), to_float_lanes(mu[2]));
    f.barycentric_noperspective = LaneVec3(to_float_lanes(l[0]), to_float_lanes(l[1]), to_float_lanes(l[2]));
    const float fx = static_cast<float>(x), fx1 = static_cast<float>(x + 1);
    const float fy = static_cast<float>(y), fy1 = static_cast<float>(y + 1);
    f.frag_coord = LaneVec4{FloatLanes::of(fx, fx1, fx, fx1) + 0.5f, FloatLanes::of(fy, fy, fy1, fy1) + 0.5f, s.z,
                            to_float_lanes(d)};
    f.front_facing = t.edges.counter_clockwise;
    f.helper = ~written & 0xFu;
    f.primitive_id = t.primitive_id;
}

}  // namespace baryviz::detail
