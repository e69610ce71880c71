#pragma once
// The fixed-function state of a draw: viewport, snapping precision, culling, depth, tiling.
//
// Conventions (the same as OpenGL's, so a GPU render of the same scene is comparable):
//   * clip space -> normalized device coordinates by division by w;
//   * window x = (x_ndc + 1) * width/2 + x0, window y = (y_ndc + 1) * height/2 + y0, with the
//     origin at the BOTTOM-left corner of the framebuffer and y pointing up;
//   * window depth = z_ndc * 0.5 + 0.5 (glDepthRange(0, 1)); near and far clipping at z = ±w;
//   * pixel (x, y) has its centre at (x + 0.5, y + 0.5);
//   * front faces are counter-clockwise in window coordinates (glFrontFace(GL_CCW)).
#include <cstdint>

namespace baryviz {

enum class CullMode : std::uint8_t { none, back, front };
enum class DepthTest : std::uint8_t { off, less, less_equal, always };

// Tile sizes accepted (RenderState::tile_size, always even): tiles start on even pixels so
// that no 2×2 quad straddles two tiles, and 2 is one quad. 1024 is a bound on what is
// accepted, not a limit of the rasterizer (larger tiles would only leave threads idle).
inline constexpr int kMinTileSize = 2;
inline constexpr int kMaxTileSize = 1024;

struct Viewport {
    int x = 0, y = 0;           // lower-left corner, in pixels
    int width = 0, height = 0;  // in pixels
};

struct RenderState {
    Viewport viewport;

    // Window coordinates are snapped to 1/2^subpixel_bits of a pixel before coverage,
    // culling and barycentric setup (see fixed_point.hpp). 8 matches llvmpipe and
    // D3D-class GPUs; OpenGL allows as few as 4 (query GL_SUBPIXEL_BITS on your GPU).
    int subpixel_bits = 8;

    CullMode cull = CullMode::none;
    DepthTest depth_test = DepthTest::less;
    bool depth_write = true;

    // Square screen tiles, in pixels; an even number from kMinTileSize to kMaxTileSize. The
    // image does not depend on it, only the speed does.
    int tile_size = 64;

    // Worker threads for the parallel stages; 0 means "as many as OpenMP offers". The image
    // does not depend on it.
    int threads = 0;
};

}  // namespace baryviz
