// Data on mesh elements: built-in sources, user files (formats and errors), averaging to
// vertices, and the scene checks that refuse data a mode cannot show.
#include "mode_test_support.hpp"

#include "baryviz/mesh/shapes.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/average_to_vertices.hpp"
#include "baryviz/vis/builtin_data.hpp"
#include "baryviz/vis/data_file.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <string>

using namespace baryviz;

namespace {

std::string error_of(auto&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// Two triangles sharing the edge 1-2: vertices 0..3, edges (0,1) (0,2) (1,2) (1,3) (2,3).
Mesh two_triangles() { return test::window_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {{0, 1, 2}, {1, 3, 2}}); }

}  // namespace

TEST_CASE("builtin data: every quantity lives on its element with one value per element") {
    const Mesh mesh = make_shape("saddle:6");
    const vis::MeshGeometry g = vis::build_mesh_geometry(mesh);
    for (const vis::BuiltinQuantity& q : vis::builtin_quantities()) {
        CAPTURE(q.name);
        const vis::ElementData d = vis::builtin_data(g, q.name);
        CHECK(d.element == q.element);
        CHECK(d.values.size() == vis::element_count(g.topology, q.element));
    }
    CHECK(contains(error_of([&] { vis::builtin_data(g, "curvy"); }), "unknown data 'curvy'"));
}

TEST_CASE("builtin data: boundary vertices have no curvature unless shown, edges without two faces no angle") {
    const Mesh mesh = make_shape("saddle:6");
    const vis::MeshGeometry g = vis::build_mesh_geometry(mesh);
    const vis::ElementData hidden = vis::builtin_data(g, "gaussian", vis::BoundaryPolicy::no_data);
    const vis::ElementData shown = vis::builtin_data(g, "gaussian", vis::BoundaryPolicy::show);
    int boundary = 0;
    for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
        if (!g.topology.vertex_is_boundary[v]) {
            CHECK(hidden.values[v] == shown.values[v]);
            continue;
        }
        ++boundary;
        CHECK(std::isnan(hidden.values[v]));
        CHECK(std::isfinite(shown.values[v]));
    }
    CHECK(boundary == 24);  // the rim of a 6×6 grid of quads
    const vis::ElementData dihedral = vis::builtin_data(g, "dihedral");
    for (std::size_t e = 0; e < g.topology.edges.size(); ++e) {
        CHECK(std::isnan(dihedral.values[e]) == (g.topology.edge_is_boundary[e] != 0));
    }
}

TEST_CASE("data files: one number per line, CSV with a header, comments and nan") {
    const Mesh mesh = two_triangles();
    const MeshTopology t = build_topology(mesh);
    const vis::ElementData plain = vis::parse_element_data("1\n2.5\n# a comment\n\n-3e-1\nnan\n", "v.txt",
                                                           vis::Element::vertex, t);
    REQUIRE(plain.values.size() == 4);
    CHECK(plain.values[1] == 2.5f);
    CHECK(plain.values[2] == -0.3f);
    CHECK(std::isnan(plain.values[3]));
    // As `baryviz curvature --per edge` writes it: edge,v0,v1,value.
    const std::string csv = "edge,v0,v1,value\n0,0,1,0.5\n1,0,2,1.5\n2,2,1,2.5\n3,1,3,3.5\n4,2,3,4.5\n";
    const vis::ElementData edges = vis::parse_element_data(csv, "e.csv", vis::Element::edge, t);
    CHECK(edges.values == std::vector<float>{0.5f, 1.5f, 2.5f, 3.5f, 4.5f});
    // An empty value is "not defined" there (a boundary edge's dihedral angle): no data.
    const vis::ElementData holes = vis::parse_element_data("vertex,value\n0,1\n1,\n2,3\n3,\n", "h.csv",
                                                           vis::Element::vertex, t);
    CHECK(holes.values[0] == 1.0f);
    CHECK(std::isnan(holes.values[1]));
    CHECK(std::isnan(holes.values[3]));
    const vis::ElementData column = vis::parse_element_data("face,area,k\n0,1,7\n1,2,8\n", "f.csv",
                                                            vis::Element::face, t, "k");
    CHECK(column.values == std::vector<float>{7.0f, 8.0f});
}

TEST_CASE("data files: wrong length, bad numbers, columns and edge order give one-line errors") {
    const Mesh mesh = two_triangles();
    const MeshTopology t = build_topology(mesh);
    using vis::Element;
    CHECK(error_of([&] { vis::parse_element_data("1\n2\n3\n", "v.txt", Element::vertex, t); }) ==
          "v.txt: 3 vertex values, but the mesh has 4 vertices");
    CHECK(error_of([&] { vis::parse_element_data("1\n2\n", "f.txt", Element::edge, t); }) ==
          "f.txt: 2 edge values, but the mesh has 5 edges");
    CHECK(error_of([&] { vis::parse_element_data("1\nx2\n3\n4\n", "v.txt", Element::vertex, t); }) ==
          "v.txt:2: 'x2' is not a number");
    CHECK(contains(error_of([&] { vis::parse_element_data("a,b\n1,2\n", "c.csv", Element::face, t); }),
                   "c.csv:1: no column 'value' (columns: a, b)"));
    CHECK(contains(error_of([&] { vis::parse_element_data("1,2\n", "c.csv", Element::face, t); }),
                   "without a header"));
    CHECK(contains(error_of([&] {
                       vis::parse_element_data("edge,v0,v1,value\n0,0,1,1\n1,1,2,1\n2,2,1,1\n3,1,3,1\n4,2,3,1\n",
                                               "e.csv", Element::edge, t);
                   }),
                   "e.csv:3: edge 1 is 0-2 in this mesh, the file says 1-2"));
    CHECK(contains(error_of([&] { vis::parse_element_data("vertex,value\n0,1\n2,1\n", "v.csv", Element::vertex, t); }),
                   "v.csv:3: vertex index 2 out of order (expected 1)"));
    CHECK(contains(error_of([&] { vis::read_element_data_file("/nonexistent/data.txt", Element::vertex, t); }),
                   "/nonexistent/data.txt: cannot read"));
}

TEST_CASE("average_to_vertices: the plain mean of the touching elements, NaN skipped") {
    const Mesh mesh = two_triangles();
    const MeshTopology t = build_topology(mesh);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const vis::ElementData faces{vis::Element::face, {2.0f, 4.0f}, "f"};
    const vis::ElementData fv = vis::average_to_vertices(faces, mesh, t);
    CHECK(fv.element == vis::Element::vertex);
    CHECK(fv.values == std::vector<float>{2.0f, 3.0f, 3.0f, 4.0f});
    const vis::ElementData edges{vis::Element::edge, {1.0f, 2.0f, nan, 4.0f, 5.0f}, "e"};
    const vis::ElementData ev = vis::average_to_vertices(edges, mesh, t);
    CHECK(ev.values[0] == 1.5f);  // edges (0,1), (0,2)
    CHECK(ev.values[1] == 2.5f);  // (0,1), (1,3); (1,2) has no value
    CHECK(ev.values[3] == 4.5f);  // (1,3), (2,3)
    const vis::ElementData corners{vis::Element::corner, {1, 2, 3, 4, 5, 6}, "c"};
    CHECK(vis::average_to_vertices(corners, mesh, t).values == std::vector<float>{1.0f, 3.0f, 4.5f, 5.0f});
}

TEST_CASE("validate_scene: data a mode cannot show is refused with a hint") {
    const Mesh mesh = make_shape("icosphere:1");
    const vis::MeshGeometry g = vis::build_mesh_geometry(mesh);
    vis::Scene scene;
    scene.mesh = &mesh;
    scene.geometry = &g;
    auto check = [&](std::string_view mode) { vis::validate_scene(scene, vis::render_mode_by_name(mode)); };
    scene.data = vis::builtin_data(g, "dihedral");
    CHECK(contains(error_of([&] { check("curvature-constant"); }), "shows vertex or corner data, not edge data"));
    CHECK(contains(error_of([&] { check("interpolate"); }), "or add --average-to-vertices"));
    scene.average_to_vertices = true;
    CHECK(error_of([&] { check("interpolate"); }).empty());
    scene.average_to_vertices = false;
    CHECK(contains(error_of([&] { check("flat"); }), "mode flat shows no data"));
    CHECK(error_of([&] { check("edge-linear"); }).empty());
    scene.isolines = 5;
    CHECK(error_of([&] { check("edge-linear"); }).empty());
    CHECK(contains(error_of([&] { check("edge-regions"); }), "--isolines applies to the interpolated modes"));
    scene.isolines = 0;
    scene.data->values.pop_back();
    CHECK(contains(error_of([&] { check("edge-linear"); }), "dihedral: 119 edge values, but the mesh has 120 edges"));
    scene.data.reset();
    CHECK(contains(error_of([&] { check("face-flat"); }), "mode face-flat needs data"));
    CHECK(contains(error_of([&] { vis::render_mode_by_name("maxdiagram"); }), "unknown mode 'maxdiagram'"));
}
