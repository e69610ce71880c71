#include "baryviz/geometry/vertex_normals.hpp"

#include "baryviz/geometry/corner.hpp"

#include <glm/geometric.hpp>

namespace baryviz {

std::vector<glm::dvec3> compute_vertex_normals(const Mesh& mesh, const MeshTopology& topology,
                                               const FaceGeometry& faces, NormalWeighting weighting) {
    const long long nv = static_cast<long long>(mesh.positions.size());
    std::vector<glm::dvec3> normals(mesh.positions.size(), glm::dvec3(0.0));
#ifdef BARYVIZ_HAVE_OPENMP
#pragma omp parallel for schedule(static)
#endif
    for (long long vs = 0; vs < nv; ++vs) {
        const auto v = static_cast<std::uint32_t>(vs);
        glm::dvec3 sum(0.0);
        for (auto f : topology.faces_of_vertex(v)) {
            const double w = weighting == NormalWeighting::angle ? faces.corner_angle[f][corner_of(mesh.triangles[f], v)]
                                                                 : faces.area[f];
            sum += w * faces.normal[f];
        }
        const double length = glm::length(sum);
        if (length > 0.0) normals[v] = sum / length;
    }
    return normals;
}

std::vector<glm::dvec3> compute_vertex_normals(const Mesh& mesh, NormalWeighting weighting) {
    return compute_vertex_normals(mesh, build_topology(mesh), compute_face_geometry(mesh), weighting);
}

}  // namespace baryviz
