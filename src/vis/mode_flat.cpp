// Mode `flat` (thesis §1.5): shaders/flat.hpp.
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/shaders/flat.hpp"

namespace baryviz::vis::modes {

void draw_flat(const Scene& scene, const Camera& camera, Framebuffer& fb) {
    const ModeInputs in = prepare_mode_inputs(scene, camera);
    draw(fb, scene.state, FlatVertexShader{in.view_projection}, FlatGeometryShader{in.phong},
         FlatFragmentShader{in.overlay}, std::span<const SurfaceVertex>(in.vertices),
         std::span<const std::uint32_t>(in.indices));
}

}  // namespace baryviz::vis::modes
