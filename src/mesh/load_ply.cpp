// PLY reader (Greg Turk's Polygon File Format, the format of the Stanford scans), for the subset
// baryviz needs: ASCII and binary little-endian bodies, the `vertex` element's x, y, z (and
// nx, ny, nz) and the `face` element's vertex index list. Every other element and property is
// read past and dropped. Header reference: http://paulbourke.net/dataformats/ply/
// Work is bounded before the body is read: the elements the header declares must fit in the
// bytes after it (load.hpp, "Limits"), and each value read consumes bytes of the body.
#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/text_scan.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/util/message.hpp"

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace baryviz {
namespace {

using text_scan::next_token;
using text_scan::quote;

enum class Type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct Property {
    std::string name;
    bool is_list = false;
    Type type = Type::float32;  // the scalar's type, or the list's item type
    Type count_type = Type::uint8;
};

struct Element {
    std::string name;
    long long count = 0;
    std::vector<Property> properties;
};

[[noreturn]] void fail(const std::string& path, std::size_t line, const std::string& what) {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
}

bool parse_type(std::string_view name, Type& type) {
    if (name == "char" || name == "int8") type = Type::int8;
    else if (name == "uchar" || name == "uint8") type = Type::uint8;
    else if (name == "short" || name == "int16") type = Type::int16;
    else if (name == "ushort" || name == "uint16") type = Type::uint16;
    else if (name == "int" || name == "int32") type = Type::int32;
    else if (name == "uint" || name == "uint32") type = Type::uint32;
    else if (name == "float" || name == "float32") type = Type::float32;
    else if (name == "double" || name == "float64") type = Type::float64;
    else return false;
    return true;
}

std::size_t type_size(Type t) {
    switch (t) {
        case Type::int8: case Type::uint8: return 1;
        case Type::int16: case Type::uint16: return 2;
        case Type::int32: case Type::uint32: case Type::float32: return 4;
        case Type::float64: return 8;
    }
    return 0;
}

bool is_integer_type(Type t) { return t != Type::float32 && t != Type::float64; }

// Whether a value read as a double lies in the range of integer type t.
bool in_integer_range(Type t, double v) {
    switch (t) {
        case Type::int8: return v >= -128.0 && v <= 127.0;
        case Type::uint8: return v >= 0.0 && v <= 255.0;
        case Type::int16: return v >= -32768.0 && v <= 32767.0;
        case Type::uint16: return v >= 0.0 && v <= 65535.0;
        case Type::int32: return v >= -2147483648.0 && v <= 2147483647.0;
        case Type::uint32: return v >= 0.0 && v <= 4294967295.0;
        case Type::float32: case Type::float64: return true;
    }
    return false;
}

// "NAME ITEM" of an element item, for messages (the name is the file's, made printable).
std::string item_name(const Element& e, long long item) { return printable(e.name, 64) + " " + std::to_string(item); }

// Reads the body's values one at a time, as doubles (every PLY integer type fits exactly).
class ValueReader {
public:
    virtual ~ValueReader() = default;
    // Reads one value of type t, of item `item` of element e (named in messages).
    virtual double read(Type t, const Element& e, long long item) = 0;
};

class AsciiReader final : public ValueReader {
public:
    AsciiReader(const std::string& path, std::string_view body, std::size_t first_line)
        : path_(path), lines_(body), line_offset_(first_line) {}
    double read(Type t, const Element& e, long long item) override {
        for (;;) {
            const auto token = next_token(rest_);
            if (!token.empty()) {
                const auto value = text_scan::parse_double(token);
                const std::size_t line = line_offset_ + lines_.number();
                if (!value) fail(path_, line, "malformed number " + quote(token) + " in " + item_name(e, item));
                if (is_integer_type(t) &&
                    (!std::isfinite(*value) || *value != std::floor(*value) || !in_integer_range(t, *value))) {
                    fail(path_, line, "expected an integer of the property's type for " + item_name(e, item) + ", got " +
                                          quote(token));
                }
                last_line_ = line;
                return *value;
            }
            if (!lines_.next(rest_)) {
                throw InputError(path_ + ": unexpected end of file while reading " + item_name(e, item));
            }
        }
    }
    std::size_t line() const { return last_line_; }

private:
    const std::string& path_;
    text_scan::Lines lines_;
    std::string_view rest_;
    std::size_t line_offset_, last_line_ = 0;
};

class BinaryReader final : public ValueReader {
public:
    BinaryReader(const std::string& path, std::string_view body) : path_(path), body_(body) {}
    double read(Type t, const Element& e, long long item) override {
        const auto size = type_size(t);
        if (size > body_.size() - pos_) {
            throw InputError(path_ + ": unexpected end of file while reading " + item_name(e, item));
        }
        unsigned char b[8];
        std::memcpy(b, body_.data() + pos_, size);
        pos_ += size;
        if constexpr (std::endian::native == std::endian::big) {
            for (std::size_t i = 0; i < size / 2; ++i) std::swap(b[i], b[size - 1 - i]);
        }
        switch (t) {
            case Type::int8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
            case Type::uint8: { std::uint8_t v; std::memcpy(&v, b, 1); return v; }
            case Type::int16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
            case Type::uint16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
            case Type::int32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
            case Type::uint32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
            case Type::float32: { float v; std::memcpy(&v, b, 4); return v; }
            case Type::float64: { double v; std::memcpy(&v, b, 8); return v; }
        }
        return 0.0;
    }

private:
    const std::string& path_;
    std::string_view body_;
    std::size_t pos_ = 0;
};

// The fewest body bytes one item of e can take: in binary the fixed-size properties (a list
// counts its length field), in ASCII one byte per value; at least one byte in either.
std::uint64_t min_item_bytes(const Element& e, bool ascii) {
    std::uint64_t bytes = 0;
    for (const auto& p : e.properties) bytes += ascii ? 1 : type_size(p.is_list ? p.count_type : p.type);
    return bytes == 0 ? 1 : bytes;
}

}  // namespace

Mesh load_ply(const std::string& file, const LoadLimits& limits) {
    const std::string text = text_scan::read_file(file, limits.max_file_bytes);
    const std::string path = text_scan::shown_path(file);  // for messages
    text_scan::Lines lines(text);
    std::string_view line;
    if (!lines.next(line) || line != "ply") throw InputError(path + ":1: not a PLY file (first line must be 'ply')");

    bool ascii = false, have_format = false;
    std::vector<Element> elements;
    bool ended = false;
    // A header line must not go on after what it declares ("element vertex 8 junk").
    const auto end_of_line = [&](std::string_view rest, std::size_t number) {
        if (const auto extra = next_token(rest); !extra.empty()) {
            fail(path, number, "unexpected " + quote(extra) + " at the end of a header line");
        }
    };
    while (lines.next(line)) {
        const auto number = lines.number();
        std::string_view rest = line;
        const auto keyword = next_token(rest);
        if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
        if (keyword == "format") {
            const auto format = next_token(rest);
            if (format == "ascii") ascii = true;
            else if (format == "binary_little_endian") ascii = false;
            else if (format == "binary_big_endian") fail(path, number, "binary big-endian PLY is not supported (convert it to little-endian or ASCII)");
            else fail(path, number, "unknown PLY format " + quote(format));
            next_token(rest);  // the version, "1.0"
            end_of_line(rest, number);
            have_format = true;
        } else if (keyword == "element") {
            Element e;
            e.name = std::string(next_token(rest));
            const auto count = text_scan::parse_int(next_token(rest));
            if (e.name.empty() || !count || *count < 0 || *count > std::numeric_limits<std::uint32_t>::max()) {
                fail(path, number, "malformed element line");
            }
            end_of_line(rest, number);
            e.count = *count;
            if (e.name == "vertex" && static_cast<std::uint64_t>(e.count) > limits.max_vertices) {
                fail(path, number, "header declares " + std::to_string(e.count) + " vertices, more than " +
                                       text_scan::limit_text(limits.max_vertices, "max_vertices"));
            }
            if (e.name == "face" && static_cast<std::uint64_t>(e.count) > limits.max_faces) {
                fail(path, number, "header declares " + std::to_string(e.count) + " faces, more than " +
                                       text_scan::limit_text(limits.max_faces, "max_faces"));
            }
            elements.push_back(std::move(e));
        } else if (keyword == "property") {
            if (elements.empty()) fail(path, number, "property before any element");
            Property p;
            auto type_name = next_token(rest);
            if (type_name == "list") {
                p.is_list = true;
                if (!parse_type(next_token(rest), p.count_type) || !is_integer_type(p.count_type)) {
                    fail(path, number, "malformed list count type");
                }
                type_name = next_token(rest);
            }
            if (!parse_type(type_name, p.type)) fail(path, number, "unknown property type " + quote(type_name));
            p.name = std::string(next_token(rest));
            if (p.name.empty()) fail(path, number, "property without a name");
            end_of_line(rest, number);
            elements.back().properties.push_back(std::move(p));
        } else if (keyword == "end_header") {
            end_of_line(rest, number);
            ended = true;
            break;
        } else {
            fail(path, number, "unknown header line " + quote(keyword));
        }
    }
    if (!ended) throw InputError(path + ": header has no end_header line");
    if (!have_format) throw InputError(path + ": header has no format line");
    const std::size_t header_lines = lines.number();
    const std::string_view body = std::string_view(text).substr(lines.offset());

    // Locate what we read.
    const Element* vertex = nullptr;
    const Element* face = nullptr;
    for (const auto& e : elements) {
        if (e.name == "vertex") vertex = &e;
        if (e.name == "face") face = &e;
    }
    if (!vertex) throw InputError(path + ": no vertex element");
    if (!face || face->count == 0) throw InputError(path + ": no faces in file");
    int px = -1, py = -1, pz = -1, pnx = -1, pny = -1, pnz = -1, pindices = -1;
    for (int i = 0; i < static_cast<int>(vertex->properties.size()); ++i) {
        const auto& p = vertex->properties[i];
        if (p.is_list) continue;
        if (p.name == "x") px = i;
        if (p.name == "y") py = i;
        if (p.name == "z") pz = i;
        if (p.name == "nx") pnx = i;
        if (p.name == "ny") pny = i;
        if (p.name == "nz") pnz = i;
    }
    if (px < 0 || py < 0 || pz < 0) throw InputError(path + ": vertex element lacks x, y or z");
    const bool has_normals = pnx >= 0 && pny >= 0 && pnz >= 0;
    for (int i = 0; i < static_cast<int>(face->properties.size()); ++i) {
        const auto& p = face->properties[i];
        if (p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index")) pindices = i;
    }
    if (pindices < 0) throw InputError(path + ": face element has no vertex_indices list");
    if (!is_integer_type(face->properties[pindices].type)) throw InputError(path + ": vertex_indices are not integers");

    // Bound the work before any item is read: every item costs bytes of the body (a header may
    // declare 4e9 items of an element without properties in a 250-byte file).
    {
        std::uint64_t left = body.size();
        for (const auto& e : elements) {
            const std::uint64_t each = min_item_bytes(e, ascii);
            if (static_cast<std::uint64_t>(e.count) > left / each) {
                throw InputError(path + ": element " + printable(e.name, 64) + " declares " + std::to_string(e.count) +
                                 " items, more than the " + std::to_string(body.size()) +
                                 " bytes after the header can hold (at least " + std::to_string(each) +
                                 (each == 1 ? " byte" : " bytes") + " an item)");
            }
            left -= static_cast<std::uint64_t>(e.count) * each;
        }
    }

    std::unique_ptr<ValueReader> reader;
    AsciiReader* ascii_reader = nullptr;
    if (ascii) {
        auto r = std::make_unique<AsciiReader>(path, body, header_lines);
        ascii_reader = r.get();
        reader = std::move(r);
    } else {
        reader = std::make_unique<BinaryReader>(path, body);
    }
    // A message prefix naming the line (ASCII) or the element item (binary).
    auto where = [&](const Element& e, long long item) {
        const std::string name = item_name(e, item) + ": ";
        if (ascii_reader) return path + ":" + std::to_string(ascii_reader->line()) + ": " + name;
        return path + ": " + name;
    };

    Mesh mesh;
    mesh.source = file;
    mesh.positions.reserve(static_cast<std::size_t>(vertex->count));
    std::vector<glm::dvec3> vertex_normals;
    if (has_normals) vertex_normals.reserve(static_cast<std::size_t>(vertex->count));
    std::vector<double> values;
    std::vector<std::uint64_t> polygon;
    for (const auto& e : elements) {
        const bool is_vertex = &e == vertex, is_face = &e == face;
        for (long long item = 0; item < e.count; ++item) {
            values.assign(e.properties.size(), 0.0);
            for (std::size_t pi = 0; pi < e.properties.size(); ++pi) {
                const auto& p = e.properties[pi];
                if (!p.is_list) {
                    values[pi] = reader->read(p.type, e, item);
                    continue;
                }
                const double n = reader->read(p.count_type, e, item);  // an integer in its type's range
                if (n < 0) throw InputError(where(e, item) + "negative list length");
                const bool indices = is_face && static_cast<int>(pi) == pindices;
                if (indices) {
                    if (n < 3) throw InputError(where(e, item) + "face needs at least 3 vertices");
                    if (n > static_cast<double>(limits.max_polygon_vertices)) {
                        throw InputError(where(e, item) + "face has " + std::to_string(static_cast<long long>(n)) +
                                         " vertices, more than " +
                                         text_scan::limit_text(limits.max_polygon_vertices, "max_polygon_vertices"));
                    }
                    if (n - 2 > static_cast<double>(limits.max_triangles - mesh.triangles.size())) {
                        throw InputError(where(e, item) + "more triangles than " +
                                         text_scan::limit_text(limits.max_triangles, "max_triangles"));
                    }
                    polygon.clear();
                }
                // Each value read takes bytes of the body, so a long list ends at the end of file.
                for (long long k = 0; k < static_cast<long long>(n); ++k) {
                    const double value = reader->read(p.type, e, item);
                    if (!indices) continue;
                    if (value < 0 || value >= static_cast<double>(vertex->count)) {
                        throw InputError(where(e, item) + "vertex index " + std::to_string(static_cast<long long>(value)) +
                                         " out of range (file has " + std::to_string(vertex->count) + " vertices)");
                    }
                    polygon.push_back(static_cast<std::uint64_t>(value));
                }
                if (indices) {
                    if (const auto repeated = text_scan::repeated_vertex(polygon)) {
                        throw InputError(where(e, item) + "face repeats vertex " + std::to_string(*repeated));
                    }
                    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
                        mesh.triangles.push_back({static_cast<std::uint32_t>(polygon[0]), static_cast<std::uint32_t>(polygon[k]),
                                                  static_cast<std::uint32_t>(polygon[k + 1])});
                    }
                }
            }
            if (is_vertex) {
                const glm::dvec3 p{values[px], values[py], values[pz]};
                if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
                    throw InputError(where(e, item) + "non-finite coordinate");
                }
                mesh.positions.push_back(p);
                if (has_normals) {
                    const glm::dvec3 n{values[pnx], values[pny], values[pnz]};
                    if (!std::isfinite(n.x) || !std::isfinite(n.y) || !std::isfinite(n.z)) {
                        throw InputError(where(e, item) + "non-finite normal");
                    }
                    vertex_normals.push_back(n);
                }
            }
        }
    }
    if (has_normals) {
        mesh.corner_normals.reserve(3 * mesh.triangles.size());
        for (const auto& t : mesh.triangles) {
            for (auto v : t) mesh.corner_normals.push_back(vertex_normals[v]);
        }
    }
    validate_mesh(mesh);
    return mesh;
}

}  // namespace baryviz
