// Mode `vertex-flat` (thesis §3.2, listings 2–4): shaders/vertex_flat.hpp.
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/shaders/vertex_flat.hpp"

namespace baryviz::vis::modes {

void draw_vertex_flat(const Scene& scene, const Camera& camera, Framebuffer& fb) {
    const ModeInputs in = prepare_mode_inputs(scene, camera);
    draw(fb, scene.state, VertexFlatVertexShader{in.view_projection, in.phong}, WedgeGeometryShader{},
         VertexFlatFragmentShader{in.overlay}, std::span<const SurfaceVertex>(in.vertices),
         std::span<const std::uint32_t>(in.indices));
}

}  // namespace baryviz::vis::modes
