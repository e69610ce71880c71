// Wavefront OBJ reader: our own line-by-line check (for error messages with line numbers), then
// tinyobjloader for the parse itself.
#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/text_scan.hpp"
#include "baryviz/util/error.hpp"

#include <tiny_obj_loader.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace baryviz {
namespace {

using text_scan::next_token;

struct ForwardReference {
    std::size_t line;
    long long index;
};

// What the check learnt, so that tinyobjloader's output can be matched back to lines.
struct ObjScan {
    std::size_t face_lines = 0;
    // The `v` lines' coordinates, parsed correctly rounded (std::from_chars): tinyobjloader's own
    // number parser can be an ulp off, which would break exact round trips of double data.
    std::vector<glm::dvec3> positions;
};

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

void check_numbers(const std::string& path, std::size_t line, std::string_view rest, int required,
                   const char* what) {
    for (int i = 0; i < required; ++i) {
        const auto token = next_token(rest);
        if (token.empty()) {
            fail(path, line, std::string(what) + " needs " + std::to_string(required) + " numbers");
        }
        const auto value = text_scan::parse_double(token);
        if (!value) fail(path, line, "malformed number '" + std::string(token) + "' in " + what);
        if (!std::isfinite(*value)) fail(path, line, "non-finite coordinate '" + std::string(token) + "'");
    }
    // Further columns (a w weight, vertex colours) are allowed but must be numbers too.
    for (auto token = next_token(rest); !token.empty(); token = next_token(rest)) {
        if (!text_scan::parse_double(token)) {
            fail(path, line, "malformed number '" + std::string(token) + "' in " + what);
        }
    }
}

// Resolves one index of a face corner (1-based, negative = relative to the count so far).
long long resolve_index(const std::string& path, std::size_t line, std::string_view text, long long count,
                        const char* kind, std::vector<ForwardReference>* forward) {
    const auto value = text_scan::parse_int(text);
    if (!value || *value == 0) fail(path, line, "malformed " + std::string(kind) + " index '" + std::string(text) + "'");
    if (*value < 0) {
        const long long resolved = count + *value;
        if (resolved < 0) {
            fail(path, line, std::string(kind) + " index " + std::to_string(*value) + " out of range (" +
                                 std::to_string(count) + " defined so far)");
        }
        return resolved;
    }
    if (*value > count && forward) forward->push_back({line, *value});  // checked at the end
    return *value - 1;
}

ObjScan check_obj(const std::string& path, std::string_view text) {
    ObjScan scan;
    long long nv = 0, nt = 0, nn = 0;
    std::vector<ForwardReference> forward_v;
    std::vector<long long> face;
    text_scan::Lines lines(text);
    std::string_view line;
    while (lines.next(line)) {
        const auto number = lines.number();
        std::string_view rest = line;
        const auto keyword = next_token(rest);
        if (keyword.empty() || keyword.front() == '#') continue;
        if (keyword == "v") {
            check_numbers(path, number, rest, 3, "vertex");
            std::string_view coordinates = rest;
            glm::dvec3 p;
            for (int k = 0; k < 3; ++k) p[k] = *text_scan::parse_double(next_token(coordinates));
            scan.positions.push_back(p);
            ++nv;
        } else if (keyword == "vn") {
            check_numbers(path, number, rest, 3, "normal");
            ++nn;
        } else if (keyword == "vt") {
            check_numbers(path, number, rest, 1, "texture coordinate");
            ++nt;
        } else if (keyword == "f") {
            face.clear();
            for (auto token = next_token(rest); !token.empty(); token = next_token(rest)) {
                // v, v/t, v//n or v/t/n
                const auto slash1 = token.find('/');
                const auto vtext = token.substr(0, slash1);
                face.push_back(resolve_index(path, number, vtext, nv, "vertex", &forward_v));
                if (slash1 != std::string_view::npos) {
                    auto after = token.substr(slash1 + 1);
                    const auto slash2 = after.find('/');
                    const auto ttext = after.substr(0, slash2);
                    if (!ttext.empty()) {
                        const auto t = resolve_index(path, number, ttext, nt, "texture coordinate", nullptr);
                        if (t >= nt) fail(path, number, "texture coordinate index " + std::string(ttext) + " out of range");
                    }
                    if (slash2 != std::string_view::npos) {
                        const auto ntext = after.substr(slash2 + 1);
                        const auto n = resolve_index(path, number, ntext, nn, "normal", nullptr);
                        if (n >= nn) fail(path, number, "normal index " + std::string(ntext) + " out of range");
                    } else if (ttext.empty()) {
                        fail(path, number, "malformed face corner '" + std::string(token) + "'");
                    }
                }
            }
            if (face.size() < 3) fail(path, number, "face needs at least 3 vertices");
            for (std::size_t i = 0; i < face.size(); ++i) {
                for (std::size_t j = i + 1; j < face.size(); ++j) {
                    if (face[i] == face[j]) {
                        fail(path, number, "face repeats vertex " + std::to_string(face[i] + 1));
                    }
                }
            }
            ++scan.face_lines;
        }
        // Everything else (o, g, s, usemtl, mtllib, l, p, vp, ...) is ignored, as OBJ allows.
    }
    for (const auto& f : forward_v) {
        if (f.index > nv) {
            fail(path, f.line, "vertex index " + std::to_string(f.index) + " out of range (file has " +
                                   std::to_string(nv) + " vertices)");
        }
    }
    if (scan.face_lines == 0) throw InputError(path + ": no faces in file");
    return scan;
}

}  // namespace

Mesh load_obj(const std::string& path) {
    const std::string text = text_scan::read_file(path);
    ObjScan scan = check_obj(path, text);

    tinyobj::ObjReaderConfig config;
    config.triangulate = false;  // we fan-triangulate ourselves to keep one polygon per `f` line
    config.vertex_color = false;
    tinyobj::ObjReader reader;
    // ParseFromString ignores `mtllib`, so a missing or broken material file cannot fail the load.
    if (!reader.ParseFromString(text, std::string(), config)) {
        throw InputError(path + ": " + (reader.Error().empty() ? std::string("cannot parse OBJ") : reader.Error()));
    }
    const auto& attrib = reader.GetAttrib();

    Mesh mesh;
    mesh.source = path;
    if (attrib.vertices.size() != 3 * scan.positions.size()) {
        throw InputError(path + ": tinyobjloader read " + std::to_string(attrib.vertices.size() / 3) +
                         " vertices where the file has " + std::to_string(scan.positions.size()));
    }
    mesh.positions = std::move(scan.positions);

    std::size_t polygons = 0;
    bool all_normals = true, all_uvs = true;
    std::vector<tinyobj::index_t> corners;  // per triangle corner, to fill normals and uvs after
    for (const auto& shape : reader.GetShapes()) {
        std::size_t offset = 0;
        for (const auto count : shape.mesh.num_face_vertices) {
            ++polygons;
            for (std::size_t k = 1; k + 1 < count; ++k) {
                const tinyobj::index_t c[3] = {shape.mesh.indices[offset], shape.mesh.indices[offset + k],
                                               shape.mesh.indices[offset + k + 1]};
                Triangle tri{};
                for (int i = 0; i < 3; ++i) {
                    tri[i] = static_cast<std::uint32_t>(c[i].vertex_index);
                    all_normals = all_normals && c[i].normal_index >= 0;
                    all_uvs = all_uvs && c[i].texcoord_index >= 0;
                    corners.push_back(c[i]);
                }
                mesh.triangles.push_back(tri);
            }
            offset += count;
        }
    }
    if (polygons != scan.face_lines) {
        throw InputError(path + ": read " + std::to_string(polygons) + " faces but the file has " +
                         std::to_string(scan.face_lines) + " face lines");
    }
    if (all_normals && !attrib.normals.empty()) {
        mesh.corner_normals.reserve(corners.size());
        for (const auto& c : corners) {
            const auto n = static_cast<std::size_t>(c.normal_index);
            mesh.corner_normals.push_back({attrib.normals[3 * n], attrib.normals[3 * n + 1], attrib.normals[3 * n + 2]});
        }
    }
    if (all_uvs && !attrib.texcoords.empty()) {
        mesh.corner_uvs.reserve(corners.size());
        for (const auto& c : corners) {
            const auto t = static_cast<std::size_t>(c.texcoord_index);
            mesh.corner_uvs.push_back({attrib.texcoords[2 * t], attrib.texcoords[2 * t + 1]});
        }
    }
    validate_mesh(mesh);
    return mesh;
}

}  // namespace baryviz
