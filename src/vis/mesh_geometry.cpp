#include "baryviz/vis/mesh_geometry.hpp"

namespace baryviz::vis {

MeshGeometry build_mesh_geometry(const Mesh& mesh) {
    validate_mesh(mesh);
    MeshGeometry g;
    g.mesh = &mesh;
    g.topology = build_topology(mesh);
    g.curvature = compute_curvature(mesh, g.topology);
    g.bounds = bounding_sphere(mesh);
    return g;
}

}  // namespace baryviz::vis
