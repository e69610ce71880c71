#pragma once
// GL's topologies on top of draw() and draw_points_lines(): glDrawArrays and glDrawElements for
// points, lines, line strips and loops, triangle lists, strips and fans, with 8-, 16- or 32-bit
// indices and primitive restart (issue 13). Triangles go to draw() (draw.hpp), points and lines
// to draw_points_lines() (line_point_draw.hpp, which says how they are rasterized).
//
// Primitive assembly (assemble_triangle_list) turns the vertex or index stream into the
// triangle list that draw() takes, in the order and with the vertex order GL 4.6 §10.1 gives
// for the default provoking-vertex convention (GL_LAST_VERTEX_CONVENTION, which the pipeline's
// flat varyings follow):
//   triangles       triangle i = (3i, 3i+1, 3i+2)
//   triangle_strip  triangle i = (i, i+1, i+2) for even i, (i+1, i, i+2) for odd i: every
//                   triangle keeps the first one's winding and has vertex i+2 last, its
//                   provoking vertex (glProvokingVertex's table: "i + 2")
//   triangle_fan    triangle i = (0, i+1, i+2): the same winding for all, provoking i+2
//   points          point i = (i)
//   lines           segment i = (2i, 2i+1), provoking 2i+1
//   line_strip      segment i = (i, i+1), provoking i+1
//   line_loop       the strip's segments, then (n−1, 0) when n >= 2, provoking 0 (GL: "1" of
//                   vertices 1..n): a loop of two vertices draws its segment both ways
// (i counts from 0; positions in the stream, before the indices are looked up). An incomplete
// primitive at the end of the stream -- one or two vertices of a list or a strip shorter than
// three, an odd last vertex of a line list, a line strip of one vertex -- draws nothing, as in
// GL; it is not an error. Restart ends a line loop as it ends a strip: the loop is closed first.
//
// Primitive restart (glPrimitiveRestartIndex / GL_PRIMITIVE_RESTART_FIXED_INDEX; GL 4.6 §10.3, "Primitive Restart"):
// an index equal to the restart index ends the current strip, fan or list and starts a new one
// with the next index; the restart index itself draws nothing and is never looked up. It applies
// to draw_elements only (glDrawArrays has no indices to compare). gl_PrimitiveID (Fragment's
// primitive_id) counts the triangles of the whole draw in order, across restarts: "restarting a
// primitive topology using the primitive restart index has no effect on the primitive ID counter"
// (the GL 4.6 specification on the geometry shader's gl_PrimitiveIDIn).
//
// What this header does not do: adjacency topologies, the first-vertex provoking convention, base
// vertex, instancing (draw_instanced.hpp builds it on these draws). Vertex shading is draw()'s:
// every vertex of `vertices` is shaded once, whether indexed or not (for draw_arrays, only the
// [first, first + count) range is passed on, and a shader that reads gl_VertexID gets first + i).
//
// A geometry stage takes triangles: with points and lines only PassThroughGeometry is accepted
// (anything else is an InputError). On triangle topologies it may output triangle strips, points
// or line strips (geometry_output.hpp); `raster` then gives the emitted points' size (unless their
// flat `point_size` says) and lines' width. A fragment shader that takes only a PointFragment (reads
// gl_PointCoord) draws points, or the points a geometry stage with `output = GeometryOutput::points`
// emits; with another topology or geometry stage it is an InputError (or does not compile).
//
// Limits: the assembled list holds three 32-bit indices per triangle: at most 3·(n − 2) for a
// stream of n indices (a strip or fan), 12 bytes a triangle; an index out of range of
// `vertices` is an InputError (draw()'s check, on the assembled list).
#include "baryviz/pipeline/draw.hpp"
#include "baryviz/pipeline/line_point_draw.hpp"
#include "baryviz/pipeline/topology.hpp"
#include "baryviz/util/error.hpp"

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace baryviz {

namespace detail {

// Appends the triangles of one run of `n` stream positions (no restart inside), their vertex
// numbers given by index_at(position).
template <class IndexAt>
void assemble_run(PrimitiveTopology topology, std::size_t n, IndexAt index_at, std::vector<std::uint32_t>& out) {
    auto push = [&](std::size_t a, std::size_t b, std::size_t c) {
        out.push_back(index_at(a));
        out.push_back(index_at(b));
        out.push_back(index_at(c));
    };
    switch (topology) {
        case PrimitiveTopology::triangles:
            for (std::size_t i = 0; i + 3 <= n; i += 3) push(i, i + 1, i + 2);
            break;
        case PrimitiveTopology::triangle_strip:
            for (std::size_t i = 0; i + 3 <= n; ++i) {
                if (i % 2 == 0) {
                    push(i, i + 1, i + 2);
                } else {
                    push(i + 1, i, i + 2);
                }
            }
            break;
        case PrimitiveTopology::triangle_fan:
            for (std::size_t i = 0; i + 3 <= n; ++i) push(0, i + 1, i + 2);
            break;
        case PrimitiveTopology::points:
            for (std::size_t i = 0; i < n; ++i) out.push_back(index_at(i));
            break;
        case PrimitiveTopology::lines:
            for (std::size_t i = 0; i + 2 <= n; i += 2) {
                out.push_back(index_at(i));
                out.push_back(index_at(i + 1));
            }
            break;
        case PrimitiveTopology::line_strip:
        case PrimitiveTopology::line_loop:
            for (std::size_t i = 0; i + 2 <= n; ++i) {
                out.push_back(index_at(i));
                out.push_back(index_at(i + 1));
            }
            if (topology == PrimitiveTopology::line_loop && n >= 2) {
                out.push_back(index_at(n - 1));
                out.push_back(index_at(0));
            }
            break;
    }
}

// The list topology draw() or draw_points_lines() takes for `topology`.
constexpr PrimitiveTopology assembled_topology(PrimitiveTopology topology) {
    if (is_triangle_topology(topology)) return PrimitiveTopology::triangles;
    return topology == PrimitiveTopology::points ? PrimitiveTopology::points : PrimitiveTopology::lines;
}

inline void check_topology(PrimitiveTopology topology) {
    if (!is_triangle_topology(topology)) {
        throw InputError("not a triangle topology: " + std::to_string(static_cast<int>(topology)));
    }
}

inline void check_any_topology(PrimitiveTopology topology) {
    if (!is_triangle_topology(topology) && topology != PrimitiveTopology::points && !is_line_topology(topology)) {
        throw InputError("unknown primitive topology " + std::to_string(static_cast<int>(topology)));
    }
}

}  // namespace detail

// The primitive list of an indexed stream (glDrawElements), restart applied: three vertex
// numbers a triangle, two a segment, one a point (assembled_topology says which list).
template <DrawIndex Index>
std::vector<std::uint32_t> assemble_primitive_list(PrimitiveTopology topology, std::span<const Index> indices,
                                                   PrimitiveRestart restart = {}) {
    detail::check_any_topology(topology);
    std::vector<std::uint32_t> out;
    out.reserve(3 * indices.size());
    std::size_t begin = 0;
    for (std::size_t i = 0; i <= indices.size(); ++i) {
        const bool run_ends = i == indices.size() || (restart.enabled && static_cast<std::uint32_t>(indices[i]) == restart.index);
        if (!run_ends) continue;
        const std::span<const Index> run = indices.subspan(begin, i - begin);
        detail::assemble_run(topology, run.size(), [&](std::size_t k) { return static_cast<std::uint32_t>(run[k]); }, out);
        begin = i + 1;
    }
    return out;
}

// The primitive list of `count` consecutive vertices (glDrawArrays), numbered from 0.
inline std::vector<std::uint32_t> assemble_primitive_list(PrimitiveTopology topology, std::uint32_t count) {
    detail::check_any_topology(topology);
    std::vector<std::uint32_t> out;
    out.reserve(3 * static_cast<std::size_t>(count));
    detail::assemble_run(topology, count, [](std::size_t k) { return static_cast<std::uint32_t>(k); }, out);
    return out;
}

// The triangle list of an indexed stream or of `count` vertices: assemble_primitive_list for the
// triangle topologies only (InputError for another).
template <DrawIndex Index>
std::vector<std::uint32_t> assemble_triangle_list(PrimitiveTopology topology, std::span<const Index> indices,
                                                  PrimitiveRestart restart = {}) {
    detail::check_topology(topology);
    return assemble_primitive_list(topology, indices, restart);
}
inline std::vector<std::uint32_t> assemble_triangle_list(PrimitiveTopology topology, std::uint32_t count) {
    detail::check_topology(topology);
    return assemble_primitive_list(topology, count);
}

// A geometry stage GS on triangles of In with a fragment stage FS that fits its output: a
// triangle-strip stage (shader.hpp) and a FragmentStage, or a point or line-strip stage
// (geometry_output.hpp) and the fragment stage its output takes.
template <class GS, class FS, class In>
concept AnyGeometryStage = (TriangleGeometryStage<GS, In> && FragmentStage<FS, typename GS::Output>) ||
                           (PointOrLineGeometryStage<GS, In> && GeometryOutputFragmentStage<FS, GS>);

namespace detail {

// Draws an assembled list: triangles through draw(), points and lines through draw_points_lines().
template <class VS, class GS, class FS>
void draw_assembled(Framebuffer& fb, const RenderState& state, const VS& vertex_shader, const GS& geometry_shader,
                    const FS& fragment_shader, std::span<const typename VS::Input> vertices, PrimitiveTopology topology,
                    const std::vector<std::uint32_t>& list, const PointLineState& raster) {
    using VOut = typename VS::Output;
    const std::span<const std::uint32_t> elements(list);
    if (is_triangle_topology(topology)) {
        if constexpr (TriangleGeometryStage<GS, VOut> && FragmentStage<FS, typename GS::Output>) {
            draw(fb, state, vertex_shader, geometry_shader, fragment_shader, vertices, elements);
        } else if constexpr (PointOrLineGeometryStage<GS, VOut> && GeometryOutputFragmentStage<FS, GS>) {
            draw(fb, state, vertex_shader, geometry_shader, fragment_shader, vertices, elements, raster);
        } else {
            throw InputError("draw: this fragment shader takes PointFragment: it draws points only");
        }
        return;
    }
    if constexpr (std::is_same_v<GS, PassThroughGeometry<VOut>>) {
        draw_points_lines(fb, state, vertex_shader, fragment_shader, vertices, assembled_topology(topology), elements, raster);
    } else {
        throw InputError("draw: a geometry stage takes triangles; points and lines are drawn without one");
    }
}

}  // namespace detail

// glDrawElements(topology, indices) with restart: draw() or draw_points_lines() of the
// assembled list; `raster` is glPointSize / glLineWidth (points and lines only).
template <class VS, class GS, class FS, DrawIndex Index>
    requires VertexStage<VS> && AnyGeometryStage<GS, FS, typename VS::Output>
void draw_elements(Framebuffer& fb, const RenderState& state, const VS& vertex_shader, const GS& geometry_shader,
                   const FS& fragment_shader, std::span<const typename VS::Input> vertices, PrimitiveTopology topology,
                   std::span<const Index> indices, PrimitiveRestart restart = {}, PointLineState raster = {}) {
    const std::vector<std::uint32_t> list = assemble_primitive_list(topology, indices, restart);
    detail::draw_assembled(fb, state, vertex_shader, geometry_shader, fragment_shader, vertices, topology, list, raster);
}

template <class VS, class FS, DrawIndex Index>
    requires VertexStage<VS> && PointFragmentStage<FS, typename VS::Output>
void draw_elements(Framebuffer& fb, const RenderState& state, const VS& vertex_shader, const FS& fragment_shader,
                   std::span<const typename VS::Input> vertices, PrimitiveTopology topology,
                   std::span<const Index> indices, PrimitiveRestart restart = {}, PointLineState raster = {}) {
    const std::vector<std::uint32_t> list = assemble_primitive_list(topology, indices, restart);
    detail::draw_assembled(fb, state, vertex_shader, PassThroughGeometry<typename VS::Output>{}, fragment_shader, vertices,
                           topology, list, raster);
}

namespace detail {
inline void check_array_range(std::size_t first, std::size_t count, std::size_t size) {
    if (first > size || count > size - first) {
        throw InputError("draw_arrays: vertices [" + std::to_string(first) + ", " + std::to_string(first) + " + " +
                         std::to_string(count) + ") lie beyond the " + std::to_string(size) + " given");
    }
    if (count > std::numeric_limits<std::uint32_t>::max()) throw InputError("draw_arrays: more than 2^32 - 1 vertices");
}

// draw_arrays' draw of vertices [first, first + count): the shader sees the subspan, so a shader
// that reads gl_VertexID is given first + i for its vertex i (GL 4.6 §10.4: gl_VertexID of
// glDrawArrays is the vertex's position in the buffer, first included); a shader that does not
// read it is called as it is.
template <class VS, class GS, class FS>
void draw_array_range(Framebuffer& fb, const RenderState& state, const VS& vertex_shader, const GS& geometry_shader,
                      const FS& fragment_shader, std::span<const typename VS::Input> vertices, PrimitiveTopology topology,
                      std::size_t first, std::size_t count, PointLineState raster) {
    check_array_range(first, count, vertices.size());
    const std::vector<std::uint32_t> list = assemble_primitive_list(topology, static_cast<std::uint32_t>(count));
    if constexpr (VertexStageTakesBuiltins<VS>) {
        draw_assembled(fb, state, FirstVertexShader<VS>{&vertex_shader, static_cast<std::uint32_t>(first)}, geometry_shader,
                       fragment_shader, vertices.subspan(first, count), topology, list, raster);
    } else {
        draw_assembled(fb, state, vertex_shader, geometry_shader, fragment_shader, vertices.subspan(first, count), topology,
                       list, raster);
    }
}
}  // namespace detail

// glDrawArrays(topology, first, count): vertices [first, first + count) of `vertices`.
template <class VS, class GS, class FS>
    requires VertexStage<VS> && AnyGeometryStage<GS, FS, typename VS::Output>
void draw_arrays(Framebuffer& fb, const RenderState& state, const VS& vertex_shader, const GS& geometry_shader,
                 const FS& fragment_shader, std::span<const typename VS::Input> vertices, PrimitiveTopology topology,
                 std::size_t first, std::size_t count, PointLineState raster = {}) {
    detail::draw_array_range(fb, state, vertex_shader, geometry_shader, fragment_shader, vertices, topology, first, count,
                             raster);
}

template <class VS, class FS>
    requires VertexStage<VS> && PointFragmentStage<FS, typename VS::Output>
void draw_arrays(Framebuffer& fb, const RenderState& state, const VS& vertex_shader, const FS& fragment_shader,
                 std::span<const typename VS::Input> vertices, PrimitiveTopology topology, std::size_t first,
                 std::size_t count, PointLineState raster = {}) {
    detail::draw_array_range(fb, state, vertex_shader, PassThroughGeometry<typename VS::Output>{}, fragment_shader, vertices,
                             topology, first, count, raster);
}

}  // namespace baryviz
