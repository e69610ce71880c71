// The passes of lines, points and --blend (overlay_passes.hpp).
#include "baryviz/vis/overlay_passes.hpp"

#include "baryviz/pipeline/draw_primitives.hpp"
#include "baryviz/vis/shaders/debug.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <string_view>

namespace baryviz::vis {

namespace {

// The lines' and points' fragment shader: one colour (GLSL: overlay_color.frag.glsl). It takes
// any fragment, so it serves points (PointFragment) and lines alike.
struct OverlayColorFragmentShader {
    static constexpr bool uses_derivatives = false;
    glm::vec4 color;
    template <class F>
    FragmentResult operator()(const F&, glm::vec4& out) const {
        out = color;
        return FragmentResult::keep;
    }
};

std::vector<glm::vec3> float_positions(const Mesh& mesh) {
    // The same conversion as prepare_mode_inputs' SurfaceVertex::position, so a vertex's clip
    // position is the surface's, bit for bit.
    std::vector<glm::vec3> out;
    out.reserve(mesh.positions.size());
    for (const glm::dvec3& p : mesh.positions) out.emplace_back(p);
    return out;
}

}  // namespace

bool has_overlay_passes(const Scene& scene) { return scene.wireframe_lines || scene.points || scene.blend.has_value(); }

BlendState overlay_blend() {
    BlendState b;
    b.enabled = true;
    b.equation_rgb = b.equation_alpha = BlendEquation::add;
    b.src_rgb = BlendFactor::constant_alpha;
    b.dst_rgb = BlendFactor::one_minus_constant_alpha;
    b.src_alpha = BlendFactor::one;
    b.dst_alpha = BlendFactor::zero;
    return b;
}

namespace {

// Each pixel's colour is blended at most once per pass: the stencil test passes where the stored
// value is below `ref` and replaces it by `ref` (GL_GREATER, GL_REPLACE on depth pass).
StencilState blend_once(int ref) {
    StencilState st;
    st.enabled = true;
    st.front.function = StencilFunction::greater;  // passes when ref > stored
    st.front.ref = ref;
    st.front.dppass = StencilOp::replace;
    st.back = st.front;
    return st;
}

}  // namespace

float surface_offset_factor(const Scene& scene) {
    float factor = 1.0f;
    if (scene.wireframe_lines) {
        // The width as the rasterizer takes it: rounded, at least 1, single-sample (GL 4.6
        // §14.5.2.1); as it is, multisampled (§14.5.4). The larger of the two.
        const float w = std::max({1.0f, std::floor(scene.wireframe_width + 0.5f), scene.wireframe_width});
        factor = std::max(factor, kLineOffsetPerPixel * w);
    }
    if (scene.points) factor = std::max(factor, scene.point_size);
    return factor;
}

OverlayPasses plan_overlay_passes(const Scene& scene, const RenderMode& mode) {
    OverlayPasses plan;
    plan.lines = scene.wireframe_lines;
    plan.points = scene.points;
    const bool blend = scene.blend.has_value();
    // Mode phong is the lit surface itself: it is drawn once, opaque.
    plan.underlay = blend && mode.name != std::string_view("phong");
    const bool offset = plan.lines || plan.points;
    const PolygonOffset surface_offset{.fill = true, .factor = surface_offset_factor(scene), .units = 1.0f};

    plan.underlay_state = scene.state;
    if (offset) plan.underlay_state.polygon_offset = surface_offset;
    plan.underlay_state.blend = BlendState{};

    plan.surface_state = scene.state;
    if (offset) plan.surface_state.polygon_offset = surface_offset;
    if (plan.underlay) {
        if (plan.surface_state.depth_test == DepthTest::less) plan.surface_state.depth_test = DepthTest::less_equal;
        plan.surface_state.blend = overlay_blend();
        plan.surface_state.blend_constant = glm::vec4(0.0f, 0.0f, 0.0f, *scene.blend);
        plan.surface_state.stencil = blend_once(kSurfaceStencil);
    }

    plan.lines_state = scene.state;
    plan.lines_state.polygon_offset = PolygonOffset{};
    if (plan.lines_state.depth_test != DepthTest::off) plan.lines_state.depth_test = DepthTest::less_equal;
    plan.lines_state.depth_write = false;
    if (blend) {
        plan.lines_state.blend = overlay_blend();
        plan.lines_state.blend_constant = glm::vec4(0.0f, 0.0f, 0.0f, *scene.blend);
    }
    plan.points_state = plan.lines_state;
    if (blend) {
        plan.lines_state.stencil = blend_once(kLinesStencil);
        plan.points_state.stencil = blend_once(kPointsStencil);
    }
    plan.raster.line_width = scene.wireframe_width;
    plan.raster.point_size = scene.point_size;
    return plan;
}

Scene underlay_scene(const Scene& scene, const OverlayPasses& plan) {
    Scene u = scene;
    u.data.reset();
    u.average_to_vertices = false;
    u.wireframe = false;
    u.wireframe_lines = false;
    u.points = false;
    u.borders = false;
    u.isolines = 0;
    u.colorbar = false;
    u.blend.reset();
    u.state = plan.underlay_state;
    return u;
}

std::vector<std::uint32_t> wireframe_line_indices(const MeshTopology& topology) {
    std::vector<std::uint32_t> out;
    out.reserve(2 * topology.edges.size());
    for (const Edge& e : topology.edges) {
        out.push_back(e[0]);
        out.push_back(e[1]);
    }
    return out;
}

void draw_scene_passes(const Scene& scene, const RenderMode& mode, const Camera& camera, Framebuffer& fb) {
    if (!has_overlay_passes(scene)) {
        mode.draw(scene, camera, fb);
        return;
    }
    const OverlayPasses plan = plan_overlay_passes(scene, mode);
    if (plan.underlay) {
        const Scene u = underlay_scene(scene, plan);
        render_mode_by_name("phong").draw(u, camera, fb);
    }
    {
        Scene s = scene;
        s.state = plan.surface_state;
        mode.draw(s, camera, fb);
    }
    if (!plan.lines && !plan.points) return;
    const std::vector<glm::vec3> positions = float_positions(*scene.mesh);
    const std::span<const glm::vec3> vertices(positions);
    const PositionVertexShader vs{camera.view_projection};
    if (plan.lines) {
        const std::vector<std::uint32_t> indices = wireframe_line_indices(scene.geometry->topology);
        draw_elements(fb, plan.lines_state, vs, OverlayColorFragmentShader{kWireframeLineColor}, vertices,
                      PrimitiveTopology::lines, std::span<const std::uint32_t>(indices), PrimitiveRestart{}, plan.raster);
    }
    if (plan.points) {
        draw_arrays(fb, plan.points_state, vs, OverlayColorFragmentShader{kPointColor}, vertices, PrimitiveTopology::points,
                    0, positions.size(), plan.raster);
    }
}

}  // namespace baryviz::vis
