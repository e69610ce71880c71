// The benchmark's scenes (scenes.hpp).
#include "scenes.hpp"

#include "baryviz/mesh/load.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/mesh/topology.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/builtin_data.hpp"

#include <filesystem>

namespace baryviz::bench {

namespace {

std::vector<SceneSpec> make_catalog() {
    std::vector<SceneSpec> c = {
        {"S1", "main", "icosphere:8", "gouraud", 1920, 1080},
        {"S2", "main", "icosphere:2", "phong", 3840, 2160},
        {"S3-vf", "main", "horse", "vertex-flat", 1024, 1024},
        {"S3-cc", "main", "horse", "curvature-constant", 1024, 1024},
        {"S4", "main", "icosphere:8", "vertex-flat", 1920, 1080},
    };
    for (int level = 5; level <= 9; ++level) {
        c.push_back({"tri-L" + std::to_string(level), "triangles", "icosphere:" + std::to_string(level), "gouraud", 1920, 1080});
    }
    for (int side = 256; side <= 4096; side *= 2) {
        c.push_back({"px-" + std::to_string(side), "pixels", "icosphere:2", "phong", side, side});
    }
    return c;
}

// As `baryviz render --outward`: a closed mesh with negative signed volume is turned inside out,
// so that its normals point outwards (the horse's faces are wound clockwise).
void orient_outward(Mesh& mesh) {
    const MeshTopology topology = build_topology(mesh);
    if (topology.is_closed() && topology.inconsistent_edge_count == 0 && signed_volume(mesh) < 0.0) flip_orientation(mesh);
}

}  // namespace

const std::vector<SceneSpec>& scene_catalog() {
    static const std::vector<SceneSpec> catalog = make_catalog();
    return catalog;
}

const SceneSpec& scene_by_id(const std::string& id) {
    for (const SceneSpec& s : scene_catalog()) {
        if (s.id == id) return s;
    }
    throw InputError("unknown benchmark scene '" + id + "'");
}

std::unique_ptr<PreparedScene> prepare_scene(const SceneSpec& spec, const std::string& mesh_dir) {
    auto p = std::make_unique<PreparedScene>();
    p->spec = spec;
    if (spec.mesh == "horse") {
        const std::filesystem::path horse = std::filesystem::path(mesh_dir) / "horse.obj";
        if (std::filesystem::exists(horse)) {
            p->mesh = std::make_unique<Mesh>(load_mesh(horse.string()));
            p->mesh_source = horse.lexically_normal().string();
        } else {
            p->mesh = std::make_unique<Mesh>(make_shape("bumpy-sphere:6"));
            p->mesh_source = "bumpy-sphere:6 (no horse.obj in " + mesh_dir + ")";
        }
    } else {
        // The scaling series goes up to icosphere:9 (5.2M triangles), beyond the default limit
        // for a built-in shape (4M, which guards the CLI against a typo); the bench's own shapes
        // are known, so it allows 16M.
        p->mesh = std::make_unique<Mesh>(make_shape(spec.mesh, 0, ShapeLimits{std::uint64_t{1} << 24}));
        p->mesh_source = spec.mesh;
    }
    orient_outward(*p->mesh);
    p->geometry = std::make_unique<vis::MeshGeometry>(vis::build_mesh_geometry(*p->mesh));
    p->mode = &vis::render_mode_by_name(spec.mode);
    vis::Scene& s = p->scene;
    s.mesh = p->mesh.get();
    s.geometry = p->geometry.get();
    s.width = spec.width;
    s.height = spec.height;
    if (p->mode->data == vis::DataUse::required) s.data = vis::builtin_data(*p->geometry, p->mode->default_data);
    vis::validate_scene(s, *p->mode);
    return p;
}

}  // namespace baryviz::bench
