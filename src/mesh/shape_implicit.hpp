#pragma once
// Turning an implicit surface f(p) = 0 into a triangle mesh, deterministically (private to
// src/mesh/; used by the genus2 shape).
//
//  1. polygonize_marching_tetrahedra: samples f on a regular grid and extracts the zero set of its
//     piecewise-linear interpolant over the Kuhn (Freudenthal) subdivision of every cube into six
//     tetrahedra sharing the cube's main diagonal (Doi & Koide, "An efficient method of
//     triangulating equi-valued surfaces by using tetrahedral cells", IEICE 1991; the subdivision
//     is conforming across cubes, so the result is watertight). With f ≥ 0 counted as outside,
//     0 is never a sample value of the "inside" test, so the zero set is a closed 2-manifold
//     wherever the grid lies inside the domain. One mesh vertex per grid edge that changes sign,
//     shared through the edge's two grid indices (integers, never coordinates). Every triangle is
//     oriented so that its normal points to the side where f > 0 (outwards for f < 0 inside),
//     decided exactly in integer arithmetic on the edge midpoints.
//  2. project_onto_surface: a few Newton steps p ← p − f(p) ∇f / |∇f|² per vertex.
//  3. relax_on_surface: tangential Laplacian smoothing (each vertex moves towards the average of
//     its neighbours within its tangent plane, then is projected back), which evens out the thin
//     triangles marching tetrahedra leaves near grid points; connectivity, hence topology, stays.
//  4. flip_towards_valence_six: edge flips that regularize the connectivity (topology stays).
// Determinism: extraction and flips run sequentially in a fixed order (hash tables are only looked
// up, never iterated); relaxation is a Jacobi update, parallel over vertices, each writing only its
// own position. The result is bit-identical on every run and for every thread count.
#include "baryviz/mesh/mesh.hpp"

#include <array>

#include <glm/vec3.hpp>

namespace baryviz::implicit_surface {

// f(p) and its gradient; f < 0 inside, f > 0 outside.
struct FieldValue {
    double value;
    glm::dvec3 gradient;
};
using Field = FieldValue (*)(const glm::dvec3& p);

struct Grid {
    glm::dvec3 origin;          // grid point (0, 0, 0)
    double spacing;             // cube side
    std::array<int, 3> cells;   // cubes along x, y, z
};

Mesh polygonize_marching_tetrahedra(Field field, const Grid& grid);

void project_onto_surface(Mesh& mesh, Field field, int newton_steps);

// `threads`: for meshes of more than 50000 vertices (0 = as many as OpenMP offers).
void relax_on_surface(Mesh& mesh, Field field, int iterations, int newton_steps, int threads = 0);

// Flips every interior edge whose flip brings the four vertices involved closer to valence 6 (the
// sum of (valence − 6)² decreases; Botsch & Kobbelt, "A remeshing approach to multiresolution
// modeling", SGP 2004, §3), sweeping the edges in index order until a sweep flips nothing or
// max_sweeps have run. A flip that would duplicate an edge or turn a face over is skipped. Angle
// defects on irregular meshes are noisy (Borrelli, Cazals & Morvan 2003); valence-6 vertices with
// evened-out neighbours (relax_on_surface) are what makes them converge. Returns the flip count.
int flip_towards_valence_six(Mesh& mesh, int max_sweeps);

}  // namespace baryviz::implicit_surface
