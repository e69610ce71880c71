#pragma once
// Setting the GLSL uniform structs from their C++ twins, member for member
// (src/gl/shaders/phong_model.glsl, overlays.glsl, value_range.glsl, surface.glsl).
#include "baryviz/gl/program.hpp"
#include "baryviz/vis/shaders/surface.hpp"

#include <string>

namespace baryviz::gl {

void set_uniform(const Program& p, const std::string& name, const vis::ValueRange& range);
void set_uniform(const Program& p, const std::string& name, const vis::PhongUniforms& phong);
void set_uniform(const Program& p, const std::string& name, const vis::OverlayUniforms& overlay);
// The map is not a uniform: it is compiled into the program (colormap_table.glsl).
void set_uniform(const Program& p, const std::string& name, const vis::DataUniforms& data);

}  // namespace baryviz::gl
