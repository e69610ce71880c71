#include "baryviz/geometry/curvature.hpp"

#include "baryviz/geometry/gaussian_curvature.hpp"
#include "baryviz/geometry/vertex_normals.hpp"
#include "baryviz/util/error.hpp"

#include <algorithm>
#include <cmath>

namespace baryviz {

MeanCurvatureMethod parse_mean_curvature_method(const std::string& name) {
    if (name == "edge") return MeanCurvatureMethod::edge;
    if (name == "cotan") return MeanCurvatureMethod::cotan;
    throw InputError("unknown mean curvature method '" + name + "' (expected edge or cotan)");
}

const char* to_string(MeanCurvatureMethod method) {
    return method == MeanCurvatureMethod::edge ? "edge" : "cotan";
}

void principal_curvatures(double mean, double gaussian, double& k1, double& k2) {
    const double root = std::sqrt(std::max(mean * mean - gaussian, 0.0));
    k1 = mean + root;
    k2 = mean - root;
}

Curvature compute_curvature(const Mesh& mesh, const MeshTopology& topology, const CurvatureOptions& options) {
    Curvature c;
    c.options = options;
    const int threads = options.threads;
    c.faces = compute_face_geometry(mesh, threads);
    c.corner_area = compute_corner_areas(mesh, c.faces, options.area, threads);
    c.vertex_area = gather_corner_values(mesh, topology, c.corner_area, threads);
    c.edges = compute_edge_curvature(mesh, topology, c.faces, threads);
    c.vertex_normal = compute_vertex_normals(mesh, topology, c.faces, NormalWeighting::angle, threads);
    c.gaussian_integrated = compute_angle_defect(mesh, topology, c.faces, threads);
    if (options.mean_method == MeanCurvatureMethod::edge) {
        c.mean_integrated = integrated_mean_curvature_from_edges(topology, c.edges, threads);
    } else {
        c.mean_integrated = integrated_mean_curvature_cotan(
            compute_mean_curvature_normal(mesh, topology, c.faces, threads), c.vertex_normal);
    }

    const std::size_t nv = mesh.positions.size();
    c.vertex_boundary = topology.vertex_is_boundary;
    c.vertex_valid.assign(nv, 1);
    for (std::size_t v = 0; v < nv; ++v) {
        if (topology.vertex_is_isolated[v] || topology.vertex_is_nonmanifold[v] || !(c.vertex_area[v] > 0.0)) {
            c.vertex_valid[v] = 0;
        }
    }
    for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
        if (c.faces.degenerate[f]) for (auto v : mesh.triangles[f]) c.vertex_valid[v] = 0;
    }
    for (std::size_t e = 0; e < topology.edges.size(); ++e) {
        if (topology.edge_is_inconsistent[e] || topology.edge_is_nonmanifold[e]) {
            c.vertex_valid[topology.edges[e][0]] = c.vertex_valid[topology.edges[e][1]] = 0;
        }
    }

    c.gaussian.assign(nv, 0.0);
    c.mean.assign(nv, 0.0);
    c.k1.assign(nv, 0.0);
    c.k2.assign(nv, 0.0);
    for (std::size_t v = 0; v < nv; ++v) {
        c.total_gaussian += c.gaussian_integrated[v];
        c.total_mean += c.mean_integrated[v];
        if (!c.vertex_valid[v]) {
            ++c.invalid_vertex_count;
            continue;
        }
        const double K = c.gaussian_integrated[v] / c.vertex_area[v];
        const double H = c.mean_integrated[v] / c.vertex_area[v];
        if (!std::isfinite(K) || !std::isfinite(H)) {  // an area so small the quotient overflows
            c.vertex_valid[v] = 0;
            ++c.invalid_vertex_count;
            continue;
        }
        c.gaussian[v] = K;
        c.mean[v] = H;
        principal_curvatures(H, K, c.k1[v], c.k2[v]);
    }
    return c;
}

}  // namespace baryviz
