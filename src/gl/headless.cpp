// HeadlessRenderer (headless.hpp): a context, a renderer, and the colour bar as vis::render_image adds it.
#include "baryviz/gl/headless.hpp"

#include "baryviz/vis/colorbar.hpp"

#include <optional>

namespace baryviz::gl {

HeadlessRenderer::HeadlessRenderer(EglPlatform platform, SourceOverrides overrides)
    : context_(platform), renderer_(std::move(overrides)) {}

ImageRGBA8 HeadlessRenderer::render(const vis::Scene& scene, const vis::RenderMode& mode, const vis::Camera& camera) {
    context_.make_current();
    return renderer_.render(scene, mode, camera);
}

ImageRGBA8 HeadlessRenderer::render_image(const vis::Scene& scene, const vis::RenderMode& mode) {
    vis::validate_scene(scene, mode);
    vis::Scene s = scene;
    std::optional<vis::MeshGeometry> owned;
    if (s.geometry == nullptr) {
        owned = vis::build_mesh_geometry(*s.mesh, s.state.threads);
        s.geometry = &*owned;
    }
    ImageRGBA8 image = render(s, mode, vis::scene_camera(s));
    if (!s.colorbar || !s.data) return image;
    const vis::ElementData shown = vis::displayed_data(s, *s.geometry);
    const vis::DataColoring coloring = vis::data_coloring(s, shown);
    vis::ColorBar bar;
    bar.map = coloring.map;
    bar.range = coloring.range;
    bar.values = shown.values;
    bar.title = shown.name;
    bar.background = s.background;
    return vis::append_colorbar(image, bar);
}

}  // namespace baryviz::gl
