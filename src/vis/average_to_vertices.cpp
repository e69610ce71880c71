// The classic route: element data averaged to the vertices (average_to_vertices.hpp).
#include "baryviz/vis/average_to_vertices.hpp"

#include <limits>
#include <vector>

namespace baryviz::vis {

ElementData average_to_vertices(const ElementData& data, const Mesh& mesh, const MeshTopology& topology) {
    if (data.element == Element::vertex) return data;
    check_element_count(data, topology);
    const std::size_t nv = topology.vertex_count;
    std::vector<double> sum(nv, 0.0);
    std::vector<std::size_t> count(nv, 0);
    auto add = [&](std::uint32_t v, float value) {
        if (value != value) return;  // NaN: no data
        sum[v] += value;
        ++count[v];
    };
    switch (data.element) {
        case Element::edge:
            for (std::size_t e = 0; e < topology.edges.size(); ++e) {
                add(topology.edges[e][0], data.values[e]);
                add(topology.edges[e][1], data.values[e]);
            }
            break;
        case Element::halfedge:
            for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
                for (int i = 0; i < 3; ++i) {  // side i runs from corner i+1 to corner i+2
                    add(mesh.triangles[f][(i + 1) % 3], data.values[3 * f + i]);
                    add(mesh.triangles[f][(i + 2) % 3], data.values[3 * f + i]);
                }
            }
            break;
        case Element::corner:
            for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
                for (int i = 0; i < 3; ++i) add(mesh.triangles[f][i], data.values[3 * f + i]);
            }
            break;
        case Element::face:
            for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
                for (int i = 0; i < 3; ++i) add(mesh.triangles[f][i], data.values[f]);
            }
            break;
        case Element::vertex: break;
    }
    ElementData out;
    out.element = Element::vertex;
    out.name = data.name + " averaged to vertices";
    out.magnitude = data.magnitude;
    out.values.resize(nv);
    for (std::size_t v = 0; v < nv; ++v) {
        out.values[v] = count[v] ? static_cast<float>(sum[v] / static_cast<double>(count[v]))
                                 : std::numeric_limits<float>::quiet_NaN();
    }
    return out;
}

}  // namespace baryviz::vis
