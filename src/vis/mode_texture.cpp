// Mode `texture`: shaders/texture.hpp, and its textures and buffers (texture_mode.hpp).
#include "baryviz/vis/texture_mode.hpp"

#include "baryviz/pipeline/draw.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/util/parallel_for.hpp"
#include "baryviz/vis/shaders/texture.hpp"

#include <cstdint>
#include <cstring>
#include <vector>

namespace baryviz::vis {

Texture texture_from_image(const ImageRGBA8& image) {
    Texture tex = Texture::make_2d(TextureFormat::rgba8, image.width, image.height);
    const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 4;
    std::vector<std::uint8_t> bytes(row_bytes * static_cast<std::size_t>(image.height));
    // The image's bottom row is t = 0 (GL's and OBJ's convention).
    for (int y = 0; y < image.height; ++y) {
        std::memcpy(bytes.data() + static_cast<std::size_t>(y) * row_bytes, image.at(0, image.height - 1 - y), row_bytes);
    }
    tex.set_image_rgba8(0, 0, image.width, image.height, bytes);
    tex.generate_mipmaps();
    return tex;
}

Texture read_texture_png(const std::string& path, const PngReadLimits& limits) {
    const ImageRGBA8 image = read_png(path, limits);
    try {
        return texture_from_image(image);
    } catch (const InputError& e) {
        throw InputError("texture " + path + ": " + e.what());
    }
}

const Texture& builtin_checker_texture() {
    static const Texture checker = [] {
        constexpr int kSize = 256, kSquare = 32;
        ImageRGBA8 image(kSize, kSize);
        for (int row = 0; row < kSize; ++row) {
            const int y = kSize - 1 - row;  // texel row (t from the bottom)
            for (int x = 0; x < kSize; ++x) {
                const bool light = ((x / kSquare) + (y / kSquare)) % 2 == 0;
                std::uint8_t* p = image.at(x, row);
                p[0] = light ? 230 : 60;
                p[1] = light ? 230 : 100;
                p[2] = light ? 230 : 170;
                p[3] = 255;
            }
        }
        return texture_from_image(image);
    }();
    return checker;
}

const Texture& scene_texture(const Scene& scene) { return scene.texture ? *scene.texture : builtin_checker_texture(); }

void texture_mode_buffers(const Mesh& mesh, ModeInputs& in, int threads) {
    const std::size_t corners = 3 * mesh.triangles.size();
    if (mesh.corner_uvs.size() != corners) {
        throw InputError("mode texture needs texture coordinates on every corner; " +
                         (mesh.source.empty() ? std::string("the mesh") : mesh.source) +
                         " has none (an OBJ file needs vt indices on every face corner; every built-in shape has them)");
    }
    ModeInputs::Buffer<SurfaceVertex> vertices(corners);
    ModeInputs::Buffer<std::uint32_t> indices(corners);
    // Each corner is written from its inputs alone: the split among threads changes nothing.
    parallel_for(threads, static_cast<long long>(corners), [&](long long c) {
        const std::size_t k = static_cast<std::size_t>(c);
        SurfaceVertex v = in.vertices[mesh.triangles[k / 3][k % 3]];
        const glm::dvec2 uv = mesh.corner_uvs[k];
        v.color = glm::vec3(static_cast<float>(uv.x), static_cast<float>(uv.y), 0.0f);
        vertices[k] = v;
        indices[k] = static_cast<std::uint32_t>(k);
    });
    in.vertices = std::move(vertices);
    in.indices = std::move(indices);
}

namespace modes {

void draw_texture(const Scene& scene, const Camera& camera, Framebuffer& fb) {
    ModeInputs in = prepare_mode_inputs(scene, camera);
    texture_mode_buffers(*scene.mesh, in, scene.state.threads);
    const TextureFragmentShader fs{&scene_texture(scene), scene.texture_sampler, in.phong, in.overlay, scene.lit};
    draw(fb, scene.state, TextureVertexShader{in.view_projection}, fs, std::span<const SurfaceVertex>(in.vertices),
         std::span<const std::uint32_t>(in.indices));
}

}  // namespace modes

}  // namespace baryviz::vis
