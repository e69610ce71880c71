// Preparing a mode's buffers and uniforms from a scene (mode_inputs.hpp).
#include "baryviz/vis/mode_inputs.hpp"

#include "baryviz/util/parallel_for.hpp"

#include <limits>

namespace baryviz::vis {

namespace {

// Every loop below writes each element from its inputs alone, so splitting it among threads
// cannot change a value.
std::vector<glm::vec3> per_face_wedges(const ElementData& d, const Mesh& mesh, const MeshTopology& topology,
                                       int threads) {
    std::vector<glm::vec3> out(mesh.triangles.size());
    parallel_for(threads, static_cast<long long>(out.size()), [&](long long f) {
        for (int i = 0; i < 3; ++i) {
            float v = 0.0f;
            switch (d.element) {
                case Element::vertex: v = d.values[mesh.triangles[f][i]]; break;
                case Element::edge: v = d.values[topology.face_edges[f][i]]; break;
                case Element::halfedge:
                case Element::corner: v = d.values[3 * f + i]; break;
                case Element::face: v = d.values[f]; break;
            }
            out[f][i] = v;
        }
    });
    return out;
}

}  // namespace

ModeInputs prepare_mode_inputs(const Scene& scene, const Camera& camera) {
    const MeshGeometry& g = *scene.geometry;
    const Mesh& mesh = *scene.mesh;
    ModeInputs in;
    in.view_projection = camera.view_projection;

    in.has_data = scene.data.has_value();
    if (in.has_data) in.displayed = displayed_data(scene, g);
    in.coloring = data_coloring(scene, in.displayed);

    const int threads = scene.state.threads;
    const long long nv = static_cast<long long>(mesh.positions.size());
    in.vertices.resize(static_cast<std::size_t>(nv));
    const bool vertex_values = in.has_data && in.displayed.element == Element::vertex;
    parallel_for(threads, nv, [&](long long v) {
        SurfaceVertex& out = in.vertices[v];
        out.position = glm::vec3(mesh.positions[v]);
        out.normal = glm::vec3(g.curvature.vertex_normal[v]);
        out.value = vertex_values ? in.displayed.values[v] : std::numeric_limits<float>::quiet_NaN();
        out.color = 0.5f + 0.5f * out.normal;
    });
    const long long nf = static_cast<long long>(mesh.triangles.size());
    in.indices.resize(static_cast<std::size_t>(3 * nf));
    parallel_for(threads, nf, [&](long long f) {
        for (int i = 0; i < 3; ++i) in.indices[3 * f + i] = mesh.triangles[f][i];
    });
    if (in.has_data && in.displayed.element != Element::vertex) {
        in.per_face = per_face_wedges(in.displayed, mesh, g.topology, threads);
    }

    // The lights are placed around the bounding box's centre, as fit_camera frames it.
    in.phong = make_phong_uniforms(scene.lighting, world_lights(scene.lighting, camera, g.bounds.centre), camera.eye);
    in.overlay.wireframe = scene.wireframe;
    in.overlay.wireframe_width = scene.wireframe_width;
    in.overlay.borders = scene.borders;
    in.overlay.antialias = scene.antialias;
    in.overlay.isolines = scene.isolines;
    in.overlay.range = in.coloring.range;

    in.data.map = in.coloring.map;
    in.data.range = in.coloring.range;
    in.data.lit = scene.lit;
    in.data.phong = in.phong;
    in.data.overlay = in.overlay;
    return in;
}

}  // namespace baryviz::vis
