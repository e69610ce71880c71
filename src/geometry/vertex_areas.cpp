// Vertex areas (thesis §3.3.1 and Listing 6; Meyer et al. 2003, §3.3, Fig. 4 "A_Mixed").
#include "baryviz/geometry/vertex_areas.hpp"

#include "baryviz/geometry/corner.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/util/parallel_for.hpp"

#include <glm/geometric.hpp>

namespace baryviz {

VertexAreaType parse_vertex_area_type(const std::string& name) {
    if (name == "barycentric") return VertexAreaType::barycentric;
    if (name == "voronoi") return VertexAreaType::voronoi;
    if (name == "mixed") return VertexAreaType::mixed;
    throw InputError("unknown vertex area '" + name + "' (expected mixed, voronoi or barycentric)");
}

const char* to_string(VertexAreaType type) {
    switch (type) {
        case VertexAreaType::barycentric: return "barycentric";
        case VertexAreaType::voronoi: return "voronoi";
        case VertexAreaType::mixed: return "mixed";
    }
    return "?";
}

std::vector<std::array<double, 3>> compute_corner_areas(const Mesh& mesh, const FaceGeometry& faces,
                                                        VertexAreaType type, int threads) {
    const std::size_t nf = mesh.triangles.size();
    std::vector<std::array<double, 3>> parts(nf, {0.0, 0.0, 0.0});
    parallel_for(threads, static_cast<long long>(nf), [&](long long fs) {
        const auto f = static_cast<std::size_t>(fs);
        if (faces.degenerate[f]) return;
        const double A = faces.area[f];
        if (type == VertexAreaType::barycentric) {
            parts[f] = {A / 3.0, A / 3.0, A / 3.0};
            return;
        }
        const auto& t = mesh.triangles[f];
        const auto& cot = faces.corner_cot[f];
        // Squared length of the edge opposite corner i.
        double len2[3];
        for (int i = 0; i < 3; ++i) {
            const glm::dvec3 e = mesh.positions[t[(i + 2) % 3]] - mesh.positions[t[(i + 1) % 3]];
            len2[i] = glm::dot(e, e);
        }
        // Thesis §3.3.1: for P = corner i, Q = i+1, R = i+2:
        // A_Voronoi(P) = (|PR|² cot∠Q + |PQ|² cot∠R) / 8, |PR| opposite Q, |PQ| opposite R.
        std::array<double, 3> voronoi;
        for (int i = 0; i < 3; ++i) {
            const int q = (i + 1) % 3, r = (i + 2) % 3;
            voronoi[i] = (len2[q] * cot[q] + len2[r] * cot[r]) / 8.0;
        }
        if (type == VertexAreaType::voronoi) {
            parts[f] = voronoi;
            return;
        }
        // Listing 6. An angle is obtuse when its cotangent is negative (cot = u·v / |u×v|).
        int obtuse = -1;
        for (int i = 0; i < 3; ++i) {
            if (cot[i] < 0.0) obtuse = i;
        }
        if (obtuse < 0) {
            parts[f] = voronoi;  // non-obtuse: Voronoi safe
        } else {
            for (int i = 0; i < 3; ++i) parts[f][i] = (i == obtuse) ? A / 2.0 : A / 4.0;
        }
    });
    return parts;
}

std::vector<double> gather_corner_values(const Mesh& mesh, const MeshTopology& topology,
                                         const std::vector<std::array<double, 3>>& corner_values, int threads) {
    std::vector<double> sum(mesh.positions.size(), 0.0);
    parallel_for(threads, static_cast<long long>(sum.size()), [&](long long vs) {
        const auto v = static_cast<std::uint32_t>(vs);
        double s = 0.0;
        for (auto f : topology.faces_of_vertex(v)) s += corner_values[f][corner_of(mesh.triangles[f], v)];
        sum[v] = s;
    });
    return sum;
}

std::vector<double> compute_vertex_areas(const Mesh& mesh, const MeshTopology& topology, const FaceGeometry& faces,
                                         VertexAreaType type, int threads) {
    return gather_corner_values(mesh, topology, compute_corner_areas(mesh, faces, type, threads), threads);
}

}  // namespace baryviz
