// GLSL stage assembly (#include resolution, #line directives), compiling, linking and uniforms
// (program.hpp).
#include "baryviz/gl/program.hpp"

#include "baryviz/gl/shader_sources.hpp"
#include "baryviz/util/error.hpp"

#include <epoxy/gl.h>

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <array>
#include <functional>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace baryviz::gl {

namespace {

struct Assembly {
    const ProgramSources& sources;
    const SourceOverrides& overrides;
    std::set<std::string> included;
    std::vector<std::string> files;  // source-string number -> file name (for #line)
    std::string text;

    std::string lookup(const std::string& name) const {
        if (auto g = sources.generated.find(name); g != sources.generated.end()) return g->second;
        if (auto o = overrides.find(name); o != overrides.end()) return o->second;
        return std::string(shader_source(name));
    }

    // `#include "name"` -> name, or empty when the line is not an include.
    static std::string include_target(const std::string& line) {
        std::size_t i = line.find_first_not_of(" \t");
        if (i == std::string::npos || line.compare(i, 8, "#include") != 0) return "";
        const std::size_t open = line.find('"', i + 8), close = line.rfind('"');
        if (open == std::string::npos || close <= open) throw std::runtime_error("GLSL: malformed line '" + line + "'");
        return line.substr(open + 1, close - open - 1);
    }

    void append(const std::string& name) {
        if (!included.insert(name).second) return;  // once per stage
        const int number = static_cast<int>(files.size());
        files.push_back(name);
        std::istringstream in(lookup(name));
        std::string line;
        int line_number = 0;
        text += "#line 1 " + std::to_string(number) + "\n";
        while (std::getline(in, line)) {
            ++line_number;
            const std::string target = include_target(line);
            if (target.empty()) {
                text += line + "\n";
                continue;
            }
            append(target);
            text += "#line " + std::to_string(line_number + 1) + " " + std::to_string(number) + "\n";
        }
    }
};

std::string source_legend(const std::vector<std::string>& files) {
    std::string s = "(source strings:";
    for (std::size_t i = 0; i < files.size(); ++i) {
        s += ' ';
        s += std::to_string(i);
        s += " = ";
        s += files[i];
    }
    return s + ")";
}

std::string prelude(GLenum type, const ProgramSources& sources) {
    const char* stage = type == GL_VERTEX_SHADER ? "VERTEX" : type == GL_GEOMETRY_SHADER ? "GEOMETRY" : "FRAGMENT";
    return std::string("#version 330 core\n#define BARYVIZ_") + stage + "_STAGE 1\n" + sources.defines;
}

// Compiles one stage's complete text; `what` names it in the error, `legend` may follow.
unsigned compile_text(GLenum type, const std::string& text, const std::string& what, const std::string& legend = "") {
    const GLuint shader = glCreateShader(type);
    const char* source = text.c_str();
    glShaderSource(shader, 1, &source, nullptr);
    glCompileShader(shader);
    GLint ok = GL_FALSE;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        throw std::runtime_error("GLSL: " + what + " does not compile" + (legend.empty() ? "" : " " + legend) + ":\n" + log);
    }
    return shader;
}

unsigned compile(GLenum type, const std::string& file, const ProgramSources& sources, const SourceOverrides& overrides) {
    Assembly a{sources, overrides, {}, {}, prelude(type, sources)};
    a.append(file);
    return compile_text(type, a.text, file, source_legend(a.files));
}

// Compiles the stages that are given (empty text: no such stage), links them and returns the
// program; `what` names the program in errors.
unsigned build_program(const std::array<std::function<unsigned()>, 3>& stages, const std::string& what) {
    std::vector<GLuint> shaders;
    try {
        for (const auto& stage : stages) {
            if (stage) shaders.push_back(stage());
        }
    } catch (...) {
        for (GLuint s : shaders) glDeleteShader(s);
        throw;
    }
    const GLuint id = glCreateProgram();
    for (GLuint s : shaders) glAttachShader(id, s);
    glBindFragDataLocation(id, 0, "color");  // a `layout(location = ...)` in the source wins
    glLinkProgram(id);
    for (GLuint s : shaders) {
        glDetachShader(id, s);
        glDeleteShader(s);
    }
    GLint ok = GL_FALSE;
    glGetProgramiv(id, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(id, GL_INFO_LOG_LENGTH, &length);
        std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
        glGetProgramInfoLog(id, length, nullptr, log.data());
        glDeleteProgram(id);
        throw std::runtime_error("GLSL: " + what + " do not link:\n" + log);
    }
    return id;
}

}  // namespace

std::string assemble_stage(unsigned stage, const std::string& file, const ProgramSources& sources,
                           const SourceOverrides& overrides) {
    Assembly a{sources, overrides, {}, {}, prelude(stage, sources)};
    a.append(file);
    return a.text;
}

SourceOverrides read_source_overrides(const std::string& directory) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_directory(directory, ec)) throw InputError("--glsl-dir: '" + directory + "' is not a directory");
    SourceOverrides overrides;
    for (const fs::directory_entry& e : fs::directory_iterator(directory, ec)) {
        if (!e.is_regular_file() || e.path().extension() != ".glsl") continue;
        const std::string name = e.path().filename().string();
        bool embedded = false;
        for (const ShaderSourceFile& f : shader_source_files()) embedded = embedded || f.name == name;
        if (!embedded) throw InputError("--glsl-dir: " + e.path().string() + " replaces no embedded shader file");
        std::ifstream in(e.path(), std::ios::binary);
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        if (!in.good() && !in.eof()) throw InputError("--glsl-dir: cannot read " + e.path().string());
        overrides[name] = std::move(text);
    }
    if (ec) throw InputError("--glsl-dir: cannot list '" + directory + "': " + ec.message());
    return overrides;
}

Program::Program(const ProgramSources& sources, const SourceOverrides& overrides) {
    auto stage = [&](GLenum type, const std::string& file) -> std::function<unsigned()> {
        if (file.empty()) return {};
        return [&, type] { return compile(type, file, sources, overrides); };
    };
    id_ = build_program({stage(GL_VERTEX_SHADER, sources.vertex), stage(GL_GEOMETRY_SHADER, sources.geometry),
                         stage(GL_FRAGMENT_SHADER, sources.fragment)},
                        sources.vertex + " + " + (sources.geometry.empty() ? "" : sources.geometry + " + ") +
                            sources.fragment);
}

Program::Program(const ProgramText& text) {
    auto stage = [](GLenum type, const std::string& source, const char* name) -> std::function<unsigned()> {
        if (source.empty()) return {};
        return [type, &source, name] { return compile_text(type, source, std::string("the ") + name + " stage"); };
    };
    id_ = build_program({stage(GL_VERTEX_SHADER, text.vertex, "vertex"),
                         stage(GL_GEOMETRY_SHADER, text.geometry, "geometry"),
                         stage(GL_FRAGMENT_SHADER, text.fragment, "fragment")},
                        "the vertex, geometry and fragment stages");
}

Program::~Program() { glDeleteProgram(id_); }

void Program::use() const { glUseProgram(id_); }

int Program::location(const std::string& name) const { return glGetUniformLocation(id_, name.c_str()); }

void Program::set(const std::string& name, float v) const { glUniform1f(location(name), v); }
void Program::set(const std::string& name, int v) const { glUniform1i(location(name), v); }
void Program::set(const std::string& name, bool v) const { glUniform1i(location(name), v ? 1 : 0); }
void Program::set(const std::string& name, unsigned v) const { glUniform1ui(location(name), v); }
void Program::set(const std::string& name, const glm::vec2& v) const { glUniform2fv(location(name), 1, glm::value_ptr(v)); }
void Program::set(const std::string& name, const glm::vec3& v) const { glUniform3fv(location(name), 1, glm::value_ptr(v)); }
void Program::set(const std::string& name, const glm::vec4& v) const { glUniform4fv(location(name), 1, glm::value_ptr(v)); }
void Program::set(const std::string& name, const glm::mat3& m) const {
    glUniformMatrix3fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}
void Program::set(const std::string& name, const glm::mat4& m) const {
    glUniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}

}  // namespace baryviz::gl
