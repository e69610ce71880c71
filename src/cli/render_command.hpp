#pragma once
// `baryviz render`'s options and what they mean, in pieces the gallery shares: it builds each
// image from the very `render` command it prints under it, parsed by this code, so a caption's
// command makes that image by construction.
#include "args.hpp"

#include "baryviz/mesh/mesh.hpp"
#include "baryviz/vis/scene.hpp"

#include <string>
#include <vector>

namespace baryviz::cli {

// Declares every option of `baryviz render`.
void add_render_options(ArgParser& parser);

// `words` (a command without its leading "baryviz": "render", then the arguments) parsed with
// render's options; throws InputError as `baryviz render` would.
ArgParser parse_render_command(std::vector<std::string> words);

// The mesh the parsed command names: loaded or built (mesh_input.hpp), posed by --view,
// reoriented by --outward.
Mesh render_mesh(const ArgParser& parser, int threads);

// The scene the parsed command describes -- size, camera, fixed-function state, background,
// data, colouring and overlays -- drawn on `mesh` with its `geometry`, which must outlive it.
vis::Scene render_scene(const ArgParser& parser, const vis::RenderMode& mode, const Mesh& mesh,
                        const vis::MeshGeometry& geometry);

}  // namespace baryviz::cli
