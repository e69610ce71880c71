#pragma once
// `--colormap-texture` (Scene::colormap_texture): a scene whose data modes look their colour
// map up in a 1D texture of its table (colormap.hpp, "The colour map as a 1D texture").
//
// Both backends call use_colormap_texture on the scene they prepare (vis::render,
// gl::Renderer::draw): the scene's map -- the one data_coloring resolves, automatic included --
// is replaced by its texture variant by name ("viridis" -> "viridis:texture"), so every mode,
// the colour bar and the GL program built for the map take the texture route.
//
// What it does NOT do: anything for a scene without data (no lookups), or for a map already a
// texture variant (the call is idempotent).
#include "baryviz/vis/scene.hpp"

namespace baryviz::vis {

// `scene.geometry` must be set (data_coloring needs the displayed data).
void use_colormap_texture(Scene& scene);

}  // namespace baryviz::vis
