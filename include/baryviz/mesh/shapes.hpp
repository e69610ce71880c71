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
// Which parameters there are, their defaults and ranges: shape_catalog().
#include "baryviz/mesh/mesh.hpp"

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

// Parses "NAME[:p1,p2,...]" and builds the shape. Throws InputError naming the spec for an
// unknown name, a malformed or out-of-range parameter, or too many parameters. `threads` is for
// the shapes whose construction runs parallel loops (genus2); 0 = as many as OpenMP offers. The
// mesh does not depend on it.
Mesh make_shape(const std::string& spec, int threads = 0);

// The generators behind the names (same defaults, no range checks beyond what geometry needs).
Mesh make_icosphere(int level);
Mesh make_uv_sphere(int stacks, int slices);
Mesh make_torus(double major_radius, double minor_radius, int major_segments, int minor_segments);
Mesh make_genus2(int k, int threads = 0);
Mesh make_cylinder(double radius, double height, int segments, int rings);
Mesh make_saddle(int n, double c);
Mesh make_bumpy_sphere(int level, double amplitude);
Mesh make_cube(int n);

// The radial displacement of bumpy-sphere: radius(p) = 1 + amplitude · bumpy_sphere_bump(p) for
// a unit vector p (exposed for tests that compare against the smooth surface).
double bumpy_sphere_bump(double x, double y, double z);

}  // namespace baryviz
