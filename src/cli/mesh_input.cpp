#include "mesh_input.hpp"

#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/mesh/weld.hpp"
#include "baryviz/util/error.hpp"

#include <filesystem>

namespace baryviz::cli {

void add_mesh_input_options(ArgParser& parser) {
    parser.positional("MESH", std::string("a mesh file (") + supported_mesh_extensions() + "); or use --shape", false);
    parser.option("--shape", "NAME[:params]", "a built-in shape instead of a file (see 'baryviz shapes')");
    parser.flag("--weld", "merge vertices whose positions are identical before anything else");
}

std::vector<NamedInput> mesh_input_files(const ArgParser& parser) {
    if (const auto file = parser.positional_value("MESH")) return {{"MESH", *file}};
    return {};
}

Mesh mesh_from_arguments(const ArgParser& parser, int threads) {
    const auto file = parser.positional_value("MESH");
    const bool shape = parser.has("--shape");
    if (file && shape) throw InputError("give either a MESH file or --shape, not both");
    if (!file && !shape) throw InputError("no mesh: give a MESH file or --shape NAME (see 'baryviz shapes')");
    LoadOptions options;
    options.weld = parser.has("--weld");
    if (file) {
        std::error_code ignored;  // a missing file is the loader's to report, as it always has
        if (std::filesystem::exists(*file, ignored)) check_input_file("MESH", *file);
        return load_mesh(*file, options);
    }
    Mesh mesh = make_shape(parser.get("--shape"), threads);
    if (options.weld) weld_vertices(mesh);
    return mesh;
}

}  // namespace baryviz::cli
