// GLSL source for a colour-map lookup, for the OpenGL backend (see colormap.hpp).
#include <charconv>
#include <string>

#include "baryviz/vis/colormap.hpp"

namespace baryviz::vis {

namespace {

// The shortest decimal that reads back to the same float, always with a '.' or an exponent so
// that GLSL parses it as a float literal.
void append_float(std::string& out, float v) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    std::string s(buf, res.ptr);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    out += s;
}

}  // namespace

std::string glsl_colormap_function(const ColorMap& map, std::string_view function_name) {
    const std::size_t n = map.table().size();
    const std::string name(function_name);
    const std::string table = name + "_table";
    std::string out;
    out += "// colour map \"" + std::string(map.name()) + "\": " + std::string(map.citation()) + "\n";
    if (map.texture() != nullptr) {
        // The table as a 1D RGBA32F texture, LINEAR, CLAMP_TO_EDGE (colormap.hpp): texel centre i
        // at s = (i + 0.5) / n.
        const std::string sampler = name + "_texture";
        out += "uniform sampler1D " + sampler + ";  // texture unit " + std::to_string(kColormapTextureUnit) + "\n";
        out += "vec3 " + name + "(float t) {\n";
        out += "    float s = (clamp(t, 0.0, 1.0) * " + std::to_string(n - 1) + ".0 + 0.5) / " + std::to_string(n) + ".0;\n";
        out += "    return textureLod(" + sampler + ", s, 0.0).rgb;\n";
        out += "}\n";
        return out;
    }
    out += "const vec3 " + table + "[" + std::to_string(n) + "] = vec3[](\n";
    for (std::size_t i = 0; i < n; ++i) {
        const Rgb& c = map.table()[i];
        out += "    vec3(";
        append_float(out, c[0]);
        out += ", ";
        append_float(out, c[1]);
        out += ", ";
        append_float(out, c[2]);
        out += i + 1 < n ? "),\n" : ")\n";
    }
    out += ");\n";
    out += "vec3 " + name + "(float t) {\n";
    out += "    float x = clamp(t, 0.0, 1.0) * " + std::to_string(n - 1) + ".0;\n";
    out += "    int i = min(int(x), " + std::to_string(n - 2) + ");\n";
    out += "    float f = x - float(i);\n";
    out += "    return (1.0 - f) * " + table + "[i] + f * " + table + "[i + 1];\n";
    out += "}\n";
    return out;
}

}  // namespace baryviz::vis
