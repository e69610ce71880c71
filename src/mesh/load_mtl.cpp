// An OBJ file's diffuse texture: its `mtllib` and `usemtl` lines, and the material's `map_Kd`
// read by tinyobjloader's MTL parser (load.hpp, obj_diffuse_map).
#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/text_scan.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/util/message.hpp"

#include <tiny_obj_loader.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace baryviz {

namespace {

// The rest of the line after the keyword, without its leading and trailing blanks.
std::string_view rest_of_line(std::string_view rest) {
    while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
    while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\t')) rest.remove_suffix(1);
    return rest;
}

std::string relative_to(const std::string& file, const std::string& name) {
    const std::filesystem::path p(name);
    if (p.is_absolute()) return name;
    return (std::filesystem::path(file).parent_path() / p).lexically_normal().string();
}

}  // namespace

std::optional<std::string> obj_diffuse_map(const std::string& obj_path, const LoadLimits& limits) {
    const std::string shown = text_scan::shown_path(obj_path);
    const std::string text = text_scan::read_file(obj_path, limits.max_file_bytes);
    std::vector<std::pair<std::size_t, std::string>> libraries;  // (line, file name)
    std::string material;
    std::size_t material_line = 0;
    std::string current;
    std::size_t current_line = 0;
    text_scan::Lines lines(text);
    std::string_view line;
    while (lines.next(line)) {
        std::string_view rest = line;
        const auto keyword = text_scan::next_token(rest);
        if (keyword == "mtllib") {
            // Several files may follow; names with blanks are not supported (the OBJ format has no quoting).
            for (auto token = text_scan::next_token(rest); !token.empty(); token = text_scan::next_token(rest)) {
                libraries.emplace_back(lines.number(), std::string(token));
            }
        } else if (keyword == "usemtl") {
            current = std::string(rest_of_line(rest));
            current_line = lines.number();
        } else if (keyword == "f" && material.empty()) {
            if (current.empty()) return std::nullopt;  // the first face has no material
            material = current;
            material_line = current_line;
        }
    }
    if (material.empty()) return std::nullopt;
    for (const auto& [line_number, library] : libraries) {
        const std::string mtl_path = relative_to(obj_path, library);
        std::string mtl;
        try {
            mtl = text_scan::read_file(mtl_path, limits.max_file_bytes);
        } catch (const InputError& e) {
            throw InputError(shown + ":" + std::to_string(line_number) + ": material library " +
                             quoted_text(library, 120) + " cannot be read (" + e.what() + ")");
        }
        std::map<std::string, int> names;
        std::vector<tinyobj::material_t> materials;
        std::istringstream in(mtl);
        std::string warning, error;
        tinyobj::LoadMtl(&names, &materials, &in, &warning, &error);
        const auto it = names.find(material);
        if (it == names.end() || it->second < 0 || static_cast<std::size_t>(it->second) >= materials.size()) continue;
        const std::string& map = materials[static_cast<std::size_t>(it->second)].diffuse_texname;
        if (map.empty()) return std::nullopt;
        return relative_to(mtl_path, map);
    }
    if (libraries.empty()) return std::nullopt;
    throw InputError(shown + ":" + std::to_string(material_line) + ": material " + quoted_text(material, 120) +
                     " is in none of its material libraries");
}

}  // namespace baryviz
