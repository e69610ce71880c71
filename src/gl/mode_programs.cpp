// The GLSL counterpart of every mode (mode_programs.hpp). Each set_* function mirrors the
// reference's draw function in src/vis/mode_<name>.cpp (or render.cpp for the debug modes):
// the uniforms are the members of the functors constructed there, under the same names.
#include "baryviz/gl/mode_programs.hpp"

#include "uniforms.hpp"

#include "baryviz/vis/shaders/area_cells.hpp"
#include "baryviz/vis/shaders/interpolate.hpp"

namespace baryviz::gl {

namespace {

int glsl_source(vis::InterpolateSource s) {
    switch (s) {
        case vis::InterpolateSource::value: return 0;          // kSourceValue
        case vis::InterpolateSource::vertex_color: return 1;  // kSourceVertexColor
        case vis::InterpolateSource::buffer_color: return 2;  // kSourceBufferColor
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
    const vis::InterpolateSource source = !in.has_data ? vis::InterpolateSource::buffer_color
                                          : scene.interpolation == vis::InterpolationRoute::color
                                              ? vis::InterpolateSource::vertex_color
                                              : vis::InterpolateSource::value;
    set_interpolate_with(p, in, source);
}

void set_curvature_gouraud(const Program& p, const vis::Scene& scene, const vis::ModeInputs& in) {
    set_interpolate_with(p, in,
                         scene.interpolation == vis::InterpolationRoute::color ? vis::InterpolateSource::vertex_color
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

// RegionVertexShader{vp} + AreaCellsGeometryShader{} + AreaCellsFragmentShader{data, area, categorical}.
void set_area_cells(const Program& p, const vis::Scene& scene, const vis::ModeInputs& in) {
    set_region(p, scene, in);
    p.set("area", vis::area_cells_code(scene.area));
    p.set("categorical", vis::area_cells_categorical(in.displayed.name));
}

// TextureVertexShader{vp} + TextureFragmentShader{texture, sampler, phong, overlay, lit}: the
// texture and its sampler are bound by the renderer (unit 1, gl/texture.hpp).
void set_texture(const Program& p, const vis::Scene& scene, const vis::ModeInputs& in) {
    set_lighting(p, scene, in);
    p.set("lit", scene.lit);
    p.set("scene_texture", 1);  // texture unit 1
}

}  // namespace

bool has_glsl(const vis::RenderMode& mode) { return !mode.glsl.vertex.empty() && !mode.glsl.fragment.empty(); }

void set_mode_uniforms(const Program& p, const vis::RenderMode& mode, const vis::Scene& scene,
                       const vis::ModeInputs& in) {
    switch (mode.uniforms) {
        case vis::UniformSet::position: set_debug(p, scene, in); break;
        case vis::UniformSet::interpolate: set_interpolate(p, scene, in); break;
        case vis::UniformSet::curvature_gouraud: set_curvature_gouraud(p, scene, in); break;
        case vis::UniformSet::lighting: set_lighting(p, scene, in); break;
        case vis::UniformSet::region: set_region(p, scene, in); break;
        case vis::UniformSet::curvature_constant: set_curvature_constant(p, scene, in); break;
        case vis::UniformSet::edge_regions: set_edge_regions(p, scene, in); break;
        case vis::UniformSet::area_cells: set_area_cells(p, scene, in); break;
        case vis::UniformSet::texture: set_texture(p, scene, in); break;
    }
    p.set("has_per_face", mode.glsl.per_face && !in.per_face.empty());
    p.set("per_face", 0);  // texture unit 0
}

ProgramSources program_sources(const vis::RenderMode& mode, const vis::ColorMap& map) {
    const vis::GlslProgram& program = mode.glsl;
    ProgramSources s;
    s.vertex = program.vertex;
    s.geometry = program.geometry;
    s.fragment = program.fragment;
    if (!program.varyings.empty()) s.defines = "#define VARYINGS " + std::string(program.varyings) + "\n";
    s.generated["mode_varyings.glsl"] =
        program.varyings_file.empty() ? "" : "#include \"" + std::string(program.varyings_file) + "\"\n";
    s.generated["colormap_table.glsl"] =
        vis::glsl_colormap_function(map, "color_map_at") + "const int color_map_normalization = " +
        (map.normalization() == vis::Normalization::zero_centered ? "kZeroCentered" : "kLinear") + ";\n";
    return s;
}

}  // namespace baryviz::gl
