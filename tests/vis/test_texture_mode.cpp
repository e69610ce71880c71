// Mode texture (vis/shaders/texture.hpp, vis/texture_mode.hpp): known answers through a quad in
// window coordinates (a 2×2 texture read with NEAREST at its texel centres, the built-in
// checker's period seen head-on), the lighting's use of the texel, the UVs of the built-in
// shapes, bad input, and 1- vs 2-thread identity.
#include "mode_test_support.hpp"

#include "baryviz/image/compare.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/mesh_geometry.hpp"
#include "baryviz/vis/texture_mode.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

using namespace baryviz;

namespace {

// The window-space quad [0, s]² at depth 0.5, UV (0, 0) at its lower left and (1, 1) at its upper right.
Mesh window_quad(double s) {
    Mesh m = test::window_mesh({{0, 0, 0.5}, {s, 0, 0.5}, {s, s, 0.5}, {0, s, 0.5}}, {{0, 1, 2}, {0, 2, 3}});
    m.corner_uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
    return m;
}

std::shared_ptr<const Texture> two_by_two() {
    // Texel (x, y), y from the bottom: (0,0) red, (1,0) green, (0,1) blue, (1,1) white.
    Texture t = Texture::make_2d(TextureFormat::rgba8, 2, 2, 1);
    const std::vector<std::uint8_t> bytes = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    t.set_image_rgba8(0, 0, 2, 2, bytes);
    return std::make_shared<const Texture>(std::move(t));
}

}  // namespace

TEST_CASE("texture mode: a 2x2 texture with NEAREST at its texel centres gives its four colours") {
    const Mesh quad = window_quad(64);
    vis::Scene s = test::window_scene(quad, 64);
    s.texture = two_by_two();
    s.texture_sampler.min_filter = TextureFilter::nearest;
    s.texture_sampler.mag_filter = TextureFilter::nearest;
    const test::WindowImage img = test::render_window(s, "texture");
    // Texel centres (0.25, 0.25) ... at window pixels 16 and 48 (pixel centre 16.5: u = 0.2578).
    CHECK(img.at(16, 16) == test::Rgb8{255, 0, 0});
    CHECK(img.at(48, 16) == test::Rgb8{0, 255, 0});
    CHECK(img.at(16, 48) == test::Rgb8{0, 0, 255});
    CHECK(img.at(48, 48) == test::Rgb8{255, 255, 255});
    // NEAREST: every pixel of a quarter is its texel's colour, the step at pixel 32 exactly.
    int wrong = 0;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            const test::Rgb8 want = x < 32 ? (y < 32 ? test::Rgb8{255, 0, 0} : test::Rgb8{0, 0, 255})
                                           : (y < 32 ? test::Rgb8{0, 255, 0} : test::Rgb8{255, 255, 255});
            wrong += img.at(x, y) == want ? 0 : 1;
        }
    }
    CHECK(wrong == 0);
}

TEST_CASE("texture mode: LINEAR between two texel centres weights them by the distance (GL 4.6 8.14.2)") {
    const Mesh quad = window_quad(64);
    vis::Scene s = test::window_scene(quad, 64);
    // 2 × 1: red, green. One row, so β does not matter (both rows are the same texel row).
    Texture t = Texture::make_2d(TextureFormat::rgba8, 2, 1, 1);
    t.set_image_rgba8(0, 0, 2, 1, std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 255});
    s.texture = std::make_shared<const Texture>(std::move(t));
    const test::WindowImage img = test::render_window(s, "texture");
    // Pixel 31: u = 31.5 / 64, u · 2 − 0.5 = 0.484375 = α (λ = log2(2/64) < 0: magnification,
    // LINEAR): R = 1 − α = 0.515625 -> 131 (131.48), G = α -> 124 (123.52). Pixel 32 mirrors it.
    CHECK(img.at(31, 20) == test::Rgb8{131, 124, 0});
    CHECK(img.at(32, 20) == test::Rgb8{124, 131, 0});
    // Texel centre u = 0.25 falls between pixels 15 and 16: pixel 16 is 1/128 past it, α = 1/64
    // -> R = 251.02 -> 251, G = 3.98 -> 4.
    CHECK(img.at(16, 20) == test::Rgb8{251, 4, 0});
    // REPEAT: left of the first centre the filter reads the last texel (green) too.
    CHECK(img.at(0, 20) == test::Rgb8{131, 124, 0});
}

TEST_CASE("texture mode: the built-in checker seen head-on has squares of 32 px and a period of 64 px") {
    const Mesh quad = window_quad(256);
    const vis::Scene s = test::window_scene(quad, 256);  // no texture: the checker
    const test::WindowImage img = test::render_window(s, "texture");
    const test::Rgb8 light{230, 230, 230}, blue{60, 100, 170};
    int wrong_centres = 0, wrong_period = 0;
    for (int j = 0; j < 8; ++j) {
        for (int i = 0; i < 8; ++i) wrong_centres += img.at(32 * i + 16, 32 * j + 16) == ((i + j) % 2 == 0 ? light : blue) ? 0 : 1;
    }
    // Away from the squares' borders (where LINEAR blends two texels) the image repeats every 64 px.
    for (int y = 0; y < 256; ++y) {
        for (int x = 0; x + 64 < 256; ++x) {
            if (x % 32 == 0 || x % 32 == 31 || y % 32 == 0 || y % 32 == 31) continue;
            wrong_period += img.at(x, y) == img.at(x + 64, y) && img.at(x, y) != img.at(x + 32, y) ? 0 : 1;
        }
    }
    CHECK(wrong_centres == 0);
    CHECK(wrong_period == 0);
}

TEST_CASE("texture mode: lit, the texel multiplies the material's diffuse reflectance") {
    const Mesh torus = make_shape("torus:1,0.4,24,12");
    vis::Scene s;
    s.mesh = &torus;
    s.width = s.height = 96;
    vis::Scene white = s;
    Texture t = Texture::make_2d(TextureFormat::rgba8, 1, 1);
    t.set_image(0, 0, 1, 1, std::vector<glm::vec4>{glm::vec4(1.0f)});
    white.texture = std::make_shared<const Texture>(std::move(t));
    // A white texture is the phong mode exactly (ρ_d · 1 = ρ_d; the same operations).
    const ImageRGBA8 phong = vis::render_image(s, vis::render_mode_by_name("phong"));
    CHECK(compare_images(vis::render_image(white, vis::render_mode_by_name("texture")), phong).bitwise_equal);
    // A black one leaves emission + ambient + specular: darker everywhere the surface is.
    Texture k = Texture::make_2d(TextureFormat::rgba8, 1, 1);
    vis::Scene black = s;
    black.texture = std::make_shared<const Texture>(std::move(k));
    const ImageRGBA8 dark = vis::render_image(black, vis::render_mode_by_name("texture"));
    int brighter = 0, covered = 0;
    for (std::size_t i = 0; i < phong.pixels.size(); i += 4) {
        if (phong.pixels[i] == 0 && phong.pixels[i + 1] == 0 && phong.pixels[i + 2] == 0) continue;
        ++covered;
        brighter += dark.pixels[i] > phong.pixels[i] ? 1 : 0;
    }
    CHECK(covered > 1000);
    CHECK(brighter == 0);
}

TEST_CASE("texture mode: the built-in shapes have texture coordinates on every corner, in 0..1") {
    for (const ShapeInfo& info : shape_catalog()) {
        const Mesh m = make_shape(info.name);
        CAPTURE(info.name);
        REQUIRE(m.corner_uvs.size() == 3 * m.triangles.size());
        bool inside = true;
        for (const glm::dvec2& uv : m.corner_uvs) inside = inside && uv.x >= 0.0 && uv.x <= 1.0 && uv.y >= 0.0 && uv.y <= 1.0;
        CHECK(inside);
    }
    // The torus's grid: cell (i, j) of U × V has UVs (i / U, j / V) .. ((i + 1) / U, (j + 1) / V), and
    // the seam's last column ends at u = 1.
    const Mesh torus = make_shape("torus:1,0.4,8,4");
    CHECK(torus.corner_uvs[0] == glm::dvec2(0.0, 0.0));
    CHECK(torus.corner_uvs[2] == glm::dvec2(1.0 / 8, 1.0 / 4));
    const std::size_t last_cell = 2 * (8 * 4 - 1);  // triangle (a, b, c) of cell (7, 3)
    CHECK(torus.corner_uvs[3 * last_cell + 2] == glm::dvec2(1.0, 1.0));
    // The cube's box projection: each side maps onto [0, 1]² ((p - min) / 2).
    const Mesh cube = make_shape("cube:1");
    for (std::size_t c = 0; c < cube.corner_uvs.size(); ++c) {
        const glm::dvec2 uv = cube.corner_uvs[c];
        CHECK(((uv.x == 0.0 || uv.x == 1.0) && (uv.y == 0.0 || uv.y == 1.0)));
    }
}

TEST_CASE("texture mode: bad input is a one-line InputError") {
    Mesh no_uvs = make_shape("torus:1,0.4,8,4");
    no_uvs.corner_uvs.clear();
    no_uvs.source = "plain.obj";
    vis::Scene s;
    s.mesh = &no_uvs;
    s.width = s.height = 32;
    std::string message;
    try {
        (void)vis::render_image(s, vis::render_mode_by_name("texture"));
    } catch (const InputError& e) {
        message = e.what();
    }
    CHECK(message.find("texture coordinates") != std::string::npos);
    CHECK(message.find("plain.obj") != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);

    // A missing PNG, and a file that is not one.
    CHECK_THROWS_AS(vis::read_texture_png("/nonexistent/texture.png"), InputError);
    const std::string bad = "/tmp/baryviz_test_bad_texture.png";
    {
        std::FILE* f = std::fopen(bad.c_str(), "wb");
        REQUIRE(f != nullptr);
        std::fputs("not a png at all", f);
        std::fclose(f);
    }
    try {
        (void)vis::read_texture_png(bad);
        FAIL("a file that is not a PNG was read");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()).find(bad) != std::string::npos);
    }
    std::remove(bad.c_str());

    // A texture that is not 2-D, and a mipmap filter as the magnification filter.
    const Mesh quad = window_quad(32);
    vis::Scene one_d = test::window_scene(quad, 32);
    one_d.texture = std::make_shared<const Texture>(Texture::make_1d(TextureFormat::rgba8, 4));
    CHECK_THROWS_AS(vis::render_image(one_d, vis::render_mode_by_name("texture")), InputError);
    vis::Scene bad_mag = test::window_scene(quad, 32);
    bad_mag.texture_sampler.mag_filter = TextureFilter::linear_mipmap_linear;
    CHECK_THROWS_AS(vis::render_image(bad_mag, vis::render_mode_by_name("texture")), InputError);
}

TEST_CASE("texture mode: PNG rows become texture rows bottom-up") {
    ImageRGBA8 image(1, 2);
    image.at(0, 0)[0] = 200;  // top row
    image.at(0, 1)[1] = 100;  // bottom row
    const Texture t = vis::texture_from_image(image);
    CHECK(t.levels() == 2);
    CHECK(t.texel(0, 0, 0, 0).y == unorm8_to_float(100));  // t = 0: the image's bottom row
    CHECK(t.texel(0, 0, 0, 1).x == unorm8_to_float(200));
    // Level 1 is the box filter's mean of the two.
    CHECK(t.texel(1, 0, 0, 0).x == unorm8_to_float(100));
    CHECK(t.texel(1, 0, 0, 0).y == unorm8_to_float(50));
}

TEST_CASE("texture mode: the image does not depend on the thread count (minification, mip blending)") {
    const Mesh torus = make_shape("torus:1,0.4,48,24");
    vis::Scene s;
    s.mesh = &torus;
    s.width = s.height = 160;  // the checker's 256² texels minified: λ > 0 and mip blending
    vis::Scene one = s, two = s;
    one.state.threads = 1;
    two.state.threads = 2;
    const vis::RenderMode& mode = vis::render_mode_by_name("texture");
    const ImageRGBA8 a = vis::render_image(one, mode);
    CHECK(compare_images(a, vis::render_image(two, mode)).bitwise_equal);
    CHECK(compare_images(a, ImageRGBA8(160, 160)).differing_pixels > 5000u);
}
