#pragma once
// The GLSL sources embedded in the binary: every file of src/gl/shaders/, turned into string
// constants at build time (src/gl/embed_shaders.cmake), so the tool needs no files at run time.
//
// Naming: `<name>.vert.glsl`, `<name>.geom.glsl` and `<name>.frag.glsl` are stages; plain
// `<name>.glsl` files are libraries that stages pull in with `#include "<name>.glsl"`
// (resolved by program.hpp before compiling, each file at most once per stage, like
// `#pragma once`). The libraries mirror the C++ shader headers of include/baryviz/vis/shaders/,
// function for function (README.md, "Which functor is which shader").
#include <span>
#include <string_view>

namespace baryviz::gl {

struct ShaderSourceFile {
    std::string_view name;  // file name in src/gl/shaders/, e.g. "phong_model.glsl"
    std::string_view text;
};

// Every embedded file, sorted by name.
std::span<const ShaderSourceFile> shader_source_files();

// The text of one embedded file; throws std::out_of_range for an unknown name.
std::string_view shader_source(std::string_view name);

}  // namespace baryviz::gl
