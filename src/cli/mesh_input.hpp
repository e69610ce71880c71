#pragma once
// The mesh a command works on: a file (MESH positional) or a built-in shape (--shape S).
#include "args.hpp"

#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/mesh.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/util/atomic_file.hpp"
#include "baryviz/vis/scene.hpp"

#include <vector>

namespace baryviz::cli {

// Declares the MESH positional (optional), --shape, --weld and the limits' flags (--max-triangles,
// --max-vertices, --max-faces, --max-polygon-vertices, --max-file-bytes).
void add_mesh_input_options(ArgParser& parser);

// The limits as the flags set them (the library's defaults where not given).
void mesh_limits_from_arguments(const ArgParser& parser, LoadLimits& file, ShapeLimits& shape);

// The MESH file, if one is given, for refuse_output_onto_inputs.
std::vector<NamedInput> mesh_input_files(const ArgParser& parser);

// Loads the file (after check_input_file: a directory, FIFO or device is refused at once) or
// builds the shape (on `threads` threads where the shape's construction has parallel loops;
// 0 = all); exactly one of the two must be given (InputError otherwise).
Mesh mesh_from_arguments(const ArgParser& parser, int threads = 0);

// Mode texture's texture and the colour-map texture (vis/texture_mode.hpp, colormap.hpp):
// declares --texture FILE|checker and --colormap-texture.
void add_texture_options(ArgParser& parser);
// The --texture file, if one is given, for refuse_output_onto_inputs.
std::vector<NamedInput> texture_input_files(const ArgParser& parser);
// Sets scene.colormap_texture and, for mode texture, scene.texture: --texture FILE (a PNG),
// --texture checker (the built-in checker), else the MESH file's material map_Kd (an OBJ file:
// obj_diffuse_map), else, for a --shape, the checker. InputError (one line) for a MESH file
// without a map_Kd, a map or --texture file that cannot be read as a PNG, and what
// obj_diffuse_map refuses.
void apply_texture_options(const ArgParser& parser, const vis::RenderMode& mode, vis::Scene& scene);

}  // namespace baryviz::cli
