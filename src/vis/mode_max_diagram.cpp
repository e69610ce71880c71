// Mode `max-diagram` (thesis §3.1, listing 1): shaders/max_diagram.hpp.
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/shaders/max_diagram.hpp"

namespace baryviz::vis::modes {

void draw_max_diagram(const Scene& scene, const Camera& camera, Framebuffer& fb) {
    const ModeInputs in = prepare_mode_inputs(scene, camera);
    draw(fb, scene.state, RegionVertexShader{in.view_projection}, WedgeGeometryShader{},
         MaxDiagramFragmentShader{in.data}, std::span<const SurfaceVertex>(in.vertices),
         std::span<const std::uint32_t>(in.indices));
}

}  // namespace baryviz::vis::modes
