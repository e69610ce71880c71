// The viewer: its orbit camera (untouched it is the reference's automatic camera; moved, both
// backends still agree through it), and `baryviz view` started under Xvfb with --screenshot,
// its image compared with the CPU reference of the same scene.
#include "gl_test_support.hpp"

#include "cli/cli_run.hpp"

#include "baryviz/gl/orbit_camera.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/vis/view_pose.hpp"

#include <cstdlib>

using namespace baryviz;
using test::quote;

namespace {

bool have_xvfb_run() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

}  // namespace

TEST_CASE("the orbit camera at rest is the automatic camera, and moved it changes the view") {
    const Mesh mesh = make_shape("torus");
    gl::OrbitCamera orbit;
    CHECK(orbit.at_rest());
    const vis::Camera rest = orbit.camera(mesh, 200, 100), fit = vis::fit_camera(mesh, 200, 100);
    CHECK(rest.view_projection == fit.view_projection);
    CHECK(rest.eye == fit.eye);
    orbit.orbit(40, 0);
    CHECK_FALSE(orbit.at_rest());
    const vis::Camera turned = orbit.camera(mesh, 200, 100);
    CHECK(turned.view_projection != fit.view_projection);
    // Same distance from the centre, so the same framing: the eye turned about y by 20°.
    CHECK(glm::length(glm::dvec3(turned.eye) - glm::dvec3(0.0)) == doctest::Approx(glm::length(glm::dvec3(fit.eye))).epsilon(1e-6));
    orbit.zoom(3);
    orbit.pan(10, -5, 100);
    orbit.reset();
    CHECK(orbit.at_rest());
}

TEST_CASE("moved views: both backends agree through the orbit camera") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    const test::ShapeScene shape("genus2");
    gl::OrbitCamera orbit;
    orbit.orbit(50, 70);
    orbit.zoom(2);
    orbit.pan(12, 8, 128);
    for (const char* name : {"phong", "max-diagram", "curvature-gouraud", "primitive-id"}) {
        const vis::RenderMode& mode = vis::render_mode_by_name(name);
        vis::Scene s = shape.scene(mode, 128, 128);
        const vis::Camera camera = orbit.camera(shape.mesh, 128, 128);
        s.state.viewport = {0, 0, 128, 128};
        Framebuffer fb(128, 128);
        fb.clear(s.background, 1.0f);
        mode.draw(s, camera, fb);
        const gl::Verdict v = gl::judge(fb.read_rgba8(), renderer->render(s, mode, camera), gl::default_tolerance(name));
        CAPTURE(name);
        CAPTURE(v.comparison.unexplained_pixels);
        CHECK(v.within());
    }
}

TEST_CASE("baryviz view under Xvfb: the screenshot is the reference's image of the scene") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    if (!have_xvfb_run()) {
        test::cannot_run("xvfb-run not found (Debian: xvfb xauth)");
        return;
    }
    test::ScratchDir dir("gl-view");
    struct Case {
        const char* args;      // of `baryviz view`
        const char* mode;      // what the window shows when the screenshot is taken
        bool wireframe;
        const char* data;      // "" = the mode's default
        const char* colormap;  // "" = automatic
    };
    const Case cases[] = {
        {"--shape icosphere --mode phong --size 128x128 --frames 3", "phong", false, "", ""},
        {"--shape torus --view tilted --mode max-diagram --size 160x120 --keys w", "max-diagram", true, "", ""},
        // interpolate -> flat -> gouraud
        {"--shape bumpy-sphere --mode interpolate --size 120x140 --keys mm", "gouraud", false, "", ""},
        // the next quantity (gaussian -> mean) and the next colour map (automatic -> thesis)
        {"--shape torus --view tilted --mode curvature-gouraud --size 150x150 --keys dc", "curvature-gouraud", false, "mean",
         "thesis"},
    };
    int k = 0;
    for (const Case& c : cases) {
        const std::string shot = dir.file("view" + std::to_string(k++) + ".png");
        const std::string command = std::string("xvfb-run -a -s '-screen 0 640x480x24' '") + BARYVIZ_CLI_PATH + "' view " +
                                    c.args + " --screenshot " + quote(shot) + " 2>&1";
        FILE* pipe = ::popen(command.c_str(), "r");
        REQUIRE(pipe != nullptr);
        std::string output;
        char buffer[1024];
        std::size_t n;
        while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, n);
        const int raw = ::pclose(pipe);
        CAPTURE(c.args);
        CAPTURE(output);
        REQUIRE(WIFEXITED(raw));
        REQUIRE(WEXITSTATUS(raw) == 0);
        CHECK(test::contains(output, "renderer: llvmpipe"));
        const ImageRGBA8 screenshot = read_png(shot);

        // The same scene through the reference, at the window's size.
        const std::string args = c.args;
        const std::string shape_name = args.substr(8, args.find(' ', 8) - 8);
        Mesh mesh = make_shape(shape_name);
        if (args.find("--view tilted") != std::string::npos) mesh = vis::posed_mesh(mesh, vis::ViewPose::tilted);
        const vis::MeshGeometry geometry = vis::build_mesh_geometry(mesh);
        const vis::RenderMode& mode = vis::render_mode_by_name(c.mode);
        vis::Scene s;
        s.mesh = &mesh;
        s.geometry = &geometry;
        s.width = screenshot.width;
        s.height = screenshot.height;
        s.wireframe = c.wireframe;
        if (!mode.default_data.empty()) s.data = vis::builtin_data(geometry, mode.default_data);
        if (*c.data) s.data = vis::builtin_data(geometry, c.data);
        s.colormap = c.colormap;
        const gl::Verdict v = gl::judge(vis::render_image(s, mode), screenshot, gl::default_tolerance(c.mode));
        CAPTURE(v.comparison.unexplained_pixels);
        CAPTURE(v.allowed);
        CHECK(v.within());
        CHECK(test::contains(output, std::string(c.mode) + ")"));  // "screenshot: FILE (WxH, MODE)"
    }
}
