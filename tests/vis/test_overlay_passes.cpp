// The GL-primitive overlays and --blend (vis/overlay_passes.hpp): the lines and points are the
// pixels a direct draw of the mesh's edges and vertices lights over the polygon-offset surface,
// --blend 1 is the opaque image and --blend A is A·mode + (1 − A)·phong, every variant the same
// for any thread count and tile size.
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/pipeline/draw_primitives.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/mesh_geometry.hpp"
#include "baryviz/vis/overlay_passes.hpp"
#include "baryviz/vis/builtin_data.hpp"
#include "baryviz/vis/scene.hpp"
#include "baryviz/vis/shaders/debug.hpp"
#include "baryviz/vis/view_pose.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

using namespace baryviz;

namespace {

struct Shape {
    Mesh mesh;
    vis::MeshGeometry geometry;
    // Tilted (`--view tilted`), so that no face is seen head-on.
    explicit Shape(const std::string& spec)
        : mesh(vis::posed_mesh(make_shape(spec), vis::ViewPose::tilted)), geometry(vis::build_mesh_geometry(mesh)) {}
    vis::Scene scene(const vis::RenderMode& mode, int size) const {
        vis::Scene s;
        s.mesh = &mesh;
        s.geometry = &geometry;
        s.width = s.height = size;
        if (!mode.default_data.empty()) s.data = vis::builtin_data(geometry, mode.default_data);
        return s;
    }
};

// The test's own constant-colour fragment shader (for points and lines alike).
struct Constant {
    static constexpr bool uses_derivatives = false;
    glm::vec4 color;
    template <class F>
    FragmentResult operator()(const F&, glm::vec4& out) const {
        out = color;
        return FragmentResult::keep;
    }
};

// The undirected edges of the triangles, each once, found here from the triangles (not from the
// topology the overlay uses).
std::vector<std::uint32_t> edges_of(const Mesh& mesh) {
    std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
    for (const Triangle& t : mesh.triangles) {
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t a = t[i], b = t[(i + 1) % 3];
            edges.insert({std::min(a, b), std::max(a, b)});
        }
    }
    std::vector<std::uint32_t> out;
    for (const auto& [a, b] : edges) out.insert(out.end(), {a, b});
    return out;
}

std::vector<glm::vec3> positions_of(const Mesh& mesh) {
    std::vector<glm::vec3> out;
    for (const glm::dvec3& p : mesh.positions) out.emplace_back(p);
    return out;
}

// What primitive-id with lines and/or points must be, drawn here call by call: the triangles
// with polygon offset (factor, 1), then the edges as GL lines and the vertices as GL points with depth
// LEQUAL and no depth write. `depth` off draws the lines and points over everything.
ImageRGBA8 expected_primitive_id(const vis::Scene& scene, bool lines, bool points, DepthTest overlay_depth = DepthTest::less_equal,
                                 bool surface = true) {
    const vis::Camera camera = vis::scene_camera(scene);
    Framebuffer fb(scene.width, scene.height, scene.background, 1.0f, 1, ColorFormat::rgba8);
    RenderState state;
    state.viewport = {0, 0, scene.width, scene.height};
    const std::vector<glm::vec3> positions = positions_of(*scene.mesh);
    const vis::PositionVertexShader vs{camera.view_projection};
    if (surface) {
        std::vector<std::uint32_t> triangles;
        for (const Triangle& t : scene.mesh->triangles) triangles.insert(triangles.end(), t.begin(), t.end());
        RenderState s = state;
        // The documented factor: 1, 0.625 per pixel of (rounded) line width, the point size.
        float factor = 1.0f;
        if (lines) factor = std::max(factor, 0.625f * std::max({1.0f, std::round(scene.wireframe_width), scene.wireframe_width}));
        if (points) factor = std::max(factor, scene.point_size);
        s.polygon_offset = {true, factor, 1.0f};
        draw(fb, s, vs, vis::PrimitiveIdFragmentShader{}, std::span<const glm::vec3>(positions),
             std::span<const std::uint32_t>(triangles));
    }
    RenderState o = state;
    o.depth_test = overlay_depth;
    o.depth_write = false;
    PointLineState raster;
    raster.line_width = scene.wireframe_width;
    raster.point_size = scene.point_size;
    if (lines) {
        const std::vector<std::uint32_t> e = edges_of(*scene.mesh);
        draw_elements(fb, o, vs, Constant{vis::kWireframeLineColor}, std::span<const glm::vec3>(positions),
                      PrimitiveTopology::lines, std::span<const std::uint32_t>(e), PrimitiveRestart{}, raster);
    }
    if (points) {
        draw_arrays(fb, o, vs, Constant{vis::kPointColor}, std::span<const glm::vec3>(positions), PrimitiveTopology::points, 0,
                    positions.size(), raster);
    }
    return fb.read_rgba8();
}

std::size_t pixels_of_color(const ImageRGBA8& img, const glm::vec4& c) {
    const std::uint8_t r = unorm8_from_float(c.r), g = unorm8_from_float(c.g), b = unorm8_from_float(c.b);
    std::size_t n = 0;
    for (int y = 0; y < img.height; ++y) {
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.at(x, y);
            n += p[0] == r && p[1] == g && p[2] == b;
        }
    }
    return n;
}

const vis::RenderMode& mode(const char* name) { return vis::render_mode_by_name(name); }

}  // namespace

TEST_CASE("wireframe lines light exactly the pixels a direct draw of the edge list lights over the offset surface") {
    for (const char* spec : {"icosphere:2", "torus:1,0.4,24,12"}) {
        const Shape shape(spec);
        for (float width : {1.0f, 2.0f, 3.0f}) {
            CAPTURE(spec);
            CAPTURE(width);
            vis::Scene s = shape.scene(mode("primitive-id"), 160);
            s.wireframe_lines = true;
            s.wireframe_width = width;
            const ImageRGBA8 got = vis::render_image(s, mode("primitive-id"));
            const ImageRGBA8 want = expected_primitive_id(s, true, false);
            CHECK(got.pixels == want.pixels);
            // The lines are there, and the surface hides those at the back: fewer line pixels than
            // the same lines drawn without a depth test.
            const std::size_t lit = pixels_of_color(got, vis::kWireframeLineColor);
            const std::size_t all = pixels_of_color(expected_primitive_id(s, true, false, DepthTest::off), vis::kWireframeLineColor);
            CAPTURE(lit);
            CAPTURE(all);
            CHECK(lit > 500u);
            CHECK(lit < all);
        }
    }
}

TEST_CASE("wireframe lines on a plane: the offset surface hides no line pixel") {
    // saddle with curvature scale 0 is a flat grid: every edge lies on the front surface, so the
    // lines drawn with LEQUAL over it light the same pixels as with no depth test at all.
    const Shape shape("saddle:8,0");
    for (float width : {1.0f, 3.0f}) {
        CAPTURE(width);
        vis::Scene s = shape.scene(mode("primitive-id"), 128);
        s.wireframe_lines = true;
        s.wireframe_width = width;
        const ImageRGBA8 got = vis::render_image(s, mode("primitive-id"));
        const ImageRGBA8 over_all = expected_primitive_id(s, true, false, DepthTest::off);
        CHECK(pixels_of_color(got, vis::kWireframeLineColor) == pixels_of_color(over_all, vis::kWireframeLineColor));
        CHECK(pixels_of_color(got, vis::kWireframeLineColor) > 500u);
        // Without the polygon offset the coplanar surface does hide some of them: the offset is needed.
        vis::Scene plain = s;
        plain.wireframe_lines = false;
        Framebuffer fb = vis::render(plain, mode("primitive-id"));
        const vis::Camera camera = vis::scene_camera(s);
        RenderState o;
        o.viewport = {0, 0, s.width, s.height};
        o.depth_test = DepthTest::less_equal;
        o.depth_write = false;
        const std::vector<glm::vec3> positions = positions_of(shape.mesh);
        const std::vector<std::uint32_t> e = edges_of(shape.mesh);
        PointLineState raster;
        raster.line_width = width;
        draw_elements(fb, o, vis::PositionVertexShader{camera.view_projection}, Constant{vis::kWireframeLineColor},
                      std::span<const glm::vec3>(positions), PrimitiveTopology::lines, std::span<const std::uint32_t>(e),
                      PrimitiveRestart{}, raster);
        CHECK(pixels_of_color(fb.read_rgba8(), vis::kWireframeLineColor) < pixels_of_color(got, vis::kWireframeLineColor));
    }
}

TEST_CASE("points light exactly the pixels a direct draw of the vertices lights over the lines") {
    const Shape shape("icosphere:2");
    for (float size : {1.0f, 4.0f, 7.0f}) {
        CAPTURE(size);
        vis::Scene s = shape.scene(mode("primitive-id"), 160);
        s.points = true;
        s.point_size = size;
        CHECK(vis::render_image(s, mode("primitive-id")).pixels == expected_primitive_id(s, false, true).pixels);
        s.wireframe_lines = true;
        const ImageRGBA8 both = vis::render_image(s, mode("primitive-id"));
        CHECK(both.pixels == expected_primitive_id(s, true, true).pixels);
        CHECK(pixels_of_color(both, vis::kPointColor) > 40u);  // 162 vertices, about half at the front
        CHECK(pixels_of_color(both, vis::kPointColor) < pixels_of_color(expected_primitive_id(s, false, true, DepthTest::off),
                                                                         vis::kPointColor));
    }
}

TEST_CASE("blend 1 is the opaque image bit for bit") {
    const Shape shape("torus:1,0.4,24,12");
    for (const vis::RenderMode& m : vis::render_modes()) {
        if (m.name == "phong") continue;
        CAPTURE(m.name);
        vis::Scene s = shape.scene(m, 96);
        const ImageRGBA8 opaque = vis::render_image(s, m);
        s.blend = 1.0f;
        CHECK(vis::render_image(s, m).pixels == opaque.pixels);
    }
    // With the lines and points too (their own opaque image has the offset surface).
    vis::Scene s = shape.scene(mode("curvature-gouraud"), 128);
    s.wireframe_lines = true;
    s.points = true;
    const ImageRGBA8 opaque = vis::render_image(s, mode("curvature-gouraud"));
    s.blend = 1.0f;
    CHECK(vis::render_image(s, mode("curvature-gouraud")).pixels == opaque.pixels);
}

TEST_CASE("blend A: every pixel is A times the mode plus 1 - A times the Phong surface within 1/255") {
    const Shape shape("torus:1,0.4,24,12");
    for (const char* name : {"curvature-gouraud", "edge-linear", "barycentric", "face-flat"}) {
        for (float a : {0.5f, 0.25f}) {
            CAPTURE(name);
            CAPTURE(a);
            vis::Scene s = shape.scene(mode(name), 128);
            s.background = glm::vec4(0.2f, 0.3f, 0.4f, 1.0f);
            const ImageRGBA8 top = vis::render_image(s, mode(name));
            vis::Scene lit = s;
            lit.data.reset();
            const ImageRGBA8 under = vis::render_image(lit, mode("phong"));
            s.blend = a;
            const ImageRGBA8 got = vis::render_image(s, mode(name));
            int worst = 0;
            std::size_t blended = 0;
            for (std::size_t i = 0; i < got.pixels.size(); ++i) {
                if (i % 4 == 3) {
                    CHECK(got.pixels[i] == 255);
                    continue;
                }
                const double want = a * top.pixels[i] + (1.0 - a) * under.pixels[i];
                const int d = static_cast<int>(std::ceil(std::fabs(got.pixels[i] - want) - 1e-9));
                worst = std::max(worst, d);
                blended += got.pixels[i] != top.pixels[i];
            }
            CHECK(worst <= 1);
            CHECK(blended > got.pixels.size() / 8);  // the blend changed the picture
        }
    }
}

TEST_CASE("lines points and blend: identical pixels for 1 and 2 threads and tile sizes 8 and 64") {
    const Shape shape("torus:1,0.4,24,12");
    struct Variant {
        const char* mode;
        bool lines, points;
        float width, size;
        std::optional<float> blend;
        int samples = 1;
    };
    const Variant variants[] = {{"phong", true, false, 2.0f, 5.0f, std::nullopt},
                                {"curvature-gouraud", false, true, 1.0f, 6.0f, std::nullopt},
                                {"edge-linear", false, false, 1.0f, 5.0f, 0.4f},
                                {"area-cells", true, true, 3.0f, 4.0f, 0.6f},
                                {"phong", true, true, 1.0f, 5.0f, 0.5f},
                                {"curvature-gouraud", true, true, 1.5f, 4.0f, 0.7f, 4}};
    for (const Variant& v : variants) {
        CAPTURE(v.mode);
        vis::Scene s = shape.scene(mode(v.mode), 160);
        s.wireframe_lines = v.lines;
        s.points = v.points;
        s.wireframe_width = v.width;
        s.point_size = v.size;
        s.blend = v.blend;
        s.samples = v.samples;
        s.state.threads = 1;
        s.state.tile_size = 64;
        const ImageRGBA8 one = vis::render_image(s, mode(v.mode));
        s.state.threads = 2;
        s.state.tile_size = 8;
        CHECK(vis::render_image(s, mode(v.mode)).pixels == one.pixels);
    }
}

TEST_CASE("validate_scene refuses a bad opacity and a bad point size") {
    const Shape shape("icosphere:1");
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    for (float a : {0.0f, -0.5f, 1.0001f, 2.0f, nan, inf}) {
        CAPTURE(a);
        vis::Scene s = shape.scene(mode("barycentric"), 32);
        s.blend = a;
        CHECK_THROWS_AS(vis::validate_scene(s, mode("barycentric")), InputError);
    }
    for (float size : {0.0f, 0.99f, 64.5f, 1000.0f, nan, inf}) {
        CAPTURE(size);
        vis::Scene s = shape.scene(mode("barycentric"), 32);
        s.points = true;
        s.point_size = size;
        CHECK_THROWS_AS(vis::validate_scene(s, mode("barycentric")), InputError);
    }
    vis::Scene ok = shape.scene(mode("barycentric"), 32);
    ok.points = true;
    ok.point_size = 64.0f;
    ok.blend = 1.0f;
    ok.wireframe_lines = true;
    CHECK_NOTHROW(vis::validate_scene(ok, mode("barycentric")));
    ok.samples = 4;  // multisampled lines and points: line_point_draw.hpp
    CHECK_NOTHROW(vis::validate_scene(ok, mode("barycentric")));
    vis::Scene phong = shape.scene(mode("phong"), 32);
    phong.blend = 0.5f;
    CHECK_THROWS_AS(vis::validate_scene(phong, mode("phong")), InputError);
    phong.points = true;
    CHECK_NOTHROW(vis::validate_scene(phong, mode("phong")));
}
