// The GLSL counterpart of every mode (mode_programs.hpp). Each set_* function mirrors the
// reference's draw function in src/vis/mode_<name>.cpp (or render.cpp for the debug modes):
// the uniforms are the members of the functors constructed there, under the same names.
#include "baryviz/gl/mode_programs.hpp"

#include "uniforms.hpp"

#include "baryviz/vis/shaders/interpolate.hpp"

namespace baryviz::gl {

namespace {

int glsl_source(vis::InterpolateSource s) {
    switch (s) {
        case vis::InterpolateSource::value: return 0;          // kSourceValue
        case vis::InterpolateSource::vertex_colour: return 1;  // kSourceVertexColour
        case vis::InterpolateSource::buffer_colour: return 2;  // kSourceBufferColour
    }
    return 0;
}

void set_debug(const Program& p, const vis::Scene&, const vis::ModeInputs& in) {
    p.set("view_projection", in.view_projection);  // PositionVertexShader{camera.view_projection}
}

// InterpolateVertexShader{vp, source, map, range} + InterpolateFragmentShader{data, source}.
void set_interpolate_with(const Program& p, const vis::ModeInputs& in, vis::InterpolateSource source) {
    p.set("view_projection", in.view_projection);
    p.set("source", glsl_source(source));
    set_uniform(p, "range", in.data.range);
    set_uniform(p, "u", in.data);
}

void set_interpolate(const Program& p, const vis::Scene& scene, const vis::ModeInputs& in) {
    const vis::InterpolateSource source = !in.has_data ? vis::InterpolateSource::buffer_colour
                                          : scene.interpolation == vis::InterpolationRoute::colour
                                              ? vis::InterpolateSource::vertex_colour
                                              : vis::InterpolateSource::value;
    set_interpolate_with(p, in, source);
}

void set_curvature_gouraud(const Program& p, const vis::Scene& scene, const vis::ModeInputs& in) {
    set_interpolate_with(p, in,
                         scene.interpolation == vis::InterpolationRoute::colour ? vis::InterpolateSource::vertex_colour
                                                                                : vis::InterpolateSource::value);
}

// FlatVertexShader{vp}, FlatGeometryShader{phong}, FlatFragmentShader{overlay}; likewise
// GouraudVertexShader{vp, phong} + GouraudFragmentShader{overlay}, PhongVertexShader{vp} +
// PhongFragmentShader{phong, overlay}, VertexFlatVertexShader{vp, phong} +
// VertexFlatFragmentShader{overlay}: the same three uniforms, each read by its stage.
void set_lighting(const Program& p, const vis::Scene&, const vis::ModeInputs& in) {
    p.set("view_projection", in.view_projection);
    set_uniform(p, "phong", in.phong);
    set_uniform(p, "overlay", in.overlay);
}

// RegionVertexShader{vp} + WedgeGeometryShader{per_face} + a region fragment shader{data}.
void set_region(const Program& p, const vis::Scene&, const vis::ModeInputs& in) {
    p.set("view_projection", in.view_projection);
    set_uniform(p, "u", in.data);
}

// CurvatureVertexShader{vp, map, range} + WedgeGeometryShader{per_face} +
// CurvatureConstantFragmentShader{data, corners}.
void set_curvature_constant(const Program& p, const vis::Scene&, const vis::ModeInputs& in) {
    p.set("view_projection", in.view_projection);
    set_uniform(p, "range", in.data.range);
    set_uniform(p, "u", in.data);
    p.set("per_corner_data", in.displayed.element == vis::Element::corner);
}

void set_edge_regions(const Program& p, const vis::Scene& scene, const vis::ModeInputs& in) {
    set_region(p, scene, in);
    p.set("per_halfedge_data", in.displayed.element == vis::Element::halfedge);
}

constexpr std::string_view kPassThrough = "pass_through.geom.glsl";
constexpr std::string_view kWedge = "wedge.geom.glsl";

const ModeProgram kPrograms[] = {
    {"barycentric", "position.vert.glsl", kPassThrough, "barycentric.frag.glsl", "", "",
     "PositionVertexShader / built-in barycentrics / BarycentricFragmentShader", set_debug},
    {"primitive-id", "position.vert.glsl", "", "primitive_id.frag.glsl", "", "",
     "PositionVertexShader / - / PrimitiveIdFragmentShader", set_debug},
    {"depth", "position.vert.glsl", "", "depth.frag.glsl", "", "", "PositionVertexShader / - / DepthFragmentShader",
     set_debug},
    {"interpolate", "interpolate.vert.glsl", kPassThrough, "interpolate.frag.glsl", "InterpolateVaryings",
     "interpolate.glsl", "InterpolateVertexShader / built-in barycentrics / InterpolateFragmentShader", set_interpolate},
    {"flat", "surface.vert.glsl", "flat.geom.glsl", "flat.frag.glsl", "", "",
     "FlatVertexShader / FlatGeometryShader / FlatFragmentShader", set_lighting},
    {"gouraud", "gouraud.vert.glsl", kPassThrough, "gouraud.frag.glsl", "GouraudVaryings", "gouraud.glsl",
     "GouraudVertexShader / built-in barycentrics / GouraudFragmentShader", set_lighting},
    {"phong", "surface.vert.glsl", kPassThrough, "phong.frag.glsl", "SurfaceVaryings", "surface.glsl",
     "PhongVertexShader / built-in barycentrics / PhongFragmentShader", set_lighting},
    {"max-diagram", "region.vert.glsl", kWedge, "max_diagram.frag.glsl", "", "",
     "RegionVertexShader / WedgeGeometryShader / MaxDiagramFragmentShader", set_region},
    {"vertex-flat", "vertex_flat.vert.glsl", kWedge, "vertex_flat.frag.glsl", "", "",
     "VertexFlatVertexShader / WedgeGeometryShader / VertexFlatFragmentShader", set_lighting},
    {"curvature-constant", "curvature.vert.glsl", kWedge, "curvature_constant.frag.glsl", "", "",
     "CurvatureVertexShader / WedgeGeometryShader / CurvatureConstantFragmentShader", set_curvature_constant, true},
    {"curvature-gouraud", "interpolate.vert.glsl", kPassThrough, "interpolate.frag.glsl", "InterpolateVaryings",
     "interpolate.glsl", "CurvatureGouraudVertexShader / built-in barycentrics / CurvatureGouraudFragmentShader",
     set_curvature_gouraud},
    {"edge-regions", "region.vert.glsl", kWedge, "edge_regions.frag.glsl", "", "",
     "RegionVertexShader / WedgeGeometryShader / EdgeRegionsFragmentShader", set_edge_regions, true},
    {"edge-linear", "region.vert.glsl", kWedge, "edge_linear.frag.glsl", "", "",
     "RegionVertexShader / WedgeGeometryShader / EdgeLinearFragmentShader", set_region, true},
    {"face-flat", "region.vert.glsl", kWedge, "face_flat.frag.glsl", "", "",
     "RegionVertexShader / WedgeGeometryShader / FaceFlatFragmentShader", set_region, true},
};

}  // namespace

std::span<const ModeProgram> mode_programs() { return kPrograms; }

const ModeProgram* find_mode_program(std::string_view mode) {
    for (const ModeProgram& p : kPrograms) {
        if (p.mode == mode) return &p;
    }
    return nullptr;
}

ProgramSources program_sources(const ModeProgram& program, const vis::ColorMap& map) {
    ProgramSources s;
    s.vertex = program.vertex;
    s.geometry = program.geometry;
    s.fragment = program.fragment;
    if (!program.varyings.empty()) s.defines = "#define VARYINGS " + std::string(program.varyings) + "\n";
    s.generated["mode_varyings.glsl"] =
        program.varyings_file.empty() ? "" : "#include \"" + std::string(program.varyings_file) + "\"\n";
    s.generated["colormap_table.glsl"] =
        vis::glsl_colormap_function(map, "colour_map_at") + "const int colour_map_normalisation = " +
        (map.normalisation() == vis::Normalisation::ZeroCentred ? "kZeroCentred" : "kLinear") + ";\n";
    return s;
}

}  // namespace baryviz::gl
