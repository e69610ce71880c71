// Vertex areas: every branch of thesis Listing 6 (Meyer et al.'s A_Mixed), against regions
// computed independently from circumcentres and edge midpoints.
#include <doctest/doctest.h>

#include "baryviz/geometry/curvature.hpp"
#include "baryviz/geometry/vertex_areas.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "mesh/shared_meshes.hpp"
#include "baryviz/mesh/load.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

using namespace baryviz;

namespace {

Mesh triangle(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    Mesh m;
    m.positions = {a, b, c};
    m.triangles = {{0, 1, 2}};
    return m;
}

double area_of(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) { return 0.5 * glm::length(glm::cross(b - a, c - a)); }

// The circumcentre of a planar triangle in the z = 0 plane (perpendicular bisectors).
glm::dvec3 circumcentre(glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
    const double d = 2.0 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
    const double a2 = a.x * a.x + a.y * a.y, b2 = b.x * b.x + b.y * b.y, c2 = c.x * c.x + c.y * c.y;
    return {(a2 * (b.y - c.y) + b2 * (c.y - a.y) + c2 * (a.y - b.y)) / d,
            (a2 * (c.x - b.x) + b2 * (a.x - c.x) + c2 * (b.x - a.x)) / d, 0.0};
}

// Vertex p's Voronoi region inside the triangle: the quadrilateral p, mid(p,q), O, mid(p,r),
// with signed areas (so it goes negative when O lies outside, as the cotangent formula does).
double voronoi_region(glm::dvec3 p, glm::dvec3 q, glm::dvec3 r) {
    const glm::dvec3 o = circumcentre(p, q, r), mq = 0.5 * (p + q), mr = 0.5 * (p + r);
    auto signed_area = [](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
        return 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
    };
    return signed_area(p, mq, o) + signed_area(p, o, mr);
}

std::array<double, 3> parts(const Mesh& m, VertexAreaType type) {
    const auto faces = compute_face_geometry(m);
    return compute_corner_areas(m, faces, type)[0];
}

}  // namespace

TEST_CASE("Listing 6, non-obtuse triangle: the Voronoi region of each corner") {
    const glm::dvec3 a{0, 0, 0}, b{4, 0, 0}, c{1.5, 3, 0};  // all angles < 90°
    const Mesh m = triangle(a, b, c);
    const auto mixed = parts(m, VertexAreaType::mixed);
    const auto voronoi = parts(m, VertexAreaType::voronoi);
    const glm::dvec3 p[3] = {a, b, c};
    for (int i = 0; i < 3; ++i) {
        const double expected = voronoi_region(p[i], p[(i + 1) % 3], p[(i + 2) % 3]);
        CHECK(mixed[i] == doctest::Approx(expected).epsilon(1e-12));
        CHECK(voronoi[i] == mixed[i]);
        CHECK(expected > 0.0);
    }
    CHECK(mixed[0] + mixed[1] + mixed[2] == doctest::Approx(area_of(a, b, c)).epsilon(1e-14));
}

TEST_CASE("Listing 6, right triangle: Voronoi safe, the circumcentre on the hypotenuse") {
    const glm::dvec3 a{0, 0, 0}, b{3, 0, 0}, c{0, 2, 0};  // right angle at a
    const auto mixed = parts(triangle(a, b, c), VertexAreaType::mixed);
    const double A = area_of(a, b, c);
    // The hypotenuse midpoint splits the triangle into halves: A/2 to the right-angle corner,
    // A/4 to each other corner.
    CHECK(mixed[0] == doctest::Approx(A / 2).epsilon(1e-12));
    CHECK(mixed[1] == doctest::Approx(A / 4).epsilon(1e-12));
    CHECK(mixed[2] == doctest::Approx(A / 4).epsilon(1e-12));
}

TEST_CASE("Listing 6, obtuse triangle: A/2 at the obtuse corner, A/4 at the others") {
    const glm::dvec3 a{0, 0, 0}, b{4, 0, 0}, c{1, 0.5, 0};  // obtuse at c
    for (int rotation = 0; rotation < 3; ++rotation) {
        // The obtuse corner at each position in turn (branches "x is obtuse" and "else").
        glm::dvec3 p[3] = {a, b, c};
        std::rotate(p, p + rotation, p + 3);
        const Mesh m = triangle(p[0], p[1], p[2]);
        const int obtuse = (2 - rotation + 3) % 3;
        CHECK(m.positions[obtuse] == c);
        const auto mixed = parts(m, VertexAreaType::mixed);
        const auto voronoi = parts(m, VertexAreaType::voronoi);
        const double A = area_of(a, b, c);
        for (int i = 0; i < 3; ++i) {
            CHECK(mixed[i] == doctest::Approx(i == obtuse ? A / 2 : A / 4).epsilon(1e-12));
            // The raw cotangent formula is the signed circumcentre region (negative outside).
            const double region = voronoi_region(m.positions[i], m.positions[(i + 1) % 3], m.positions[(i + 2) % 3]);
            CHECK(voronoi[i] == doctest::Approx(region).epsilon(1e-9));
        }
        // The circumcentre lies outside: some Voronoi part is negative, the obtuse one exceeds A.
        CHECK(*std::min_element(voronoi.begin(), voronoi.end()) < 0.0);
        CHECK(voronoi[obtuse] > A);
        CHECK(voronoi[0] + voronoi[1] + voronoi[2] == doctest::Approx(A).epsilon(1e-12));
    }
}

TEST_CASE("barycentric: a third of each face") {
    const auto bary = parts(triangle({0, 0, 0}, {4, 0, 0}, {1, 0.5, 0}), VertexAreaType::barycentric);
    for (double x : bary) CHECK(x == doctest::Approx(1.0 / 3.0));
}

TEST_CASE("mixed areas sum to the surface area, obtuse triangles included") {
    // Jitter an icosphere so that many triangles become obtuse, and check the sum on every shape.
    Mesh jittered = make_icosphere(3);
    auto hash = [](double x) {
        const double s = std::sin(x) * 43758.5453;
        return s - std::floor(s) - 0.5;  // a fixed pseudo-random number in [−0.5, 0.5)
    };
    for (std::size_t v = 0; v < jittered.positions.size(); ++v) {
        const double i = static_cast<double>(v);
        jittered.positions[v] += 0.12 * glm::dvec3(hash(12.9898 * i), hash(78.233 * i + 1.0), hash(37.719 * i + 2.0));
    }
    std::vector<Mesh> meshes = {jittered, make_shape("genus2"), make_shape("bumpy-sphere"), make_shape("cube:3"),
                                make_shape("saddle"), make_shape("uvsphere")};
    for (const auto& m : meshes) {
        CAPTURE(m.source);
        const auto t = build_topology(m);
        const auto faces = compute_face_geometry(m);
        int obtuse = 0;
        for (const auto& cot : faces.corner_cot) obtuse += (cot[0] < 0 || cot[1] < 0 || cot[2] < 0);
        const auto areas = compute_vertex_areas(m, t, faces, VertexAreaType::mixed);
        double sum = 0.0;
        for (double a : areas) {
            sum += a;
            CHECK(a > 0.0);
        }
        CHECK(std::abs(sum - faces.total_area) <= 1e-12 * faces.total_area);
        if (&m == &meshes[0]) CHECK(obtuse > 50);
        const auto bary = compute_vertex_areas(m, t, faces, VertexAreaType::barycentric);
        double bsum = 0.0;
        for (double a : bary) bsum += a;
        CHECK(std::abs(bsum - faces.total_area) <= 1e-12 * faces.total_area);
    }
}

TEST_CASE("mixed areas of the shared scans match the README (where present)") {
    const auto dir = shared_meshes::directory();
    if (!std::filesystem::exists(dir / "README.md")) {
        MESSAGE("skipping: " << dir.string() << " is absent");
        return;
    }
    const auto table = shared_meshes::read_table();
    const char* min_median = "min / median mixed (Voronoi) area per vertex";
    const char* tiny = "vertices with A_mixed ≤ 1.19e−7 (MeshLab writes 0 there)";
    REQUIRE(table.count(min_median) == 1);
    REQUIRE(table.count(tiny) == 1);
    for (const auto& entry : table.at(min_median)) {
        const std::string name = entry.first;  // copies: Clang 14 cannot capture structured bindings
        const auto& cell = entry.second;
        const auto path = dir / (name + ".obj");
        if (!std::filesystem::exists(path)) continue;
        CAPTURE(name);
        const Mesh m = load_mesh(path.string());
        const auto t = build_topology(m);
        const auto faces = compute_face_geometry(m);
        const auto areas = compute_vertex_areas(m, t, faces, VertexAreaType::mixed);
        std::vector<double> referenced;
        std::size_t small = 0;
        for (std::size_t v = 0; v < areas.size(); ++v) {
            if (t.vertex_is_isolated[v]) continue;
            referenced.push_back(areas[v]);
            small += areas[v] <= 1.19e-7;
        }
        std::sort(referenced.begin(), referenced.end());
        const auto expected = shared_meshes::numbers(cell);
        REQUIRE(expected.size() == 2);
        // The README gives two or three significant digits.
        CHECK(referenced.front() == doctest::Approx(expected[0]).epsilon(0.02));
        CHECK(referenced[referenced.size() / 2] == doctest::Approx(expected[1]).epsilon(0.04));
        CHECK(small == shared_meshes::numbers(table.at(tiny).at(name)).at(0));
    }
}
