#pragma once
// A linked GLSL program: either a user's own complete GLSL text (ProgramText), or one assembled
// from baryviz's embedded sources (ProgramSources, shader_sources.hpp).
//
// A ProgramText stage is compiled exactly as written: its own `#version` line, nothing
// prepended, no `#include` resolution. An assembled stage's source is
//     #version 330 core
//     #define BARYVIZ_VERTEX_STAGE 1     (or _GEOMETRY_, _FRAGMENT_: derivatives exist only in
//                                         fragment shaders, so the libraries guard them)
//     <the program's defines>
//     <the stage file with every `#include "name.glsl"` line replaced by that file>
// with `#line` directives restarting the line count in each file (a compile error lists the
// files in order; Mesa reports every line as source string 0). Includes come
// first from `generated` (text made at run time, e.g. the colour map's table from
// vis::glsl_colormap_function), then from `overrides`, then from the embedded files.
//
// Uniforms are set by name; a name the compiler optimised away (or that a stage does not
// declare) is silently ignored, as glUniform* does for location −1. Needs a current context.
#include <map>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

namespace baryviz::gl {

struct ProgramSources {
    std::string vertex;    // file names in src/gl/shaders/
    std::string geometry;  // empty: no geometry stage
    std::string fragment;
    std::string defines;   // lines inserted after #version, e.g. "#define VARYINGS PhongVaryings\n"
    std::map<std::string, std::string> generated;  // virtual include files
};

// A user's own program: each stage's complete GLSL text (the twin of a functor). `geometry`
// empty: no geometry stage. The fragment output at location 0 is the colour (name it `color`
// or give it `layout(location = 0)`).
struct ProgramText {
    std::string vertex;
    std::string geometry;
    std::string fragment;
};

// Source text replacing embedded files (for experiments and for the tests' deliberately wrong
// shaders); keyed by file name.
using SourceOverrides = std::map<std::string, std::string>;

// Every *.glsl file of `directory`, as overrides (`--glsl-dir`: edit a shader and run it without
// rebuilding). Throws InputError for a missing directory or a file name that is not embedded.
SourceOverrides read_source_overrides(const std::string& directory);

// The full text of one stage (GL_VERTEX_SHADER, GL_GEOMETRY_SHADER or GL_FRAGMENT_SHADER) as it
// is handed to the compiler.
std::string assemble_stage(unsigned stage, const std::string& file, const ProgramSources& sources,
                           const SourceOverrides& overrides = {});

class Program {
public:
    // Compiles and links; throws std::runtime_error with the compiler's log on failure.
    explicit Program(const ProgramSources& sources, const SourceOverrides& overrides = {});
    explicit Program(const ProgramText& text);
    ~Program();
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;

    unsigned id() const { return id_; }
    void use() const;

    // The program must be in use (use()).
    void set(const std::string& name, float v) const;
    void set(const std::string& name, int v) const;
    void set(const std::string& name, bool v) const;
    void set(const std::string& name, unsigned v) const;
    void set(const std::string& name, const glm::vec2& v) const;
    void set(const std::string& name, const glm::vec3& v) const;
    void set(const std::string& name, const glm::vec4& v) const;
    void set(const std::string& name, const glm::mat3& m) const;
    void set(const std::string& name, const glm::mat4& m) const;

private:
    int location(const std::string& name) const;
    unsigned id_ = 0;
};

}  // namespace baryviz::gl
