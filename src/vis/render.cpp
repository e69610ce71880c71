// The mode table and the render entry points (scene.hpp).
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/average_to_vertices.hpp"
#include "baryviz/vis/colorbar.hpp"
#include "baryviz/vis/scene.hpp"
#include "baryviz/vis/shaders/debug.hpp"

#include <algorithm>
#include <utility>
#include <cmath>
#include <string>
#include <vector>

namespace baryviz::vis {

namespace {

struct FloatMesh {
    std::vector<glm::vec3> positions;
    std::vector<std::uint32_t> indices;
};

FloatMesh float_mesh(const Mesh& mesh) {
    FloatMesh m;
    m.positions.reserve(mesh.positions.size());
    for (const glm::dvec3& p : mesh.positions) m.positions.emplace_back(p);
    m.indices.reserve(mesh.triangles.size() * 3);
    for (const Triangle& t : mesh.triangles) m.indices.insert(m.indices.end(), t.begin(), t.end());
    return m;
}

template <class FS>
void draw_positions(const Scene& scene, const Camera& camera, Framebuffer& fb, const FS& fs) {
    const FloatMesh m = float_mesh(*scene.mesh);
    draw(fb, scene.state, PositionVertexShader{camera.view_projection}, fs, std::span<const glm::vec3>(m.positions),
         std::span<const std::uint32_t>(m.indices));
}

void draw_barycentric(const Scene& s, const Camera& c, Framebuffer& fb) { draw_positions(s, c, fb, BarycentricFragmentShader{}); }
void draw_primitive_id(const Scene& s, const Camera& c, Framebuffer& fb) { draw_positions(s, c, fb, PrimitiveIdFragmentShader{}); }
void draw_depth(const Scene& s, const Camera& c, Framebuffer& fb) { draw_positions(s, c, fb, DepthFragmentShader{}); }

constexpr unsigned kVertex = element_bit(Element::vertex);
constexpr unsigned kEdge = element_bit(Element::edge);
constexpr unsigned kHalfedge = element_bit(Element::halfedge);
constexpr unsigned kCorner = element_bit(Element::corner);
constexpr unsigned kFace = element_bit(Element::face);

// A row per mode: name, summary, citation, draw function, then what it does with data.
constexpr RenderMode mode(std::string_view name, std::string_view summary, std::string_view citation,
                          void (*draw)(const Scene&, const Camera&, Framebuffer&), DataUse data = DataUse::none,
                          unsigned elements = 0, std::string_view default_data = {}, bool interpolated = false,
                          bool regions = false) {
    return RenderMode{name, summary, citation, draw, data, elements, default_data, interpolated, regions};
}

const RenderMode kModes[] = {
    mode("barycentric", "RGB = perspective-correct barycentric coordinates", "debug mode", draw_barycentric),
    mode("primitive-id", "RGB = triangle index + 1 as a 24-bit number, R the lowest byte", "debug mode", draw_primitive_id),
    mode("depth", "window depth as grey", "debug mode", draw_depth),
    mode("interpolate", "vertex data (or, without data, vertex colours) linearly interpolated",
         "thesis 1.4 (linear interpolation)", modes::draw_interpolate, DataUse::optional, kVertex, "", true),
    mode("flat", "Phong lighting with the face normal at the centroid, one colour per triangle",
         "thesis 1.5 (flat shading)", modes::draw_flat),
    mode("gouraud", "Phong lighting per vertex, colours interpolated", "thesis 1.6 (Gouraud shading)", modes::draw_gouraud),
    mode("phong", "the full Phong model per fragment: emission, ambient, diffuse, specular, two lights",
         "thesis 1.3 (Phong lighting model)", modes::draw_phong),
    mode("max-diagram", "colour of the corner with the largest barycentric coordinate (blue, green, red)",
         "thesis 3.1, listing 1 (max diagram)", modes::draw_max_diagram, DataUse::none, 0, "", false, true),
    mode("vertex-flat", "Phong lighting per vertex, constant over the vertex's max-diagram region",
         "thesis 3.2, listings 2-4 (flat shading per vertex)", modes::draw_vertex_flat, DataUse::none, 0, "", false, true),
    mode("curvature-constant", "vertex (or corner) data constant over max-diagram regions",
         "thesis 3.4, listing 5 (constant Gaussian curvature per vertex)", modes::draw_curvature_constant,
         DataUse::required, kVertex | kCorner, "gaussian", false, true),
    mode("curvature-gouraud", "vertex data interpolated over each triangle", "thesis 3.5 (Gouraud Gaussian curvature)",
         modes::draw_curvature_gouraud, DataUse::required, kVertex, "gaussian", true),
    mode("edge-regions", "edge (or halfedge) data on the region of the edge opposite the smallest barycentric coordinate",
         "edge analogue of thesis 3.1 (max diagram)", modes::draw_edge_regions, DataUse::required,
         kEdge | kHalfedge, "dihedral", false, true),
    mode("edge-linear", "edge data interpolated linearly through the edge midpoints, f = sum f_e (1 - 2 lambda_opposite)",
         "Crouzeix-Raviart 1973 (nonconforming linear element)", modes::draw_edge_linear, DataUse::required,
         kEdge | kHalfedge, "dihedral", true),
    mode("face-flat", "face data constant over each triangle", "thesis abstract, 1.5 (flat shading of face data)",
         modes::draw_face_flat, DataUse::required, kFace, "area", false, true),
};

// The scene with its geometry built when the caller did not provide it.
struct PreparedScene {
    Scene scene;
    std::optional<MeshGeometry> owned;
};
void prepare(PreparedScene& p, const Scene& scene) {
    p.scene = scene;
    if (p.scene.geometry == nullptr) {
        p.owned = build_mesh_geometry(*scene.mesh);
        p.scene.geometry = &*p.owned;
    }
    p.scene.state.viewport = {0, 0, scene.width, scene.height};
}

}  // namespace

Camera scene_camera(const Scene& scene) {
    if (scene.camera_mode == CameraMode::window) return window_camera(scene.width, scene.height);
    // The bounding sphere is part of the prepared geometry: not recomputed every frame.
    if (scene.geometry != nullptr && scene.geometry->mesh == scene.mesh) {
        return fit_camera(scene.geometry->bounds, scene.width, scene.height);
    }
    return fit_camera(*scene.mesh, scene.width, scene.height);
}

std::span<const RenderMode> render_modes() { return kModes; }

const RenderMode& render_mode_by_name(std::string_view name) {
    for (const RenderMode& m : kModes) {
        if (m.name == name) return m;
    }
    std::string names;
    for (const RenderMode& m : kModes) names += (names.empty() ? "" : ", ") + std::string(m.name);
    throw InputError("unknown mode '" + std::string(name) + "' (modes: " + names + ")");
}

Framebuffer render(const Scene& scene, const RenderMode& mode) {
    validate_scene(scene, mode);
    PreparedScene p;
    prepare(p, scene);
    validate_scene(p.scene, mode);  // now with the element counts
    Framebuffer fb(scene.width, scene.height, scene.background, 1.0f, scene.state.threads);
    mode.draw(p.scene, scene_camera(p.scene), fb);
    return fb;
}

ImageRGBA8 render_image(const Scene& scene, const RenderMode& mode) {
    validate_scene(scene, mode);
    PreparedScene p;
    prepare(p, scene);
    Framebuffer fb = render(p.scene, mode);
    ImageRGBA8 image = std::move(fb).take_rgba8(scene.state.threads);
    if (!scene.colorbar || !scene.data) return image;
    const ElementData shown = displayed_data(p.scene, *p.scene.geometry);
    const DataColouring colouring = data_colouring(p.scene, shown);
    ColorBar bar;
    bar.map = colouring.map;
    bar.range = colouring.range;
    bar.values = shown.values;
    bar.title = shown.name;
    bar.background = scene.background;
    return append_colorbar(image, bar);
}

}  // namespace baryviz::vis
