// Coverage: with the depth test off the last triangle drawn over a pixel is visible, so the
// primitive-id images of the two backends are equal exactly when every triangle covers the same
// pixels. For scenes inside the clip volume they must be IDENTICAL -- every built-in shape under
// the automatic camera, triangles with edges exactly through pixel centres, random triangles --
// and a reference with another fill rule must be caught. (Triangles crossing the viewport's x/y
// edges are not compared exactly: llvmpipe clips them at the view volume, the reference does not,
// which may move the clipped edge by a pixel -- README.md, "Measured differences and tolerances".)
#include "gl_test_support.hpp"

#include "baryviz/image/compare.hpp"
#include "baryviz/pipeline/fixed_point.hpp"
#include "baryviz/pipeline/setup.hpp"
#include "baryviz/vis/shaders/debug.hpp"

#include <cstring>
#include <random>

using namespace baryviz;

namespace {

const vis::RenderMode& primitive_id() { return vis::render_mode_by_name("primitive-id"); }

Mesh window_mesh(std::vector<glm::dvec3> positions, std::vector<Triangle> triangles, const char* name) {
    Mesh m;
    m.positions = std::move(positions);
    m.triangles = std::move(triangles);
    m.source = name;
    return m;
}

vis::Scene window_scene(const Mesh& mesh, int size) {
    vis::Scene s;
    s.mesh = &mesh;
    s.width = s.height = size;
    s.camera_mode = vis::CameraMode::window;
    s.state.depth_test = DepthTest::off;
    return s;
}

// An n×n grid of cells `cell` pixels wide, two triangles each, every vertex on a pixel centre,
// so that edges -- horizontal, vertical and diagonal -- run through rows of pixel centres.
Mesh centre_grid(int n, int cell) {
    std::vector<glm::dvec3> p;
    std::vector<Triangle> t;
    for (int j = 0; j <= n; ++j) {
        for (int i = 0; i <= n; ++i) p.push_back({i * cell + 0.5, j * cell + 0.5, 0.5});
    }
    auto at = [n](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            t.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            t.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    }
    return window_mesh(std::move(p), std::move(t), "centre grid");
}

// The primitive-id image a rasterizer with a TOP-left fill rule (horizontal top edges inclusive
// instead of bottom ones, as llvmpipe would give with glClipControl(GL_UPPER_LEFT)) would draw:
// the reference's own setup, with the bias of horizontal edges flipped.
ImageRGBA8 top_left_rule_ids(const Mesh& mesh, int size) {
    ImageRGBA8 image(size, size);
    const Viewport viewport{0, 0, size, size};
    const glm::mat4 m = vis::window_camera(size, size).view_projection;
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        std::array<SnappedVertex, 3> v;
        for (int i = 0; i < 3; ++i) {
            const WindowVertex w = window_from_clip(m * glm::vec4(glm::vec3(mesh.positions[mesh.triangles[f][i]]), 1.0f), viewport);
            v[i] = {snap_to_subpixel(w.x, 8), snap_to_subpixel(w.y, 8)};
        }
        std::optional<TriangleEdges> t = setup_triangle(v, 8);
        if (!t) continue;
        for (EdgeFunction& e : t->edge) {
            if (e.a == 0) e.bias = e.b < 0 ? 0 : -1;  // top edges inclusive, bottom ones not
        }
        const glm::vec4 id = vis::encode_primitive_id(static_cast<std::uint32_t>(f));
        for (int y = 0; y < size; ++y) {
            for (int x = 0; x < size; ++x) {
                if (!covers_pixel(*t, x, y)) continue;
                std::uint8_t* p = image.at(x, size - 1 - y);
                for (int c = 0; c < 4; ++c) p[c] = unorm8_from_float(id[c]);
            }
        }
    }
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;  // opaque background, as cleared
    return image;
}

}  // namespace

TEST_CASE("primitive-id coverage is identical for every built-in shape with the depth test off") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    BARYVIZ_REQUIRE_FMA();
    for (const ShapeInfo& info : shape_catalog()) {
        const test::ShapeScene shape(info.name);
        for (int size : {97, 128, 256}) {
            vis::Scene s = shape.scene(primitive_id(), size, size);
            s.state.depth_test = DepthTest::off;
            const ImageRGBA8 reference = vis::render_image(s, primitive_id());
            const ImageRGBA8 gl_image = renderer->render_image(s, primitive_id());
            CAPTURE(info.name);
            CAPTURE(size);
            const CompareResult c = compare_images(reference, gl_image);
            CAPTURE(c.differing_pixels);
            CHECK(c.bitwise_equal);
        }
    }
}

TEST_CASE("with the depth test on, only depth ties at silhouettes show another triangle") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    for (const ShapeInfo& info : shape_catalog()) {
        const test::ShapeScene shape(info.name);
        const vis::Scene s = shape.scene(primitive_id(), 256, 256);
        const test::Judged j = test::judge_scene(*renderer, s, primitive_id());
        CAPTURE(info.name);
        CAPTURE(j.verdict.comparison.differing_pixels);
        CHECK(j.verdict.within());
        // Where they differ, both show some triangle: the covered set itself is the same.
        for (std::size_t i = 0; i < j.reference.pixels.size(); i += 4) {
            const bool a = (j.reference.pixels[i] | j.reference.pixels[i + 1] | j.reference.pixels[i + 2]) != 0;
            const bool b = (j.gl.pixels[i] | j.gl.pixels[i + 1] | j.gl.pixels[i + 2]) != 0;
            if (a != b) FAIL_CHECK("covered in one image only, pixel " << i / 4);
        }
    }
}

TEST_CASE("edges through pixel centres: the fill rule is the GPU's, and a top-left rule is caught") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    BARYVIZ_REQUIRE_FMA();
    const int size = 64;
    const Mesh grid = centre_grid(7, 9);
    const vis::Scene s = window_scene(grid, size);
    const ImageRGBA8 reference = vis::render_image(s, primitive_id());
    const ImageRGBA8 gl_image = renderer->render_image(s, primitive_id());
    CHECK(compare_images(reference, gl_image).bitwise_equal);

    const ImageRGBA8 wrong = top_left_rule_ids(grid, size);
    const gl::Verdict v = gl::judge(wrong, gl_image, gl::default_tolerance("primitive-id"));
    CAPTURE(v.comparison.unexplained_pixels);
    CHECK_FALSE(v.within());
    // Every horizontal grid line changes owner (8 lines, 64 pixel centres each, the corners aside)...
    CHECK(v.comparison.differing_pixels >= 6u * 63u);
    // ...and nothing else does: the rules differ only on horizontal edges, pixel rows 9j.
    for (int row = 0; row < size; ++row) {
        for (int x = 0; x < size; ++x) {
            const int y = size - 1 - row;
            if (y % 9 == 0) continue;
            if (std::memcmp(wrong.at(x, row), reference.at(x, row), 4) != 0) FAIL_CHECK("differs off a horizontal edge at " << x << ", " << y);
        }
    }
}

TEST_CASE("random triangles on the sub-pixel grid inside the viewport: identical coverage") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    BARYVIZ_REQUIRE_FMA();
    std::mt19937 rng(20240501);
    for (int round = 0; round < 6; ++round) {
        const int size = 128;
        std::uniform_int_distribution<int> coordinate(0, size * 256);  // 1/256-pixel grid, centres included
        std::vector<glm::dvec3> p;
        std::vector<Triangle> t;
        const int count = round < 3 ? 60 : 400;  // few big ones, then many overlapping
        for (int k = 0; k < count; ++k) {
            for (int i = 0; i < 3; ++i) {
                int x = coordinate(rng), y = coordinate(rng);
                if (round % 3 == 1) x = (x / 256) * 256 + 128;  // on pixel centres in x
                if (round % 3 == 2) y = (y / 256) * 256 + 128;  // and in y
                p.push_back({x / 256.0, y / 256.0, 0.5});
            }
            const auto b = static_cast<std::uint32_t>(3 * k);
            t.push_back({b, b + 1, b + 2});
        }
        const Mesh mesh = window_mesh(std::move(p), std::move(t), "random triangles");
        const vis::Scene s = window_scene(mesh, size);
        CAPTURE(round);
        CHECK(compare_images(vis::render_image(s, primitive_id()), renderer->render_image(s, primitive_id())).bitwise_equal);
    }
}

TEST_CASE("face culling: GL and the reference keep counter-clockwise front faces under back culling") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    // Two triangles side by side: the left one counter-clockwise (front), the right one clockwise.
    const Mesh mesh = window_mesh({{2, 2, 0.5}, {14, 2, 0.5}, {2, 14, 0.5}, {18, 2, 0.5}, {18, 14, 0.5}, {30, 2, 0.5}},
                                  {{0, 1, 2}, {3, 4, 5}}, "front and back");
    vis::Scene s = window_scene(mesh, 32);
    auto drawn = [](const ImageRGBA8& image, int x, std::uint8_t id) { return image.at(x, 31 - 4)[0] == id; };
    for (CullMode cull : {CullMode::none, CullMode::back, CullMode::front}) {
        s.state.cull = cull;
        const ImageRGBA8 gl_image = renderer->render_image(s, primitive_id());
        CAPTURE(static_cast<int>(cull));
        CHECK(drawn(gl_image, 4, 1) == (cull != CullMode::front));
        CHECK(drawn(gl_image, 20, 2) == (cull != CullMode::back));
        CHECK(compare_images(vis::render_image(s, primitive_id()), gl_image).bitwise_equal);
    }
}
