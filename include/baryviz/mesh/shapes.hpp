#pragma once
// Built-in shapes: deterministic meshes for tests, the gallery, benchmarks and users without a
// mesh file. Every shape winds counter-clockwise seen from outside (normals point outwards; for
// the open patches "outside" is +z for the saddle and away from the axis for the cylinder), and
// every generator is pure: the same parameters give bit-identical meshes on every run.
//
// Named shapes (make_shape parses "NAME[:p1,p2,...]"; parameters are optional from the right):
//   icosphere[:level]                 unit sphere, subdivided icosahedron: 20·4^level faces
//   uvsphere[:stacks,slices]          unit sphere, latitude/longitude grid with one vertex per pole
//   torus[:R,r,U,V]                   ring torus, major radius R, minor radius r < R, U×V grid
//   genus2[:k]                        closed genus-2 surface: two tori blended smoothly (implicit,
//                                     polygonized at k grid cells per tube radius, projected)
//   cylinder[:r,h,segments,rings]     open tube of radius r and height h around the z axis
//   saddle[:n,c]                      open patch z = c(x² − y²)/2 over [−1,1]², n×n quads
//   bumpy-sphere[:level,amplitude]    icosphere displaced radially: bumps with K > 0 and K < 0
//   cube[:n]                          the cube [−1,1]³ with n×n quads per side
//   fan                               flat fan of 5 triangles around a centre vertex, acute and
//                                     obtuse ones (the averaging regions of thesis §3.3.1)
// Which parameters there are, their defaults and ranges: shape_catalog().
//
// Texture coordinates (Mesh::corner_uvs, for mode texture): the parameter-grid shapes have them,
// the grid's (i / U, j / V) on every corner so that the grid covers [0, 1]² once -- torus (u
// around the axis, v around the tube), cylinder (u around, v up), saddle (x, y from −1 to 1 as u,
// v from 0 to 1), uvsphere ((φ / 2π, 1 − θ / π): v = 1 at the north pole, a pole corner at its
// triangle's middle u). A periodic direction's seam keeps both ends: the last column's corners
// have u = 1, the first column's u = 0. The other shapes (icosphere, genus2, bumpy-sphere, cube,
// fan) have no natural parameterization: make_shape gives them add_box_uvs's box projection
// (exact per side for the cube, the plane's own x, y for the fan).
//
// Limits (ShapeLimits): a spec is a few bytes, so what it may cost is capped before anything is
// built -- at most max_triangles triangles (default 2^22 = 4,194,304: torus:1,0.4,2048,1024 has
// exactly that many and takes 1.5 GB and 14 s to render with curvature; measured with
// /usr/bin/time, 2 cores). Parameters inside their ranges can ask for far more (torus U = V =
// 4096: 33.5M triangles, ~12 GB; cube:1024: 12.6M, 4.3 GB); make_shape refuses them with an
// InputError naming the limit, which ShapeLimits (or the CLI's --max-triangles) raises.
#include "baryviz/mesh/mesh.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace baryviz {

struct ShapeParameter {
    std::string name;
    double default_value;
    double min_value, max_value;  // inclusive
    bool integer;
    std::string help;
};

struct ShapeInfo {
    std::string name;
    std::string description;
    bool closed;  // no boundary
    std::vector<ShapeParameter> parameters;
    std::string synopsis() const;  // "torus[:R,r,U,V]"
};

// Every named shape, in the order `baryviz shapes` lists them.
const std::vector<ShapeInfo>& shape_catalog();

struct ShapeLimits {
    std::uint64_t max_triangles = std::uint64_t{1} << 22;
};

// Parses "NAME[:p1,p2,...]" and builds the shape. Throws InputError naming the spec for an
// unknown name, a malformed or out-of-range parameter, too many parameters, or more triangles
// than `limits` allow (checked before anything is allocated). `threads` is for the shapes whose
// construction runs parallel loops (genus2); 0 = as many as OpenMP offers. The mesh does not
// depend on it.
Mesh make_shape(const std::string& spec, int threads = 0, const ShapeLimits& limits = {});

// The triangles make_shape(spec) would build, without building them: exact for every shape but
// genus2, for which it is an upper bound (2000·k²). Throws as make_shape does for a bad spec.
std::uint64_t shape_triangle_count(const std::string& spec);

// The generators behind the names (same defaults, no range checks beyond what geometry needs).
Mesh make_icosphere(int level);
Mesh make_uv_sphere(int stacks, int slices);
Mesh make_torus(double major_radius, double minor_radius, int major_segments, int minor_segments);
Mesh make_genus2(int k, int threads = 0);
Mesh make_cylinder(double radius, double height, int segments, int rings);
Mesh make_saddle(int n, double c);
Mesh make_bumpy_sphere(int level, double amplitude);
Mesh make_cube(int n);
Mesh make_fan();

// Box projection: per triangle, the axis k its normal is nearest to (the largest |n_k| of the
// cross product of its edges, ties to x then y), and every corner's UV = its two other
// coordinates (k+1, k+2 mod 3) minus the bounding box's minimum, divided by the box's largest
// side: the mesh's box maps into [0, 1]² per side, squares stay square. Replaces corner_uvs.
void add_box_uvs(Mesh& mesh);

// The radial displacement of bumpy-sphere: radius(p) = 1 + amplitude · bumpy_sphere_bump(p) for
// a unit vector p (exposed for tests that compare against the smooth surface).
double bumpy_sphere_bump(double x, double y, double z);

}  // namespace baryviz
