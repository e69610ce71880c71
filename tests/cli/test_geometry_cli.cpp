// End-to-end tests of the geometry commands: `baryviz info`, `shapes`, `curvature` and `convert`.
// Expected values are derived independently of the code under test: Euler's formula and the
// genus of the shape, counts of a subdivided icosahedron, Gauss–Bonnet (Σ K(V) = 2πχ), the
// unit sphere's K = H = 1, and Σ_V H(V) = Σ_E H(E) (each edge's H(E) is split between its ends).
#include "cli/cli_run.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace baryviz::test;

namespace {

constexpr double kFourPi = 4.0 * std::numbers::pi;

// The rest of the line that starts with `prefix` in a command's output ("" when absent).
std::string value_after(const std::string& text, const std::string& prefix) {
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind(prefix, 0) == 0) return line.substr(prefix.size());
    }
    return "";
}

// The first whitespace-separated word of value_after(...).
std::string word_after(const std::string& text, const std::string& prefix) {
    std::istringstream in(value_after(text, prefix));
    std::string word;
    in >> word;
    return word;
}

std::vector<std::string> read_lines(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::string> lines;
    std::string line;
    while (std::getline(in, line)) lines.push_back(line);
    return lines;
}

std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> parts;
    std::string part;
    std::istringstream in(line);
    while (std::getline(in, part, sep)) parts.push_back(part);
    if (!line.empty() && line.back() == sep) parts.push_back("");
    return parts;
}

// The values of a `vertex,value` CSV (after its header); every value must be present.
std::vector<double> vertex_values(const std::string& path) {
    const auto lines = read_lines(path);
    REQUIRE(!lines.empty());
    REQUIRE(lines[0] == "vertex,value");
    std::vector<double> values;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const auto parts = split(lines[i], ',');
        REQUIRE(parts.size() == 2);
        REQUIRE(parts[0] == std::to_string(i - 1));
        REQUIRE_FALSE(parts[1].empty());
        values.push_back(std::stod(parts[1]));
    }
    return values;
}

double sum(const std::vector<double>& values) {
    double s = 0.0;
    for (double v : values) s += v;
    return s;
}

void write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

// Everything in the scratch folder except the listed inputs (a failed command must leave nothing).
std::vector<std::string> leftovers(const ScratchDir& dir, const std::vector<std::string>& inputs) {
    std::vector<std::string> found;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
        const std::string name = entry.path().filename().string();
        bool input = false;
        for (const auto& i : inputs) input = input || name == i;
        if (!input) found.push_back(name);
    }
    return found;
}

struct Topology {
    const char* spec;
    const char* vertices;
    const char* faces;
    const char* edges;
    const char* loops;
    const char* chi;
    const char* genus;
};

}  // namespace

TEST_CASE("info on built-in shapes: counts, boundary loops, Euler characteristic and genus") {
    // icosphere:2 = 320 faces, E = 3F/2, V = 2 − F + E; torus U×V grid: V = UV, E = 3UV, F = 2UV;
    // open cylinder with 64 segments and 16 rings: V = 64·17, F = 2·64·16, E = V + F (χ = 0), 2 rims;
    // cube:1: 8 corners, 12 triangles, 18 edges; genus2: χ = 2 − 2·2.
    const Topology cases[] = {
        {"icosphere:2", "162", "320", "480", "0", "2", "0"},
        {"torus:1,0.4,12,8", "96", "192", "288", "0", "0", "1"},
        {"cylinder", "1088", "2048", "3136", "2", "0", "0"},
        {"cube", "8", "12", "18", "0", "2", "0"},
    };
    for (const auto& c : cases) {
        const std::string spec = c.spec;
        CAPTURE(spec);
        const Run r = run_baryviz("info --shape " + spec);
        REQUIRE(r.status == 0);
        CHECK(word_after(r.output, "vertices: ") == c.vertices);
        CHECK(word_after(r.output, "faces: ") == c.faces);
        CHECK(word_after(r.output, "edges: ") == c.edges);
        CHECK(contains(value_after(r.output, "boundary: "), std::string(c.loops) + " loops"));
        CHECK(word_after(r.output, "euler characteristic: ") == c.chi);
        CHECK(word_after(r.output, "genus: ") == c.genus);
        CHECK(word_after(r.output, "degenerate faces: ") == "0");
    }
    const Run g = run_baryviz("info --shape genus2");
    REQUIRE(g.status == 0);
    CHECK(word_after(g.output, "euler characteristic: ") == "-2");
    CHECK(word_after(g.output, "genus: ") == "2");
    CHECK(word_after(g.output, "closed: ") == "yes");
    CHECK(contains(g.output, "(normals point outwards)"));
    const Run cube = run_baryviz("info --shape cube:3");
    CHECK(value_after(cube.output, "bounding box: ") == "min (-1, -1, -1) max (1, 1, 1), diagonal 3.46410162");
    CHECK(word_after(cube.output, "surface area: ") == "24");
}

TEST_CASE("genus2 is a smooth closed genus-2 surface at every resolution tried") {
    for (const std::string spec : {"genus2:1", "genus2:2", "genus2:5"}) {
        CAPTURE(spec);
        const Run r = run_baryviz("info --shape " + spec);
        REQUIRE(r.status == 0);
        CHECK(word_after(r.output, "genus: ") == "2");
        CHECK(word_after(r.output, "euler characteristic: ") == "-2");
        CHECK(word_after(r.output, "connected components: ") == "1");
        CHECK(word_after(r.output, "inconsistently oriented edges: ") == "0");
        CHECK(contains(r.output, "(normals point outwards)"));
    }
    // Smooth: the blended tori have K in [-5.8, 1.8] (R = 1, r = 0.4, blend 0.2); the old voxel
    // slab's corners gave -38 to 458. The discrete K of the default mesh stays near that range.
    const Run k = run_baryviz("curvature --shape genus2 --quantity gaussian");
    REQUIRE(k.status == 0);
    std::istringstream summary(value_after(k.output, "  min "));
    double min = 0.0, max = 0.0;
    std::string label;
    summary >> min >> label >> max;
    CHECK(label == "max");
    CHECK(min > -10.0);
    CHECK(max < 5.0);
}

TEST_CASE("info on small OBJ, OFF and PLY files written here") {
    ScratchDir dir("geometry-cli");
    // A tetrahedron (closed, genus 0) as OFF, wound outwards.
    write_file(dir.file("tet.off"), "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    const Run tet = run_baryviz("info " + quote(dir.file("tet.off")));
    REQUIRE(tet.status == 0);
    CHECK(word_after(tet.output, "vertices: ") == "4");
    CHECK(word_after(tet.output, "edges: ") == "6");
    CHECK(word_after(tet.output, "euler characteristic: ") == "2");
    CHECK(word_after(tet.output, "genus: ") == "0");
    CHECK(word_after(tet.output, "closed: ") == "yes");
    CHECK(word_after(tet.output, "signed volume: ") == "0.166666667");  // 1/6
    CHECK(value_after(tet.output, "bounding box: ") == "min (0, 0, 0) max (1, 1, 1), diagonal 1.73205081");

    // An open square of two triangles as ASCII PLY: one boundary loop of 4 edges, χ = 1.
    write_file(dir.file("square.ply"),
               "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
               "element face 2\nproperty list uchar int vertex_indices\nend_header\n"
               "0 0 0\n2 0 0\n2 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n");
    const Run square = run_baryviz("info " + quote(dir.file("square.ply")));
    REQUIRE(square.status == 0);
    CHECK(value_after(square.output, "boundary: ") == "4 edges, 4 vertices, 1 loops");
    CHECK(word_after(square.output, "euler characteristic: ") == "1");
    CHECK(word_after(square.output, "genus: ") == "0");
    CHECK(word_after(square.output, "surface area: ") == "2");

    // OBJ: the square plus a degenerate (collinear) triangle and an unreferenced vertex.
    write_file(dir.file("degenerate.obj"),
               "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 0 1 0\nv 1 0 0\nv 5 5 5\nf 1 2 3\nf 1 3 4\nf 1 5 2\n");
    const Run degenerate = run_baryviz("info " + quote(dir.file("degenerate.obj")));
    REQUIRE(degenerate.status == 0);
    CHECK(word_after(degenerate.output, "degenerate faces: ") == "1");
    CHECK(value_after(degenerate.output, "vertices: ") == "6 (5 referenced, 1 unreferenced)");
    CHECK(value_after(degenerate.output, "bounding box: ") == "min (0, 0, 0) max (5, 5, 5), diagonal 8.66025404");
    // Edge 1–2 now has the faces 1-2-3 and 1-5-2, edges 1-5 and 5-2 one each: still one loop.
    CHECK(contains(value_after(degenerate.output, "boundary: "), "1 loops"));
}

TEST_CASE("shapes lists every shape with its parameters") {
    const Run r = run_baryviz("shapes");
    REQUIRE(r.status == 0);
    for (const char* synopsis : {"icosphere[:level]", "uvsphere[:stacks,slices]", "torus[:R,r,U,V]", "genus2[:k]",
                                 "cylinder[:r,h,segments,rings]", "saddle[:n,c]", "bumpy-sphere[:level,amplitude]",
                                 "cube[:n]"}) {
        CAPTURE(synopsis);
        CHECK(contains(r.output, std::string("\n  ") + synopsis + "\n"));
    }
    CHECK(contains(r.output, "[closed]"));
    CHECK(contains(r.output, "[open]"));
}

TEST_CASE("curvature --quantity gaussian on icosphere:3: one row per vertex, Gauss-Bonnet 4 pi") {
    ScratchDir dir("geometry-cli");
    // icosphere:3 has 20·4³ = 1280 faces and V = F/2 + 2 = 642 vertices.
    const Run pointwise = run_baryviz("curvature --shape icosphere:3 --quantity gaussian -o " + quote(dir.file("k.csv")));
    REQUIRE(pointwise.status == 0);
    const auto k = vertex_values(dir.file("k.csv"));
    REQUIRE(k.size() == 642);
    for (double v : k) CHECK(v == doctest::Approx(1.0).epsilon(0.05));  // unit sphere: K = 1
    // The summary: the total angle defect against 2πχ, χ = 2.
    const std::string gb = value_after(pointwise.output, "Gauss-Bonnet: ");
    CHECK(contains(gb, "vs 2*pi*chi = 12.56637061 (chi = 2)"));
    CHECK(contains(gb, "total angle defect 12.56637061"));

    const Run integrated = run_baryviz("curvature --shape icosphere:3 --quantity gaussian --integrated -o " +
                                       quote(dir.file("kv.csv")));
    REQUIRE(integrated.status == 0);
    const auto kv = vertex_values(dir.file("kv.csv"));
    REQUIRE(kv.size() == 642);
    CHECK(std::abs(sum(kv) - kFourPi) <= 1e-9);
    // Pointwise × area gives the integrated value back: K(V) / K is the mixed area, and the areas of
    // the unit icosphere's vertices add up to its surface area, a little less than 4π.
    double area = 0.0;
    for (std::size_t v = 0; v < k.size(); ++v) area += kv[v] / k[v];
    CHECK(area < kFourPi);
    CHECK(area > 0.99 * kFourPi);

    // The torus: χ = 0.
    const Run torus = run_baryviz("curvature --shape torus --quantity gaussian");
    REQUIRE(torus.status == 0);
    CHECK(contains(value_after(torus.output, "Gauss-Bonnet: "), "vs 2*pi*chi = 0 (chi = 0)"));
    // genus2: χ = −2, total −4π to 1e-9 as printed.
    const Run genus2 = run_baryviz("curvature --shape genus2 --quantity gaussian --integrated -o " +
                                   quote(dir.file("g.csv")));
    REQUIRE(genus2.status == 0);
    CHECK(std::abs(sum(vertex_values(dir.file("g.csv"))) + kFourPi) <= 1e-9);
}

TEST_CASE("curvature --per edge: edge,v0,v1,value, one row per edge, adding up to the vertex totals") {
    ScratchDir dir("geometry-cli");
    const Run edges = run_baryviz("curvature --shape icosphere:3 --per edge --quantity mean -o " + quote(dir.file("e.csv")));
    REQUIRE(edges.status == 0);
    const auto lines = read_lines(dir.file("e.csv"));
    REQUIRE(!lines.empty());
    CHECK(lines[0] == "edge,v0,v1,value");
    REQUIRE(lines.size() == 1 + 1920);  // E = 3F/2
    double total_edges = 0.0;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const auto parts = split(lines[i], ',');
        REQUIRE(parts.size() == 4);
        CHECK(parts[0] == std::to_string(i - 1));
        CHECK(std::stoul(parts[1]) < std::stoul(parts[2]));
        CHECK(std::stoul(parts[2]) < 642);
        REQUIRE_FALSE(parts[3].empty());
        const double h = std::stod(parts[3]);
        CHECK(h > 0.0);  // convex, outward normals
        total_edges += h;
    }
    const Run vertices = run_baryviz("curvature --shape icosphere:3 --quantity mean --integrated -o " +
                                     quote(dir.file("hv.csv")));
    REQUIRE(vertices.status == 0);
    CHECK(sum(vertex_values(dir.file("hv.csv"))) == doctest::Approx(total_edges).epsilon(1e-12));
    // Steiner: the integrated mean curvature of the unit sphere is 4π (H = 1, area 4π).
    CHECK(total_edges == doctest::Approx(kFourPi).epsilon(0.01));

    // Boundary edges have no dihedral angle: their value is empty. The cylinder has 2 × 64.
    const Run cylinder = run_baryviz("curvature --shape cylinder --per edge --quantity dihedral -o " +
                                     quote(dir.file("c.csv")));
    REQUIRE(cylinder.status == 0);
    int empty = 0;
    const auto cyl = read_lines(dir.file("c.csv"));
    CHECK(cyl.size() == 1 + 3136);
    for (std::size_t i = 1; i < cyl.size(); ++i) empty += split(cyl[i], ',').back().empty();
    CHECK(empty == 128);
}

TEST_CASE("curvature --flip turns the sign of mean curvature") {
    ScratchDir dir("geometry-cli");
    REQUIRE(run_baryviz("curvature --shape icosphere:2 --quantity mean -o " + quote(dir.file("a.csv"))).status == 0);
    REQUIRE(run_baryviz("curvature --shape icosphere:2 --quantity mean --flip -o " + quote(dir.file("b.csv"))).status == 0);
    const auto a = vertex_values(dir.file("a.csv")), b = vertex_values(dir.file("b.csv"));
    REQUIRE(a.size() == b.size());
    for (std::size_t v = 0; v < a.size(); ++v) {
        CHECK(a[v] > 0.0);
        CHECK(b[v] == doctest::Approx(-a[v]).epsilon(1e-12));
    }
}

TEST_CASE("convert writes PLY, OBJ and OFF that read back to the very same mesh") {
    ScratchDir dir("geometry-cli");
    const Run reference = run_baryviz("curvature --shape genus2:2 --quantity mean --method cotan -o " +
                                      quote(dir.file("ref.csv")));
    REQUIRE(reference.status == 0);
    const auto expected = read_lines(dir.file("ref.csv"));
    for (const std::string ext : {"ply", "obj", "off"}) {
        CAPTURE(ext);
        const std::string mesh = dir.file("g." + ext);
        const Run c = run_baryviz("convert --shape genus2:2 -o " + quote(mesh));
        REQUIRE(c.status == 0);
        const Run info = run_baryviz("info " + quote(mesh));
        REQUIRE(info.status == 0);
        CHECK(word_after(info.output, "genus: ") == "2");
        CHECK(word_after(info.output, "duplicate positions: ") == "0");
        const Run again = run_baryviz("curvature " + quote(mesh) + " --quantity mean --method cotan -o " +
                                      quote(dir.file("again.csv")));
        REQUIRE(again.status == 0);
        // Every format reads back the shortest decimal convert wrote to the very same double.
        CHECK(read_lines(dir.file("again.csv")) == expected);
    }
    // --flip: the signed volume changes sign.
    REQUIRE(run_baryviz("convert --shape icosphere:1 --flip -o " + quote(dir.file("flipped.ply"))).status == 0);
    const Run flipped = run_baryviz("info " + quote(dir.file("flipped.ply")));
    CHECK(contains(value_after(flipped.output, "signed volume: "), "normals point inwards"));
}

TEST_CASE("bad input to info, curvature and convert: exit 2, one line, no file left behind") {
    ScratchDir dir("geometry-cli");
    write_file(dir.file("bad.obj"), "v 0 0 0\nv 1 0 0\nv 0 1\nf 1 2 3\n");  // malformed vertex line
    write_file(dir.file("range.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");  // index out of range
    write_file(dir.file("ok.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    const std::vector<std::string> inputs = {"bad.obj", "range.off", "ok.off"};
    const std::string out = quote(dir.file("out.csv"));
    const std::vector<std::string> cases = {
        "info " + quote(dir.file("missing.obj")),
        "info " + quote(dir.file("bad.obj")),
        "info --shape genus2:0",
        "curvature " + quote(dir.file("missing.ply")) + " -o " + out,
        "curvature " + quote(dir.file("bad.obj")) + " -o " + out,
        "curvature " + quote(dir.file("range.off")) + " -o " + out,
        "curvature --shape icosphere:2 --quantity torsion -o " + out,
        "curvature --shape icosphere:2 --per face -o " + out,
        "curvature --shape icosphere:2 --area hexagonal -o " + out,
        "curvature --shape icosphere:2 --quantity k1 --integrated -o " + out,
        "curvature --shape icosphere:2 --per edge --quantity gaussian -o " + out,
        "curvature " + quote(dir.file("ok.off")) + " --shape cube -o " + out,
        "curvature --shape icosphere:2 -o " + quote(dir.file("no/such/dir/out.csv")),
        "convert --shape cube -o " + quote(dir.file("cube.stl")),
        "convert " + quote(dir.file("bad.obj")) + " -o " + quote(dir.file("x.ply")),
        "convert --shape cube -o " + quote(dir.file("no/such/dir/x.ply")),
    };
    for (const auto& c : cases) {
        CAPTURE(c);
        const Run r = run_baryviz(c);
        CHECK(r.status == 2);
        CHECK(line_count(r.output) == 1);
        CHECK(contains(r.output, "baryviz: error: "));
        CHECK(leftovers(dir, inputs).empty());
    }
    // The messages name the culprit: file and line, the bad quantity, the unwritable path.
    CHECK(contains(run_baryviz("info " + quote(dir.file("bad.obj"))).output, "bad.obj:3"));
    CHECK(contains(run_baryviz("curvature --shape icosphere --quantity torsion").output, "torsion"));
    CHECK(contains(run_baryviz("curvature --shape icosphere -o " + quote(dir.file("no/such/dir/out.csv"))).output,
                   "no/such/dir/out.csv"));
}
