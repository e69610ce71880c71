#pragma once
// What mode `texture` (shaders/texture.hpp) draws with: the texture (a PNG, an OBJ material's
// map_Kd, or the built-in checker), and the vertex buffer with one vertex per triangle corner,
// so that a texture seam (two UVs at one position) is kept.
//
// Texture images: a PNG read with the project's reader (image/png.hpp: any colour type to RGBA8)
// becomes an RGBA8 TEXTURE_2D with its whole mip chain (Texture::generate_mipmaps, GL 4.6
// §8.14.4: the box filter texture.hpp documents). Row order: the image's BOTTOM row is the
// texture's t = 0 row (GL's lower-left origin, and the convention of OBJ's `vt` lines: v = 0 at
// the bottom of the image), so a PNG appears upright on a quad with UV (0, 0) at its lower left.
//
// The built-in checker (`--texture checker`, and what a scene without a texture is drawn with):
// 256 × 256 RGBA8, 8 × 8 squares of 32 × 32 texels; the square (i, j) = (⌊32·s⌋ / 32, ...) that
// holds texel (x, y) is i = ⌊x / 32⌋, j = ⌊y / 32⌋, light (230, 230, 230) when i + j is even,
// else blue (60, 100, 170); alpha 255. Every level down to 8 × 8 is then the same pattern exactly
// (a box of one colour averages to itself); from 4 × 4 on the squares blend.
//
// What it does NOT do: several textures per mesh (one material's map_Kd: load.hpp), alpha, sRGB.
//
// Bad input (a one-line baryviz::InputError): a PNG that cannot be read (missing, not a PNG,
// corrupt: png.hpp's message, which names the file), an image larger than the texture limits
// (texture.hpp: kMaxTextureSize per side, kMaxTextureTexels over the chain; the PNG reader's
// max_pixels first), a mesh without texture coordinates on every corner (texture_mode_buffers).
#include "baryviz/image/image.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/texture/texture.hpp"
#include "baryviz/vis/mode_inputs.hpp"
#include "baryviz/vis/scene.hpp"

#include <string>
#include <string_view>

namespace baryviz::vis {

// The name `--texture` takes for the built-in checker.
inline constexpr std::string_view kBuiltinCheckerName = "checker";

// An RGBA8 2-D texture of `image` (rows flipped as above) with its mip chain generated.
Texture texture_from_image(const ImageRGBA8& image);
// read_png(path, limits), then texture_from_image. InputError naming the file on failure.
Texture read_texture_png(const std::string& path, const PngReadLimits& limits = {});
// The checker above (built once, thread-safe).
const Texture& builtin_checker_texture();
// scene.texture, or the checker when the scene has none.
const Texture& scene_texture(const Scene& scene);

// Replaces in.vertices and in.indices (prepare_mode_inputs' shared vertices) by one vertex per
// triangle corner: vertex 3t + c is in.vertices[triangle t's corner c] with color = (u, v, 0) of
// mesh.corner_uvs[3t + c] (double to float, round to nearest), and indices 0 .. 3T − 1. InputError
// (naming mesh.source) when the mesh has no corner UVs. `threads` as parallel_for's.
void texture_mode_buffers(const Mesh& mesh, ModeInputs& in, int threads = 0);

namespace modes {
// Mode `texture`'s draw function (src/vis/mode_texture.cpp), registered in render.cpp.
void draw_texture(const Scene& scene, const Camera& camera, Framebuffer& fb);
}  // namespace modes

}  // namespace baryviz::vis
