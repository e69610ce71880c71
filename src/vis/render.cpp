// The mode table, scene validation and the render entry points (scene.hpp).
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/average_to_vertices.hpp"
#include "baryviz/vis/colorbar.hpp"
#include "baryviz/vis/scene.hpp"
#include "baryviz/vis/shaders/debug.hpp"

#include <algorithm>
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

const RenderMode kModes[] = {
    {"barycentric", "RGB = perspective-correct barycentric coordinates", "debug mode", draw_barycentric},
    {"primitive-id", "RGB = triangle index + 1 as a 24-bit number, R the lowest byte", "debug mode", draw_primitive_id},
    {"depth", "window depth as grey", "debug mode", draw_depth},
    {"interpolate", "vertex data (or, without data, vertex colours) linearly interpolated",
     "thesis 1.4 (linear interpolation)", modes::draw_interpolate, DataUse::optional, kVertex, "", true, false},
    {"flat", "Phong lighting with the face normal at the centroid, one colour per triangle",
     "thesis 1.5 (flat shading)", modes::draw_flat},
    {"gouraud", "Phong lighting per vertex, colours interpolated", "thesis 1.6 (Gouraud shading)", modes::draw_gouraud},
    {"phong", "the full Phong model per fragment: emission, ambient, diffuse, specular, two lights",
     "thesis 1.3 (Phong lighting model)", modes::draw_phong},
    {"max-diagram", "colour of the corner with the largest barycentric coordinate (blue, green, red)",
     "thesis 3.1, listing 1 (max diagram)", modes::draw_max_diagram, DataUse::none, 0, "", false, true},
    {"vertex-flat", "Phong lighting per vertex, constant over the vertex's max-diagram region",
     "thesis 3.2, listings 2-4 (flat shading per vertex)", modes::draw_vertex_flat, DataUse::none, 0, "", false, true},
    {"curvature-constant", "vertex (or corner) data constant over max-diagram regions",
     "thesis 3.4, listing 5 (constant Gaussian curvature per vertex)", modes::draw_curvature_constant,
     DataUse::required, kVertex | kCorner, "gaussian", false, true},
    {"curvature-gouraud", "vertex data interpolated over each triangle",
     "thesis 3.5 (Gouraud Gaussian curvature)", modes::draw_curvature_gouraud, DataUse::required, kVertex,
     "gaussian", true, false},
    {"edge-regions", "edge (or halfedge) data on the region of the edge opposite the smallest barycentric coordinate",
     "issue 4 (edge analogue of the max diagram, thesis 3)", modes::draw_edge_regions, DataUse::required,
     kEdge | kHalfedge, "dihedral", false, true},
    {"edge-linear", "edge data interpolated linearly through the edge midpoints, f = sum f_e (1 - 2 lambda_opposite)",
     "Crouzeix-Raviart 1973 (issue 4)", modes::draw_edge_linear, DataUse::required, kEdge | kHalfedge, "dihedral",
     true, false},
    {"face-flat", "face data constant over each triangle", "thesis abstract, 1.5 (flat shading of face data)",
     modes::draw_face_flat, DataUse::required, kFace, "area", false, true},
};

std::string element_list(unsigned elements) {
    std::string s;
    for (Element e : {Element::vertex, Element::edge, Element::halfedge, Element::corner, Element::face}) {
        if (elements & element_bit(e)) s += (s.empty() ? "" : " or ") + std::string(to_string(e));
    }
    return s;
}

std::string modes_showing(Element e) {
    std::string s;
    for (const RenderMode& m : kModes) {
        if (m.data != DataUse::none && (m.elements & element_bit(e))) s += (s.empty() ? "" : ", ") + std::string(m.name);
    }
    return s;
}

bool has_both_signs(std::span<const float> values) {
    bool negative = false, positive = false;
    for (float v : values) {
        if (!std::isfinite(v)) continue;
        negative = negative || v < 0.0f;
        positive = positive || v > 0.0f;
    }
    return negative && positive;
}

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
    return scene.camera_mode == CameraMode::window ? window_camera(scene.width, scene.height)
                                                   : fit_camera(*scene.mesh, scene.width, scene.height);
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

void validate_scene(const Scene& scene, const RenderMode& mode) {
    if (scene.mesh == nullptr) throw InputError("render: no mesh");
    const std::string name(mode.name);
    if (mode.data == DataUse::none && scene.data) {
        throw InputError("mode " + name + " shows no data (it takes no --data or data file); data modes: " +
                         modes_showing(Element::vertex) + ", " + modes_showing(Element::edge) + ", face-flat");
    }
    if (mode.data == DataUse::required && !scene.data) throw InputError("mode " + name + " needs data (--data or a data file)");
    if (scene.data) {
        const Element shown = scene.average_to_vertices ? Element::vertex : scene.data->element;
        if (!(mode.elements & element_bit(shown))) {
            std::string hint = "modes for " + std::string(to_string(shown)) + " data: " + modes_showing(shown);
            if (shown != Element::vertex && (mode.elements & kVertex)) hint += "; or add --average-to-vertices";
            throw InputError("mode " + name + " shows " + element_list(mode.elements) + " data, not " +
                             std::string(to_string(shown)) + " data ('" + scene.data->name + "'); " + hint);
        }
        if (scene.geometry) check_element_count(*scene.data, scene.geometry->topology);
    }
    if (scene.average_to_vertices && !scene.data) throw InputError("--average-to-vertices needs data");
    if (scene.isolines < 0 || scene.isolines > 1000) throw InputError("--isolines: expected 0..1000");
    if (scene.isolines > 0 && !mode.interpolated) {
        throw InputError("--isolines applies to the interpolated modes (interpolate with data, curvature-gouraud, "
                         "edge-linear), not to " + name);
    }
    if (scene.isolines > 0 && !scene.data) throw InputError("--isolines needs data");
    if (scene.interpolation == InterpolationRoute::colour && !(mode.name == "interpolate" || mode.name == "curvature-gouraud")) {
        throw InputError("--interpolate colour applies to interpolate and curvature-gouraud, not to " + name);
    }
    if (scene.borders && !mode.regions) throw InputError("--borders applies to the region modes, not to " + name);
    if (!(scene.wireframe_width > 0.0f && scene.wireframe_width <= 64.0f)) {
        throw InputError("--wireframe-width: expected a width in (0, 64] pixels");
    }
}

ElementData displayed_data(const Scene& scene, const MeshGeometry& geometry) {
    if (!scene.data) return {};
    check_element_count(*scene.data, geometry.topology);
    if (scene.average_to_vertices) return average_to_vertices(*scene.data, *scene.mesh, geometry.topology);
    return *scene.data;
}

DataColouring data_colouring(const Scene& scene, const ElementData& displayed) {
    DataColouring c;
    const std::span<const float> values(displayed.values);
    const bool signed_data = has_both_signs(values);
    RangeSpec spec;
    if (scene.range) {
        spec = *scene.range;
    } else if (signed_data) {
        spec = parse_range_spec("percentile:95");
    }
    c.computed = compute_range(spec, values);
    c.range = c.computed.range;
    if (!scene.range && displayed.magnitude > 0.0) {
        // Rounding noise around zero (element_data.hpp, magnitude) is shown as zero.
        float largest = 0.0f;
        for (float v : values) {
            if (std::isfinite(v)) largest = std::max(largest, std::fabs(v));
        }
        if (largest <= 1e-6 * displayed.magnitude) {
            const float m = static_cast<float>(displayed.magnitude);
            c.range = {-m, m};
            c.computed.range = c.range;
            c.computed.fallback = true;
        }
    }
    const std::string name = !scene.colormap.empty()                     ? scene.colormap
                             : (c.range.lo < 0.0f && c.range.hi > 0.0f) ? "coolwarm"
                                                                         : "viridis";
    c.map = &colormap_by_name(name);
    return c;
}

Framebuffer render(const Scene& scene, const RenderMode& mode) {
    validate_scene(scene, mode);
    PreparedScene p;
    prepare(p, scene);
    validate_scene(p.scene, mode);  // now with the element counts
    Framebuffer fb(scene.width, scene.height);
    fb.clear(scene.background, 1.0f);
    mode.draw(p.scene, scene_camera(p.scene), fb);
    return fb;
}

ImageRGBA8 render_image(const Scene& scene, const RenderMode& mode) {
    validate_scene(scene, mode);
    PreparedScene p;
    prepare(p, scene);
    const Framebuffer fb = render(p.scene, mode);
    ImageRGBA8 image = fb.read_rgba8();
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
