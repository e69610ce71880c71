#pragma once
// What the visualization modes derive from a mesh once: topology, per-element geometry and
// curvature (geometry/curvature.hpp). Building it is the expensive part of a render; a caller
// that draws the same mesh many times (the gallery) builds it once and hands it to every Scene.
#include "baryviz/geometry/curvature.hpp"
#include "baryviz/mesh/mesh.hpp"
#include "baryviz/mesh/topology.hpp"
#include "baryviz/vis/camera.hpp"

namespace baryviz::vis {

struct MeshGeometry {
    const Mesh* mesh = nullptr;  // the mesh it was built from (not owned)
    MeshTopology topology;
    Curvature curvature;  // mixed areas, edge-based mean curvature (the thesis's §1.8)
    BoundingSphere bounds;  // what fit_camera frames and the lights are placed around
};

// Validates the mesh (mesh/mesh.hpp's validate_mesh, InputError on failure) and builds the rest,
// on `threads` threads (0 = as many as OpenMP offers; as RenderState::threads, the result does not
// depend on it).
MeshGeometry build_mesh_geometry(const Mesh& mesh, int threads = 0);

}  // namespace baryviz::vis
