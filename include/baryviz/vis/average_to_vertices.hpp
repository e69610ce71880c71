#pragma once
// The classic route the thesis's abstract argues against: aggregate edge, halfedge, corner or
// face data to the vertices, then interpolate (`--mode interpolate --average-to-vertices`).
//
// Every vertex gets the plain (unweighted) mean of the values of the elements that touch it:
//   edge      its edges
//   halfedge  the halfedges that start or end at it: two per incident face
//   corner    its corners, one per incident face
//   face      its faces
// NaN values are skipped; a vertex with none left gets NaN (no data). Sums run in increasing
// element order, in double, so the result is the same on every run and thread count. (A
// weighted mean, by edge length or face area, would be as defensible; the plain mean is what
// "averaging the data neighbouring each vertex" says and what libigl's average_onto_vertices does.)
#include "baryviz/mesh/mesh.hpp"
#include "baryviz/mesh/topology.hpp"
#include "baryviz/vis/element_data.hpp"

namespace baryviz::vis {

// Vertex data are returned unchanged. The name becomes "<name> averaged to vertices".
ElementData average_to_vertices(const ElementData& data, const Mesh& mesh, const MeshTopology& topology);

}  // namespace baryviz::vis
