// Every mode's image is the same whatever the thread count and tile size (draw.hpp's promise,
// checked through the modes, their geometry stages and derivative-based overlays).
#include "mode_test_support.hpp"

#include "baryviz/image/hash.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/vis/builtin_data.hpp"

#include <doctest/doctest.h>

#include <cstring>

using namespace baryviz;

namespace {

// `mode` on the mesh with its default data and every overlay it takes (wireframe, isolines,
// region borders).
vis::Scene mode_scene(const Mesh& mesh, const vis::MeshGeometry& g, const vis::RenderMode& mode, int width, int height) {
    vis::Scene scene;
    scene.mesh = &mesh;
    scene.geometry = &g;
    scene.width = width;
    scene.height = height;
    scene.wireframe = true;
    if (!mode.default_data.empty()) scene.data = vis::builtin_data(g, mode.default_data);
    if (mode.interpolated && scene.data) scene.isolines = 4;
    if (mode.regions) scene.borders = true;
    return scene;
}

}  // namespace

TEST_CASE("every mode: identical pixels for 1 and 2 threads and tile sizes 8 and 64") {
    const Mesh mesh = make_shape("torus:1,0.45,24,12");
    const vis::MeshGeometry g = vis::build_mesh_geometry(mesh);
    for (const vis::RenderMode& mode : vis::render_modes()) {
        CAPTURE(mode.name);
        vis::Scene scene = mode_scene(mesh, g, mode, 96, 80);
        scene.state.threads = 1;
        scene.state.tile_size = 64;
        const std::string reference = sha256_hex(vis::render_image(scene, mode));
        scene.state.threads = 2;
        scene.state.tile_size = 8;
        CHECK(sha256_hex(vis::render_image(scene, mode)) == reference);
    }
}

// RenderState::lane_shading only picks the speed (render_state.hpp): the lane-parallel vertex
// and fragment shaders (gouraud, vertex-flat, phong, curvature-constant, ...) against their
// one-at-a-time forms, on a 32-bit float target where every bit shows, lit, with the overlays and
// the region modes' antialiased borders on and off (curvature-constant then looks up the neighbour's colour
// too), on a mesh whose vertex count is not a multiple of four.
TEST_CASE("every mode: the same float pixels with and without lane-parallel shading") {
    const Mesh mesh = make_shape("bumpy-sphere:2");
    const vis::MeshGeometry g = vis::build_mesh_geometry(mesh);
    CHECK(mesh.positions.size() % 4 != 0);
    for (const vis::RenderMode& mode : vis::render_modes()) {
        for (const bool antialias : {true, false}) {
            CAPTURE(mode.name);
            CAPTURE(antialias);
            vis::Scene scene = mode_scene(mesh, g, mode, 112, 96);
            scene.antialias = antialias;
            scene.state.threads = 2;
            const ImageRGBA32F lanes = vis::render(scene, mode, ColorFormat::rgba32f).read_rgba32f(1);
            scene.state.lane_shading = false;
            const ImageRGBA32F scalar = vis::render(scene, mode, ColorFormat::rgba32f).read_rgba32f(1);
            REQUIRE(lanes.pixels.size() == scalar.pixels.size());
            CHECK(std::memcmp(lanes.pixels.data(), scalar.pixels.data(), lanes.pixels.size() * sizeof(float)) == 0);
        }
    }
}
