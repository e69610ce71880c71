// The GL-primitive overlays and --blend (vis/overlay_passes.hpp) through the OpenGL backend on
// llvmpipe against the reference: the edges as GL_LINES with glLineWidth, the vertices as
// GL_POINTS with glPointSize over a glPolygonOffset(1, 1) surface, and the mode blended with
// glBlendFuncSeparate(CONSTANT_ALPHA, ONE_MINUS_CONSTANT_ALPHA, ONE, ZERO) over mode phong.
#include "gl_test_support.hpp"

#include "baryviz/image/compare.hpp"
#include "baryviz/vis/overlay_passes.hpp"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>

using namespace baryviz;

namespace {

bool has_color(const ImageRGBA8& img, std::size_t i, const glm::vec4& c) {
    const std::uint8_t* p = &img.pixels[4 * i];
    return p[0] == unorm8_from_float(c.r) && p[1] == unorm8_from_float(c.g) && p[2] == unorm8_from_float(c.b);
}

struct OverlayCount {
    std::size_t reference = 0, gl = 0, either_only = 0;  // pixels of the overlay colour
};
OverlayCount count_overlay(const ImageRGBA8& reference, const ImageRGBA8& gl, const glm::vec4& c) {
    OverlayCount n;
    for (std::size_t i = 0; i < reference.pixels.size() / 4; ++i) {
        const bool r = has_color(reference, i, c), g = has_color(gl, i, c);
        n.reference += r;
        n.gl += g;
        n.either_only += r != g;
    }
    return n;
}

struct Variant {
    const char* name;
    bool lines, points;
    float width, size;
    std::optional<float> blend;
};
constexpr Variant kVariants[] = {
    {"lines 1", true, false, 1.0f, 5.0f, std::nullopt},  {"lines 2", true, false, 2.0f, 5.0f, std::nullopt},
    {"lines 3", true, false, 3.0f, 5.0f, std::nullopt},  {"points 1", false, true, 1.0f, 1.0f, std::nullopt},
    {"points 4", false, true, 1.0f, 4.0f, std::nullopt}, {"points 7", false, true, 1.0f, 7.0f, std::nullopt},
    {"blend 0.5", false, false, 1.0f, 5.0f, 0.5f},       {"blend 0.3 lines points", true, true, 2.0f, 5.0f, 0.3f},
};

}  // namespace

TEST_CASE("lines points and blend through the GL backend match the reference on llvmpipe") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    std::size_t line_pixels = 0, line_only = 0, point_pixels = 0, point_only = 0;
    std::size_t worst_line_only = 0, worst_point_only = 0;
    for (const char* shape_name : {"icosphere", "torus", "saddle"}) {
        const test::ShapeScene shape(shape_name);
        for (const char* mode_name : {"primitive-id", "phong", "curvature-gouraud", "edge-linear"}) {
            const vis::RenderMode& mode = vis::render_mode_by_name(mode_name);
            for (const Variant& v : kVariants) {
                if (v.blend && mode.name == "primitive-id") continue;  // ids blended are not ids
                if (v.blend && mode.name == "phong" && !v.lines && !v.points) continue;  // phong over phong: refused
                vis::Scene s = shape.scene(mode, 160, 160);
                s.wireframe_lines = v.lines;
                s.points = v.points;
                s.wireframe_width = v.width;
                s.point_size = v.size;
                s.blend = v.blend;
                const std::string what = std::string(shape_name) + " / " + mode_name + " / " + v.name;
                CAPTURE(what);
                const test::Judged j = test::judge_scene(*renderer, s, mode);
                const CompareResult& c = j.verdict.comparison;
                CAPTURE(c.unexplained_pixels);
                CAPTURE(j.verdict.allowed);
                std::size_t overlay_only = 0;
                if (v.lines && !v.blend) {
                    const OverlayCount n = count_overlay(j.reference, j.gl, vis::kWireframeLineColor);
                    CAPTURE(n.reference);
                    CAPTURE(n.either_only);
                    line_pixels += n.reference;
                    line_only += n.either_only;
                    worst_line_only = std::max(worst_line_only, n.either_only);
                    overlay_only += n.either_only;
                    CHECK(n.reference > 1000u);
                    // Measured: at most 13 of 9780 (0.13%), at width 2 (GL decides the end pixels
                    // of even widths on the segment moved by half a pixel, llvmpipe on the segment).
                    CHECK(n.either_only * 1000 <= 3 * n.reference);
                }
                if (v.points && !v.blend) {
                    const OverlayCount n = count_overlay(j.reference, j.gl, vis::kPointColor);
                    CAPTURE(n.reference);
                    point_pixels += n.reference;
                    point_only += n.either_only;
                    worst_point_only = std::max(worst_point_only, n.either_only);
                    CHECK(n.reference > 100u);
                    CHECK(n.either_only == 0u);  // measured: points are the same pixels everywhere
                }
                if (!v.blend) {
                    // Beyond the mode's own tolerance only where a line pixel is in one image only.
                    CHECK(c.unexplained_pixels <= j.verdict.allowed + overlay_only);
                } else if (!v.lines && !v.points) {
                    // llvmpipe blends in 8-bit fixed point (fragment_ops.hpp): measured at most 1
                    // level, within the modes' T = 2 everywhere.
                    CHECK(c.unexplained_pixels == 0u);
                } else {
                    CHECK(j.verdict.within());  // measured: at most 11 (icosphere), allowed 19 or more
                }
                // Measured: at most 13 of 25600 pixels differ beyond T (0.05%).
                CHECK(c.differing_share() < 0.001);
            }
        }
    }
    MESSAGE("lines: " << line_only << " of " << line_pixels << " line pixels in one image only (worst " << worst_line_only
                      << "); points: " << point_only << " of " << point_pixels << " (worst " << worst_point_only << ")");
}
