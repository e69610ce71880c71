// The GLSL side: every mode has a counterpart, every file it names is embedded, every program
// compiles and links for every colour map on llvmpipe, and the stage assembly resolves includes.
#include "gl_test_support.hpp"

#include "baryviz/gl/mode_programs.hpp"
#include "baryviz/gl/program.hpp"
#include "baryviz/gl/shader_sources.hpp"
#include "baryviz/gl/tolerance.hpp"

#include <epoxy/gl.h>

#include <set>
#include <stdexcept>
#include <string>

using namespace baryviz;

TEST_CASE("every mode of the reference has a GLSL counterpart naming embedded files, and a tolerance") {
    std::set<std::string> embedded;
    for (const gl::ShaderSourceFile& f : gl::shader_source_files()) embedded.insert(std::string(f.name));
    for (const vis::RenderMode& mode : vis::render_modes()) {
        CAPTURE(mode.name);
        REQUIRE(gl::has_glsl(mode));
        CHECK(embedded.count(std::string(mode.glsl.vertex)) == 1);
        CHECK(embedded.count(std::string(mode.glsl.fragment)) == 1);
        if (!mode.glsl.geometry.empty()) CHECK(embedded.count(std::string(mode.glsl.geometry)) == 1);
        if (!mode.glsl.varyings_file.empty()) CHECK(embedded.count(std::string(mode.glsl.varyings_file)) == 1);
        // Only pass_through.geom.glsl copies a VARYINGS struct, declared in varyings_file.
        if (!mode.glsl.varyings.empty()) CHECK(mode.glsl.geometry == "pass_through.geom.glsl");
        CHECK(mode.glsl.varyings.empty() == mode.glsl.varyings_file.empty());
        CHECK(!mode.functors.empty());
        CHECK(!mode.gpu_tolerance.reason.empty());
        CHECK(gl::default_tolerance(mode.name).outliers_per_100px == mode.gpu_tolerance.outliers_per_100px);
    }
    CHECK(gl::default_tolerance("no-such-mode").outliers_per_100px == 0.0);
}

TEST_CASE("the embedded GLSL is ASCII and every include it names exists") {
    std::set<std::string> embedded;
    for (const gl::ShaderSourceFile& f : gl::shader_source_files()) embedded.insert(std::string(f.name));
    const std::set<std::string> generated = {"colormap_table.glsl", "mode_varyings.glsl"};
    for (const gl::ShaderSourceFile& f : gl::shader_source_files()) {
        CAPTURE(f.name);
        CHECK(!f.text.empty());
        bool ascii = true;
        for (unsigned char c : f.text) ascii = ascii && c < 128;
        CHECK(ascii);
        for (std::size_t pos = 0; (pos = f.text.find("#include \"", pos)) != std::string_view::npos; ++pos) {
            const std::size_t open = pos + 10, close = f.text.find('"', open);
            const std::string name(f.text.substr(open, close - open));
            CAPTURE(name);
            CHECK((embedded.count(name) == 1 || generated.count(name) == 1));
        }
    }
    CHECK_THROWS_AS(gl::shader_source("missing.glsl"), std::out_of_range);
}

TEST_CASE("stage assembly: version first, stage define, each include once, generated files, overrides") {
    gl::ProgramSources s;
    s.vertex = "position.vert.glsl";
    s.fragment = "barycentric.frag.glsl";
    s.generated["colormap_table.glsl"] = "const int color_map_normalization = kLinear;\nvec3 color_map_at(float t) { return vec3(t); }\n";
    const std::string text = gl::assemble_stage(GL_VERTEX_SHADER, "position.vert.glsl", s);
    CHECK(text.rfind("#version 330 core\n#define BARYVIZ_VERTEX_STAGE 1\n", 0) == 0);
    CHECK(text.find("#include") == std::string::npos);
    // value_range.glsl is included by colormap.glsl and overlays.glsl, but appears once.
    const std::string marker = "struct ValueRange {";
    const std::size_t first = text.find(marker);
    REQUIRE(first != std::string::npos);
    CHECK(text.find(marker, first + 1) == std::string::npos);
    CHECK(text.find("vec3 color_map_at(float t) { return vec3(t); }") != std::string::npos);

    const gl::SourceOverrides overrides = {{"position.vert.glsl", "void main() { gl_Position = vec4(0.0); }\n"}};
    const std::string replaced = gl::assemble_stage(GL_VERTEX_SHADER, "position.vert.glsl", s, overrides);
    CHECK(replaced.find("void main() { gl_Position = vec4(0.0); }") != std::string::npos);
    CHECK(replaced.find("clip_position") == std::string::npos);
    CHECK(gl::assemble_stage(GL_FRAGMENT_SHADER, "barycentric.frag.glsl", s).find("#define BARYVIZ_FRAGMENT_STAGE 1") !=
          std::string::npos);
}

TEST_CASE("every mode's program compiles and links on llvmpipe, with every colour map") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    for (const vis::RenderMode& mode : vis::render_modes()) {
        for (std::string_view map : vis::colormap_names()) {
            CAPTURE(mode.name);
            CAPTURE(map);
            CHECK_NOTHROW(gl::Program(gl::program_sources(mode, vis::colormap_by_name(map))));
        }
    }
}

TEST_CASE("a GLSL error is reported with the compiler's log and the files of the stage") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    gl::ProgramSources s = gl::program_sources(vis::render_mode_by_name("depth"), vis::colormap_by_name("viridis"));
    const gl::SourceOverrides broken = {{"depth.frag.glsl", "out vec4 color;\nvoid main() { color = undefined_thing; }\n"}};
    try {
        gl::Program program(s, broken);
        FAIL("a broken shader linked");
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        CHECK(what.find("depth.frag.glsl does not compile") != std::string::npos);
        CHECK(what.find("undefined_thing") != std::string::npos);
    }
}
