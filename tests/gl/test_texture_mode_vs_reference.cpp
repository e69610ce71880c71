// Mode texture and the colour-map texture on llvmpipe against the reference: the GLSL twin
// (texture.frag.glsl's sampler2D, colormap.glsl's sampler1D) with the same texture, filter, wrap
// and mip state uploaded through gl/texture.hpp. Known answers first (NEAREST texel centres are
// exact on any GPU), then the built-in shapes within the mode's measured tolerance, with the
// figures the tolerance was set from (MESSAGE: per-channel max difference, pixels differing).
#include "gl_test_support.hpp"

#include "baryviz/image/compare.hpp"
#include "baryviz/vis/colormap_texture.hpp"
#include "baryviz/vis/texture_mode.hpp"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

using namespace baryviz;

TEST_CASE("texture mode on the GPU: a 2x2 texture with NEAREST gives the reference's pixels exactly") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    Mesh quad;
    quad.positions = {{0, 0, 0.5}, {64, 0, 0.5}, {64, 64, 0.5}, {0, 64, 0.5}};
    quad.triangles = {{0, 1, 2}, {0, 2, 3}};
    quad.corner_uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
    quad.source = "quad";
    vis::Scene s;
    s.mesh = &quad;
    s.width = s.height = 64;
    s.camera_mode = vis::CameraMode::window;
    s.lit = false;
    Texture t = Texture::make_2d(TextureFormat::rgba8, 2, 2, 1);
    t.set_image_rgba8(0, 0, 2, 2, std::vector<std::uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255});
    s.texture = std::make_shared<const Texture>(std::move(t));
    s.texture_sampler.min_filter = TextureFilter::nearest;
    s.texture_sampler.mag_filter = TextureFilter::nearest;
    const vis::RenderMode& mode = vis::render_mode_by_name("texture");
    const ImageRGBA8 gl = renderer->render_image(s, mode);
    CHECK(compare_images(vis::render_image(s, mode), gl).bitwise_equal);
    // Top-left pixel of the image: texel (0, 1), blue (the image's rows are top-down).
    CHECK(gl.at(0, 0)[2] == 255);
    CHECK(gl.at(0, 0)[0] == 0);
}

TEST_CASE("texture mode on the GPU: every built-in shape at 128 and 256 px within the mode's tolerance") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    const vis::RenderMode& mode = vis::render_mode_by_name("texture");
    double worst_channel = 0.0, worst_share = 0.0;
    for (const ShapeInfo& info : shape_catalog()) {
        const test::ShapeScene shape(info.name);
        for (bool lit : {true, false}) {
            for (int size : {128, 256}) {
                vis::Scene s = shape.scene(mode, size, size);
                s.lit = lit;
                const test::Judged j = test::judge_scene(*renderer, s, mode);
                const CompareResult& c = j.verdict.comparison;
                const double channel = std::max({c.max_abs_difference[0], c.max_abs_difference[1], c.max_abs_difference[2]});
                worst_channel = std::max(worst_channel, channel);
                worst_share = std::max(worst_share, c.differing_share());
                // Pixels by their largest channel difference: 1, 2, 3-4, 5-8, 9-16, 17-32, more.
                std::string histogram;
                for (std::size_t k = 0; k < c.histogram.size() && k < 7; ++k) histogram += " " + std::to_string(c.histogram[k]);
                MESSAGE(info.name << std::string(lit ? " lit " : " unlit ") << size << ": max channel difference " << channel
                                  << ", by difference 1 2 3-4 5-8 9-16 17-32 33-64:" << histogram << "; unexplained "
                                  << c.unexplained_pixels << " of " << j.verdict.allowed << " allowed");
                CAPTURE(info.name);
                CAPTURE(size);
                CAPTURE(lit);
                CHECK(j.verdict.within());
                CHECK(compare_images(j.reference, ImageRGBA8(size, size)).differing_pixels > 0u);
            }
        }
    }
    MESSAGE("texture mode, worst over the shapes: channel " << worst_channel << ", share " << worst_share);
}

TEST_CASE("colour-map texture on the GPU: the data modes through a sampler1D match the reference's texture route") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    for (const char* shape_name : {"torus", "icosphere", "saddle", "bumpy-sphere"}) {
        const test::ShapeScene shape(shape_name);
        for (const char* mode_name : {"interpolate", "curvature-gouraud", "curvature-constant", "face-flat", "edge-linear",
                                      "edge-regions"}) {
            const vis::RenderMode& mode = vis::render_mode_by_name(mode_name);
            for (int size : {128, 256}) {
                vis::Scene s = shape.scene(mode, size, size);
                if (!s.data) s.data = vis::builtin_data(shape.geometry, "gaussian");
                s.colormap_texture = true;
                const test::Judged j = test::judge_scene(*renderer, s, mode);
                vis::Scene table = s;
                table.colormap_texture = false;
                const CompareResult route = compare_images(renderer->render_image(table, mode), j.gl);
                const CompareResult& c = j.verdict.comparison;
                MESSAGE(std::string(shape_name) << " " << std::string(mode_name) << " " << size << " --colormap-texture: GL vs reference max "
                                   << std::max({c.max_abs_difference[0], c.max_abs_difference[1], c.max_abs_difference[2]})
                                   << ", differing " << c.differing_pixels << "; GL texture vs GL table max "
                                   << std::max({route.max_abs_difference[0], route.max_abs_difference[1],
                                                route.max_abs_difference[2]})
                                   << ", differing " << route.differing_pixels);
                CAPTURE(shape_name);
                CAPTURE(mode_name);
                CAPTURE(size);
                CHECK(j.verdict.within());
            }
        }
    }
}
