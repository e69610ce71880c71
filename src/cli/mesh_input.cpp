#include "mesh_input.hpp"

#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/mesh/weld.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/texture_mode.hpp"

#include <cstdint>
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <memory>
#include <string>

namespace baryviz::cli {

void add_mesh_input_options(ArgParser& parser) {
    parser.positional("MESH", std::string("a mesh file (") + supported_mesh_extensions() + "); or use --shape", false);
    parser.option("--shape", "NAME[:params]", "a built-in shape instead of a file (see 'baryviz shapes')");
    parser.flag("--weld", "merge vertices whose positions are identical before anything else");
    // The caps on what an input may make baryviz do (mesh/load.hpp and mesh/shapes.hpp, "Limits").
    const LoadLimits file;
    const ShapeLimits shape;
    parser.option("--max-triangles", "N",
                  "refuse a mesh with more triangles (default " + std::to_string(file.max_triangles) + " from a file, " +
                      std::to_string(shape.max_triangles) + " for a --shape)");
    parser.option("--max-vertices", "N", "refuse a mesh file with more vertices", std::to_string(file.max_vertices));
    parser.option("--max-faces", "N", "refuse a mesh file with more faces (polygons)", std::to_string(file.max_faces));
    parser.option("--max-polygon-vertices", "N", "refuse a mesh file with a face of more vertices",
                  std::to_string(file.max_polygon_vertices));
    parser.option("--max-file-bytes", "N", "refuse a larger mesh or data file before reading it", std::to_string(file.max_file_bytes));
}

namespace {

// Up to 2^40 of anything: far beyond what fits in memory, and no overflow in the loaders' sums.
constexpr long long kMaxLimit = 1LL << 40;

std::uint64_t limit_flag(const ArgParser& parser, const std::string& flag, std::uint64_t fallback) {
    return parser.has(flag) ? static_cast<std::uint64_t>(parser.get_int(flag, 1, kMaxLimit)) : fallback;
}

}  // namespace

void mesh_limits_from_arguments(const ArgParser& parser, LoadLimits& file, ShapeLimits& shape) {
    file.max_triangles = limit_flag(parser, "--max-triangles", file.max_triangles);
    shape.max_triangles = limit_flag(parser, "--max-triangles", shape.max_triangles);
    file.max_vertices = limit_flag(parser, "--max-vertices", file.max_vertices);
    file.max_faces = limit_flag(parser, "--max-faces", file.max_faces);
    file.max_polygon_vertices = limit_flag(parser, "--max-polygon-vertices", file.max_polygon_vertices);
    file.max_file_bytes = limit_flag(parser, "--max-file-bytes", file.max_file_bytes);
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
    ShapeLimits shape_limits;
    mesh_limits_from_arguments(parser, options.limits, shape_limits);
    if (file) {
        std::error_code ignored;  // a missing file is the loader's to report, as it always has
        if (std::filesystem::exists(*file, ignored)) check_input_file("MESH", *file);
        return load_mesh(*file, options);
    }
    Mesh mesh = make_shape(parser.get("--shape"), threads, shape_limits);
    if (options.weld) weld_vertices(mesh);
    return mesh;
}

void add_texture_options(ArgParser& parser) {
    parser.option("--texture", "FILE|checker",
                  "mode texture: the PNG to sample at the mesh's texture coordinates (bottom row at v = 0), or "
                  "'checker' for the built-in 8x8 checker; default: the OBJ material's map_Kd, the checker for a --shape");
    parser.flag("--colormap-texture", "data modes: look the colour map up in a 1D RGBA32F texture of its table "
                                      "(GL_LINEAR, CLAMP_TO_EDGE), as a GPU can, instead of in the table");
}

std::vector<NamedInput> texture_input_files(const ArgParser& parser) {
    if (parser.has("--texture") && parser.get("--texture") != vis::kBuiltinCheckerName) {
        return {{"--texture", parser.get("--texture")}};
    }
    return {};
}

void apply_texture_options(const ArgParser& parser, const vis::RenderMode& mode, vis::Scene& scene) {
    scene.colormap_texture = parser.has("--colormap-texture");
    if (mode.uniforms != vis::UniformSet::texture) return;
    scene.texture = nullptr;  // the built-in checker
    if (parser.has("--texture")) {
        const std::string file = parser.get("--texture");
        if (file == vis::kBuiltinCheckerName) return;
        std::error_code ignored;  // a missing file is the PNG reader's to report
        if (std::filesystem::exists(file, ignored)) check_input_file("--texture", file);
        scene.texture = std::make_shared<const Texture>(vis::read_texture_png(file));
        return;
    }
    const auto mesh_file = parser.positional_value("MESH");
    if (!mesh_file) return;  // a --shape
    std::string ext = std::filesystem::path(*mesh_file).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    LoadLimits limits;
    ShapeLimits shape_limits;
    mesh_limits_from_arguments(parser, limits, shape_limits);
    const std::optional<std::string> map = ext == ".obj" ? obj_diffuse_map(*mesh_file, limits) : std::nullopt;
    if (!map) {
        throw InputError("mode texture: " + *mesh_file + " names no texture (no material with a map_Kd at its first "
                         "face); give --texture FILE.png or --texture checker");
    }
    try {
        scene.texture = std::make_shared<const Texture>(vis::read_texture_png(*map));
    } catch (const InputError& e) {
        throw InputError("map_Kd of " + *mesh_file + ": " + e.what());
    }
}

}  // namespace baryviz::cli
