// Lookup in the embedded GLSL table (shader_sources.hpp; the table itself is generated).
#include "baryviz/gl/shader_sources.hpp"

#include <stdexcept>
#include <string>

namespace baryviz::gl {

std::string_view shader_source(std::string_view name) {
    for (const ShaderSourceFile& f : shader_source_files()) {
        if (f.name == name) return f.text;
    }
    throw std::out_of_range("no embedded GLSL file '" + std::string(name) + "'");
}

}  // namespace baryviz::gl
