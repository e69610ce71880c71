#include "baryviz/vis/mesh_geometry.hpp"

namespace baryviz::vis {

MeshGeometry build_mesh_geometry(const Mesh& mesh, int threads) {
    validate_mesh(mesh);
    MeshGeometry g;
    g.mesh = &mesh;
    g.topology = build_topology(mesh, threads);
    CurvatureOptions options;  // the defaults: mixed areas, edge-based mean curvature
    options.threads = threads;
    g.curvature = compute_curvature(mesh, g.topology, options);
    g.bounds = bounding_sphere(mesh);
    return g;
}

}  // namespace baryviz::vis
