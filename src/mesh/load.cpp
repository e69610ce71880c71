#include "baryviz/mesh/load.hpp"

#include "baryviz/mesh/text_scan.hpp"
#include "baryviz/mesh/weld.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/util/message.hpp"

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
        mesh = load_obj(path, options.limits);
    } else if (ext == ".off") {
        mesh = load_off(path, options.limits);
    } else if (ext == ".ply") {
        mesh = load_ply(path, options.limits);
    } else {
        throw InputError(text_scan::shown_path(path) + ": unknown mesh file extension " + quoted_text(ext, 64) +
                         " (supported: " + supported_mesh_extensions() + ")");
    }
    if (options.weld) {
        weld_vertices(mesh);
        validate_mesh(mesh);  // a mesh whose every face collapsed is an empty mesh
    }
    return mesh;
}

}  // namespace baryviz
