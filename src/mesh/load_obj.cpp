// Wavefront OBJ reader: our own line-by-line parse (positions, faces and their corners, with
// line numbers for every message), then tinyobjloader for the values of the `vn` and `vt` lines
// only: it is handed exactly the lines our parse classified as such, so the two cannot disagree
// on which lines hold normals (the bytes they would tokenize differently, '\v', '\f' and NUL,
// are refused outright), and the lines it would otherwise act on (`t` tags, which make it
// allocate 3 x 8192 values each, `l`, `p`, `vw`, groups) never reach it. Its arrays are indexed
// only after their sizes are checked against our counts.
#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/text_scan.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/util/message.hpp"

#include <tiny_obj_loader.h>

#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace baryviz {
namespace {

using text_scan::next_token;
using text_scan::quote;

constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

struct ForwardReference {
    std::size_t line;
    long long index;
};

// What our parse read: everything but the values of `vn` and `vt`.
struct ObjScan {
    // The `v` lines' coordinates, parsed correctly rounded (std::from_chars): tinyobjloader's own
    // number parser can be an ulp off, which would break exact round trips of double data.
    std::vector<glm::dvec3> positions;
    std::vector<Triangle> triangles;
    // Per triangle corner: the normal and texture coordinate index, or kNone.
    std::vector<std::uint32_t> corner_normal, corner_uv;
    bool all_normals = true, all_uvs = true;
    long long normals = 0, uvs = 0;
    // The `vn` and `vt` lines, for tinyobjloader to read the values of.
    std::string attribute_lines;
};

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

void check_numbers(const std::string& path, std::size_t line, std::string_view rest, int required,
                   const char* what) {
    int count = 0;
    // Further columns (a w weight, vertex colours) are allowed but must be finite numbers too.
    for (auto token = next_token(rest); !token.empty(); token = next_token(rest), ++count) {
        const auto value = text_scan::parse_double(token);
        if (!value) fail(path, line, "malformed number " + quote(token) + " in " + what);
        if (!std::isfinite(*value)) fail(path, line, "non-finite coordinate " + quote(token));
    }
    if (count < required) fail(path, line, std::string(what) + " needs " + std::to_string(required) + " numbers");
}

// Resolves one index of a face corner (1-based, negative = relative to the count so far).
long long resolve_index(const std::string& path, std::size_t line, std::string_view text, long long count,
                        const char* kind, std::vector<ForwardReference>* forward) {
    const auto value = text_scan::parse_int(text);
    if (!value || *value == 0) fail(path, line, "malformed " + std::string(kind) + " index " + quote(text));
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

ObjScan scan_obj(const std::string& path, std::string_view text, const LoadLimits& limits) {
    ObjScan scan;
    long long nv = 0;
    std::size_t faces = 0;
    std::vector<ForwardReference> forward_v;
    std::vector<std::uint64_t> face;
    std::vector<std::uint32_t> face_t, face_n;
    text_scan::Lines lines(text);
    std::string_view line;
    while (lines.next(line)) {
        const auto number = lines.number();
        // tinyobjloader separates fields by spaces and tabs only and ends a line at NUL: a line
        // with '\v', '\f' or NUL would be one thing to our check and another to its parse.
        if (const auto bad = line.find_first_of(std::string_view("\0\v\f", 3)); bad != std::string_view::npos) {
            fail(path, number, "control byte " + printable(line.substr(bad, 1)) +
                                   " in an OBJ line (fields are separated by spaces and tabs)");
        }
        std::string_view rest = line;
        const auto keyword = next_token(rest);
        if (keyword.empty() || keyword.front() == '#') continue;
        if (keyword == "v") {
            check_numbers(path, number, rest, 3, "vertex");
            if (scan.positions.size() >= limits.max_vertices) {
                fail(path, number, "more vertices than " + text_scan::limit_text(limits.max_vertices, "max_vertices"));
            }
            std::string_view coordinates = rest;
            glm::dvec3 p;
            for (int k = 0; k < 3; ++k) p[k] = *text_scan::parse_double(next_token(coordinates));
            scan.positions.push_back(p);
            ++nv;
        } else if (keyword == "vn") {
            check_numbers(path, number, rest, 3, "normal");
            ++scan.normals;
            scan.attribute_lines.append(line).push_back('\n');
        } else if (keyword == "vt") {
            check_numbers(path, number, rest, 1, "texture coordinate");
            ++scan.uvs;
            scan.attribute_lines.append(line).push_back('\n');
        } else if (keyword == "f") {
            face.clear();
            face_t.clear();
            face_n.clear();
            for (auto token = next_token(rest); !token.empty(); token = next_token(rest)) {
                if (face.size() >= limits.max_polygon_vertices) {
                    fail(path, number, "face has more vertices than " +
                                           text_scan::limit_text(limits.max_polygon_vertices, "max_polygon_vertices"));
                }
                // v, v/t, v//n or v/t/n
                const auto slash1 = token.find('/');
                const auto vtext = token.substr(0, slash1);
                face.push_back(static_cast<std::uint64_t>(resolve_index(path, number, vtext, nv, "vertex", &forward_v)));
                std::uint32_t t = kNone, n = kNone;
                if (slash1 != std::string_view::npos) {
                    auto after = token.substr(slash1 + 1);
                    const auto slash2 = after.find('/');
                    const auto ttext = after.substr(0, slash2);
                    if (!ttext.empty()) {
                        const auto ti = resolve_index(path, number, ttext, scan.uvs, "texture coordinate", nullptr);
                        if (ti >= scan.uvs) fail(path, number, "texture coordinate index " + std::string(ttext) + " out of range");
                        t = static_cast<std::uint32_t>(ti);
                    }
                    if (slash2 != std::string_view::npos) {
                        const auto ntext = after.substr(slash2 + 1);
                        const auto ni = resolve_index(path, number, ntext, scan.normals, "normal", nullptr);
                        if (ni >= scan.normals) fail(path, number, "normal index " + std::string(ntext) + " out of range");
                        n = static_cast<std::uint32_t>(ni);
                    } else if (ttext.empty()) {
                        fail(path, number, "malformed face corner " + quote(token));
                    }
                }
                face_t.push_back(t);
                face_n.push_back(n);
            }
            if (face.size() < 3) fail(path, number, "face needs at least 3 vertices");
            if (const auto repeated = text_scan::repeated_vertex(face)) {
                fail(path, number, "face repeats vertex " + std::to_string(*repeated + 1));
            }
            if (++faces > limits.max_faces) {
                fail(path, number, "more faces than " + text_scan::limit_text(limits.max_faces, "max_faces"));
            }
            if (face.size() - 2 > limits.max_triangles - scan.triangles.size()) {
                fail(path, number, "more triangles than " + text_scan::limit_text(limits.max_triangles, "max_triangles"));
            }
            // Fan triangulation (0, k, k+1), as tinyobjloader's triangulation would do. Indices
            // that are still forward references are checked below, before the mesh is used.
            for (std::size_t k = 1; k + 1 < face.size(); ++k) {
                const std::size_t c[3] = {0, k, k + 1};
                Triangle tri{};
                for (int i = 0; i < 3; ++i) {
                    tri[i] = static_cast<std::uint32_t>(face[c[i]]);
                    scan.corner_uv.push_back(face_t[c[i]]);
                    scan.corner_normal.push_back(face_n[c[i]]);
                    scan.all_uvs = scan.all_uvs && face_t[c[i]] != kNone;
                    scan.all_normals = scan.all_normals && face_n[c[i]] != kNone;
                }
                scan.triangles.push_back(tri);
            }
        }
        // Everything else (o, g, s, usemtl, mtllib, l, p, vp, ...) is ignored, as OBJ allows.
    }
    for (const auto& f : forward_v) {
        if (f.index > nv) {
            fail(path, f.line, "vertex index " + std::to_string(f.index) + " out of range (file has " +
                                   std::to_string(nv) + " vertices)");
        }
    }
    if (faces == 0) throw InputError(path + ": no faces in file");
    return scan;
}

}  // namespace

Mesh load_obj(const std::string& path, const LoadLimits& limits) {
    const std::string shown = text_scan::shown_path(path);
    const std::string text = text_scan::read_file(path, limits.max_file_bytes);
    ObjScan scan = scan_obj(shown, text, limits);

    // tinyobjloader reads the normals' and texture coordinates' values, as it always has (its
    // number parser can differ from ours by an ulp, and the pictures of files with normals
    // depend on those bits).
    tinyobj::ObjReader reader;
    if (!scan.attribute_lines.empty()) {
        tinyobj::ObjReaderConfig config;
        config.triangulate = false;
        config.vertex_color = false;
        if (!reader.ParseFromString(scan.attribute_lines, std::string(), config)) {
            std::string error = reader.Error();
            if (const auto eol = error.find_first_of("\r\n"); eol != std::string::npos) error.resize(eol);
            throw InputError(shown + ": " + (error.empty() ? std::string("cannot parse OBJ") : printable(error)));
        }
    }
    const tinyobj::attrib_t& attrib = reader.GetAttrib();  // empty when it read nothing
    const auto disagree = [&](const char* what, std::size_t theirs, long long ours) {
        throw InputError(shown + ": tinyobjloader read " + std::to_string(theirs) + " " + what + " where the file has " +
                         std::to_string(ours));
    };
    if (attrib.normals.size() != 3 * static_cast<std::size_t>(scan.normals)) {
        disagree("normals", attrib.normals.size() / 3, scan.normals);
    }
    if (attrib.texcoords.size() != 2 * static_cast<std::size_t>(scan.uvs)) {
        disagree("texture coordinates", attrib.texcoords.size() / 2, scan.uvs);
    }

    Mesh mesh;
    mesh.source = path;
    mesh.positions = std::move(scan.positions);
    mesh.triangles = std::move(scan.triangles);
    if (scan.all_normals && scan.normals > 0) {
        mesh.corner_normals.reserve(scan.corner_normal.size());
        for (const auto n : scan.corner_normal) {
            const std::size_t i = 3 * static_cast<std::size_t>(n);
            if (i + 2 >= attrib.normals.size()) throw InputError(shown + ": normal index " + std::to_string(n + 1) + " out of range");
            const glm::dvec3 value{attrib.normals[i], attrib.normals[i + 1], attrib.normals[i + 2]};
            if (!std::isfinite(value.x) || !std::isfinite(value.y) || !std::isfinite(value.z)) {
                throw InputError(shown + ": normal " + std::to_string(n + 1) + " is not finite");
            }
            mesh.corner_normals.push_back(value);
        }
    }
    if (scan.all_uvs && scan.uvs > 0) {
        mesh.corner_uvs.reserve(scan.corner_uv.size());
        for (const auto t : scan.corner_uv) {
            const std::size_t i = 2 * static_cast<std::size_t>(t);
            if (i + 1 >= attrib.texcoords.size()) {
                throw InputError(shown + ": texture coordinate index " + std::to_string(t + 1) + " out of range");
            }
            const glm::dvec2 value{attrib.texcoords[i], attrib.texcoords[i + 1]};
            if (!std::isfinite(value.x) || !std::isfinite(value.y)) {
                throw InputError(shown + ": texture coordinate " + std::to_string(t + 1) + " is not finite");
            }
            mesh.corner_uvs.push_back(value);
        }
    }
    validate_mesh(mesh);
    return mesh;
}

}  // namespace baryviz
