// The viewer: its orbit camera (untouched it is the reference's automatic camera; moved, both
// backends still agree through it), and `baryviz view` started under Xvfb with --screenshot,
// its image compared with the CPU reference of the same scene.
#include "gl_test_support.hpp"

#include "cli/cli_run.hpp"
#include "../../src/cli/view_data.hpp"

#include "baryviz/gl/orbit_camera.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/vis/view_pose.hpp"

#include <cmath>
#include <cstdlib>

using namespace baryviz;
using test::quote;

namespace {

bool have_xvfb_run() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

}  // namespace

TEST_CASE("view's D key: the quantity it picks keeps --area and --boundary (view_data.hpp, the code the key runs)") {
    // An open saddle: boundary vertices, and triangles of unequal size, so A_Barycentric != A_Mixed.
    const Mesh mesh = make_shape("saddle");
    const vis::MeshGeometry geometry = vis::build_mesh_geometry(mesh);
    const vis::RenderMode& mode = vis::render_mode_by_name("curvature-gouraud");
    const std::vector<std::string> names = cli::view_quantities(mode);
    REQUIRE(names.size() >= 2);
    CHECK(names.front() == mode.default_data);
    std::size_t mean = names.size();
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == "mean") mean = i;
    }
    REQUIRE(mean < names.size());
    // What `view --area barycentric --boundary show` passes on; the press count wraps around.
    const cli::ViewDataOptions options = cli::view_data_options("show", VertexAreaType::barycentric);
    const vis::ElementData wanted = vis::builtin_data(geometry, "mean", vis::BoundaryPolicy::show, VertexAreaType::barycentric);
    const vis::ElementData defaults = vis::builtin_data(geometry, "mean");
    const vis::ElementData mixed_shown = vis::builtin_data(geometry, "mean", vis::BoundaryPolicy::show, VertexAreaType::mixed);
    auto same = [](float a, float b) { return (std::isnan(a) && std::isnan(b)) || a == b; };
    for (std::size_t presses : {mean, mean + names.size()}) {
        CAPTURE(presses);
        const vis::ElementData got = cli::view_quantity_data(geometry, mode, presses, options);
        CHECK(got.name == "mean");
        REQUIRE(got.values.size() == wanted.values.size());
        int unequal = 0, unlike_defaults = 0, unlike_mixed = 0;
        for (std::size_t v = 0; v < got.values.size(); ++v) {
            unequal += same(got.values[v], wanted.values[v]) ? 0 : 1;
            unlike_defaults += same(got.values[v], defaults.values[v]) ? 0 : 1;
            unlike_mixed += same(got.values[v], mixed_shown.values[v]) ? 0 : 1;
        }
        CHECK(unequal == 0);
        // The mesh tells the options apart: the defaults (no data on the boundary, A_Mixed) and
        // the mixed area alone both give other values.
        CHECK(unlike_defaults > 0);
        CHECK(unlike_mixed > 0);
    }
    // --boundary no-data with the default area is the plain builtin_data.
    const vis::ElementData plain = cli::view_quantity_data(geometry, mode, mean, cli::view_data_options("no-data", VertexAreaType::mixed));
    REQUIRE(plain.values.size() == defaults.values.size());
    int plain_unequal = 0;
    for (std::size_t v = 0; v < plain.values.size(); ++v) plain_unequal += same(plain.values[v], defaults.values[v]) ? 0 : 1;
    CHECK(plain_unequal == 0);
    // A mode without data offers none.
    CHECK(cli::view_quantities(vis::render_mode_by_name("phong")).empty());
}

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
        const char* area = "";  // --area of the reference's data ("" = mixed)
        bool boundary_show = false;  // --boundary show
    };
    const Case cases[] = {
        {"--shape icosphere --mode phong --size 128x128 --frames 3", "phong", false, "", ""},
        {"--shape torus --view tilted --mode max-diagram --size 160x120 --keys w", "max-diagram", true, "", ""},
        // interpolate -> flat -> gouraud
        {"--shape bumpy-sphere --mode interpolate --size 120x140 --keys mm", "gouraud", false, "", ""},
        // the next quantity (gaussian -> mean) and the next colour map (automatic -> thesis)
        {"--shape torus --view tilted --mode curvature-gouraud --size 150x150 --keys dc", "curvature-gouraud", false, "mean",
         "thesis"},
        // D keeps --area and --boundary (view_data.hpp): the next quantity (mean) over A_Barycentric,
        // boundary vertices painted; before the fix it was over A_Mixed with grey boundary vertices.
        {"--shape saddle --mode curvature-gouraud --size 128x128 --area barycentric --boundary show --keys d",
         "curvature-gouraud", false, "mean", "", "barycentric", true},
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
        const vis::BoundaryPolicy boundary = c.boundary_show ? vis::BoundaryPolicy::show : vis::BoundaryPolicy::no_data;
        if (*c.area) s.area = parse_vertex_area_type(c.area);
        if (!mode.default_data.empty()) s.data = vis::builtin_data(geometry, mode.default_data, boundary, s.area);
        if (*c.data) s.data = vis::builtin_data(geometry, c.data, boundary, s.area);
        s.colormap = c.colormap;
        const gl::Verdict v = gl::judge(vis::render_image(s, mode), screenshot, gl::default_tolerance(c.mode));
        CAPTURE(v.comparison.unexplained_pixels);
        CAPTURE(v.allowed);
        CHECK(v.within());
        CHECK(test::contains(output, std::string(c.mode) + ")"));  // "screenshot: FILE (WxH, MODE)"
    }
}
