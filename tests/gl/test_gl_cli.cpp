// The command line's OpenGL side end to end: `render --backend gl`, `verify` (its table, its
// images, its exit status with right and wrong shaders), and one-line errors.
#include "gl_test_support.hpp"

#include "cli/cli_run.hpp"

#include "baryviz/image/png.hpp"

#include <filesystem>
#include <fstream>

using namespace baryviz;
using test::contains;
using test::quote;
using test::run_baryviz;

TEST_CASE("render --backend gl writes the GL image of the scene, in the reference's layout") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    test::ScratchDir dir("gl-cli");
    const std::string args = "--shape torus --view tilted --mode curvature-gouraud --size 160x120 --colorbar ";
    const test::Run gl_run = run_baryviz("render " + args + "--backend gl -o " + quote(dir.file("gl.png")));
    const test::Run cpu_run = run_baryviz("render " + args + "-o " + quote(dir.file("cpu.png")));
    REQUIRE(gl_run.status == 0);
    REQUIRE(cpu_run.status == 0);
    const ImageRGBA8 gl_image = read_png(dir.file("gl.png"));
    const ImageRGBA8 cpu_image = read_png(dir.file("cpu.png"));
    REQUIRE(gl_image.width == cpu_image.width);  // the colour bar is appended on both
    CHECK(gl_image.width > 160);
    CHECK(!compare_images(cpu_image, gl_image).bitwise_equal);  // really another renderer
    CHECK(gl::judge(cpu_image, gl_image, gl::default_tolerance("curvature-gouraud")).within());
}

TEST_CASE("verify --all-modes: the renderer, one row per mode, images, exit 0") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    test::ScratchDir dir("gl-cli");
    const test::Run r = run_baryviz("verify --shape icosphere --all-modes --size 128x96 -o " + quote(dir.file("out")));
    INFO(r.output);
    CHECK(r.status == 0);
    CHECK(contains(r.output, "renderer: llvmpipe"));
    CHECK(contains(r.output, "GL_SUBPIXEL_BITS 8"));
    for (const vis::RenderMode& mode : vis::render_modes()) {
        CAPTURE(mode.name);
        std::string row = "\n";  // the row starts a line with the mode's name
        row += mode.name;
        row += ' ';
        CHECK(contains(r.output, row));
        for (const char* kind : {"-reference.png", "-gl.png", "-heatmap.png"}) {
            const ImageRGBA8 image = read_png(dir.file("out/" + std::string(mode.name) + kind));
            CHECK(image.width == 128);
            CHECK(image.height == 96);
        }
    }
    CHECK(contains(r.output, "result: " + std::to_string(vis::render_modes().size()) + " of " +
                                 std::to_string(vis::render_modes().size()) + " modes within tolerance"));
}

TEST_CASE("verify with a wrong shader from --glsl-dir: exit 1, the mode marked, the heatmap red where it is wrong") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    test::ScratchDir dir("gl-cli");
    std::filesystem::create_directories(dir.file("glsl"));
    std::ofstream(dir.file("glsl/barycentric.frag.glsl"))
        << "in Fragment { vec3 barycentric; noperspective vec3 barycentric_noperspective; } f;\n"
           "out vec4 color;\n"
           "void main() { color = vec4(f.barycentric.zyx, 1.0); }\n";
    const test::Run r = run_baryviz("verify --shape cube --mode barycentric --size 64x64 --glsl-dir " +
                                    quote(dir.file("glsl")) + " -o " + quote(dir.file("out")));
    INFO(r.output);
    CHECK(r.status == 1);
    CHECK(contains(r.output, "OUTSIDE tolerance"));
    CHECK(contains(r.output, "result: 0 of 1 modes within tolerance"));
    CHECK(contains(r.output, "differences in x "));  // where, without opening the heatmap
    const ImageRGBA8 heatmap = read_png(dir.file("out/barycentric-heatmap.png"));
    std::size_t red = 0;
    for (std::size_t i = 0; i < heatmap.pixels.size(); i += 4) red += heatmap.pixels[i] == 255 && heatmap.pixels[i + 1] == 0;
    CHECK(red > 64u * 64u / 10u);
    // The same run with the embedded shader passes, and so do the flags that loosen nothing.
    CHECK(run_baryviz("verify --shape cube --mode barycentric --size 64x64").status == 0);
}

TEST_CASE("verify's flags override the tolerance for every mode") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    // Exact comparison of a mode that differs by rounding: outside tolerance.
    const test::Run strict = run_baryviz("verify --shape icosphere --mode phong --size 96x96 --threshold 0 --outliers-per-100px 0");
    INFO(strict.output);
    CHECK(strict.status == 1);
    CHECK(contains(strict.output, "   0  0 "));  // T and P as given
    const test::Run loose = run_baryviz("verify --shape icosphere --mode phong --size 96x96 --threshold 255");
    CHECK(loose.status == 0);
}

TEST_CASE("GL command errors are one line with exit status 2") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    test::ScratchDir dir("gl-cli");
    const char* cases[] = {
        "verify --shape icosphere --mode no-such-mode",
        "verify --shape icosphere --all-modes --mode phong",
        "verify --shape icosphere --outliers-per-100px -1",
        "verify --shape icosphere --glsl-dir /nonexistent/dir",
        "verify --shape icosphere --mode barycentric --data gaussian",
        "verify",
        "render --shape icosphere --backend vulkan -o x.png",
    };
    for (const char* c : cases) {
        const test::Run r = run_baryviz(c);
        const std::string command = c;
        CAPTURE(command);
        CAPTURE(r.output);
        CHECK(r.status == 2);
        CHECK(test::line_count(r.output) == 1);
        CHECK(contains(r.output, "baryviz: error: "));
    }
    std::filesystem::create_directories(dir.file("glsl"));
    std::ofstream(dir.file("glsl/not_a_shader.glsl")) << "void main() {}\n";
    const test::Run r = run_baryviz("verify --shape icosphere --glsl-dir " + quote(dir.file("glsl")));
    CHECK(r.status == 2);
    CHECK(contains(r.output, "replaces no embedded shader file"));
}

TEST_CASE("without an OpenGL driver: a one-line error naming what failed, exit status 2") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    test::ScratchDir dir("gl-cli");
    // glvnd with no vendor library: EGL loads, but no platform gives a display.
    for (const char* command : {"verify --shape icosphere", "render --shape icosphere --backend gl -o "}) {
        std::string c = std::string("__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json '") + BARYVIZ_CLI_PATH + "' " + command;
        if (std::string(command).find("-o ") != std::string::npos) c += quote(dir.file("none.png"));
        FILE* pipe = ::popen((c + " 2>&1").c_str(), "r");
        REQUIRE(pipe != nullptr);
        std::string output;
        char buffer[1024];
        std::size_t n;
        while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
        const int raw = ::pclose(pipe);
        CAPTURE(output);
        CHECK(WIFEXITED(raw));
        CHECK(WEXITSTATUS(raw) == 2);
        CHECK(test::line_count(output) == 1);
        CHECK(contains(output, "no OpenGL 3.3 context"));
        CHECK_FALSE(std::filesystem::exists(dir.file("none.png")));
    }
}
