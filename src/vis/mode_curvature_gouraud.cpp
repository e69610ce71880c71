// Mode `curvature-gouraud` (thesis §3.5): shaders/curvature_gouraud.hpp.
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/shaders/curvature_gouraud.hpp"

namespace baryviz::vis::modes {

void draw_curvature_gouraud(const Scene& scene, const Camera& camera, Framebuffer& fb) {
    const ModeInputs in = prepare_mode_inputs(scene, camera);
    const InterpolateSource source =
        scene.interpolation == InterpolationRoute::color ? InterpolateSource::vertex_color : InterpolateSource::value;
    draw(fb, scene.state, CurvatureGouraudVertexShader{in.view_projection, source, in.data.map, in.data.range},
         CurvatureGouraudFragmentShader{in.data, source}, std::span<const SurfaceVertex>(in.vertices),
         std::span<const std::uint32_t>(in.indices));
}

}  // namespace baryviz::vis::modes
