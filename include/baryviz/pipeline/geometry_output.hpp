#pragma once
// Output topologies of the geometry stage: GLSL's `layout(points) out`, `layout(line_strip) out`
// and `layout(triangle_strip) out` (GLSL 4.60 §4.4.2.2; GL 4.6 §11.3.2, geometry shader output
// primitives).
//
// A geometry functor says what it emits with a trait, next to its Output type:
//
//   struct NormalsAsLines {                               // GLSL: layout(triangles) in;
//       static constexpr GeometryOutput output = GeometryOutput::line_strip;  // layout(line_strip) out;
//       using Output = ShaderVertex<...>;
//       void operator()(const std::array<In, 3>& gl_in, std::uint32_t primitive_id,
//                       LineStripEmitter<Output>& out) const;
//   };
//
// A functor without the trait emits a triangle strip through shader.hpp's Emitter, as before
// (GeometryOutput::triangle_strip is the default, so every existing functor compiles unchanged).
// The emitters here assemble the other two:
//   * PointEmitter      -- every emit_vertex() is one point (end_primitive() changes nothing:
//                          a point is complete with its one vertex);
//   * LineStripEmitter  -- consecutive emits between two end_primitive() calls form a strip:
//                          the k-th emit after a restart (k >= 1) makes the segment (v_k−1, v_k),
//                          whose provoking vertex (for `flat`) is its last, v_k
//                          (GL_LAST_VERTEX_CONVENTION; GL 4.6's provoking-vertex table: line
//                          strip "i + 1").
//                          A strip of one vertex draws nothing.
//
// What the emitted points and segments become is line_point_draw.hpp's business (draw() with a
// point or line-strip geometry stage is declared there): they are rasterized exactly as the
// points and lines of draw_elements, in submission order -- every output of input primitive k
// before any of primitive k + 1, within a primitive in emit order. gl_PrimitiveID of their
// fragments is the INPUT triangle's number in the draw (the geometry shader's gl_PrimitiveIDIn).
// GL 4.6 §11.3.4.5 makes the fragment's gl_PrimitiveID whatever the geometry shader wrote to its
// gl_PrimitiveID output, undefined when it wrote none; a functor here cannot write one, so the
// reference picks the value a shader that does `gl_PrimitiveID = gl_PrimitiveIDIn;` gives.
//
// Does NOT: adjacency inputs, points or lines as geometry-stage INPUT (the stage takes
// triangles), max_vertices (an emitter holds whatever is emitted), multiple streams (GLSL's
// EmitStreamVertex), instanced geometry shaders (`layout(invocations = N)`).
//
// Limits: none numerical; the emitters only copy vertices.
#include "baryviz/pipeline/shader.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace baryviz {

enum class GeometryOutput : std::uint8_t { points, line_strip, triangle_strip };

// GS::output when the functor declares it, else GeometryOutput::triangle_strip.
template <class GS>
constexpr GeometryOutput geometry_output_of() {
    if constexpr (requires { GS::output; }) {
        return static_cast<GeometryOutput>(GS::output);
    } else {
        return GeometryOutput::triangle_strip;
    }
}
template <class GS>
inline constexpr GeometryOutput geometry_output_v = geometry_output_of<GS>();

// `layout(points) out`: each emitted vertex is one point.
template <class Vertex>
class PointEmitter {
public:
    void emit_vertex(const Vertex& v) { points_.push_back(v); }
    void end_primitive() {}

    // For the pipeline: the points emitted so far, and a reset between invocations.
    const std::vector<Vertex>& points() const { return points_; }
    void reset() { points_.clear(); }

private:
    std::vector<Vertex> points_;
};

// `layout(line_strip) out`: segment (previous emit, this emit) for every emit after the first of
// a strip; end_primitive() starts a new strip.
template <class Vertex>
class LineStripEmitter {
public:
    void emit_vertex(const Vertex& v) {
        if (has_previous_) segments_.push_back({previous_, v});
        previous_ = v;
        has_previous_ = true;
    }
    void end_primitive() { has_previous_ = false; }

    // For the pipeline: the segments emitted so far (second vertex provoking), and a reset.
    const std::vector<std::array<Vertex, 2>>& segments() const { return segments_; }
    void reset() {
        has_previous_ = false;
        segments_.clear();
    }

private:
    Vertex previous_{};
    bool has_previous_ = false;
    std::vector<std::array<Vertex, 2>> segments_;
};

// A geometry stage taking triangles of `In` that outputs points:
// `static constexpr GeometryOutput output = GeometryOutput::points;` and
// `gs(const std::array<In, 3>&, std::uint32_t primitive_id, PointEmitter<GS::Output>&) const`.
template <class GS, class In>
concept PointGeometryStage =
    geometry_output_v<GS> == GeometryOutput::points && ShaderOutput<typename GS::Output> &&
    requires(const GS& gs, const std::array<In, 3>& tri, std::uint32_t primitive_id,
             PointEmitter<typename GS::Output>& out) { gs(tri, primitive_id, out); };

// The same for `output = GeometryOutput::line_strip`, emitting through a LineStripEmitter.
template <class GS, class In>
concept LineStripGeometryStage =
    geometry_output_v<GS> == GeometryOutput::line_strip && ShaderOutput<typename GS::Output> &&
    requires(const GS& gs, const std::array<In, 3>& tri, std::uint32_t primitive_id,
             LineStripEmitter<typename GS::Output>& out) { gs(tri, primitive_id, out); };

template <class GS, class In>
concept PointOrLineGeometryStage = PointGeometryStage<GS, In> || LineStripGeometryStage<GS, In>;

// A triangle-strip geometry stage (shader.hpp's GeometryStage) that does not declare another output.
template <class GS, class In>
concept TriangleGeometryStage = geometry_output_v<GS> == GeometryOutput::triangle_strip && GeometryStage<GS, In>;

}  // namespace baryviz
