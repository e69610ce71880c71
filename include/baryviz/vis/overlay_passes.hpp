#pragma once
// The drawing passes of a scene with GL-primitive overlays or a translucent mode: the mesh's
// edges as GL lines (`--wireframe-style lines`), its vertices as GL points (`--points`), and the
// mode blended over the Phong-lit surface (`--blend OPACITY`). Both backends follow the same
// plan (plan_overlay_passes): the reference here (draw_scene_passes), the OpenGL backend in
// src/gl/renderer.cpp with the same RenderStates through gl::apply_render_state.
//
// The passes, in order (a pass is skipped when the scene does not ask for it):
//   1. underlay  (--blend, every mode but phong): mode phong, opaque, without overlays or data;
//   2. surface   the mode as it always draws, blended over pass 1 with
//                glBlendFuncSeparate(CONSTANT_ALPHA, ONE_MINUS_CONSTANT_ALPHA, ONE, ZERO) and
//                glBlendColor(0, 0, 0, OPACITY) -- that is, result = OPACITY·mode + (1 −
//                OPACITY)·phong per RGB channel, alpha the mode's (GL 4.6 §17.3.6, tables 17.1,
//                17.2) -- at depth test LEQUAL, so only the front surface blends: every mode draws
//                the mesh's triangles with the same clip positions (clip_position), so each
//                pixel's fragment of the front surface has pass 1's depth exactly;
//   3. lines     the mesh's undirected edges (MeshTopology::edges, each once, in its order) as
//                GL_LINES of wireframe_width pixels (GL 4.6 §14.5.2.1, line_point_draw.hpp), in
//                kWireframeLineColor;
//   4. points    every vertex as a GL point of point_size pixels (GL 4.6 §14.4), in kPointColor.
// Passes 3 and 4 are blended at OPACITY with --blend (the same factors), opaque without.
//
// Hidden-line handling, the standard technique (GL 4.6 §14.6.5; the OpenGL Programming Guide's
// "polygon offset" recipe): when lines or points are drawn, passes 1 and 2 draw with polygon
// offset fill, units 1 and factor 1 or more (surface_offset_factor: every surface fragment moved
// back by factor times its triangle's largest depth slope per pixel plus one step of the depth
// buffer), and passes 3 and 4 test depth with LEQUAL and write none. So an edge of the front
// surface is not hidden by the triangles it borders, and edges and vertices behind the surface are.
//
// Colours: the lines are the derivative wireframe's dark grey (OverlayUniforms::wireframe_color),
// so both wireframe styles look alike; the points are magenta. Both are far from the isolines'
// light core and dark halo (overlays.hpp) and from every colour map's hues but the darkest.
//
// With --samples N the passes draw into the multisampled framebuffer: lines and points are
// covered per sample (line_point_draw.hpp: GL 4.6 §14.4.3, §14.5.4), depth and stencil per sample.
//
// What it does NOT do: antialiased (GL_LINE_SMOOTH) points and lines, lines for region borders
// or isolines (those stay derivative-based), per-element colours.
//
// Limits: the offset is exact for a plane. Where the surface folds towards the viewer (a concave
// edge seen at a grazing angle) a wide line or point can be partly hidden by the neighbouring
// triangles; where the front surface is steep and the back close behind it (near silhouettes)
// the offset can let a back edge or vertex show. The depth buffer (`--depth-out`) holds the
// offset surface's depth when lines or points are drawn; --blend uses the stencil buffer.
#include "baryviz/mesh/topology.hpp"
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/pipeline/render_state.hpp"
#include "baryviz/pipeline/topology.hpp"
#include "baryviz/vis/camera.hpp"
#include "baryviz/vis/scene.hpp"

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

namespace baryviz::vis {

// The colours of the GL-primitive overlays (alpha 1; with --blend the blend constant's alpha
// is the opacity).
inline const glm::vec4 kWireframeLineColor{0.06f, 0.06f, 0.08f, 1.0f};
inline const glm::vec4 kPointColor{0.9f, 0.1f, 0.6f, 1.0f};

// The surface's glPolygonOffset(factor, 1) under lines and points: factor 1 (the standard
// recipe) for lines of width 1, kLineOffsetPerPixel · width for wider ones (a fragment of a line
// w pixels wide lies up to w/2 pixels off the segment in the minor direction, and on a plane the
// depth there differs from the segment's by at most (1 + √2)/4 · w · DZ; w rounded, or as given
// when multisampled, whichever is larger), and the point size for
// points (a square's corner is size/2 off in x and in y: at most size · DZ). So on a plane no
// fragment of a line or a point is hidden by the surface it lies on (tests/vis).
inline constexpr float kLineOffsetPerPixel = 0.625f;  // >= (1 + √2)/4 = 0.6036
float surface_offset_factor(const Scene& scene);

// With --blend each pass blends a pixel at most once (two triangles of one depth at a silhouette,
// segments meeting at a vertex, overlapping points would blend twice): the stencil test
// (GL_GREATER, GL_REPLACE) against these references, the stencil cleared to 0 with the image.
inline constexpr int kSurfaceStencil = 1, kLinesStencil = 2, kPointsStencil = 3;

// --point-size and --blend accept these (validate_scene).
inline constexpr float kMinPointSize = 1.0f, kMaxPointSize = 64.0f;

// Whether the scene needs more than the mode's one draw: lines, points or --blend.
bool has_overlay_passes(const Scene& scene);

// The blending of passes 2-4 at `opacity`: ADD, (CONSTANT_ALPHA, ONE_MINUS_CONSTANT_ALPHA) on
// RGB, (ONE, ZERO) on alpha; the constant is (0, 0, 0, opacity) (RenderState::blend_constant).
BlendState overlay_blend();

// The plan both backends draw: which passes, and the fixed-function state of each (the scene's
// state with depth test, depth write, polygon offset and blending changed as above).
struct OverlayPasses {
    bool underlay = false;  // pass 1 (mode phong)
    bool lines = false, points = false;
    RenderState underlay_state, surface_state, lines_state, points_state;  // passes 1 to 4
    PointLineState raster;  // glLineWidth(wireframe_width), glPointSize(point_size)
};
OverlayPasses plan_overlay_passes(const Scene& scene, const RenderMode& mode);

// The underlay's scene: `scene` without data, overlays and colour bar, in underlay_state.
Scene underlay_scene(const Scene& scene, const OverlayPasses& plan);

// GL_LINES indices of the mesh's edges: (min, max) of every edge of `topology`, in its order.
std::vector<std::uint32_t> wireframe_line_indices(const MeshTopology& topology);

// The reference's draw of the scene (prepared: geometry set, viewport the image) into `fb`: the
// mode's draw function alone when has_overlay_passes is false (so every image without the new
// options is unchanged), else the passes above. render() and render_into() call it.
void draw_scene_passes(const Scene& scene, const RenderMode& mode, const Camera& camera, Framebuffer& fb);

}  // namespace baryviz::vis
