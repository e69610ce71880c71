#pragma once
// Shader stages as C++ functors, mirroring GLSL one to one.
//
// A draw takes three functor types, resolved at compile time (no virtual call, no heap
// allocation per fragment):
//
//   struct MyVertexShader {                       // GLSL: the vertex shader
//       using Input  = MyVertex;                  //   its `in` attributes
//       using Output = ShaderVertex<MySmooth, None, MyFlat>;  // gl_Position + its `out`s
//       Output operator()(const Input& in) const;
//   };
//   struct MyGeometryShader {                     // optional; GLSL: layout(triangles) in,
//       using Output = ShaderVertex<...>;         //   layout(triangle_strip) out
//       void operator()(const std::array<MyVertexShader::Output, 3>& gl_in,
//                       std::uint32_t primitive_id, Emitter<Output>& out) const;
//   };
//   struct MyFragmentShader {                     // GLSL: the fragment shader
//       FragmentResult operator()(const Fragment<MyGeometryShader::Output>& in, glm::vec4& color) const;
//   };                                            //   keep, or discard (GLSL's `discard`)
//
// draw() checks them against the concepts VertexStage, GeometryStage and FragmentStage (below).
//
// A vertex shader that reads gl_VertexID or gl_InstanceID takes them as a second parameter:
//
//   Output operator()(const Input& in, const VertexBuiltins& b) const;  // b.vertex_id, b.instance_id
//
// and one drawn with per-instance attributes (draw_instanced.hpp) declares their type and takes
// them between the two: `using InstanceInput = I;` and
// `Output operator()(const Input& in, const I& instance, const VertexBuiltins& b) const`
// (or without the third). A one-parameter vertex shader compiles and runs as before: the
// built-ins are passed only to a shader that takes them (run_vertex_shader below).
//
// A fragment shader may write depth (GLSL's gl_FragDepth) by declaring it and taking the depth
// as a third parameter, which starts as gl_FragCoord.z (the rasterized depth, polygon offset
// included), so that a shader that leaves it alone keeps that depth:
//
//   struct MyDepthShader {
//       static constexpr bool writes_depth = true;
//       FragmentResult operator()(const Fragment<V>& in, glm::vec4& color, float& frag_depth) const;
//   };
//
// The written value is clamped to [0, 1] (fragment_ops.hpp, clamp_frag_depth; NaN becomes 0)
// and replaces the rasterized depth in the depth test and the depth write: polygon offset does
// not apply to it (GL 4.6 §14.6.5 offsets the rasterized depth only). A shader that writes depth
// turns the early depth test off: the tests run after it, on the value it wrote. A shader
// without the trait keeps its two-parameter operator() and compiles unchanged. (A trait plus a
// parameter rather than a richer output struct: every existing functor stays as it is, and the
// shader that does not write depth pays nothing for it.)
//
// `static constexpr bool early_fragment_tests = true;` is GLSL's
// `layout(early_fragment_tests) in;`: the stencil and depth tests, and all their updates, run
// before the shader, also for the fragments it then discards, and the depth it writes (if any)
// is ignored (GL 4.6 §15.2.4). Both traits: fragment_ops.hpp, "When the tests run".
//
// A fragment shader with several outputs (GLSL's `layout(location = i) out`, multiple render
// targets) declares them as a FragmentOutputs tuple and takes it in place of the colour:
//
//   struct MyGBufferShader {
//       using Outputs = FragmentOutputs<glm::vec4, glm::vec4, glm::uvec4>;  // locations 0, 1, 2
//       FragmentResult operator()(const Fragment<V>& in, Outputs& out) const;  // std::get<2>(out) = id
//   };
//
// Output i goes to the framebuffer's colour target i (framebuffer.hpp); an output without a
// target is dropped, a target without an output keeps its value (GL leaves it undefined). A
// glm::vec4 output (GLSL `out vec4`) is for a float or unorm target, a glm::uvec4 (`out uvec4`)
// for an integer one; the other pairing is an InputError at the draw (GL: undefined). Outputs
// start as zeros. The other traits and parameters (writes_depth, writes_sample_mask) combine
// with it as with the single colour. alpha-to-coverage reads output 0's alpha (a uvec4 output 0:
// no samples removed).
//
// Varyings come in three blocks, one per GLSL interpolation qualifier:
//   * `smooth`        -- perspective-correct (GLSL's default);
//   * `noperspective` -- linear in window space;
//   * `flat`          -- not interpolated: taken from the provoking vertex, the LAST vertex of
//                        each triangle (GL_LAST_VERTEX_CONVENTION, OpenGL's default).
// `smooth` and `noperspective` blocks must be trivially copyable structs made only of floats
// (float, glm::vecN, glm::matN, arrays of them); they are interpolated component by component.
// `flat` may be any trivially copyable type. Use `None` for an unused block.
#include "baryviz/pipeline/render_state.hpp"

#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <span>
#include <tuple>
#include <type_traits>
#include <vector>

#include <glm/glm.hpp>

namespace baryviz {

// An empty varying block.
struct None {};

// Number of floats in a varying block (0 for None).
template <class Block>
inline constexpr std::size_t float_count_v = std::is_empty_v<Block> ? 0 : sizeof(Block) / sizeof(float);

template <class Block>
inline constexpr bool is_float_block_v =
    std::is_trivially_copyable_v<Block> && std::is_default_constructible_v<Block> &&
    (std::is_empty_v<Block> || sizeof(Block) % sizeof(float) == 0);

// The output of a vertex or geometry shader for one vertex: gl_Position plus the varyings.
template <class SmoothBlock = None, class NoPerspectiveBlock = None, class FlatBlock = None>
struct ShaderVertex {
    static_assert(is_float_block_v<SmoothBlock>, "smooth varyings must be a trivially copyable block of floats");
    static_assert(is_float_block_v<NoPerspectiveBlock>,
                  "noperspective varyings must be a trivially copyable block of floats");
    static_assert(std::is_trivially_copyable_v<FlatBlock>, "flat varyings must be trivially copyable");
    using Smooth = SmoothBlock;
    using NoPerspective = NoPerspectiveBlock;
    using Flat = FlatBlock;

    glm::vec4 position{0.0f};  // gl_Position, in clip space
    [[no_unique_address]] Smooth smooth{};
    [[no_unique_address]] NoPerspective noperspective{};
    [[no_unique_address]] Flat flat{};
};

// What a fragment shader returns: `keep` where GLSL's shader returns normally (its colour is
// written, and its depth when the depth test and depth writes are on), `discard` for GLSL's
// `discard` statement (nothing is written, neither colour nor depth). An enum, not a bool,
// because renderers disagree on what `false` means: "not kept" or "no discard flag".
enum class FragmentResult : std::uint8_t { keep, discard };

// A fragment shader's outputs, location 0 first (the header comment): 1 to kMaxColorTargets of
// glm::vec4 and glm::uvec4.
template <class... Outputs>
using FragmentOutputs = std::tuple<Outputs...>;

template <class T>
concept FragmentOutputValue = std::same_as<T, glm::vec4> || std::same_as<T, glm::uvec4>;

namespace detail {
template <class T>
struct is_fragment_outputs : std::false_type {};
template <class... T>
struct is_fragment_outputs<std::tuple<T...>>
    : std::bool_constant<(sizeof...(T) >= 1 && sizeof...(T) <= static_cast<std::size_t>(kMaxColorTargets) &&
                          (FragmentOutputValue<T> && ...))> {};
}  // namespace detail

// What fragment shader FS writes its colour into: its Outputs (which must be a FragmentOutputs of
// glm::vec4 and glm::uvec4), or the one glm::vec4 of a shader that declares none.
template <class FS>
struct fragment_color {
    using type = glm::vec4;
};
template <class FS>
    requires requires { typename FS::Outputs; }
struct fragment_color<FS> {
    static_assert(detail::is_fragment_outputs<typename FS::Outputs>::value,
                  "a fragment shader's Outputs is a FragmentOutputs of 1 to 8 glm::vec4 / glm::uvec4");
    using type = typename FS::Outputs;
};
template <class FS>
using fragment_color_t = typename fragment_color<FS>::type;

// Whether the shader writes several outputs (declares Outputs).
template <class FS>
constexpr bool fragment_shader_has_outputs() {
    return !std::is_same_v<fragment_color_t<FS>, glm::vec4>;
}

// The value a shader's colour or outputs start as: zeros.
template <class FS>
fragment_color_t<FS> initial_fragment_color() {
    if constexpr (fragment_shader_has_outputs<FS>()) {
        return fragment_color_t<FS>{};
    } else {
        return glm::vec4(0.0f);
    }
}

// The alpha alpha-to-coverage reads (the header comment).
inline float coverage_alpha(const glm::vec4& color) { return color.a; }
template <class First, class... Rest>
float coverage_alpha(const std::tuple<First, Rest...>& outputs) {
    if constexpr (std::is_same_v<First, glm::vec4>) {
        return std::get<0>(outputs).a;
    } else {
        return 1.0f;
    }
}

// What a fragment shader receives for one fragment (GLSL's built-in inputs plus the varyings).
// Fragments are shaded in 2×2 quads; `quad` points at the four fragments of this one's quad
// (lanes 0 = (x, y), 1 = (x+1, y), 2 = (x, y+1), 3 = (x+1, y+1), x and y even, window
// coordinates with y up), so that derivatives can be taken (see dFdx below). Lanes whose
// pixel the triangle does not cover are helpers: their inputs are interpolated (extrapolated)
// all the same, but they are never written (and not even interpolated for a shader that
// declares it takes no derivatives: see uses_derivatives below).
template <class Vertex>
struct Fragment {
    typename Vertex::Smooth smooth;
    typename Vertex::NoPerspective noperspective;
    typename Vertex::Flat flat;

    glm::vec3 barycentric;                // perspective-correct barycentric coordinates (sum 1)
    glm::vec3 barycentric_noperspective;  // window-space barycentric coordinates
    glm::vec4 frag_coord;                 // gl_FragCoord: (x + 0.5, y + 0.5, window depth, 1/w)
    bool front_facing;                    // gl_FrontFacing
    bool helper;                          // gl_HelperInvocation
    std::uint32_t primitive_id;           // gl_PrimitiveID: index of the triangle in the draw
    int lane;                             // position in the quad, 0..3
    const Fragment* quad;                 // the quad's four fragments

    // Multisampling's built-ins (GLSL 4.60 §7.1.2), written only by the multisample raster path
    // (tile_raster.hpp, shade_quad_multisample); on a single-sample framebuffer they keep these
    // values, GL's for a single-sample target (the single-sample path never writes them):
    std::uint32_t sample_mask_in = 1;       // gl_SampleMaskIn[0]: bit s for each covered sample s
                                            //   of this fragment (per-sample shading: its own bit)
    int sample_id = 0;                      // gl_SampleID (0 unless shaded per sample)
    glm::vec2 sample_position{0.5f, 0.5f};  // gl_SamplePosition, in the pixel, [0, 1)
};

// --- Derivatives (GLSL 4.50 §8.14.1) ---------------------------------------------------------
// `value` is any function of a fragment's inputs (a lambda); it is evaluated on the quad's
// neighbours. Fine derivatives use this fragment's own row (dFdx) or column (dFdy); coarse
// ones use the quad's lane 0 pair for all four fragments. dFdx and dFdy are the fine ones.
template <class Vertex, class F>
auto dFdxFine(const Fragment<Vertex>& f, F&& value) {
    const int row = f.lane & 2;
    return value(f.quad[row | 1]) - value(f.quad[row]);
}
template <class Vertex, class F>
auto dFdyFine(const Fragment<Vertex>& f, F&& value) {
    const int column = f.lane & 1;
    return value(f.quad[column | 2]) - value(f.quad[column]);
}
template <class Vertex, class F>
auto dFdxCoarse(const Fragment<Vertex>& f, F&& value) {
    return value(f.quad[1]) - value(f.quad[0]);
}
template <class Vertex, class F>
auto dFdyCoarse(const Fragment<Vertex>& f, F&& value) {
    return value(f.quad[2]) - value(f.quad[0]);
}
template <class Vertex, class F>
auto dFdx(const Fragment<Vertex>& f, F&& value) {
    return dFdxFine(f, value);
}
template <class Vertex, class F>
auto dFdy(const Fragment<Vertex>& f, F&& value) {
    return dFdyFine(f, value);
}
// fwidth = |dFdx| + |dFdy|, component-wise for vectors.
template <class Vertex, class F>
auto fwidth(const Fragment<Vertex>& f, F&& value) {
    using glm::abs;
    using std::abs;
    return abs(dFdx(f, value)) + abs(dFdy(f, value));
}

// --- Geometry stage ----------------------------------------------------------------------------
// GLSL's EmitVertex()/EndPrimitive() for `layout(triangle_strip) out`: the vertices emitted
// between two end_primitive() calls form a strip; strip triangle k is (v_k, v_k+1, v_k+2) for
// even k and (v_k+1, v_k, v_k+2) for odd k (GL 4.6 §10.1.4), so every triangle keeps the
// strip's winding; its provoking vertex (for `flat`) is v_k+2.
template <class Vertex>
class Emitter {
public:
    void emit_vertex(const Vertex& v) {
        vertices_.push_back(v);
        const std::size_t last = vertices_.size() - 1;
        if (last < strip_begin_ + 2) return;
        const std::size_t k = last - 2;  // the triangle's first vertex; (k - strip_begin_) its index in the strip
        if ((k - strip_begin_) % 2 == 0) {
            triangles_.push_back({k, k + 1, k + 2});
        } else {
            triangles_.push_back({k + 1, k, k + 2});
        }
    }
    void end_primitive() { strip_begin_ = vertices_.size(); }

    // For the pipeline: the triangles emitted so far, in order, each as three vertices of this
    // invocation (valid until the next emit_vertex or reset), and a reset between invocations.
    // The vertices are stored once, however many strip triangles share them.
    std::size_t triangle_count() const { return triangles_.size(); }
    std::array<const Vertex*, 3> triangle(std::size_t i) const {
        const std::array<std::size_t, 3>& t = triangles_[i];
        return {&vertices_[t[0]], &vertices_[t[1]], &vertices_[t[2]]};
    }
    void reset() {
        vertices_.clear();
        triangles_.clear();
        strip_begin_ = 0;
    }

private:
    std::vector<Vertex> vertices_;  // every vertex emitted since reset(), all strips
    std::vector<std::array<std::size_t, 3>> triangles_;  // indices into vertices_
    std::size_t strip_begin_ = 0;  // the current strip's first vertex
};

// The default geometry stage: passes each triangle through unchanged.
template <class Vertex>
struct PassThroughGeometry {
    using Output = Vertex;
    void operator()(const std::array<Vertex, 3>& in, std::uint32_t /*primitive_id*/, Emitter<Vertex>& out) const {
        out.emit_vertex(in[0]);
        out.emit_vertex(in[1]);
        out.emit_vertex(in[2]);
        out.end_primitive();
    }
};

// --- Compile-time checks of the three stages --------------------------------------------------
// draw() requires these of its functors, so that a stage of the wrong shape fails at the call,
// naming the concept it does not satisfy, not deep inside the pipeline. They are named
// `...Stage`, not `...Shader`, so that a user's `struct VertexShader` beside
// `using namespace baryviz;` does not collide with them.

namespace detail {
template <class T>
struct is_valid_shader_vertex : std::false_type {};
// The block rules ShaderVertex static_asserts, checked here without instantiating it, so that
// a bad block fails the concept rather than the static_assert.
template <class SmoothBlock, class NoPerspectiveBlock, class FlatBlock>
struct is_valid_shader_vertex<ShaderVertex<SmoothBlock, NoPerspectiveBlock, FlatBlock>>
    : std::bool_constant<is_float_block_v<SmoothBlock> && is_float_block_v<NoPerspectiveBlock> &&
                         std::is_trivially_copyable_v<FlatBlock>> {};
}  // namespace detail

// What a vertex or geometry stage outputs per vertex: a ShaderVertex<Smooth, NoPerspective, Flat>
// whose blocks follow the rules above (floats only for smooth and noperspective, trivially
// copyable for flat).
template <class T>
concept ShaderOutput = detail::is_valid_shader_vertex<T>::value;

// The vertex shader's built-in inputs (GLSL 4.60 §7.1.1; GL 4.6 §11.1.3.9):
//   vertex_id   -- gl_VertexID: the index of the vertex fetched -- the index value for an indexed
//                  draw, first + i for the i-th vertex of a non-indexed one (draw_arrays), and i
//                  for vertex i of the span draw() is given (draw() shades every vertex once);
//   instance_id -- gl_InstanceID: the instance number, 0 to instance_count − 1 (base instance
//                  not added); 0 for a draw that is not instanced.
// GLSL declares both `int`; here they are unsigned, so that every 32-bit index is representable
// (the two agree for every value below 2^31).
struct VertexBuiltins {
    std::uint32_t vertex_id = 0;
    std::uint32_t instance_id = 0;
};

// Whether vertex shader VS takes the built-ins, `vs(in, builtins)`.
template <class VS>
concept VertexStageTakesBuiltins =
    requires(const VS& vs, const typename VS::Input& in, const VertexBuiltins& b) {
        { vs(in, b) } -> std::same_as<typename VS::Output>;
    };

// A vertex stage: `VS::Output vs(const VS::Input&) const` or
// `VS::Output vs(const VS::Input&, const VertexBuiltins&) const`, Output a ShaderOutput.
template <class VS>
concept VertexStage = ShaderOutput<typename VS::Output> && (VertexStageTakesBuiltins<VS> || requires(const VS& vs, const typename VS::Input& in) {
    { vs(in) } -> std::same_as<typename VS::Output>;
});

// A vertex stage with per-instance attributes (draw_instanced.hpp): `using InstanceInput = I;`
// and `VS::Output vs(const VS::Input&, const I&, const VertexBuiltins&) const` or
// `VS::Output vs(const VS::Input&, const I&) const`.
template <class VS>
concept InstancedVertexStageTakesBuiltins = requires(const VS& vs, const typename VS::Input& in,
                                                     const typename VS::InstanceInput& instance, const VertexBuiltins& b) {
    { vs(in, instance, b) } -> std::same_as<typename VS::Output>;
};
template <class VS>
concept InstancedVertexStage =
    ShaderOutput<typename VS::Output> &&
    (InstancedVertexStageTakesBuiltins<VS> ||
     requires(const VS& vs, const typename VS::Input& in, const typename VS::InstanceInput& instance) {
         { vs(in, instance) } -> std::same_as<typename VS::Output>;
     });

// Runs vertex shader `vs` on `in`: `builtins` is passed to a shader that takes it (the
// two-parameter form, chosen when both exist) and left alone for any other.
template <class VS>
typename VS::Output run_vertex_shader(const VS& vs, const typename VS::Input& in, const VertexBuiltins& builtins) {
    if constexpr (VertexStageTakesBuiltins<VS>) {
        return vs(in, builtins);
    } else {
        (void)builtins;
        return vs(in);
    }
}
template <class VS>
typename VS::Output run_vertex_shader(const VS& vs, const typename VS::Input& in,
                                      const typename VS::InstanceInput& instance, const VertexBuiltins& builtins) {
    if constexpr (InstancedVertexStageTakesBuiltins<VS>) {
        return vs(in, instance, builtins);
    } else {
        (void)builtins;
        return vs(in, instance);
    }
}

// Lane-parallel vertex shading: a vertex shader that can also shade four consecutive vertices at
// once, one SIMD lane each (float_lanes.hpp), declares it and takes them as spans, beside the
// one-vertex operator() it must keep:
//
//   struct MyVertexShader {
//       static constexpr bool lane_parallel = true;
//       Output operator()(const Input& in) const;                                        // one vertex
//       void operator()(std::span<const Input, 4> in, std::span<Output, 4> out) const;  // four
//   };
//
// out[i] must be, bit for bit, what operator()(in[i]) returns: write the arithmetic once over
// float and FloatLanes, as the fragment shaders do (fragment_lanes.hpp; vis/shaders/surface.hpp's
// SurfaceVertexShader does for the lit payloads). out's elements arrive default-initialized.
// The vertex stage (draw.hpp, run_vertex_stage) calls the four-vertex form on vertices 4k..4k+3
// and the one-vertex form on the last count mod 4, and on every vertex when
// RenderState::lane_shading is false; so the image does not depend on which form ran. The
// four-vertex form takes no built-ins: a shader that reads gl_VertexID declares no lane form.
// Does NOT: apply to draw_arrays' first-vertex offset or to per-instance attributes
// (draw_instanced.hpp), which run the one-vertex form.
template <class VS>
concept VertexStageHasLaneForm = requires(const VS& vs, std::span<const typename VS::Input, 4> in,
                                          std::span<typename VS::Output, 4> out) { vs(in, out); };

// Whether the vertex stage runs VS four vertices at a time (`static constexpr bool
// lane_parallel = true;`); false when it does not say. A shader that says so must have the
// four-vertex form, no built-ins, and a default-constructible Output (checked here).
template <class VS>
constexpr bool vertex_shader_lane_parallel() {
    if constexpr (requires { VS::lane_parallel; }) {
        static_assert(!VS::lane_parallel || VertexStageHasLaneForm<VS>,
                      "a lane_parallel vertex shader needs operator()(std::span<const Input, 4>, std::span<Output, 4>)");
        static_assert(!VS::lane_parallel || !VertexStageTakesBuiltins<VS>,
                      "a lane_parallel vertex shader takes no VertexBuiltins (the four-vertex form has none)");
        static_assert(!VS::lane_parallel || std::is_default_constructible_v<typename VS::Output>,
                      "a lane_parallel vertex shader's Output must be default-constructible");
        return VS::lane_parallel;
    } else {
        return false;
    }
}

// A geometry stage taking triangles of `In` (the vertex stage's Output):
// `gs(const std::array<In, 3>&, std::uint32_t primitive_id, Emitter<GS::Output>&) const`,
// Output a ShaderOutput. It must emit through an Emitter of its own Output type.
template <class GS, class In>
concept GeometryStage =
    ShaderOutput<typename GS::Output> &&
    requires(const GS& gs, const std::array<In, 3>& tri, std::uint32_t primitive_id,
             Emitter<typename GS::Output>& out) { gs(tri, primitive_id, out); };

// Whether a triangle geometry stage keeps the positions of its input
// (`static constexpr bool keeps_positions = true;`, the CPU's counterpart of
// NV_geometry_shader_passthrough's `layout(passthrough) in gl_PerVertex`): every triangle it
// emits has at corner i the position of gl_in[i], bit for bit, whatever varyings it changes or
// adds, and it may emit nothing. Face culling, zero-area rejection and trivial rejection (outside
// one clip plane) depend on the positions alone, so with face culling on the primitive stage
// makes them on the input triangle, BEFORE the stage runs, and the culled half of a closed mesh
// costs no geometry-stage invocation (the pixels are those of running it: what it would have
// emitted is rejected the same way). Without culling it runs on every triangle. The primitive
// stage checks the promise on every triangle it does emit and throws InputError on the first
// corner whose position differs; a stage that breaks it only on input triangles culled before
// it runs is not caught (those draw nothing here, whatever it would have emitted). False when
// it does not say.
template <class GS>
constexpr bool geometry_shader_keeps_positions() {
    if constexpr (requires { GS::keeps_positions; }) {
        return GS::keeps_positions;
    } else {
        return false;
    }
}

// Whether a fragment shader writes gl_FragDepth (`static constexpr bool writes_depth = true;`)
// or asks for early fragment tests (`static constexpr bool early_fragment_tests = true;`);
// false when it does not say.
template <class FS>
constexpr bool fragment_shader_writes_depth() {
    if constexpr (requires { FS::writes_depth; }) {
        return FS::writes_depth;
    } else {
        return false;
    }
}
template <class FS>
constexpr bool fragment_shader_early_fragment_tests() {
    if constexpr (requires { FS::early_fragment_tests; }) {
        return FS::early_fragment_tests;
    } else {
        return false;
    }
}

// --- Multisample shading (GL 4.6 §14.3.1, §14.9.3; GLSL 4.60 §4.5, §7.1.2) ----------------------
// On a MULTISAMPLED framebuffer a fragment shader may ask, by traits, where and how often it
// runs; on a single-sample framebuffer every trait below is ignored and the shader runs once per
// pixel at its centre, as before.
//
//   static constexpr Interpolation interpolation = Interpolation::centroid;  // or ::sample
//
// is GLSL's `centroid` or `sample` qualifier on EVERY smooth and noperspective varying of the
// shader (and on barycentric / barycentric_noperspective): one qualifier per shader, not per
// varying as in GLSL (split a shader's varyings into two draws if they need two).
//   * center (the default): the pixel centre, GL's default without a qualifier;
//   * centroid: the pixel centre when every sample of the pixel is covered, else the covered
//     sample of lowest index (GL leaves "any location within the pixel and the primitive"; this
//     is llvmpipe's rule, lp_bld_interp.c calc_centroid_offsets, applied to the pixel's whole
//     coverage; llvmpipe sometimes shades one triangle's samples of a pixel in two invocations
//     and applies it to each part: 379 of 11171 samples differ, each another legal centroid,
//     tests/gl/test_msaa_shading_vs_reference.cpp). gl_FragCoord stays at the pixel centre;
//     helper lanes (no covered sample) are evaluated at their centre;
//   * sample: per-sample shading (below).
//
//   static constexpr bool per_sample = true;
//
// is a shader that reads gl_SampleID or gl_SamplePosition (GLSL makes such a shader run per
// sample). gl_SampleMaskIn, shaded per pixel, is the pixel's covered samples before any test
// (llvmpipe's, where it shades the pixel in one invocation; see centroid above). So does RenderState::min_sample_shading (glMinSampleShading). Shaded PER SAMPLE, the
// shader runs once for every covered sample that passes the early tests (with late tests, every
// covered sample), in sample order, each invocation a quad of its own: the four lanes evaluated at
// that sample's position in their pixels (helper lanes where the lane's pixel does not cover
// that sample), every varying, the barycentrics and gl_FragCoord (x + p_x, y + p_y, the depth at
// the sample) there, whatever `interpolation` says; Fragment::sample_id is the sample,
// sample_position its position (snapped to the sub-pixel grid, as coverage is), and
// sample_mask_in only its own bit (GLSL 4.60 §7.1.2). Its colour goes to that sample only.
//
//   static constexpr bool writes_sample_mask = true;
//   FragmentResult operator()(const Fragment<V>& in, glm::vec4& color, std::uint32_t& sample_mask) const;
//   // (with writes_depth too: (in, color, frag_depth, sample_mask))
//
// is GLSL's gl_SampleMask[0] output: the mask starts as all ones (GLSL leaves the bits a shader
// does not write undefined), and the samples written are the covered ones that passed AND bit s
// of the mask (GL 4.6 §17.3.1); shaded per sample, only the invocation's own bit counts. It is
// applied before late tests, so a sample it removes is neither tested nor updates stencil.
// Ignored on a single-sample framebuffer, as alpha-to-coverage is (render_state.hpp).
enum class Interpolation : std::uint8_t { center, centroid, sample };

template <class FS>
constexpr Interpolation fragment_shader_interpolation() {
    if constexpr (requires { FS::interpolation; }) {
        return FS::interpolation;
    } else {
        return Interpolation::center;
    }
}
// Whether the shader runs per sample on a multisampled framebuffer whatever the state says: it
// declares per_sample = true or interpolation = Interpolation::sample.
template <class FS>
constexpr bool fragment_shader_per_sample() {
    if constexpr (requires { FS::per_sample; }) {
        if (FS::per_sample) return true;
    }
    return fragment_shader_interpolation<FS>() == Interpolation::sample;
}
template <class FS>
constexpr bool fragment_shader_writes_sample_mask() {
    if constexpr (requires { FS::writes_sample_mask; }) {
        return FS::writes_sample_mask;
    } else {
        return false;
    }
}

// A fragment stage for fragments of `Vertex` (the last vertex-processing stage's Output). It
// returns exactly FragmentResult: a functor returning bool (or anything that converts to it) is
// rejected, not reinterpreted. One that declares writes_depth takes the depth as a third
// parameter, `float&`; one that does not, only the fragment and the colour.
template <class FS, class Vertex>
concept ColorOnlyFragmentStage = requires(const FS& fs, const Fragment<Vertex>& f, fragment_color_t<FS>& color) {
    { fs(f, color) } -> std::same_as<FragmentResult>;  // return FragmentResult::keep or ::discard, not a bool
};
template <class FS, class Vertex>
concept DepthWritingFragmentStage =
    requires(const FS& fs, const Fragment<Vertex>& f, fragment_color_t<FS>& color, float& frag_depth) {
        { fs(f, color, frag_depth) } -> std::same_as<FragmentResult>;
    };
template <class FS, class Vertex>
concept MaskWritingFragmentStage = requires(const FS& fs, const Fragment<Vertex>& f, fragment_color_t<FS>& color, std::uint32_t& mask) {
    { fs(f, color, mask) } -> std::same_as<FragmentResult>;
};
template <class FS, class Vertex>
concept DepthAndMaskWritingFragmentStage =
    requires(const FS& fs, const Fragment<Vertex>& f, fragment_color_t<FS>& color, float& frag_depth, std::uint32_t& mask) {
        { fs(f, color, frag_depth, mask) } -> std::same_as<FragmentResult>;
    };
template <class FS, class Vertex>
concept FragmentStage =
    (!fragment_shader_writes_sample_mask<FS>() &&
     ((!fragment_shader_writes_depth<FS>() && ColorOnlyFragmentStage<FS, Vertex>) ||
      (fragment_shader_writes_depth<FS>() && DepthWritingFragmentStage<FS, Vertex>))) ||
    (fragment_shader_writes_sample_mask<FS>() &&
     ((!fragment_shader_writes_depth<FS>() && MaskWritingFragmentStage<FS, Vertex>) ||
      (fragment_shader_writes_depth<FS>() && DepthAndMaskWritingFragmentStage<FS, Vertex>)));

// Runs fragment shader `fs` on `f`: `frag_depth` (gl_FragCoord.z on entry) is passed to a shader
// that writes depth and left alone for any other; `sample_mask` (all ones on entry) to one that
// writes gl_SampleMask.
template <class FS, class Vertex, class Color>
FragmentResult run_fragment_shader(const FS& fs, const Fragment<Vertex>& f, Color& color, float& frag_depth,
                                   std::uint32_t& sample_mask) {
    if constexpr (fragment_shader_writes_sample_mask<FS>()) {
        if constexpr (fragment_shader_writes_depth<FS>()) {
            return fs(f, color, frag_depth, sample_mask);
        } else {
            (void)frag_depth;
            return fs(f, color, sample_mask);
        }
    } else if constexpr (fragment_shader_writes_depth<FS>()) {
        (void)sample_mask;
        return fs(f, color, frag_depth);
    } else {
        (void)frag_depth;
        (void)sample_mask;
        return fs(f, color);
    }
}
// The same where no sample mask counts (single-sample targets, points and lines): a shader that
// writes one gets a mask it writes into and that is then ignored.
template <class FS, class Vertex, class Color>
FragmentResult run_fragment_shader(const FS& fs, const Fragment<Vertex>& f, Color& color, float& frag_depth) {
    if constexpr (fragment_shader_writes_sample_mask<FS>()) {
        std::uint32_t ignored = ~0u;
        return run_fragment_shader(fs, f, color, frag_depth, ignored);
    } else if constexpr (fragment_shader_writes_depth<FS>()) {
        return fs(f, color, frag_depth);
    } else {
        (void)frag_depth;
        return fs(f, color);
    }
}

// Helper lanes cost interpolation. A quad whose covered lanes all fail the early depth test is
// never interpolated. Otherwise, by default, all four lanes are interpolated -- barycentrics,
// every smooth and noperspective float, the flat block and the built-ins -- so that derivatives
// can read any of them, although the shader runs only on the covered lanes that passed the
// depth test. A fragment shader that takes no derivatives may declare
//
//     static constexpr bool uses_derivatives = false;
//
// and then only the lanes the shader runs on are interpolated: the helper lanes (pixels the
// triangle does not cover) and the covered lanes that failed the depth test are skipped. Such a
// shader must not take derivatives nor read `quad`: the skipped lanes hold whatever an earlier
// quad left there.
template <class FS>
constexpr bool fragment_shader_uses_derivatives() {
    if constexpr (requires { FS::uses_derivatives; }) {
        return FS::uses_derivatives;
    } else {
        return true;
    }
}

}  // namespace baryviz
