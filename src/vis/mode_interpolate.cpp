// Mode `interpolate` (thesis §1.4): shaders/interpolate.hpp.
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/shaders/interpolate.hpp"

namespace baryviz::vis::modes {

void draw_interpolate(const Scene& scene, const Camera& camera, Framebuffer& fb) {
    const ModeInputs in = prepare_mode_inputs(scene, camera);
    const InterpolateSource source = !in.has_data ? InterpolateSource::buffer_color
                                     : scene.interpolation == InterpolationRoute::color ? InterpolateSource::vertex_color
                                                                                         : InterpolateSource::value;
    draw(fb, scene.state, InterpolateVertexShader{in.view_projection, source, in.data.map, in.data.range},
         InterpolateFragmentShader{in.data, source}, std::span<const SurfaceVertex>(in.vertices),
         std::span<const std::uint32_t>(in.indices));
}

}  // namespace baryviz::vis::modes
