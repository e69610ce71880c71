// Mode `gouraud` (thesis §1.6): shaders/gouraud.hpp.
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/shaders/gouraud.hpp"

namespace baryviz::vis::modes {

void draw_gouraud(const Scene& scene, const Camera& camera, Framebuffer& fb) {
    const ModeInputs in = prepare_mode_inputs(scene, camera);
    draw(fb, scene.state, GouraudVertexShader{in.view_projection, in.phong}, GouraudFragmentShader{in.overlay},
         std::span<const SurfaceVertex>(in.vertices), std::span<const std::uint32_t>(in.indices));
}

}  // namespace baryviz::vis::modes
