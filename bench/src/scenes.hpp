#pragma once
// The benchmark's scenes (bench/RESULTS-performance.md): what each one draws, at which size, in which mode.
//
//   S1        icosphere level 8 (1 310 720 triangles), 1920×1080, gouraud   many small triangles
//   S2        icosphere level 2 (320 triangles), 3840×2160, phong           fill-bound
//   S3-vf     horse (96 966 triangles; bumpy-sphere level 6 when ../shared/meshes has no horse),
//             1024×1024, vertex-flat                                          the thesis's case
//   S3-cc     the same mesh, curvature-constant (Gaussian curvature)
//   S4        S1's mesh, vertex-flat (geometry stage on every triangle)
//   tri-L5 .. tri-L9   icosphere level 5..9 (20 480 .. 5 242 880 triangles), 1920×1080, gouraud
//   px-256 .. px-4096  icosphere level 2, N×N, phong
#include "baryviz/mesh/mesh.hpp"
#include "baryviz/vis/mesh_geometry.hpp"
#include "baryviz/vis/scene.hpp"

#include <memory>
#include <string>
#include <vector>

namespace baryviz::bench {

struct SceneSpec {
    std::string id;
    std::string group;     // "main", "triangles" or "pixels"
    std::string mesh;      // a shape spec (make_shape) or "horse"
    std::string mode;      // a render mode name
    int width = 0, height = 0;
};

const std::vector<SceneSpec>& scene_catalog();
const SceneSpec& scene_by_id(const std::string& id);  // InputError for an unknown id

// A scene ready to draw: mesh posed and oriented, geometry built, data chosen -- everything a
// user has in memory before asking for a frame.
struct PreparedScene {
    SceneSpec spec;
    std::string mesh_source;  // what was actually loaded ("horse.obj" path or the shape spec)
    std::unique_ptr<Mesh> mesh;
    std::unique_ptr<vis::MeshGeometry> geometry;
    vis::Scene scene;
    const vis::RenderMode* mode = nullptr;
};

// `mesh_dir`: where horse.obj is looked for (the fallback is bumpy-sphere:6, 81 920 triangles).
std::unique_ptr<PreparedScene> prepare_scene(const SceneSpec& spec, const std::string& mesh_dir);

}  // namespace baryviz::bench
