// Whether a scene fits its mode (scene.hpp, validate_scene).
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/pipeline/sample_pattern.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/overlay_passes.hpp"
#include "baryviz/vis/scene.hpp"
#include "baryviz/vis/texture_mode.hpp"

#include <string>

namespace baryviz::vis {

namespace {

constexpr unsigned kVertex = element_bit(Element::vertex);

std::string element_list(unsigned elements) {
    std::string s;
    for (Element e : {Element::vertex, Element::edge, Element::halfedge, Element::corner, Element::face}) {
        if (elements & element_bit(e)) s += (s.empty() ? "" : " or ") + std::string(to_string(e));
    }
    return s;
}

std::string modes_showing(Element e) {
    std::string s;
    for (const RenderMode& m : render_modes()) {
        if (m.data != DataUse::none && (m.elements & element_bit(e))) s += (s.empty() ? "" : ", ") + std::string(m.name);
    }
    return s;
}

}  // namespace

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
    if (scene.interpolation == InterpolationRoute::color && !mode.color_route) {
        throw InputError("--interpolate colour applies to interpolate and curvature-gouraud, not to " + name);
    }
    if (scene.borders && !mode.regions) throw InputError("--borders applies to the region modes, not to " + name);
    if (!(scene.wireframe_width > 0.0f && scene.wireframe_width <= 64.0f)) {
        throw InputError("--wireframe-width: expected a width in (0, 64] pixels");
    }
    // Lines, points, --blend (overlay_passes.hpp). The negated comparisons also refuse NaN.
    if (!(scene.point_size >= kMinPointSize && scene.point_size <= kMaxPointSize)) {
        throw InputError("--point-size: expected a size in [1, 64] pixels");
    }
    if (scene.blend && !(*scene.blend > 0.0f && *scene.blend <= 1.0f)) {
        throw InputError("--blend: expected an opacity in (0, 1]");
    }
    if (scene.blend && mode.name == "phong" && !scene.wireframe_lines && !scene.points) {
        throw InputError("--blend: mode phong is the lit surface it would blend over; blend another mode, or "
                         "--wireframe-style lines or --points over it");
    }
    // Mode texture (texture_mode.hpp): UVs on every corner, a 2-D texture, a valid sampler.
    if (mode.uniforms == UniformSet::texture) {
        if (scene.mesh->corner_uvs.size() != 3 * scene.mesh->triangles.size()) {
            throw InputError("mode texture needs texture coordinates on every corner; " +
                             (scene.mesh->source.empty() ? std::string("the mesh") : scene.mesh->source) +
                             " has none (an OBJ file needs vt indices on every face corner; every built-in shape has them)");
        }
        if (scene.texture && scene.texture->target() != TextureTarget::tex_2d) {
            throw InputError("mode texture: the scene's texture must be a 2-D texture");
        }
        validate_sampler(scene.texture_sampler, scene.texture ? *scene.texture : builtin_checker_texture());
    }
    if (!is_supported_sample_count(scene.samples)) {
        throw InputError("--samples: expected 1, 2, 4, 8 or 16, got " + std::to_string(scene.samples));
    }
    if (static_cast<long long>(scene.samples) * scene.width * scene.height > kMaxFramebufferPixels) {
        throw InputError("--samples " + std::to_string(scene.samples) + " at " + std::to_string(scene.width) + "x" +
                         std::to_string(scene.height) + ": more than " + std::to_string(kMaxFramebufferPixels) +
                         " samples in all");
    }
}

}  // namespace baryviz::vis
