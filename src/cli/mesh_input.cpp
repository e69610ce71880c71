#include "mesh_input.hpp"

#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/mesh/weld.hpp"
#include "baryviz/util/error.hpp"

namespace baryviz::cli {

void add_mesh_input_options(ArgParser& parser) {
    parser.positional("MESH", std::string("a mesh file (") + supported_mesh_extensions() + "); or use --shape", false);
    parser.option("--shape", "NAME[:params]", "a built-in shape instead of a file (see 'baryviz shapes')");
    parser.flag("--weld", "merge vertices whose positions are identical before anything else");
}

Mesh mesh_from_arguments(const ArgParser& parser, int threads) {
    const auto file = parser.positional_value("MESH");
    const bool shape = parser.has("--shape");
    if (file && shape) throw InputError("give either a MESH file or --shape, not both");
    if (!file && !shape) throw InputError("no mesh: give a MESH file or --shape NAME (see 'baryviz shapes')");
    LoadOptions options;
    options.weld = parser.has("--weld");
    if (file) return load_mesh(*file, options);
    Mesh mesh = make_shape(parser.get("--shape"), threads);
    if (options.weld) weld_vertices(mesh);
    return mesh;
}

}  // namespace baryviz::cli
