#include "baryviz/pipeline/draw.hpp"

#include <cmath>

namespace baryviz::detail {

void validate_render_state(const RenderState& state, const Framebuffer& fb) {
    (void)fb;
    if (state.subpixel_bits < kMinSubpixelBits || state.subpixel_bits > kMaxSubpixelBits) {
        throw InputError("sub-pixel bits must be between " + std::to_string(kMinSubpixelBits) + " and " +
                         std::to_string(kMaxSubpixelBits) + ", got " + std::to_string(state.subpixel_bits));
    }
    if (state.tile_size < kMinTileSize || state.tile_size > kMaxTileSize || state.tile_size % 2 != 0) {
        throw InputError("tile size must be an even number from " + std::to_string(kMinTileSize) + " to " +
                         std::to_string(kMaxTileSize) + ", got " + std::to_string(state.tile_size));
    }
    if (state.viewport.width < 1 || state.viewport.height < 1 || state.viewport.width > kMaxFramebufferSide ||
        state.viewport.height > kMaxFramebufferSide) {
        throw InputError("viewport " + std::to_string(state.viewport.width) + "x" +
                         std::to_string(state.viewport.height) + " is out of range");
    }
    if (state.scissor.width < 0 || state.scissor.height < 0) {
        throw InputError("scissor rectangle " + std::to_string(state.scissor.width) + "x" +
                         std::to_string(state.scissor.height) + " has a negative side");
    }
    if (!std::isfinite(state.polygon_offset.factor) || !std::isfinite(state.polygon_offset.units)) {
        throw InputError("polygon offset factor and units must be finite");
    }
    if (std::isnan(state.min_sample_shading)) throw InputError("min sample shading must be a number in [0, 1], got NaN");
    if (state.threads < 0) throw InputError("thread count must be 0 (automatic) or positive");
}

}  // namespace baryviz::detail
