#include "baryviz/vis/element_data.hpp"

#include "baryviz/util/error.hpp"

namespace baryviz::vis {

std::string_view to_string(Element element) {
    switch (element) {
        case Element::vertex: return "vertex";
        case Element::edge: return "edge";
        case Element::halfedge: return "halfedge";
        case Element::corner: return "corner";
        case Element::face: return "face";
    }
    return "?";
}

std::size_t element_count(const MeshTopology& topology, Element element) {
    switch (element) {
        case Element::vertex: return topology.vertex_count;
        case Element::edge: return topology.edges.size();
        case Element::halfedge:
        case Element::corner: return 3 * topology.face_count;
        case Element::face: return topology.face_count;
    }
    return 0;
}

void check_element_count(const ElementData& data, const MeshTopology& topology) {
    const std::size_t expected = element_count(topology, data.element);
    if (data.values.size() == expected) return;
    const std::string kind(to_string(data.element));
    throw InputError(data.name + ": " + std::to_string(data.values.size()) + " " + kind + " values, but the mesh has " +
                     std::to_string(expected) + " " + (kind == "vertex" ? std::string("vertices") : kind + "s"));
}

}  // namespace baryviz::vis
