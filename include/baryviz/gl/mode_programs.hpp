#pragma once
// The GLSL counterpart of every mode of vis::render_modes(): which stage files of
// src/gl/shaders/ it runs, which C++ functors they stand for, and how the mode's uniforms are
// set from the same vis::ModeInputs the reference draw function builds (vis/mode_inputs.hpp).
//
// Stage for stage: a mode whose reference draw has no geometry stage (PassThroughGeometry) runs
// pass_through.geom.glsl, which does nothing but pass the triangle on and provide what GLSL 3.30
// lacks and the reference's Fragment has built in: the perspective-correct and window-space
// barycentric coordinates (see that file). primitive-id and depth need neither and run without.
#include "baryviz/gl/program.hpp"
#include "baryviz/vis/colormap.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/scene.hpp"

#include <span>
#include <string_view>

namespace baryviz::gl {

struct ModeProgram {
    std::string_view mode;      // vis::RenderMode::name
    std::string_view vertex;    // stage files in src/gl/shaders/
    std::string_view geometry;  // empty: no geometry stage
    std::string_view fragment;
    // pass_through.geom.glsl only: the struct of the mode's varyings and the file declaring it.
    std::string_view varyings;
    std::string_view varyings_file;
    // The reference's stages, "VertexShader / GeometryShader / FragmentShader" (vis::).
    std::string_view functors;
    // Sets the program's uniforms (the program is in use) as the reference draw function
    // constructs its functors; `in` is prepare_mode_inputs(scene, camera).
    void (*set_uniforms)(const Program& program, const vis::Scene& scene, const vis::ModeInputs& in);
    // The geometry stage reads in.per_face (wedge.geom.glsl's has_per_face / per_face).
    bool per_face = false;
};

// One entry per mode, in the order of vis::render_modes().
std::span<const ModeProgram> mode_programs();

// The entry for a mode name; nullptr when the mode has no GLSL counterpart (yet).
const ModeProgram* find_mode_program(std::string_view mode);

// The program's sources, with the colour map's table generated for `map`.
ProgramSources program_sources(const ModeProgram& program, const vis::ColorMap& map);

}  // namespace baryviz::gl
