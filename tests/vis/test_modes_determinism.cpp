// Every mode's image is the same whatever the thread count and tile size (draw.hpp's promise,
// checked through the modes, their geometry stages and derivative-based overlays).
#include "mode_test_support.hpp"

#include "baryviz/image/hash.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/vis/builtin_data.hpp"

#include <doctest/doctest.h>

using namespace baryviz;

TEST_CASE("every mode: identical pixels for 1 and 2 threads and tile sizes 8 and 64") {
    const Mesh mesh = make_shape("torus:1,0.45,24,12");
    const vis::MeshGeometry g = vis::build_mesh_geometry(mesh);
    for (const vis::RenderMode& mode : vis::render_modes()) {
        CAPTURE(mode.name);
        vis::Scene scene;
        scene.mesh = &mesh;
        scene.geometry = &g;
        scene.width = 96;
        scene.height = 80;
        scene.wireframe = true;
        if (!mode.default_data.empty()) scene.data = vis::builtin_data(g, mode.default_data);
        if (mode.interpolated && scene.data) scene.isolines = 4;
        if (mode.regions) scene.borders = true;
        scene.state.threads = 1;
        scene.state.tile_size = 64;
        const std::string reference = sha256_hex(vis::render_image(scene, mode));
        scene.state.threads = 2;
        scene.state.tile_size = 8;
        CHECK(sha256_hex(vis::render_image(scene, mode)) == reference);
    }
}
