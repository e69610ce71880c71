// The uniform structs, member for member (uniforms.hpp).
#include "uniforms.hpp"

namespace baryviz::gl {

void set_uniform(const Program& p, const std::string& name, const vis::ValueRange& range) {
    p.set(name + ".lo", range.lo);
    p.set(name + ".hi", range.hi);
}

void set_uniform(const Program& p, const std::string& name, const vis::PhongUniforms& u) {
    p.set(name + ".emission", u.emission);
    p.set(name + ".ambient", u.ambient);
    p.set(name + ".ambient_intensity", u.ambient_intensity);
    p.set(name + ".diffuse", u.diffuse);
    p.set(name + ".specular", u.specular);
    p.set(name + ".shininess", u.shininess);
    for (int j = 0; j < vis::kMaxLights; ++j) {
        const std::string light = name + ".lights[" + std::to_string(j) + "]";
        p.set(light + ".position", u.lights[static_cast<std::size_t>(j)].position);
        p.set(light + ".intensity", u.lights[static_cast<std::size_t>(j)].intensity);
    }
    p.set(name + ".light_count", u.light_count);
    p.set(name + ".eye", u.eye);
    p.set(name + ".data_floor", u.data_floor);
    p.set(name + ".total_intensity", u.total_intensity);
}

void set_uniform(const Program& p, const std::string& name, const vis::OverlayUniforms& u) {
    p.set(name + ".wireframe", u.wireframe);
    p.set(name + ".wireframe_width", u.wireframe_width);
    p.set(name + ".wireframe_color", u.wireframe_color);
    p.set(name + ".borders", u.borders);
    p.set(name + ".border_width", u.border_width);
    p.set(name + ".border_color", u.border_color);
    p.set(name + ".antialias", u.antialias);
    p.set(name + ".isolines", u.isolines);
    p.set(name + ".isoline_width", u.isoline_width);
    p.set(name + ".isoline_color", u.isoline_color);
    p.set(name + ".isoline_opacity", u.isoline_opacity);
    set_uniform(p, name + ".range", u.range);
}

void set_uniform(const Program& p, const std::string& name, const vis::DataUniforms& u) {
    set_uniform(p, name + ".range", u.range);
    p.set(name + ".lit", u.lit);
    set_uniform(p, name + ".phong", u.phong);
    set_uniform(p, name + ".overlay", u.overlay);
}

}  // namespace baryviz::gl
