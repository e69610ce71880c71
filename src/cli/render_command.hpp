#pragma once
// `baryviz render`'s options and what they mean, in pieces the gallery shares: it builds each
// image from the very `render` command it prints under it, parsed by this code, so a caption's
// command makes that image by construction.
#include "args.hpp"

#include "baryviz/image/convert.hpp"
#include "baryviz/mesh/mesh.hpp"
#include "baryviz/pipeline/framebuffer.hpp"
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

// What `render` writes to -o: the colour target it renders into (--target; default rgba32f for
// a PFM, else rgba8) and whether the file is a PFM (--format; default: -o ends in .pfm). Throws
// InputError for a bad value. Checks no path.
struct RenderColorOutput {
    ColorFormat target = ColorFormat::rgba8;
    bool pfm = false;
};
RenderColorOutput render_color_output(const ArgParser& parser);

// The image the -o file holds, from the target's read-back `rendered` (ImageRGBA8 or
// ImageRGBA32F): an rgba8 target as it is in a PNG (ImageRGBA8) or as v / 255 in a PFM
// (ImageRGBA32F); an rgba32f target's floats as they are in a PFM, or clamped to 16 bits in a
// PNG (ImageRGBA16, to_rgba16).
AnyImage render_file_image(AnyImage rendered, bool pfm);

// The -o image of a parsed command, rendered on the CPU and not written: vis::render_image for an
// rgba8 target, the rgba32f target's floats otherwise, then render_file_image -- the pixels
// `baryviz render` writes (without --depth-out). Throws InputError as render would.
AnyImage render_color_image(const ArgParser& parser, const vis::Scene& scene, const vis::RenderMode& mode);

}  // namespace baryviz::cli
