// The headless context and the read-back: llvmpipe through EGL, GL 3.3 core or newer, 8 sub-pixel
// bits, and the PNG layout (row 0 at the top) of the framebuffer object's pixels.
#include "gl_test_support.hpp"

#include "baryviz/gl/offscreen_target.hpp"
#include "baryviz/image/compare.hpp"

#include <epoxy/gl.h>

#include <cstdio>

using namespace baryviz;

TEST_CASE("the headless context is llvmpipe, OpenGL 3.3 core or newer, with 8 sub-pixel bits") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    const gl::GlInfo& info = renderer->info();
    MESSAGE("GL_RENDERER: " << info.renderer << ", GL_VERSION: " << info.version << ", " << info.platform);
    int major = 0, minor = 0;
    REQUIRE(std::sscanf(info.version.c_str(), "%d.%d", &major, &minor) == 2);
    CHECK(major * 10 + minor >= 33);
    CHECK(info.version.find("Core Profile") != std::string::npos);
    CHECK(info.subpixel_bits == 8);  // the reference's default snapping matches
    CHECK(info.platform == "EGL surfaceless (Mesa)");
}

TEST_CASE("EGL platform names") {
    CHECK(gl::parse_egl_platform("auto") == gl::EglPlatform::automatic);
    CHECK(gl::parse_egl_platform("device") == gl::EglPlatform::device);
    CHECK(gl::parse_egl_platform("surfaceless") == gl::EglPlatform::surfaceless);
    CHECK_THROWS_AS(gl::parse_egl_platform("x11"), InputError);
}

TEST_CASE("read-back is in PNG layout: a triangle in the top-left corner is in the first rows") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    // Window coordinates: y up, so y near 32 is the top of a 32-pixel image.
    Mesh mesh;
    mesh.positions = {{0.5, 31.5, 0.5}, {8.5, 31.5, 0.5}, {0.5, 23.5, 0.5}};  // top-left, counter-clockwise? no matter
    mesh.triangles = {{0, 2, 1}};
    mesh.source = "corner triangle";
    vis::Scene s;
    s.mesh = &mesh;
    s.width = s.height = 32;
    s.camera_mode = vis::CameraMode::window;
    const ImageRGBA8 gl_image = renderer->render_image(s, vis::render_mode_by_name("primitive-id"));
    const ImageRGBA8 reference = vis::render_image(s, vis::render_mode_by_name("primitive-id"));
    REQUIRE(gl_image.width == 32);
    REQUIRE(gl_image.height == 32);
    CHECK(gl_image.at(1, 1)[0] == 1);    // id 0 + 1, near the top-left corner
    CHECK(gl_image.at(1, 30)[0] == 0);   // bottom-left: background
    CHECK(gl_image.at(30, 1)[0] == 0);   // top-right: background
    CHECK(gl_image.at(1, 1)[3] == 255);
    CHECK(compare_images(reference, gl_image).bitwise_equal);
}

TEST_CASE("the offscreen target clears, reads back every byte, and refuses absurd sizes") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    const gl::OffscreenTarget target(5, 3);  // odd sizes: no row padding may creep in
    target.bind();
    glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    const ImageRGBA8 image = target.read_rgba8();
    REQUIRE(image.pixels.size() == 5u * 3u * 4u);
    for (int row = 0; row < 3; ++row) {
        for (int x = 0; x < 5; ++x) {
            CHECK(image.at(x, row)[0] == 255);
            CHECK(image.at(x, row)[1] == 128);  // 0.5 * 255 = 127.5 rounds to 128 (unorm8)
            CHECK(image.at(x, row)[2] == 0);
        }
    }
    CHECK_THROWS_AS(gl::OffscreenTarget(0, 4), InputError);
    CHECK_THROWS_AS(gl::OffscreenTarget(4, 1 << 30), InputError);
}

TEST_CASE("the GL render validates the scene as the reference does") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    test::ShapeScene shape("icosphere:1");
    vis::Scene s = shape.scene(vis::render_mode_by_name("barycentric"), 16, 16);
    s.data = vis::builtin_data(shape.geometry, "gaussian");  // barycentric shows no data
    CHECK_THROWS_AS(renderer->render_image(s, vis::render_mode_by_name("barycentric")), InputError);
}
