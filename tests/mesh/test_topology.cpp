// Topology on small meshes whose facts can be counted by hand.
#include <doctest/doctest.h>

#include "baryviz/mesh/shapes.hpp"
#include "baryviz/mesh/topology.hpp"

#include <algorithm>
#include <set>

using namespace baryviz;

namespace {

Mesh mesh_of(std::vector<glm::dvec3> p, std::vector<Triangle> t) {
    Mesh m;
    m.positions = std::move(p);
    m.triangles = std::move(t);
    validate_mesh(m);
    return m;
}

Mesh tetrahedron() {
    return mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
}

}  // namespace

TEST_CASE("topology: edge numbering and the edge opposite each corner") {
    const Mesh m = tetrahedron();
    const auto t = build_topology(m);
    REQUIRE(t.edges.size() == 6);
    CHECK(std::is_sorted(t.edges.begin(), t.edges.end()));
    for (const auto& e : t.edges) CHECK(e[0] < e[1]);
    for (std::size_t f = 0; f < m.triangles.size(); ++f) {
        for (int i = 0; i < 3; ++i) {
            const auto& e = t.edges[t.face_edges[f][i]];
            const auto a = m.triangles[f][(i + 1) % 3], b = m.triangles[f][(i + 2) % 3];
            CHECK(e == Edge{std::min(a, b), std::max(a, b)});
            // The corner's own vertex is not on its opposite edge.
            CHECK(e[0] != m.triangles[f][i]);
            CHECK(e[1] != m.triangles[f][i]);
        }
    }
    for (std::uint32_t e = 0; e < t.edges.size(); ++e) {
        const auto faces = t.faces_of_edge(e);
        CHECK(faces.size() == 2);
        CHECK(t.find_edge(t.edges[e][1], t.edges[e][0]) == e);
    }
    CHECK_FALSE(t.find_edge(0, 0).has_value());
    CHECK(t.is_closed());
    CHECK(t.is_manifold());
    CHECK(t.genus() == 0);
    CHECK(t.component_count == 1);
    CHECK(t.euler_characteristic == 2);
    for (std::uint32_t v = 0; v < 4; ++v) {
        CHECK(t.faces_of_vertex(v).size() == 3);
        CHECK(t.edges_of_vertex(v).size() == 3);
    }
}

TEST_CASE("topology: a single triangle and an isolated vertex") {
    const Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {5, 5, 5}}, {{0, 1, 2}});
    const auto t = build_topology(m);
    CHECK(t.boundary_edge_count == 3);
    CHECK(t.boundary_vertex_count == 3);
    REQUIRE(t.boundary_loops.size() == 1);
    // The loop follows the face's orientation.
    CHECK(t.boundary_loops[0] == std::vector<std::uint32_t>{0, 1, 2});
    CHECK(t.isolated_vertex_count == 1);
    CHECK(t.vertex_is_isolated[3] == 1);
    CHECK(t.referenced_vertex_count == 3);
    CHECK(t.euler_characteristic == 1);       // a disc
    CHECK(t.euler_characteristic_file == 2);  // counting the stray vertex
    CHECK(t.genus() == 0);
    CHECK_FALSE(t.is_closed());
}

TEST_CASE("topology: a bowtie vertex is non-manifold, its edges are not") {
    // Two triangles sharing only vertex 0.
    const Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {-1, 0, 0}, {-1, -1, 0}}, {{0, 1, 2}, {0, 3, 4}});
    const auto t = build_topology(m);
    CHECK(t.nonmanifold_edge_count == 0);
    CHECK(t.nonmanifold_vertex_count == 1);
    CHECK(t.vertex_is_nonmanifold[0] == 1);
    CHECK(t.component_count == 1);  // connected through the shared vertex
    CHECK_FALSE(t.genus().has_value());
}

TEST_CASE("topology: three faces on one edge") {
    const Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}},
                           {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
    const auto t = build_topology(m);
    CHECK(t.nonmanifold_edge_count == 1);
    const auto e = t.find_edge(0, 1);
    REQUIRE(e.has_value());
    CHECK(t.edge_is_nonmanifold[*e] == 1);
    CHECK(t.faces_of_edge(*e).size() == 3);
    CHECK(t.vertex_is_nonmanifold[0] == 1);
    CHECK(t.vertex_is_nonmanifold[1] == 1);
    CHECK(t.vertex_is_nonmanifold[2] == 0);
    CHECK_FALSE(t.is_manifold());
    CHECK_FALSE(t.is_closed());
}

TEST_CASE("topology: an inconsistently oriented pair of faces") {
    // Both faces traverse 0 -> 1.
    const Mesh m = mesh_of({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}}, {{0, 1, 2}, {0, 1, 3}});
    const auto t = build_topology(m);
    CHECK(t.inconsistent_edge_count == 1);
    CHECK(t.edge_is_inconsistent[*t.find_edge(0, 1)] == 1);
    CHECK_FALSE(t.genus().has_value());
    // The boundary is still one closed loop of 4 edges.
    REQUIRE(t.boundary_loops.size() == 1);
    CHECK(t.boundary_loops[0].size() == 4);
}

TEST_CASE("topology: two components, an annulus and a disc") {
    // The open cylinder is an annulus: χ = 0, two boundary loops, genus 0.
    const Mesh cyl = make_cylinder(1.0, 1.0, 12, 3);
    const auto t = build_topology(cyl);
    CHECK(t.euler_characteristic == 0);
    CHECK(t.boundary_loops.size() == 2);
    for (const auto& loop : t.boundary_loops) CHECK(loop.size() == 12);
    CHECK(t.genus() == 0);
    // Append a disjoint triangle.
    Mesh two = cyl;
    const auto base = static_cast<std::uint32_t>(two.positions.size());
    two.positions.push_back({5, 0, 0});
    two.positions.push_back({6, 0, 0});
    two.positions.push_back({5, 1, 0});
    two.triangles.push_back({base, base + 1, base + 2});
    const auto t2 = build_topology(two);
    CHECK(t2.component_count == 2);
    CHECK(t2.face_component.front() == 0);
    CHECK(t2.face_component.back() == 1);
    CHECK(t2.boundary_loops.size() == 3);
    CHECK(t2.euler_characteristic == 1);
    CHECK(t2.genus() == 0);  // (2·2 − 3 − 1) / 2
}

TEST_CASE("topology: adjacency lists are complete and sorted") {
    const Mesh m = make_icosphere(2);
    const auto t = build_topology(m);
    std::size_t incidences = 0;
    for (std::uint32_t v = 0; v < m.positions.size(); ++v) {
        const auto faces = t.faces_of_vertex(v);
        CHECK(std::is_sorted(faces.begin(), faces.end()));
        for (auto f : faces) {
            const auto& tri = m.triangles[f];
            CHECK((tri[0] == v || tri[1] == v || tri[2] == v));
        }
        incidences += faces.size();
        const auto edges = t.edges_of_vertex(v);
        CHECK(edges.size() == faces.size());  // closed manifold: valence = face count
        for (auto e : edges) CHECK((t.edges[e][0] == v || t.edges[e][1] == v));
    }
    CHECK(incidences == 3 * m.triangles.size());
    CHECK(2 * t.edges.size() == 3 * m.triangles.size());
}
