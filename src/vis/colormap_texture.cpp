// Scene::colormap_texture: the scene's map replaced by its texture variant (colormap_texture.hpp).
#include "baryviz/vis/colormap_texture.hpp"

#include <string>

namespace baryviz::vis {

void use_colormap_texture(Scene& scene) {
    if (!scene.colormap_texture || !scene.data || scene.geometry == nullptr) return;
    if (scene.colormap.ends_with(kColormapTextureSuffix)) return;
    const ElementData shown = displayed_data(scene, *scene.geometry);
    scene.colormap = std::string(colormap_texture_variant(*data_coloring(scene, shown).map).name());
}

}  // namespace baryviz::vis
