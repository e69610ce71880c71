#pragma once
// The triangle mesh every part of baryviz works on.
//
// A Mesh is an indexed triangle list. Vertices are *positions*: a file that splits a vertex at a
// normal or texture seam (OBJ does) still gives one position index per geometric point, so
// topology and curvature never see those seams as boundaries. Per-corner attributes (the normals
// and texture coordinates a file carried) live beside the triangles, three per triangle, in the
// same order: corner c of triangle t is element 3*t + c.
//
// Orientation convention: triangles wind counter-clockwise seen from the side their normal points
// to (OpenGL's default front face), so for a closed mesh with outward normals the signed volume is
// positive. The built-in shapes follow it; files are taken as they come (see mesh/topology.hpp for
// how inconsistent orientation is reported).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace baryviz {

using Triangle = std::array<std::uint32_t, 3>;

struct Mesh {
    std::vector<glm::dvec3> positions;   // one per vertex
    std::vector<Triangle> triangles;     // vertex indices, counter-clockwise from the front

    // Optional per-corner data read from a file: empty, or exactly 3 * triangles.size() entries.
    std::vector<glm::dvec3> corner_normals;
    std::vector<glm::dvec2> corner_uvs;

    // Where the mesh came from (a file path or a shape spec), for messages.
    std::string source;

    std::size_t vertex_count() const { return positions.size(); }
    std::size_t triangle_count() const { return triangles.size(); }
};

struct BoundingBox {
    glm::dvec3 min{0.0}, max{0.0};
    bool empty = true;  // true when the mesh has no vertices
    double diagonal() const;
};

// The axis-aligned box of all positions (referenced or not).
BoundingBox bounding_box(const Mesh& mesh);

// Checks what every consumer relies on and throws InputError (naming mesh.source) otherwise:
// at least one triangle, every index < positions.size(), no triangle that repeats a vertex,
// every coordinate finite, per-corner arrays empty or of size 3 * triangles.size().
// Degenerate (zero-area) and non-manifold geometry is accepted: it is reported elsewhere.
void validate_mesh(const Mesh& mesh);

// Signed volume enclosed by the triangles (divergence theorem, sum of det(a, b, c) / 6 in
// triangle order). Positive for a closed mesh whose normals point outwards.
double signed_volume(const Mesh& mesh);

// Reverses the winding of every triangle (and permutes the per-corner data to match), which
// flips every face normal. Use it on meshes that wind clockwise seen from outside.
void flip_orientation(Mesh& mesh);

}  // namespace baryviz
