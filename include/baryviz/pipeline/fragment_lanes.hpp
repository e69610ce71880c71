#pragma once
// Lane-parallel fragment shading: a fragment shader that runs on the four fragments of a 2×2 quad
// at once, one SIMD lane each (float_lanes.hpp), giving the same bits as running it four times.
//
// A shader opts in with a trait and a second operator() over FragmentLanes, beside the scalar one
// it must keep (GLSL's shader, one fragment; the pipeline runs it wherever the lane path does not
// apply, and RenderState::lane_shading = false runs it everywhere):
//
//   struct MyFragmentShader {
//       static constexpr bool lane_parallel = true;
//       FragmentResult operator()(const Fragment<V>& in, glm::vec4& color) const;  // one fragment
//       unsigned operator()(const FragmentLanes<V>& in, LaneVec4& color) const;    // bit i: lane i kept
//   };
//
// Write the body once, as a template over the fragment type, and call it from both (the project's
// own shaders do: vis/shaders/phong.hpp). In it, read the varyings with smooth_varying(f,
// &Smooth::member) and noperspective_varying, which give a glm type for a Fragment and the lane
// type for a FragmentLanes (float -> FloatLanes, glm::vec3 -> LaneVec3); take derivatives with
// dFdx / dFdy / fwidth, which exist for both; branch on data with select() (float_lanes.hpp)
// instead of `if`. Each lane must then compute, operation for operation, what the scalar
// instantiation computes; tests/pipeline/test_lane_shading.cpp checks the pipeline, and
// tests/vis/test_reference_images.cpp every golden image with --scalar-shading.
//
// Lanes: 0 = (x, y), 1 = (x+1, y), 2 = (x, y+1), 3 = (x+1, y+1) of the quad (shader.hpp,
// Fragment::quad). Every lane is interpolated, helpers (pixels the triangle does not cover, or
// that failed the early tests) included, so derivatives read real neighbours; only the lanes the
// shader keeps and that are covered and passed are written.
//
// Where the lane path runs: single-sample framebuffers with the default fragment operations (no
// stencil test, early or no depth test: fragment_ops.hpp, FragmentOps::general() false), for a
// shader with one glm::vec4 output that writes neither depth nor a sample mask. Everywhere else
// (multisampling, stencil, late tests, MRT outputs) the scalar operator() runs, as before.
//
// Does NOT: shade more than one quad per call, or vectorize the fragment operations (the
// tests and writes stay per lane, fragment_ops.hpp).
#include "baryviz/pipeline/float_lanes.hpp"
#include "baryviz/pipeline/shader.hpp"

#include <array>
#include <cstddef>
#include <cstdint>

namespace baryviz {

// What a lane-parallel fragment shader receives: Fragment's inputs, one lane per fragment.
template <class Vertex>
struct FragmentLanes {
    using Smooth = typename Vertex::Smooth;
    using NoPerspective = typename Vertex::NoPerspective;
    // Float k of the smooth (noperspective) block, in its memory order, per lane.
    std::array<FloatLanes, float_count_v<Smooth>> smooth;
    std::array<FloatLanes, float_count_v<NoPerspective>> noperspective;
    typename Vertex::Flat flat;

    LaneVec3 barycentric;                // perspective-correct barycentric coordinates
    LaneVec3 barycentric_noperspective;  // window-space barycentric coordinates
    LaneVec4 frag_coord;                 // gl_FragCoord
    bool front_facing;                   // gl_FrontFacing (one triangle: the same in every lane)
    // gl_HelperInvocation: bit i when lane i is not written -- its pixel is not covered, or it
    // failed the early tests (GL runs such a lane only as a helper, for its neighbours'
    // derivatives). A shader may skip work a helper lane's output would need (not its inputs:
    // neighbours' derivatives read them); active_lanes() is the complement.
    unsigned helper;
    std::uint32_t primitive_id;          // gl_PrimitiveID
};

// The lanes whose output is written (not helpers): bit i for lane i; 1 for a Fragment (which the
// pipeline runs only where it is written).
template <class Vertex>
unsigned active_lanes(const FragmentLanes<Vertex>& f) {
    return ~f.helper & 0xFu;
}
template <class Vertex>
unsigned active_lanes(const Fragment<Vertex>&) {
    return 1u;
}

// Whether fragment shader FS is shaded lane-parallel where it can be (the trait above).
template <class FS>
constexpr bool fragment_shader_lane_parallel() {
    if constexpr (requires { FS::lane_parallel; }) {
        return FS::lane_parallel;
    } else {
        return false;
    }
}

namespace detail {
// The index of member `m` of block S in floats (S is a block of floats: shader.hpp). Folded to a
// constant where `m` is one.
template <class S, class M>
std::size_t float_index(M S::*m) {
    static const S probe{};
    return static_cast<std::size_t>(reinterpret_cast<const char*>(&(probe.*m)) - reinterpret_cast<const char*>(&probe)) /
           sizeof(float);
}

template <class M, std::size_t N>
auto lanes_of_member(const std::array<FloatLanes, N>& floats, std::size_t k) {
    if constexpr (std::is_same_v<M, float>) {
        return floats[k];
    } else if constexpr (std::is_same_v<M, glm::vec3>) {
        return LaneVec3(floats[k], floats[k + 1], floats[k + 2]);
    } else if constexpr (std::is_same_v<M, glm::vec4>) {
        return LaneVec4{floats[k], floats[k + 1], floats[k + 2], floats[k + 3]};
    } else {
        static_assert(std::is_same_v<M, float>, "smooth_varying: a float, glm::vec3 or glm::vec4 member");
    }
}
}  // namespace detail

// A smooth varying: f.smooth.*member for a Fragment, its lanes for a FragmentLanes.
template <class Vertex, class M>
const M& smooth_varying(const Fragment<Vertex>& f, M Vertex::Smooth::*member) {
    return f.smooth.*member;
}
template <class Vertex, class M>
auto smooth_varying(const FragmentLanes<Vertex>& f, M Vertex::Smooth::*member) {
    return detail::lanes_of_member<M>(f.smooth, detail::float_index(member));
}
template <class Vertex, class M>
const M& noperspective_varying(const Fragment<Vertex>& f, M Vertex::NoPerspective::*member) {
    return f.noperspective.*member;
}
template <class Vertex, class M>
auto noperspective_varying(const FragmentLanes<Vertex>& f, M Vertex::NoPerspective::*member) {
    return detail::lanes_of_member<M>(f.noperspective, detail::float_index(member));
}

// The value type of fragment type F: float for a Fragment, FloatLanes for a FragmentLanes.
template <class F>
struct fragment_value;
template <class V>
struct fragment_value<Fragment<V>> {
    using type = float;
};
template <class V>
struct fragment_value<FragmentLanes<V>> {
    using type = FloatLanes;
};
template <class F>
using fragment_value_t = typename fragment_value<F>::type;

// --- Derivatives across the quad's lanes (shader.hpp's dFdxFine, dFdyFine, fwidth) ------------
// The value each lane's fine derivatives read: in lane i, v at the right (x + 1) and left (x)
// fragment of lane i's row, v[(i & 2) | 1] and v[i & 2], and at the top (y + 1) and bottom (y)
// fragment of its column, v[(i & 1) | 2] and v[i & 1].
inline FloatLanes row_right(FloatLanes v) { return FloatLanes(__builtin_shufflevector(v.v, v.v, 1, 1, 3, 3)); }
inline FloatLanes row_left(FloatLanes v) { return FloatLanes(__builtin_shufflevector(v.v, v.v, 0, 0, 2, 2)); }
inline FloatLanes column_top(FloatLanes v) { return FloatLanes(__builtin_shufflevector(v.v, v.v, 2, 3, 2, 3)); }
inline FloatLanes column_bottom(FloatLanes v) { return FloatLanes(__builtin_shufflevector(v.v, v.v, 0, 1, 0, 1)); }

// Lane i's fine dFdx and dFdy: the same subtraction, of the same two values, as the scalar quad's.
inline FloatLanes dFdx(FloatLanes v) { return row_right(v) - row_left(v); }
inline FloatLanes dFdy(FloatLanes v) { return column_top(v) - column_bottom(v); }
// fwidth = |dFdx| + |dFdy| with shader.hpp's two absolute values: std::abs for a float (the sign
// bit cleared), glm::abs for a vector (x >= 0 ? x : −x, which keeps −0.0 and flips a NaN's sign).
inline FloatLanes fwidth(FloatLanes v) { return lane_abs(dFdx(v)) + lane_abs(dFdy(v)); }
inline FloatLanes glm_abs(FloatLanes x) { return select(x >= 0.0f, x, -x); }
inline LaneVec3 fwidth(const LaneVec3& v) {
    const auto width = [](FloatLanes c) { return glm_abs(dFdx(c)) + glm_abs(dFdy(c)); };
    return {width(v.x), width(v.y), width(v.z)};
}

// GLSL's fwidth(expression) on a FragmentLanes, as shader.hpp's on a Fragment: `value` is
// evaluated once, on all four lanes.
template <class Vertex, class F>
auto fwidth(const FragmentLanes<Vertex>& f, F&& value) {
    return fwidth(value(f));
}

}  // namespace baryviz
