#pragma once
// A scene: everything that decides an image, in one description that both backends read
// (the CPU reference here, the OpenGL backend in src/gl/): mesh, camera, image size, fixed-
// function state, background, lights, the data and how it is coloured, and the overlays.
//
// The modes (render_modes(), listed with `baryviz render --help`) and what they implement:
//   barycentric, primitive-id, depth   debug modes (shaders/debug.hpp)
//   interpolate          §1.4  per-vertex data (or colours) linearly interpolated
//   flat                 §1.5  Phong lighting with the face normal at the centroid
//   gouraud              §1.6  Phong lighting per vertex, colours interpolated
//   phong                §1.3  the full Phong model per fragment
//   max-diagram          §3.1, listing 1      colour of the corner with the largest λ
//   vertex-flat          §3.2, listings 2–4   lighting per vertex, constant over its max-diagram region
//   curvature-constant   §3.4, listing 5      vertex (or corner) data constant over max-diagram regions
//   curvature-gouraud    §3.5                 vertex data interpolated
//   edge-regions         edge (or halfedge) data over the region of the edge opposite the smallest λ
//   edge-linear          edge data as the Crouzeix–Raviart interpolant Σ f_e·(1 − 2λ_opposite(e))
//   face-flat            face data constant per triangle
//   area-cells           §3.3.1, figs 12-13   each vertex's averaging cell (barycentric, Voronoi, mixed)
//   texture              Phong (§1.3) with ρ_d modulated by a 2D texture at the corner UVs (texture_mode.hpp)
// Each has its shaders in include/baryviz/vis/shaders/<mode>.hpp and its draw function in
// src/vis/mode_<mode>.cpp.
#include "baryviz/image/image.hpp"
#include "baryviz/image/verdict.hpp"
#include "baryviz/mesh/mesh.hpp"
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/pipeline/render_state.hpp"
#include "baryviz/texture/sampler.hpp"
#include "baryviz/texture/texture.hpp"
#include "baryviz/vis/camera.hpp"
#include "baryviz/vis/colormap.hpp"
#include "baryviz/vis/element_data.hpp"
#include "baryviz/vis/lighting.hpp"
#include "baryviz/vis/mesh_geometry.hpp"
#include "baryviz/vis/value_range.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <glm/vec4.hpp>

namespace baryviz::vis {

enum class CameraMode { automatic, window };

// Which quantity the interpolated modes interpolate (`--interpolate value|colour`):
//   value   the data value is interpolated and the colour map applied per fragment, so every
//           pixel shows a colour of the map (the default);
//   colour  the thesis's route (listing 5, §3.5): each vertex's colour is looked up in the vertex
//           shader and the colours are interpolated (mixtures of map colours may be off the map).
enum class InterpolationRoute { value, color };

struct Scene {
    const Mesh* mesh = nullptr;
    // Optional: topology and curvature built once by the caller (mesh_geometry.hpp). When null,
    // render() builds them itself. Must belong to `mesh`.
    const MeshGeometry* geometry = nullptr;
    int width = 512, height = 512;
    CameraMode camera_mode = CameraMode::automatic;
    glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};
    RenderState state;  // viewport is set from width/height by render()
    // Samples per pixel (`--samples`): 1 draws single-sample, as every reference image is drawn;
    // 2, 4, 8 or 16 draw into a multisampled framebuffer at the standard sample positions and
    // return its resolve (pipeline/framebuffer.hpp: coverage, depth and stencil per sample, the
    // shader run once per pixel, the box-filter resolve and its rounding), so that silhouettes
    // are anti-aliased. The OpenGL backend draws into a GL multisampled target of as many.
    int samples = 1;

    // --- Data (the data modes) ----------------------------------------------------------------
    // The values and the element they live on (element_data.hpp); none for the lighting modes.
    std::optional<ElementData> data;
    bool average_to_vertices = false;  // turn edge/halfedge/corner/face data into vertex data first
    InterpolationRoute interpolation = InterpolationRoute::value;
    // Colour map by name (colormap.hpp); empty = automatic: coolwarm when the displayed range
    // has both signs, viridis otherwise.
    std::string colormap;
    // Display range (value_range.hpp); none = automatic: percentile:95 when the data have both
    // signs (curvature has outliers: on scanned meshes 98 still lets a few tiny-area vertices
    // wash out the rest), min-max otherwise; and [-m, m] when every value is rounding
    // noise below 1e-6·m, m the data's magnitude (element_data.hpp).
    std::optional<RangeSpec> range;
    // The vertex area (`--area`, thesis §3.3.1; geometry/vertex_areas.hpp): the cells mode
    // area-cells paints. The built-in curvature data divide by the area given to builtin_data()
    // (builtin_data.hpp), which the CLI sets from the same option; a Scene built by hand must
    // pass it there too. Default mixed, as the curvature library's.
    VertexAreaType area = VertexAreaType::mixed;

    // --- Lighting -----------------------------------------------------------------------------
    Lighting lighting;
    bool lit = true;  // data modes: modulate the data colour by diffuse light (false: --unlit)

    // --- Overlays -----------------------------------------------------------------------------
    bool wireframe = false;
    float wireframe_width = 1.0f;  // pixels
    // GL-primitive overlays and translucency, drawn in passes (overlay_passes.hpp):
    bool wireframe_lines = false;  // the mesh's edges as GL lines of wireframe_width px (--wireframe-style lines)
    bool points = false;           // every vertex as a GL point of point_size px (--points)
    float point_size = 5.0f;       // pixels (--point-size), in [1, 64]
    std::optional<float> blend;    // --blend OPACITY in (0, 1]: the mode (and lines, points) over the Phong-lit surface
    bool borders = false;          // region modes: a line along every region border
    bool antialias = true;         // region modes: blend colours across region borders over a pixel
    int isolines = 0;              // interpolated modes: N isolines inside the display range
    bool colorbar = false;         // render_image(): append a legend with ticks and a histogram

    // --- Textures (vis/texture_mode.hpp) --------------------------------------------------------
    // Mode texture: the 2D texture sampled at the corner UVs (`--texture FILE`, or the OBJ
    // material's map_Kd), mip chain included; null: the built-in checker. Shared, since a Scene
    // is copied for every frame.
    std::shared_ptr<const Texture> texture;
    // Its sampler: GL's texture() with LINEAR_MIPMAP_LINEAR / LINEAR and REPEAT by default.
    SamplerState texture_sampler{.min_filter = TextureFilter::linear_mipmap_linear};
    // The data modes' colour-map lookup samples a 1D RGBA32F texture of the map's table
    // (`--colormap-texture`, colormap.hpp: colormap_texture_variant) instead of reading the table.
    bool colormap_texture = false;
};

// The camera a scene implies.
Camera scene_camera(const Scene& scene);

// What a mode does with data.
enum class DataUse {
    none,      // a lighting or debug mode: --data is an error
    optional,  // interpolate: vertex colours (from the normals) without data
    required,  // the data modes
};

// Bit set of Element values a mode accepts (after --average-to-vertices).
constexpr unsigned element_bit(Element e) { return 1u << static_cast<unsigned>(e); }

// A mode's GLSL twin: stage files of src/gl/shaders/, which the OpenGL backend compiles and runs.
struct GlslProgram {
    std::string_view vertex{};
    std::string_view geometry{};  // empty: no geometry stage
    std::string_view fragment{};
    // pass_through.geom.glsl only: the struct of the mode's varyings and the file declaring it.
    std::string_view varyings{};
    std::string_view varyings_file{};
    bool per_face = false;  // the geometry stage reads ModeInputs::per_face (wedge.geom.glsl)
};

// Which of the OpenGL backend's uniform setters mirrors the mode's functor construction
// (src/gl/mode_programs.cpp: one setter per way the draw functions build their functors).
enum class UniformSet : std::uint8_t {
    position,            // PositionVertexShader{view_projection}
    interpolate,         // InterpolateVertexShader + InterpolateFragmentShader, source from the data
    curvature_gouraud,   // the same, always the value (or colour) route
    lighting,            // view_projection, phong, overlay
    region,              // RegionVertexShader + WedgeGeometryShader + a region fragment shader
    curvature_constant,  // region + range + corner data
    edge_regions,        // region + halfedge data
    area_cells,          // RegionVertexShader + AreaCellsGeometryShader + AreaCellsFragmentShader{data, area, categorical}
    texture,             // TextureVertexShader{vp} + TextureFragmentShader{texture, sampler, phong, overlay, lit}
};

// Everything about a mode in one place: what it draws and with which data (the reference),
// its GLSL twin and how far that may be from the reference on a GPU (the OpenGL backend).
struct RenderMode {
    std::string_view name{};
    std::string_view summary{};   // one line, for --help
    std::string_view citation{};  // where the technique is specified
    void (*draw)(const Scene& scene, const Camera& camera, Framebuffer& fb) = nullptr;
    DataUse data = DataUse::none;
    unsigned elements = 0;             // accepted data elements (element_bit), when data != none
    std::string_view default_data{};     // the built-in quantity used when the user names none
    bool interpolated = false;         // --isolines applies
    bool regions = false;              // --borders and --antialias apply
    bool color_route = false;         // --interpolate colour applies
    std::string_view functors{};         // the reference's stages: "vertex / geometry / fragment"
    GlslProgram glsl{};
    UniformSet uniforms = UniformSet::position;
    // The GLSL twin against the reference, measured on Mesa's llvmpipe over every built-in shape
    // at 128² to 512² and the overlay and data variants, about twice the worst case seen (README,
    // "Measured differences and tolerances"): the defaults of `baryviz verify` and the gl tests.
    Tolerance gpu_tolerance{};
};

// Every mode, in the order --help and the gallery list them.
std::span<const RenderMode> render_modes();

// Throws InputError listing the valid names for an unknown one.
const RenderMode& render_mode_by_name(std::string_view name);

// Throws InputError (one line) when the scene does not fit the mode: data missing or given to a
// mode without data, data on an element the mode does not show (with a hint at the modes that
// do), a data count that does not match the mesh, --isolines on a region mode, and so on.
void validate_scene(const Scene& scene, const RenderMode& mode);

// The data as the mode draws it: averaged to vertices when the scene asks for it.
ElementData displayed_data(const Scene& scene, const MeshGeometry& geometry);

// How the scene's data are coloured: the display range computed from the displayed data and the
// colour map (both resolved from "automatic" where the scene leaves them open).
struct DataColoring {
    ValueRange range;
    const ColorMap* map = nullptr;
    ComputedRange computed;  // what compute_range reported
};
DataColoring data_coloring(const Scene& scene, const ElementData& displayed);

// Clears a framebuffer of the scene's size to its background and draws the mode into it.
// Validates first (validate_scene). `format` is the colour target's: every mode draws into
// every float and unorm format (pipeline/color_target.hpp; an integer format is an InputError at
// the draw, the modes write colours); an RGBA32F target keeps the fragment shaders' outputs as
// they are (render_image's RGBA8 pixels are those values through unorm8_from_float), and its depth
// buffer is the same.
Framebuffer render(const Scene& scene, const RenderMode& mode, ColorFormat format = ColorFormat::rgba8);

// render() into a framebuffer the caller keeps between frames (`render --repeat`, the gallery,
// `golden check`): when `fb` already has the scene's size, format and sample count it is only
// cleared, so no memory is allocated or faulted in anew; otherwise it is replaced by one that
// has. The pixels are render()'s, bit for bit.
void render_into(const Scene& scene, const RenderMode& mode, Framebuffer& fb, ColorFormat format = ColorFormat::rgba8);

// render() read back in PNG layout, with the colour bar appended when scene.colorbar is set
// (colorbar.hpp); the image is then wider than scene.width.
ImageRGBA8 render_image(const Scene& scene, const RenderMode& mode);

// What render_image does after reading the framebuffer back: `image` (render()'s RGBA8 read-back
// of this scene) with the colour bar appended when scene.colorbar is set and the scene has data,
// else `image` unchanged. For callers that need the framebuffer too (its depth).
ImageRGBA8 append_scene_colorbar(const Scene& scene, ImageRGBA8 image);

}  // namespace baryviz::vis
