// Mode `edge-regions`: shaders/edge_regions.hpp.
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/shaders/edge_regions.hpp"

namespace baryviz::vis::modes {

void draw_edge_regions(const Scene& scene, const Camera& camera, Framebuffer& fb) {
    const ModeInputs in = prepare_mode_inputs(scene, camera);
    const bool halfedges = in.displayed.element == Element::halfedge;
    draw(fb, scene.state, RegionVertexShader{in.view_projection}, WedgeGeometryShader{std::span<const glm::vec3>(in.per_face)},
         EdgeRegionsFragmentShader{in.data, halfedges}, std::span<const SurfaceVertex>(in.vertices),
         std::span<const std::uint32_t>(in.indices));
}

}  // namespace baryviz::vis::modes
