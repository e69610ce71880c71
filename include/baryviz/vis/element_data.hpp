#pragma once
// Data that lives on the elements of a triangle mesh, the five kinds Polyscope offers and the
// thesis's abstract asks for (data "given at the edges or triangles" shown where it lives).
//
// Numbering (stable: data files and shaders index by it):
//   vertex    v            the mesh's vertex index
//   edge      e            MeshTopology's edge index (mesh/topology.hpp: undirected, sorted by
//                          (min, max)); face_edges[f][i] is the edge opposite corner i of face f
//   halfedge  3·f + i      face f's own side opposite its corner i, i.e. the directed edge
//                          triangles[f][(i+1)%3] -> triangles[f][(i+2)%3]; an interior edge has
//                          two halfedges, one per face, that may carry different values
//   corner    3·f + i      corner i of face f (the thesis's "wedge", listing 3)
//   face      f            the mesh's triangle index
// A value that is NaN means "no data" and is drawn in vis::no_data_color (colormap.hpp).
#include "baryviz/mesh/topology.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace baryviz::vis {

enum class Element : unsigned char { vertex, edge, halfedge, corner, face };

// "vertex", "edge", "halfedge", "corner", "face".
std::string_view to_string(Element element);

// How many elements of that kind the mesh has.
std::size_t element_count(const MeshTopology& topology, Element element);

struct ElementData {
    Element element = Element::vertex;
    std::vector<float> values;  // one per element, in the numbering above; NaN = no data
    std::string name;           // what the values are ("gaussian", a file name), for captions
    // The size of a value that matters, when known (0 otherwise): e.g. 1/R² for Gaussian
    // curvature on a mesh of bounding radius R. Values all below 1e-6 of it are rounding noise
    // around zero (a cylinder's Gaussian curvature, a plane's dihedral angles), and the automatic
    // display range then shows them as zero instead of stretching the noise over the whole map.
    double magnitude = 0.0;
};

// Throws InputError naming `data.name` when the value count is not element_count(...).
void check_element_count(const ElementData& data, const MeshTopology& topology);

}  // namespace baryviz::vis
