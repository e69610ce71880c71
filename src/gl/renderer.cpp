// The OpenGL backend's draw (renderer.hpp): scene preparation, buffers, state, programs.
#include "baryviz/gl/renderer.hpp"

#include "baryviz/gl/draw.hpp"
#include "baryviz/gl/mode_programs.hpp"
#include "baryviz/gl/offscreen_target.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/vis/colormap_texture.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/texture_mode.hpp"
#include "baryviz/gl/texture.hpp"
#include "baryviz/vis/overlay_passes.hpp"
#include "uniforms.hpp"

#include <epoxy/gl.h>

#include <cstddef>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace baryviz::gl {

namespace {

// The scene as vis::render prepares it: geometry built when missing, viewport = image.
struct PreparedScene {
    vis::Scene scene;
    std::optional<vis::MeshGeometry> owned;

    PreparedScene(const vis::Scene& s, const vis::RenderMode& mode) : scene(s) {
        vis::validate_scene(scene, mode);
        if (scene.geometry == nullptr) {
            owned = vis::build_mesh_geometry(*scene.mesh, s.state.threads);
            scene.geometry = &*owned;
        }
        scene.state.viewport = {0, 0, scene.width, scene.height};
        vis::validate_scene(scene, mode);  // now with the element counts
        vis::use_colormap_texture(scene);  // --colormap-texture, as vis::render does
    }
};

}  // namespace

struct Renderer::State {
    SourceOverrides overrides;
    std::map<std::string, std::unique_ptr<Program>> programs;  // by mode program + colour map
    GLuint vertex_array = 0, vertex_buffer = 0, index_buffer = 0, per_face_buffer = 0, per_face_texture = 0;
    // Lines and points (vis/overlay_passes.hpp): the same vertex buffer, positions only, and the
    // edges' GL_LINES indices.
    GLuint overlay_array = 0, line_index_buffer = 0;

    State() {
        glGenVertexArrays(1, &vertex_array);
        glGenBuffers(1, &vertex_buffer);
        glGenBuffers(1, &index_buffer);
        glGenBuffers(1, &per_face_buffer);
        glGenTextures(1, &per_face_texture);
        glBindVertexArray(vertex_array);
        glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, index_buffer);
        // vis::SurfaceVertex, as surface_vertex.glsl declares it.
        const GLsizei stride = sizeof(vis::SurfaceVertex);
        auto attribute = [&](GLuint location, GLint size, std::size_t offset) {
            glEnableVertexAttribArray(location);
            glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
        };
        attribute(0, 3, offsetof(vis::SurfaceVertex, position));
        attribute(1, 3, offsetof(vis::SurfaceVertex, normal));
        attribute(2, 1, offsetof(vis::SurfaceVertex, value));
        attribute(3, 3, offsetof(vis::SurfaceVertex, color));
        glGenVertexArrays(1, &overlay_array);
        glGenBuffers(1, &line_index_buffer);
        glBindVertexArray(overlay_array);
        glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, line_index_buffer);
        attribute(0, 3, offsetof(vis::SurfaceVertex, position));
        glBindVertexArray(0);
    }
    ~State() {
        for (auto& [key, program] : programs) program.reset();
        texture_object.reset();
        texture_sampler.reset();
        colormap_textures.clear();
        colormap_sampler.reset();
        if (texture_array != 0) {
            glDeleteBuffers(1, &texture_vertex_buffer);
            glDeleteVertexArrays(1, &texture_array);
        }
        glDeleteBuffers(1, &line_index_buffer);
        glDeleteVertexArrays(1, &overlay_array);
        glDeleteTextures(1, &per_face_texture);
        glDeleteBuffers(1, &per_face_buffer);
        glDeleteBuffers(1, &index_buffer);
        glDeleteBuffers(1, &vertex_buffer);
        glDeleteVertexArrays(1, &vertex_array);
    }

    const Program& program(const vis::RenderMode& mode, const vis::ColorMap& map) {
        const std::string key = std::string(mode.name) + "/" + std::string(map.name());
        auto it = programs.find(key);
        if (it == programs.end()) {
            it = programs.emplace(key, std::make_unique<Program>(program_sources(mode, map), overrides)).first;
        }
        return *it->second;
    }

    // position.vert.glsl + overlay_color.frag.glsl: vis::PositionVertexShader +
    // OverlayColorFragmentShader, the reference's lines and points. The sources are mode
    // primitive-id's (position.vert.glsl and what it includes, the colour map's table generated)
    // with the fragment stage replaced.
    const Program& overlay_program(const vis::ColorMap& map) {
        const std::string key = "/overlay-color/" + std::string(map.name());
        auto it = programs.find(key);
        if (it == programs.end()) {
            ProgramSources sources = program_sources(vis::render_mode_by_name("primitive-id"), map);
            sources.fragment = "overlay_color.frag.glsl";
            it = programs.emplace(key, std::make_unique<Program>(sources, overrides)).first;
        }
        return *it->second;
    }

    // Passes 3 and 4 of vis::draw_scene_passes: GL_LINES of the edges at glLineWidth, GL_POINTS of
    // every vertex at glPointSize, in plan.lines_state and points_state (LEQUAL, no depth write,
    // blended once a pixel with --blend).
    void draw_overlays(const vis::Scene& s, const vis::OverlayPasses& plan, const vis::ModeInputs& in) {
        if (!plan.lines && !plan.points) return;
        const Program& p = overlay_program(*in.coloring.map);
        const glm::mat4& view_projection = in.view_projection;
        const std::size_t vertex_count = in.vertices.size();
        p.use();
        p.set("view_projection", view_projection);
        glBindVertexArray(overlay_array);
        if (plan.lines) {
            const std::vector<std::uint32_t> lines = vis::wireframe_line_indices(s.geometry->topology);
            glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(lines.size() * sizeof(std::uint32_t)),
                         lines.data(), GL_STREAM_DRAW);
            apply_render_state(plan.lines_state);
            p.set("overlay_color", vis::kWireframeLineColor);
            glLineWidth(plan.raster.line_width);
            if (!lines.empty()) glDrawElements(GL_LINES, static_cast<GLsizei>(lines.size()), GL_UNSIGNED_INT, nullptr);
            glLineWidth(1.0f);
        }
        if (plan.points) {
            apply_render_state(plan.points_state);
            p.set("overlay_color", vis::kPointColor);
            glPointSize(plan.raster.point_size);
            glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(vertex_count));
            glPointSize(1.0f);
        }
        glBindVertexArray(0);
    }

    // Mode texture (vis/texture_mode.hpp): its own vertex array of one vertex per corner (the same
    // SurfaceVertex layout, UV in the colour), and the texture with its sampler on unit 1.
    GLuint texture_array = 0, texture_vertex_buffer = 0;
    std::unique_ptr<TextureObject> texture_object;
    const Texture* texture_uploaded = nullptr;  // the Texture texture_object holds
    std::shared_ptr<const Texture> texture_owner;  // keeps it (and so its address) alive
    std::unique_ptr<SamplerObject> texture_sampler;
    // --colormap-texture: the map's 1D texture on unit vis::kColormapTextureUnit, by map.
    std::map<std::string, std::unique_ptr<TextureObject>> colormap_textures;
    std::unique_ptr<SamplerObject> colormap_sampler;

    void draw_texture_mode(const vis::Scene& s, const vis::ModeInputs& shared) {
        vis::ModeInputs in;
        in.vertices = shared.vertices;
        vis::texture_mode_buffers(*s.mesh, in, s.state.threads);
        if (texture_array == 0) {
            glGenVertexArrays(1, &texture_array);
            glGenBuffers(1, &texture_vertex_buffer);
            glBindVertexArray(texture_array);
            glBindBuffer(GL_ARRAY_BUFFER, texture_vertex_buffer);
            const GLsizei stride = sizeof(vis::SurfaceVertex);
            auto attribute = [&](GLuint location, GLint size, std::size_t offset) {
                glEnableVertexAttribArray(location);
                glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offset));
            };
            attribute(0, 3, offsetof(vis::SurfaceVertex, position));
            attribute(1, 3, offsetof(vis::SurfaceVertex, normal));
            attribute(2, 1, offsetof(vis::SurfaceVertex, value));
            attribute(3, 3, offsetof(vis::SurfaceVertex, color));
        }
        glBindVertexArray(texture_array);
        glBindBuffer(GL_ARRAY_BUFFER, texture_vertex_buffer);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(in.vertices.size() * sizeof(vis::SurfaceVertex)),
                     in.vertices.data(), GL_STREAM_DRAW);
        const Texture& tex = vis::scene_texture(s);
        if (!texture_object || texture_uploaded != &tex) {
            texture_object = std::make_unique<TextureObject>(tex);
            texture_uploaded = &tex;
            texture_owner = s.texture;
        }
        if (!texture_sampler) texture_sampler = std::make_unique<SamplerObject>();
        texture_sampler->set(s.texture_sampler);
        bind_texture(1, *texture_object, tex, *texture_sampler, s.texture_sampler);
        glActiveTexture(GL_TEXTURE0);
        glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(in.vertices.size()));
        glBindVertexArray(0);
    }

    void bind_colormap_texture(const Program& p, const vis::ColorMap& map) {
        if (map.texture() == nullptr) return;
        auto it = colormap_textures.find(std::string(map.name()));
        if (it == colormap_textures.end()) {
            it = colormap_textures.emplace(std::string(map.name()), std::make_unique<TextureObject>(*map.texture())).first;
        }
        const SamplerState sampler = vis::colormap_texture_sampler();
        if (!colormap_sampler) colormap_sampler = std::make_unique<SamplerObject>(sampler);
        bind_texture(vis::kColormapTextureUnit, *it->second, *map.texture(), *colormap_sampler, sampler);
        glActiveTexture(GL_TEXTURE0);
        p.set("color_map_at_texture", vis::kColormapTextureUnit);
    }

    void upload(const vis::ModeInputs& in, bool per_face) {
        glBindVertexArray(vertex_array);
        glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer);
        glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(in.vertices.size() * sizeof(vis::SurfaceVertex)),
                     in.vertices.data(), GL_STREAM_DRAW);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(in.indices.size() * sizeof(std::uint32_t)),
                     in.indices.data(), GL_STREAM_DRAW);
        // RGBA32F (RGB32F buffer textures need GL 4.0); a single zero texel when unused, so the
        // sampler always has a buffer.
        std::vector<float> texels;
        if (per_face && !in.per_face.empty()) {
            texels.reserve(in.per_face.size() * 4);
            for (const glm::vec3& v : in.per_face) texels.insert(texels.end(), {v.x, v.y, v.z, 0.0f});
        } else {
            texels.assign(4, 0.0f);
        }
        glBindBuffer(GL_TEXTURE_BUFFER, per_face_buffer);
        glBufferData(GL_TEXTURE_BUFFER, static_cast<GLsizeiptr>(texels.size() * sizeof(float)), texels.data(),
                     GL_STREAM_DRAW);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_BUFFER, per_face_texture);
        glTexBuffer(GL_TEXTURE_BUFFER, GL_RGBA32F, per_face_buffer);
    }
};

Renderer::Renderer(SourceOverrides overrides) : state_(std::make_unique<State>()) {
    state_->overrides = std::move(overrides);
}

Renderer::~Renderer() = default;

void Renderer::draw(const vis::Scene& scene, const vis::RenderMode& mode, const vis::Camera& camera) {
    if (!has_glsl(mode)) throw InputError("--backend gl: mode " + std::string(mode.name) + " has no GLSL counterpart yet");
    const PreparedScene prepared(scene, mode);
    const vis::Scene& s = prepared.scene;
    const vis::ModeInputs in = vis::prepare_mode_inputs(s, camera);

    const Program& program = state_->program(mode, *in.coloring.map);
    state_->upload(in, mode.glsl.per_face);
    apply_render_state(s.state);
    clear(s.background);

    // Lines, points, --blend: vis::draw_scene_passes' passes in its states (overlay_passes.hpp).
    const bool passes = vis::has_overlay_passes(s);
    const vis::OverlayPasses plan = passes ? vis::plan_overlay_passes(s, mode) : vis::OverlayPasses{};
    if (plan.underlay) {
        // Mode phong without overlays (vis::underlay_scene), from the same buffers.
        const vis::RenderMode& phong = vis::render_mode_by_name("phong");
        const Program& underlay = state_->program(phong, *in.coloring.map);
        apply_render_state(plan.underlay_state);
        underlay.use();
        set_mode_uniforms(underlay, phong, s, in);
        set_uniform(underlay, "overlay", vis::OverlayUniforms{});
        glBindVertexArray(state_->vertex_array);
        if (!in.indices.empty()) glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(in.indices.size()), GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
    }
    if (passes) apply_render_state(plan.surface_state);

    program.use();
    set_mode_uniforms(program, mode, s, in);
    state_->bind_colormap_texture(program, *in.coloring.map);  // --colormap-texture
    const bool texture_mode = mode.uniforms == vis::UniformSet::texture;
    if (texture_mode) state_->draw_texture_mode(s, in);  // its per-corner buffer and texture
    glBindVertexArray(state_->vertex_array);
    if (!texture_mode && !in.indices.empty()) glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(in.indices.size()), GL_UNSIGNED_INT, nullptr);
    glBindVertexArray(0);
    state_->draw_overlays(s, plan, in);
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        throw std::runtime_error("OpenGL error " + std::to_string(error) + " drawing mode " + std::string(mode.name));
    }
}

ImageRGBA8 Renderer::render(const vis::Scene& scene, const vis::RenderMode& mode, const vis::Camera& camera) {
    // --samples: a GL multisampled target of as many samples, read back through its resolve.
    const OffscreenTarget target = scene.samples > 1 ? OffscreenTarget(scene.width, scene.height, scene.samples)
                                                     : OffscreenTarget(scene.width, scene.height);
    target.bind();
    draw(scene, mode, camera);
    return target.read_rgba8();
}

}  // namespace baryviz::gl
