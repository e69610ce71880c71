// (b) The GLSL twin of the user's shader (checkerboard.*.glsl) drawn by the GPU through
// baryviz's OpenGL backend, and (c) compared with the CPU reference: the verdict a CI job acts on.
//
//   verify_gpu [OUT_DIR]    writes reference.png, gpu.png and error_mask.png into OUT_DIR
// Exit status: 0 within tolerance, 1 outside it, 2 an error, 77 no OpenGL context (a skip).
#include "scene.hpp"

#include <baryviz/gl/context.hpp>
#include <baryviz/gl/draw.hpp>
#include <baryviz/gl/offscreen_target.hpp>
#include <baryviz/gl/program.hpp>
#include <baryviz/image/png.hpp>
#include <baryviz/image/verdict.hpp>

#include <algorithm>
#include <cstddef>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

namespace {

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// The GPU image: the same Scene, the GLSL program, the same state, vertices and indices.
baryviz::ImageRGBA8 render_gpu(const checkerboard::Scene& s) {
    namespace gl = baryviz::gl;
    const gl::OffscreenTarget target(s.width, s.height);  // RGBA8 + 32-bit float depth
    target.bind();
    const gl::Program program(gl::ProgramText{read_text(CHECKERBOARD_SHADER_DIR "/checkerboard.vert.glsl"), "",
                                              read_text(CHECKERBOARD_SHADER_DIR "/checkerboard.frag.glsl")});
    program.use();
    program.set("mvp", s.vertex_shader.mvp);  // uniforms: the functors' members, by name
    program.set("eye", s.fragment_shader.eye);
    program.set("squares_per_unit", s.fragment_shader.squares_per_unit);
    program.set("line_width_pixels", s.fragment_shader.line_width_pixels);
    gl::apply_render_state(s.state);
    gl::clear(s.background);
    const gl::VertexAttribute layout[] = {{0, 3, offsetof(checkerboard::Vertex, position)},
                                          {1, 3, offsetof(checkerboard::Vertex, normal)}};
    gl::draw_indexed<checkerboard::Vertex>(s.vertices, layout, s.indices);
    return target.read_rgba8();
}

}  // namespace

int main(int argc, char** argv) {
    namespace gl = baryviz::gl;
    const std::filesystem::path out = argc > 1 ? argv[1] : ".";
    try {
        std::unique_ptr<gl::HeadlessContext> context;
        try {
            context = std::make_unique<gl::HeadlessContext>();
        } catch (const gl::ContextError& e) {
            std::cout << "skipped: no OpenGL context: " << e.what() << "\n";
            return 77;
        }
        const checkerboard::Scene scene = checkerboard::make_scene();
        const baryviz::ImageRGBA8 reference = checkerboard::render_reference(scene);
        const baryviz::ImageRGBA8 gpu = render_gpu(scene);

        // Rounding differs by 1 in the bulk (T = 2); where a floor() or a silhouette falls between
        // two float evaluations a pixel may differ by more: allow 4 such pixels per 100 px of
        // width + height (20 at 256x256). P = 0: a moved edge is never forgiven.
        const baryviz::Tolerance tolerance{
            .threshold = 2, .outliers_per_100px = 4.0, .reason = "rounding; floor() steps and silhouettes"};
        const baryviz::Verdict verdict = baryviz::judge(reference, gpu, tolerance);
        const baryviz::CompareResult& c = verdict.comparison;

        std::filesystem::create_directories(out);
        baryviz::write_png((out / "reference.png").string(), reference);
        baryviz::write_png((out / "gpu.png").string(), gpu);
        baryviz::write_png((out / "error_mask.png").string(), c.error_mask());

        std::uint64_t differing_at_all = 0;
        for (const std::uint64_t n : c.histogram) differing_at_all += n;
        std::cout << "renderer: " << context->info().renderer << " | " << context->info().version << "\n"
                  << "pixels differing at all: " << differing_at_all << "; by more than " << tolerance.threshold << ": " << c.differing_pixels << " of "
                  << c.pixel_count << ", max channel difference "
                  << std::max({c.max_abs_difference[0], c.max_abs_difference[1], c.max_abs_difference[2]})
                  << ", PSNR " << c.psnr_rgb_db << " dB\n"
                  << "unexplained " << c.unexplained_pixels << ", allowed " << verdict.allowed << "\n"
                  << "verdict: " << (verdict.within() ? "within tolerance" : "OUTSIDE tolerance") << "\n";
        return verdict.within() ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "verify_gpu: " << e.what() << "\n";
        return 2;
    }
}
