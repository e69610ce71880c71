#include "baryviz/mesh/load.hpp"

#include "baryviz/mesh/weld.hpp"
#include "baryviz/util/error.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace baryviz {

const char* supported_mesh_extensions() { return ".obj, .off, .ply"; }

Mesh load_mesh(const std::string& path, const LoadOptions& options) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    Mesh mesh;
    if (ext == ".obj") {
        mesh = load_obj(path);
    } else if (ext == ".off") {
        mesh = load_off(path);
    } else if (ext == ".ply") {
        mesh = load_ply(path);
    } else {
        throw InputError(path + ": unknown mesh file extension '" + ext + "' (supported: " +
                         supported_mesh_extensions() + ")");
    }
    if (options.weld) {
        weld_vertices(mesh);
        validate_mesh(mesh);  // a mesh whose every face collapsed is an empty mesh
    }
    return mesh;
}

}  // namespace baryviz
