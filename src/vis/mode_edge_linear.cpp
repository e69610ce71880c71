// Mode `edge-linear` (Crouzeix–Raviart interpolation of edge data): shaders/edge_linear.hpp.
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/shaders/edge_linear.hpp"

namespace baryviz::vis::modes {

void draw_edge_linear(const Scene& scene, const Camera& camera, Framebuffer& fb) {
    const ModeInputs in = prepare_mode_inputs(scene, camera);
    draw(fb, scene.state, RegionVertexShader{in.view_projection}, WedgeGeometryShader{std::span<const glm::vec3>(in.per_face)},
         EdgeLinearFragmentShader{in.data}, std::span<const SurfaceVertex>(in.vertices),
         std::span<const std::uint32_t>(in.indices));
}

}  // namespace baryviz::vis::modes
