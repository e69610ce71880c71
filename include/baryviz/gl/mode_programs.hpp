#pragma once
// The GLSL counterpart of every mode of vis::render_modes(): its stage files of src/gl/shaders/
// and the C++ functors they stand for are in the mode's descriptor (vis::RenderMode::glsl,
// ::functors); here is how the mode's uniforms are set from the same vis::ModeInputs the
// reference draw function builds (vis/mode_inputs.hpp).
//
// Stage for stage: a mode whose reference draw has no geometry stage (PassThroughGeometry) runs
// pass_through.geom.glsl, which does nothing but pass the triangle on and provide what GLSL 3.30
// lacks and the reference's Fragment has built in: the perspective-correct and window-space
// barycentric coordinates (see that file). primitive-id and depth need neither and run without.
#include "baryviz/gl/program.hpp"
#include "baryviz/vis/colormap.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/scene.hpp"

#include <string_view>

namespace baryviz::gl {

// Whether the mode has a GLSL twin (every built-in mode has: vis::RenderMode::glsl).
bool has_glsl(const vis::RenderMode& mode);

// The program's sources: the mode's stage files (vis::RenderMode::glsl), with the colour map's
// table generated for `map`.
ProgramSources program_sources(const vis::RenderMode& mode, const vis::ColorMap& map);

// Sets the uniforms of the mode's program (in use) as the reference draw function constructs
// its functors (vis::RenderMode::uniforms says which way); `in` is prepare_mode_inputs(scene,
// camera), and the per-face buffer's (has_per_face, and per_face on texture unit 0).
void set_mode_uniforms(const Program& program, const vis::RenderMode& mode, const vis::Scene& scene,
                       const vis::ModeInputs& in);

}  // namespace baryviz::gl
