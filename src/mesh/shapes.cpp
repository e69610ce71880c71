// The shape catalogue and the "NAME[:p1,p2,...]" parser.
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/mesh/text_scan.hpp"
#include "baryviz/util/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>

namespace baryviz {

std::string ShapeInfo::synopsis() const {
    std::string s = name;
    if (parameters.empty()) return s;
    s += "[:";
    for (std::size_t i = 0; i < parameters.size(); ++i) s += (i ? "," : "") + parameters[i].name;
    return s + "]";
}

const std::vector<ShapeInfo>& shape_catalog() {
    static const std::vector<ShapeInfo> catalog = {
        {"icosphere", "unit sphere: subdivided icosahedron, 20*4^level faces, nearly uniform triangles", true,
         {{"level", 3, 0, 9, true, "subdivision level (level 8: 1.3M faces)"}}},
        {"uvsphere", "unit sphere: latitude/longitude grid, one vertex at each pole", true,
         {{"stacks", 24, 2, 2048, true, "latitude bands"}, {"slices", 48, 3, 2048, true, "longitude segments"}}},
        {"torus", "ring torus around the z axis", true,
         {{"R", 1.0, 1e-6, 1e6, false, "major radius (centre of the tube)"},
          {"r", 0.4, 1e-6, 1e6, false, "minor radius (of the tube), less than R"},
          {"U", 96, 3, 4096, true, "segments around the z axis"},
          {"V", 48, 3, 4096, true, "segments around the tube"}}},
        {"genus2",
         "closed genus-2 surface: two ring tori (R = 1, r = 0.4, centres x = -1 and 1) blended smoothly; an implicit "
         "surface, polygonized and projected onto it",
         true,
         {{"k", 3, 1, 16, true,
           "resolution: grid cells per tube radius (faces grow as k^2: k = 3 gives 14K, k = 16 gives 400K)"}}},
        {"cylinder", "open tube around the z axis, centred on the origin (two boundary loops)", false,
         {{"r", 1.0, 1e-6, 1e6, false, "radius"},
          {"h", 2.0, 1e-6, 1e6, false, "height"},
          {"segments", 64, 3, 4096, true, "segments around"},
          {"rings", 16, 1, 4096, true, "segments along the axis"}}},
        {"saddle", "open patch z = c(x^2 - y^2)/2 over [-1,1]^2 (K = -c^2 at the origin; c = 0: a plane)", false,
         {{"n", 32, 1, 4096, true, "quads per side"}, {"c", 1.0, -100, 100, false, "curvature scale"}}},
        {"bumpy-sphere", "icosphere displaced radially: bumps and dents, K > 0 and K < 0 regions", true,
         {{"level", 4, 0, 8, true, "subdivision level"},
          {"amplitude", 0.15, 0.0, 0.5, false, "radial displacement relative to the radius"}}},
        {"cube", "the cube [-1,1]^3 (Gaussian curvature pi/2 at each corner, 0 elsewhere)", true,
         {{"n", 1, 1, 1024, true, "quads per side of each face"}}},
        {"fan",
         "flat fan of 5 triangles around a centre vertex in the plane z = 0: two acute, one obtuse at the "
         "centre, two obtuse at the rim (the averaging-regions figure)",
         false, {}},
    };
    return catalog;
}

namespace {

std::string format_value(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

// The spec's shape and its parameter values (defaults filled in), range-checked.
struct ParsedShape {
    const ShapeInfo* info = nullptr;
    std::vector<double> values;
};

ParsedShape parse_shape_spec(const std::string& spec) {
    const auto colon = spec.find(':');
    const std::string name = spec.substr(0, colon);
    const ShapeInfo* info = nullptr;
    for (const auto& s : shape_catalog()) {
        if (s.name == name) info = &s;
    }
    if (!info) {
        std::string names;
        for (const auto& s : shape_catalog()) names += (names.empty() ? "" : ", ") + s.name;
        throw InputError("unknown shape '" + name + "' (known: " + names + "; see 'baryviz shapes')");
    }
    std::vector<double> values;
    for (const auto& p : info->parameters) values.push_back(p.default_value);
    if (colon != std::string::npos) {
        const std::string list = spec.substr(colon + 1);
        std::size_t start = 0, index = 0;
        for (;;) {
            const auto comma = list.find(',', start);
            const std::string text = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
            if (index >= info->parameters.size()) {
                throw InputError("shape '" + spec + "': too many parameters (usage: " + info->synopsis() + ")");
            }
            const auto& p = info->parameters[index];
            const auto value = text_scan::parse_double(text);
            if (!value || !std::isfinite(*value) || (p.integer && *value != std::floor(*value))) {
                throw InputError("shape '" + spec + "': parameter " + p.name + " = '" + text + "' is not " +
                                 (p.integer ? "an integer" : "a number"));
            }
            if (*value < p.min_value || *value > p.max_value) {
                throw InputError("shape '" + spec + "': parameter " + p.name + " = " + text + " is outside [" +
                                 format_value(p.min_value) + ", " + format_value(p.max_value) + "]");
            }
            values[index++] = *value;
            if (comma == std::string::npos) break;
            start = comma + 1;
        }
    }
    return {info, values};
}

// Triangles the generator makes for these values: exact for the grid and subdivision shapes, an
// upper bound for genus2 (polygonized: 1428 at k = 1, 405576 at k = 16, ~1585·k²). In double, so
// that no parameter in range overflows it.
double triangle_count(const ParsedShape& shape) {
    const std::string& name = shape.info->name;
    const std::vector<double>& v = shape.values;
    if (name == "icosphere" || name == "bumpy-sphere") return 20.0 * std::ldexp(1.0, 2 * static_cast<int>(v[0]));
    if (name == "uvsphere") return 2.0 * v[1] * (v[0] - 1.0);
    if (name == "torus") return 2.0 * v[2] * v[3];
    if (name == "genus2") return 2000.0 * v[0] * v[0];
    if (name == "cylinder") return 2.0 * v[2] * v[3];
    if (name == "saddle") return 2.0 * v[0] * v[0];
    if (name == "cube") return 12.0 * v[0] * v[0];
    if (name == "fan") return 5.0;
    return 0.0;
}

}  // namespace

std::uint64_t shape_triangle_count(const std::string& spec) {
    return static_cast<std::uint64_t>(triangle_count(parse_shape_spec(spec)));
}

Mesh make_shape(const std::string& spec, int threads, const ShapeLimits& limits) {
    const ParsedShape parsed = parse_shape_spec(spec);
    const double triangles = triangle_count(parsed);
    if (triangles > static_cast<double>(limits.max_triangles)) {
        throw InputError("shape '" + spec + "': " + std::to_string(static_cast<std::uint64_t>(triangles)) +
                         " triangles is more than the limit of " + std::to_string(limits.max_triangles) +
                         " for a built-in shape (ShapeLimits::max_triangles, or baryviz --max-triangles N)");
    }
    const std::string& name = parsed.info->name;
    const std::vector<double>& values = parsed.values;
    auto integer = [&](std::size_t i) { return static_cast<int>(values[i]); };
    Mesh m;
    if (name == "icosphere") {
        m = make_icosphere(integer(0));
    } else if (name == "uvsphere") {
        m = make_uv_sphere(integer(0), integer(1));
    } else if (name == "torus") {
        if (values[1] >= values[0]) {
            throw InputError("shape '" + spec + "': the minor radius r must be smaller than the major radius R");
        }
        m = make_torus(values[0], values[1], integer(2), integer(3));
    } else if (name == "genus2") {
        m = make_genus2(integer(0), threads);
    } else if (name == "cylinder") {
        m = make_cylinder(values[0], values[1], integer(2), integer(3));
    } else if (name == "saddle") {
        m = make_saddle(integer(0), values[1]);
    } else if (name == "bumpy-sphere") {
        m = make_bumpy_sphere(integer(0), values[1]);
    } else if (name == "cube") {
        m = make_cube(integer(0));
    } else if (name == "fan") {
        m = make_fan();
    }
    if (m.corner_uvs.empty()) add_box_uvs(m);
    m.source = spec;
    return m;
}

void add_box_uvs(Mesh& mesh) {
    const BoundingBox box = bounding_box(mesh);
    const glm::dvec3 extent = box.max - box.min;
    const double side = std::max({extent.x, extent.y, extent.z});
    const double scale = side > 0.0 ? 1.0 / side : 1.0;
    mesh.corner_uvs.clear();
    mesh.corner_uvs.reserve(3 * mesh.triangles.size());
    for (const Triangle& t : mesh.triangles) {
        const glm::dvec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
        const glm::dvec3 e1 = b - a, e2 = c - a;
        const glm::dvec3 n{e1.y * e2.z - e1.z * e2.y, e1.z * e2.x - e1.x * e2.z, e1.x * e2.y - e1.y * e2.x};
        const double ax = std::fabs(n.x), ay = std::fabs(n.y), az = std::fabs(n.z);
        // The axis the face is most nearly perpendicular to (ties: x, then y); the other two, in
        // cyclic order, are u and v.
        const int k = (ax >= ay && ax >= az) ? 0 : (ay >= az ? 1 : 2);
        const int iu = (k + 1) % 3, iv = (k + 2) % 3;
        for (int corner = 0; corner < 3; ++corner) {
            const glm::dvec3& p = mesh.positions[t[corner]];
            mesh.corner_uvs.emplace_back((p[iu] - box.min[iu]) * scale, (p[iv] - box.min[iv]) * scale);
        }
    }
}

Mesh make_fan() {
    // The centre, then the rim counter-clockwise (seen from +z); the corner angles, from the dot
    // products of the side vectors: triangles (0,1,2) and (0,2,3) acute; (0,3,4) obtuse at the
    // centre (about 111 degrees); (0,4,5) obtuse at rim vertex 5 (about 104), (0,5,1) at vertex 5
    // too (about 97).
    Mesh m;
    m.positions = {{0.0, 0.0, 0.0},   {1.0, 0.0, 0.0},    {0.55, 0.8, 0.0}, {-0.6, 0.75, 0.0},
                   {-0.5, -0.85, 0.0}, {0.15, -0.3, 0.0}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 5}, {0, 5, 1}};
    return m;
}

}  // namespace baryviz
