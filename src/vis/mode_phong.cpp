// Mode `phong` (thesis §1.3): shaders/phong.hpp.
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/shaders/phong.hpp"

namespace baryviz::vis::modes {

void draw_phong(const Scene& scene, const Camera& camera, Framebuffer& fb) {
    const ModeInputs in = prepare_mode_inputs(scene, camera);
    draw(fb, scene.state, PhongVertexShader{in.view_projection}, PhongFragmentShader{in.phong, in.overlay},
         std::span<const SurfaceVertex>(in.vertices), std::span<const std::uint32_t>(in.indices));
}

}  // namespace baryviz::vis::modes
