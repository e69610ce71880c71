#include "baryviz/geometry/vertex_normals.hpp"

#include "baryviz/geometry/corner.hpp"
#include "baryviz/util/parallel_for.hpp"

#include <glm/geometric.hpp>

namespace baryviz {

std::vector<glm::dvec3> compute_vertex_normals(const Mesh& mesh, const MeshTopology& topology,
                                               const FaceGeometry& faces, NormalWeighting weighting, int threads) {
    std::vector<glm::dvec3> normals(mesh.positions.size(), glm::dvec3(0.0));
    parallel_for(threads, static_cast<long long>(normals.size()), [&](long long vs) {
        const auto v = static_cast<std::uint32_t>(vs);
        glm::dvec3 sum(0.0);
        for (auto f : topology.faces_of_vertex(v)) {
            const double w = weighting == NormalWeighting::angle ? faces.corner_angle[f][corner_of(mesh.triangles[f], v)]
                                                                 : faces.area[f];
            sum += w * faces.normal[f];
        }
        const double length = glm::length(sum);
        if (length > 0.0) normals[v] = sum / length;
    });
    return normals;
}

std::vector<glm::dvec3> compute_vertex_normals(const Mesh& mesh, NormalWeighting weighting, int threads) {
    return compute_vertex_normals(mesh, build_topology(mesh, threads), compute_face_geometry(mesh, threads), weighting,
                                  threads);
}

}  // namespace baryviz
