// The real scans in ../shared/meshes: loaded, and their topology checked against the facts in
// that folder's README. Skips with a message where the folder is absent.
#include <doctest/doctest.h>

#include "baryviz/geometry/face_geometry.hpp"
#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/topology.hpp"
#include "baryviz/mesh/weld.hpp"
#include "mesh/shared_meshes.hpp"

#include <cmath>

using namespace baryviz;

TEST_CASE("shared meshes: topology matches the README table") {
    const auto dir = shared_meshes::directory();
    if (!std::filesystem::exists(dir / "README.md")) {
        MESSAGE("skipping: " << dir.string() << " is absent");
        return;
    }
    const auto table = shared_meshes::read_table();
    REQUIRE(table.count("vertices in file") == 1);
    const auto& names = table.at("vertices in file");
    REQUIRE(names.size() == 3);
    for (const auto& entry : names) {
        const std::string name = entry.first;  // a copy: Clang 14 cannot capture structured bindings
        CAPTURE(name);
        const auto path = dir / (name + ".obj");
        if (!std::filesystem::exists(path)) {
            MESSAGE("skipping " << path.string() << ": absent");
            continue;
        }
        auto row = [&](const char* label) {
            REQUIRE_MESSAGE(table.count(label) == 1, "README row missing: " << label);
            return shared_meshes::numbers(table.at(label).at(name));
        };
        const Mesh m = load_mesh(path.string());
        const auto t = build_topology(m);
        const auto faces = compute_face_geometry(m);

        CHECK(m.positions.size() == row("vertices in file").at(0));
        CHECK(t.isolated_vertex_count == row("unreferenced vertices").at(0));
        CHECK(m.triangles.size() == row("faces (all triangles)").at(0));
        CHECK(t.edges.size() == row("edges").at(0));
        CHECK(t.is_closed() == (shared_meshes::word(table.at("closed (every edge in exactly 2 faces)").at(name)).rfind("yes", 0) == 0));
        const auto boundary = row("boundary edges / boundary loops");
        CHECK(t.boundary_edge_count == boundary.at(0));
        CHECK(t.boundary_loops.size() == boundary.at(1));
        const auto chi = row("χ (file V) / χ (referenced V)");
        CHECK(t.euler_characteristic_file == chi.at(0));
        CHECK(t.euler_characteristic == chi.at(1));
        REQUIRE(t.genus().has_value());
        CHECK(*t.genus() == row("genus").at(0));
        const auto nonmanifold = row("non-manifold edges / vertices");
        CHECK(t.nonmanifold_edge_count == nonmanifold.at(0));
        CHECK(t.nonmanifold_vertex_count == nonmanifold.at(1));
        CHECK(faces.degenerate_count == row("zero-area faces / faces with repeated indices").at(0));
        CHECK(count_duplicate_positions(m) == row("duplicate vertices (identical coordinates)").at(0));
        CHECK(t.inconsistent_edge_count == row("inconsistently oriented edges").at(0));
        CHECK(t.component_count == row("connected components").at(0));
        // Three significant digits in the README.
        const double volume = row("signed volume (> 0 means outward normals)").at(0);
        CHECK(signed_volume(m) == doctest::Approx(volume).epsilon(1e-3));
        const double diagonal = row("bounding-box diagonal").at(0);
        CHECK(bounding_box(m).diagonal() == doctest::Approx(diagonal).epsilon(1e-3));
    }
}
