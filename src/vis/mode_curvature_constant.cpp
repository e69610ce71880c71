// Mode `curvature-constant` (thesis §3.4, listing 5 with the max diagram of §3.1):
// shaders/curvature_constant.hpp.
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/shaders/curvature_constant.hpp"

namespace baryviz::vis::modes {

void draw_curvature_constant(const Scene& scene, const Camera& camera, Framebuffer& fb) {
    const ModeInputs in = prepare_mode_inputs(scene, camera);
    const bool corners = in.displayed.element == Element::corner;
    draw(fb, scene.state, CurvatureVertexShader{in.view_projection, in.data.map, in.data.range},
         WedgeGeometryShader{std::span<const glm::vec3>(in.per_face)}, CurvatureConstantFragmentShader{in.data, corners},
         std::span<const SurfaceVertex>(in.vertices), std::span<const std::uint32_t>(in.indices));
}

}  // namespace baryviz::vis::modes
