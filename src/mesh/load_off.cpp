// OFF reader (Geomview's Object File Format): "OFF" header (optionally with C, N, ST prefixes),
// a line "nv nf ne", nv vertex lines "x y z ...", nf face lines "n i0 ... i(n-1) ...".
// '#' starts a comment; blank lines are skipped. Every vertex and face takes a line of its own,
// so the work a file causes is bounded by its size; the declared counts are capped (LoadLimits)
// before anything is allocated.
#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/text_scan.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/util/message.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace baryviz {
namespace {

using text_scan::next_token;
using text_scan::quote;

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

// The next line with content (comments stripped), or false at the end of the file.
bool next_content_line(text_scan::Lines& lines, std::string_view& line) {
    while (lines.next(line)) {
        if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
        std::string_view probe = line;
        if (!next_token(probe).empty()) return true;
    }
    return false;
}

long long count_token(const std::string& path, std::size_t line, std::string_view token, const char* what) {
    const auto value = text_scan::parse_int(token);
    if (!value || *value < 0 || *value > std::numeric_limits<std::uint32_t>::max()) {
        fail(path, line, std::string("malformed ") + what + " " + quote(token));
    }
    return *value;
}

}  // namespace

Mesh load_off(const std::string& file, const LoadLimits& limits) {
    const std::string text = text_scan::read_file(file, limits.max_file_bytes);
    const std::string path = text_scan::shown_path(file);  // for messages
    text_scan::Lines lines(text);
    std::string_view line;
    if (!next_content_line(lines, line)) throw InputError(path + ": empty file");
    std::string_view rest = line;
    const auto header = next_token(rest);
    const bool header_ok = header == "OFF" || header == "COFF" || header == "NOFF" || header == "CNOFF" ||
                           header == "STOFF" || header == "STCOFF" || header == "STNOFF" || header == "STCNOFF";
    if (!header_ok) fail(path, lines.number(), "not an OFF file (header " + quote(header) + ")");
    // The counts may follow the header on the same line.
    std::string_view probe = rest;
    if (next_token(probe).empty()) {
        if (!next_content_line(lines, line)) fail(path, lines.number(), "missing vertex and face counts");
        rest = line;
    }
    const auto nv = count_token(path, lines.number(), next_token(rest), "vertex count");
    const auto nf_token = next_token(rest);
    if (nf_token.empty()) fail(path, lines.number(), "missing face count");
    const auto nf = count_token(path, lines.number(), nf_token, "face count");
    if (nf == 0) throw InputError(path + ": no faces in file");
    if (static_cast<std::uint64_t>(nv) > limits.max_vertices) {
        fail(path, lines.number(), "header declares " + std::to_string(nv) + " vertices, more than " +
                                       text_scan::limit_text(limits.max_vertices, "max_vertices"));
    }
    if (static_cast<std::uint64_t>(nf) > limits.max_faces) {
        fail(path, lines.number(), "header declares " + std::to_string(nf) + " faces, more than " +
                                       text_scan::limit_text(limits.max_faces, "max_faces"));
    }

    Mesh mesh;
    mesh.source = file;
    // Every vertex line takes at least 6 bytes: a lying header cannot make us reserve more.
    mesh.positions.reserve(static_cast<std::size_t>(std::min<long long>(nv, static_cast<long long>(text.size() / 6 + 1))));
    for (long long v = 0; v < nv; ++v) {
        if (!next_content_line(lines, line)) {
            throw InputError(path + ": unexpected end of file after " + std::to_string(v) + " of " +
                             std::to_string(nv) + " vertices");
        }
        rest = line;
        double xyz[3];
        for (double& c : xyz) {
            const auto token = next_token(rest);
            if (token.empty()) fail(path, lines.number(), "vertex needs 3 coordinates");
            const auto value = text_scan::parse_double(token);
            if (!value) fail(path, lines.number(), "malformed number " + quote(token));
            if (!std::isfinite(*value)) fail(path, lines.number(), "non-finite coordinate " + quote(token));
            c = *value;
        }
        mesh.positions.push_back({xyz[0], xyz[1], xyz[2]});
    }
    std::vector<std::uint64_t> polygon;
    for (long long f = 0; f < nf; ++f) {
        if (!next_content_line(lines, line)) {
            throw InputError(path + ": unexpected end of file after " + std::to_string(f) + " of " +
                             std::to_string(nf) + " faces");
        }
        const auto number = lines.number();
        rest = line;
        const auto n = count_token(path, number, next_token(rest), "face size");
        if (n < 3) fail(path, number, "face needs at least 3 vertices");
        if (static_cast<std::uint64_t>(n) > limits.max_polygon_vertices) {
            fail(path, number, "face has " + std::to_string(n) + " vertices, more than " +
                                   text_scan::limit_text(limits.max_polygon_vertices, "max_polygon_vertices"));
        }
        if (static_cast<std::uint64_t>(n - 2) > limits.max_triangles - mesh.triangles.size()) {
            fail(path, number, "more triangles than " + text_scan::limit_text(limits.max_triangles, "max_triangles"));
        }
        polygon.clear();
        for (long long k = 0; k < n; ++k) {
            const auto token = next_token(rest);
            if (token.empty()) fail(path, number, "face lists fewer than " + std::to_string(n) + " vertices");
            const auto index = text_scan::parse_int(token);
            if (!index) fail(path, number, "malformed vertex index " + quote(token));
            if (*index < 0 || *index >= nv) {
                fail(path, number, "vertex index " + std::to_string(*index) + " out of range (file has " +
                                       std::to_string(nv) + " vertices)");
            }
            polygon.push_back(static_cast<std::uint64_t>(*index));
        }
        if (const auto repeated = text_scan::repeated_vertex(polygon)) {
            fail(path, number, "face repeats vertex " + std::to_string(*repeated));
        }
        // Whatever follows (a colour) is ignored.
        for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
            mesh.triangles.push_back({static_cast<std::uint32_t>(polygon[0]), static_cast<std::uint32_t>(polygon[k]),
                                      static_cast<std::uint32_t>(polygon[k + 1])});
        }
    }
    validate_mesh(mesh);
    return mesh;
}

}  // namespace baryviz
