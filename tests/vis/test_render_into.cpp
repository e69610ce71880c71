// vis::render_into: a framebuffer kept between frames gives render()'s pixels, depth and stencil
// every frame, and one that does not fit the scene is replaced.
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/vis/builtin_data.hpp"
#include "baryviz/vis/mesh_geometry.hpp"
#include "baryviz/vis/scene.hpp"

#include <doctest/doctest.h>

using namespace baryviz;

TEST_CASE("render_into: a kept framebuffer is cleared and redrawn to render's pixels, depth and stencil, frame after frame") {
    const Mesh mesh = make_shape("torus:1,0.4,24,12");
    const vis::MeshGeometry geometry = vis::build_mesh_geometry(mesh);
    const vis::RenderMode& mode = vis::render_mode_by_name("curvature-gouraud");
    vis::Scene scene;
    scene.mesh = &mesh;
    scene.geometry = &geometry;
    scene.width = 96;
    scene.height = 80;
    scene.data = vis::builtin_data(geometry, "gaussian");
    scene.blend = 0.5f;       // the passes use the stencil buffer: a second frame must start from 0 again
    scene.points = true;
    const Framebuffer expected = vis::render(scene, mode);
    Framebuffer kept(8, 8);  // the wrong size: replaced by the first frame
    for (int frame = 0; frame < 3; ++frame) {
        CAPTURE(frame);
        vis::render_into(scene, mode, kept);
        REQUIRE(kept.width() == scene.width);
        REQUIRE(kept.height() == scene.height);
        CHECK(kept.read_rgba8(1).pixels == expected.read_rgba8(1).pixels);
        CHECK(kept.read_depth(1).pixels == expected.read_depth(1).pixels);
        CHECK(kept.read_stencil(1) == expected.read_stencil(1));
    }
    // A sample count the framebuffer lacks: replaced by a multisampled one, render's again.
    scene.samples = 4;
    vis::render_into(scene, mode, kept);
    CHECK(kept.multisampled());
    CHECK(kept.samples() == 4);
    CHECK(kept.read_rgba8(1).pixels == vis::render(scene, mode).read_rgba8(1).pixels);
}
