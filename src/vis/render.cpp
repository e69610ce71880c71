// The mode table and the render entry points (scene.hpp).
#include "modes.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/average_to_vertices.hpp"
#include "baryviz/vis/colorbar.hpp"
#include "baryviz/vis/colormap_texture.hpp"
#include "baryviz/vis/overlay_passes.hpp"
#include "baryviz/vis/scene.hpp"
#include "baryviz/vis/shaders/debug.hpp"
#include "baryviz/vis/texture_mode.hpp"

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

constexpr std::string_view kPassThrough = "pass_through.geom.glsl";
constexpr std::string_view kWedge = "wedge.geom.glsl";

// T = 2 for the colour modes: the GPU interpolates in float from plane equations and the
// reference in double from exact edge values, so a channel may round to the other side of .5 --
// once (1) or, after a non-linear step (normalisation, lighting, the map's lookup), twice.
// P = 0 everywhere: coverage is identical, so no edge may move.
const RenderMode kModes[] = {
    {.name = "barycentric",
     .summary = "RGB = perspective-correct barycentric coordinates",
     .citation = "debug mode",
     .draw = draw_barycentric,
     .functors = "PositionVertexShader / built-in barycentrics / BarycentricFragmentShader",
     .glsl = {"position.vert.glsl", kPassThrough, "barycentric.frag.glsl"},
     .uniforms = UniformSet::position,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 10.0,
                       .reason = "float plane-equation interpolation; slivers at silhouettes (up to ~0.06)"}},
    {.name = "primitive-id",
     .summary = "RGB = triangle index + 1 as a 24-bit number, R the lowest byte",
     .citation = "debug mode",
     .draw = draw_primitive_id,
     .functors = "PositionVertexShader / - / PrimitiveIdFragmentShader",
     .glsl = {"position.vert.glsl", "", "primitive_id.frag.glsl"},
     .uniforms = UniformSet::position,
     .gpu_tolerance = {.threshold = 0, .outliers_per_100px = 4.0,
                       .reason = "identical coverage; only depth ties at silhouettes show another triangle"}},
    {.name = "depth",
     .summary = "window depth as grey",
     .citation = "debug mode",
     .draw = draw_depth,
     .functors = "PositionVertexShader / - / DepthFragmentShader",
     .glsl = {"position.vert.glsl", "", "depth.frag.glsl"},
     .uniforms = UniformSet::position,
     .gpu_tolerance = {.threshold = 1, .outliers_per_100px = 1.0,
                       .reason = "gl_FragCoord.z interpolated in float: one unit of 8-bit grey"}},
    {.name = "interpolate",
     .summary = "vertex data (or, without data, vertex colours) linearly interpolated",
     .citation = "thesis 1.4 (linear interpolation)",
     .draw = modes::draw_interpolate,
     .data = DataUse::optional,
     .elements = kVertex,
     .interpolated = true,
     .color_route = true,
     .functors = "InterpolateVertexShader / built-in barycentrics / InterpolateFragmentShader",
     .glsl = {"interpolate.vert.glsl", kPassThrough, "interpolate.frag.glsl", "InterpolateVaryings", "interpolate.glsl"},
     .uniforms = UniformSet::interpolate,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 6.0,
                       .reason = "value interpolation; the no-data threshold known >= 1/2; silhouettes"}},
    {.name = "flat",
     .summary = "Phong lighting with the face normal at the centroid, one colour per triangle",
     .citation = "thesis 1.5 (flat shading)",
     .draw = modes::draw_flat,
     .functors = "FlatVertexShader / FlatGeometryShader / FlatFragmentShader",
     .glsl = {"surface.vert.glsl", "flat.geom.glsl", "flat.frag.glsl"},
     .uniforms = UniformSet::lighting,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 4.0,
                       .reason = "one colour per triangle: only depth ties at silhouettes"}},
    {.name = "gouraud",
     .summary = "Phong lighting per vertex, colours interpolated",
     .citation = "thesis 1.6 (Gouraud shading)",
     .draw = modes::draw_gouraud,
     .functors = "GouraudVertexShader / built-in barycentrics / GouraudFragmentShader",
     .glsl = {"gouraud.vert.glsl", kPassThrough, "gouraud.frag.glsl", "GouraudVaryings", "gouraud.glsl"},
     .uniforms = UniformSet::lighting,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 2.0,
                       .reason = "colour interpolation; slivers at silhouettes"}},
    {.name = "phong",
     .summary = "the full Phong model per fragment: emission, ambient, diffuse, specular, two lights",
     .citation = "thesis 1.3 (Phong lighting model)",
     .draw = modes::draw_phong,
     .functors = "PhongVertexShader / built-in barycentrics / PhongFragmentShader",
     .glsl = {"surface.vert.glsl", kPassThrough, "phong.frag.glsl", "SurfaceVaryings", "surface.glsl"},
     .uniforms = UniformSet::lighting,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 6.0,
                       .reason = "two-sided lighting flips the normal where n.v = 0, at silhouettes"}},
    {.name = "max-diagram",
     .summary = "colour of the corner with the largest barycentric coordinate (blue, green, red)",
     .citation = "thesis 3.1, listing 1 (max diagram)",
     .draw = modes::draw_max_diagram,
     .regions = true,
     .functors = "RegionVertexShader / WedgeGeometryShader / MaxDiagramFragmentShader",
     .glsl = {"region.vert.glsl", kWedge, "max_diagram.frag.glsl"},
     .uniforms = UniformSet::region,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 24.0,
                       .reason = "listing 1's ties and triple points; borders through pixel centres"}},
    {.name = "vertex-flat",
     .summary = "Phong lighting per vertex, constant over the vertex's max-diagram region",
     .citation = "thesis 3.2, listings 2-4 (flat shading per vertex)",
     .draw = modes::draw_vertex_flat,
     .regions = true,
     .functors = "VertexFlatVertexShader / WedgeGeometryShader / VertexFlatFragmentShader",
     .glsl = {"vertex_flat.vert.glsl", kWedge, "vertex_flat.frag.glsl"},
     .uniforms = UniformSet::lighting,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 24.0,
                       .reason = "max-diagram ties and triple points; lighting at silhouettes"}},
    {.name = "curvature-constant",
     .summary = "vertex (or corner) data constant over max-diagram regions",
     .citation = "thesis 3.4, listing 5 (constant Gaussian curvature per vertex)",
     .draw = modes::draw_curvature_constant,
     .data = DataUse::required,
     .elements = kVertex | kCorner,
     .default_data = "gaussian",
     .regions = true,
     .functors = "CurvatureVertexShader / WedgeGeometryShader / CurvatureConstantFragmentShader",
     .glsl = {"curvature.vert.glsl", kWedge, "curvature_constant.frag.glsl", "", "", true},
     .uniforms = UniformSet::curvature_constant,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 12.0,
                       .reason = "max-diagram ties and triple points; the colour map's steps"}},
    {.name = "curvature-gouraud",
     .summary = "vertex data interpolated over each triangle",
     .citation = "thesis 3.5 (Gouraud Gaussian curvature)",
     .draw = modes::draw_curvature_gouraud,
     .data = DataUse::required,
     .elements = kVertex,
     .default_data = "gaussian",
     .interpolated = true,
     .color_route = true,
     .functors = "CurvatureGouraudVertexShader / built-in barycentrics / CurvatureGouraudFragmentShader",
     .glsl = {"interpolate.vert.glsl", kPassThrough, "interpolate.frag.glsl", "InterpolateVaryings", "interpolate.glsl"},
     .uniforms = UniformSet::curvature_gouraud,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 6.0,
                       .reason = "as interpolate"}},
    {.name = "edge-regions",
     .summary = "edge (or halfedge) data on the region of the edge opposite the smallest barycentric coordinate",
     .citation = "edge analogue of thesis 3.1 (max diagram)",
     .draw = modes::draw_edge_regions,
     .data = DataUse::required,
     .elements = kEdge | kHalfedge,
     .default_data = "dihedral",
     .regions = true,
     .functors = "RegionVertexShader / WedgeGeometryShader / EdgeRegionsFragmentShader",
     .glsl = {"region.vert.glsl", kWedge, "edge_regions.frag.glsl", "", "", true},
     .uniforms = UniformSet::edge_regions,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 30.0,
                       .reason = "ties of the two smallest coordinates; borders through pixel centres"}},
    {.name = "edge-linear",
     .summary = "edge data interpolated linearly through the edge midpoints, f = sum f_e (1 - 2 lambda_opposite)",
     .citation = "Crouzeix-Raviart 1973 (nonconforming linear element)",
     .draw = modes::draw_edge_linear,
     .data = DataUse::required,
     .elements = kEdge | kHalfedge,
     .default_data = "dihedral",
     .interpolated = true,
     .functors = "RegionVertexShader / WedgeGeometryShader / EdgeLinearFragmentShader",
     .glsl = {"region.vert.glsl", kWedge, "edge_linear.frag.glsl", "", "", true},
     .uniforms = UniformSet::region,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 16.0,
                       .reason = "the Crouzeix-Raviart value amplifies coordinate errors by the data's range"}},
    {.name = "face-flat",
     .summary = "face data constant over each triangle",
     .citation = "thesis abstract, 1.5 (flat shading of face data)",
     .draw = modes::draw_face_flat,
     .data = DataUse::required,
     .elements = kFace,
     .default_data = "area",
     .regions = true,
     .functors = "RegionVertexShader / WedgeGeometryShader / FaceFlatFragmentShader",
     .glsl = {"region.vert.glsl", kWedge, "face_flat.frag.glsl", "", "", true},
     .uniforms = UniformSet::region,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 6.0,
                       .reason = "one value per face: depth ties and lighting at silhouettes"}},
    {.name = "area-cells",
     .summary = "each vertex's averaging cell of --area (barycentric, voronoi, mixed) in a colour of its own",
     .citation = "thesis 3.3.1, figs 12-13; Meyer et al. 2002 fig. 4 (local averaging regions)",
     .draw = modes::draw_area_cells,
     .data = DataUse::required,
     .elements = kVertex,
     .default_data = "vertex-index",
     .regions = true,
     .functors = "RegionVertexShader / AreaCellsGeometryShader / AreaCellsFragmentShader",
     .glsl = {"region.vert.glsl", "area_cells.geom.glsl", "area_cells.frag.glsl"},
     .uniforms = UniformSet::area_cells,
     .gpu_tolerance = {.threshold = 2, .outliers_per_100px = 24.0,
                       .reason = "ties on right triangles and borders through pixel centres (worst seen 11.8: cube, hard)"}},
    {.name = "texture",
     .summary = "Phong lighting with the diffuse colour from a 2D texture at the corner UVs (--texture, map_Kd, or a checker)",
     .citation = "thesis 1.3 (Phong lighting model); GL 4.6 8.14, GLSL 4.60 8.9 (texture())",
     .draw = modes::draw_texture,
     .functors = "TextureVertexShader / built-in barycentrics / TextureFragmentShader",
     .glsl = {"texture.vert.glsl", kPassThrough, "texture.frag.glsl", "TextureVaryings", "texture.glsl"},
     .uniforms = UniformSet::texture,
     // llvmpipe filters RGBA8 in 8 bits and takes the LOD from its own derivatives: unlit, the
     // checker's edges differ by up to 4 levels (3-4: up to 120 px at 128^2, cylinder); beyond 4 at
     // most 15 px at 128^2 (icosphere unlit, 5.9 per 100 px), 7 at the uvsphere's lit pole.
     .gpu_tolerance = {.threshold = 4, .outliers_per_100px = 12.0,
                       .reason = "8-bit RGBA8 filtering and llvmpipe's LOD at mip blends (worst seen 5.9 per 100 px beyond 4)"}},
};

// The scene with its geometry built when the caller did not provide it.
struct PreparedScene {
    Scene scene;
    std::optional<MeshGeometry> owned;
};
void prepare(PreparedScene& p, const Scene& scene) {
    p.scene = scene;
    if (p.scene.geometry == nullptr) {
        p.owned = build_mesh_geometry(*scene.mesh, scene.state.threads);
        p.scene.geometry = &*p.owned;
    }
    p.scene.state.viewport = {0, 0, scene.width, scene.height};
    use_colormap_texture(p.scene);  // --colormap-texture: the map's texture variant (colormap.hpp)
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

namespace {

// A framebuffer of the scene's size, format and samples, cleared to its background (a
// single-sample one allocated and cleared in one parallel pass: first touch by the clearing
// threads).
Framebuffer scene_framebuffer(const Scene& scene, ColorFormat format) {
    if (scene.samples > 1) {
        Framebuffer fb(scene.width, scene.height, format, scene.samples);
        fb.clear(scene.background, 1.0f, scene.state.threads);
        return fb;
    }
    return Framebuffer(scene.width, scene.height, scene.background, 1.0f, scene.state.threads, format);
}

bool fits_scene(const Framebuffer& fb, const Scene& scene, ColorFormat format) {
    const bool multisampled = scene.samples > 1;
    return fb.width() == scene.width && fb.height() == scene.height && fb.format() == format &&
           fb.multisampled() == multisampled && (!multisampled || fb.samples() == scene.samples);
}

}  // namespace

Framebuffer render(const Scene& scene, const RenderMode& mode, ColorFormat format) {
    validate_scene(scene, mode);
    PreparedScene p;
    prepare(p, scene);
    validate_scene(p.scene, mode);  // now with the element counts
    Framebuffer fb = scene_framebuffer(scene, format);
    draw_scene_passes(p.scene, mode, scene_camera(p.scene), fb);  // the mode, or its passes with lines, points, --blend
    return fb;
}

void render_into(const Scene& scene, const RenderMode& mode, Framebuffer& fb, ColorFormat format) {
    validate_scene(scene, mode);
    PreparedScene p;
    prepare(p, scene);
    validate_scene(p.scene, mode);
    if (fits_scene(fb, scene, format)) {
        fb.clear(scene.background, 1.0f, scene.state.threads);
    } else {
        fb = scene_framebuffer(scene, format);
    }
    draw_scene_passes(p.scene, mode, scene_camera(p.scene), fb);  // the mode, or its passes with lines, points, --blend
}

namespace {

ImageRGBA8 with_colorbar(const Scene& prepared, ImageRGBA8 image) {
    if (!prepared.colorbar || !prepared.data) return image;
    const ElementData shown = displayed_data(prepared, *prepared.geometry);
    const DataColoring coloring = data_coloring(prepared, shown);
    ColorBar bar;
    bar.map = coloring.map;
    bar.range = coloring.range;
    bar.values = shown.values;
    bar.title = shown.name;
    bar.background = prepared.background;
    return append_colorbar(image, bar);
}

}  // namespace

ImageRGBA8 render_image(const Scene& scene, const RenderMode& mode) {
    validate_scene(scene, mode);
    PreparedScene p;
    prepare(p, scene);
    Framebuffer fb = render(p.scene, mode);
    return with_colorbar(p.scene, std::move(fb).take_rgba8(scene.state.threads));
}

ImageRGBA8 append_scene_colorbar(const Scene& scene, ImageRGBA8 image) {
    if (!scene.colorbar || !scene.data) return image;
    PreparedScene p;
    prepare(p, scene);
    return with_colorbar(p.scene, std::move(image));
}

}  // namespace baryviz::vis
