#pragma once
// Fragment operations: the fixed-function tests and writes around the fragment shader (GL 4.6
// §14.9 early per-fragment tests, §17.3 per-fragment operations; the Khronos CTS reference
// renderer's rrFragmentOperations), one fragment at a time.
//
// Does:
//   * the early fragment tests, before the shader: today the depth test alone;
//   * the writes of a fragment the shader kept: depth (when the test and depth writes are on),
//     then colour, converted to the target's format (framebuffer.hpp).
// Does NOT:
//   * compute coverage or a fragment's depth (tile_raster.hpp: it passes the window depth in);
//   * run the shader, or know about quads and helper lanes: a helper lane never gets here;
//   * scissor, stencil, blending or multisampling: not implemented. They belong here, in GL's
//     order: the scissor and stencil tests before the depth test in early_tests, blending in
//     write; a sample mask and a depth per sample would join FragmentSite, the facing
//     (for two-sided stencil) too. Two cautions for whoever adds them: a scissor rectangle is
//     cheapest folded into TileGrid::scissor (bin.hpp), so nothing outside it is binned or
//     visited; and stencil operations WRITE, also for fragments that fail (sfail, zfail), but
//     under GL's default late-test rules a fragment the shader discards writes nothing -- so
//     stencil updates must wait for the shader's verdict (in write, or a new step for failed
//     fragments), and a failed fragment whose update is not KEEP must still be shaded when the
//     shader may discard. early_tests is not const for that reason.
//
// Why the depth test is always early: the fragment shaders of this pipeline cannot write depth,
// so testing before the shader gives the same pixels as GL's late test (nothing is written in
// between), and an occluded fragment is never shaded.
#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/pipeline/render_state.hpp"

#include <glm/vec4.hpp>

namespace baryviz::detail {

inline bool depth_passes(DepthTest test, float z, float stored) {
    return test == DepthTest::always || test == DepthTest::off || (test == DepthTest::less && z < stored) ||
           (test == DepthTest::less_equal && z <= stored);
}

// What the fragment operations see of a fragment: its pixel and its window depth, in [0, 1].
struct FragmentSite {
    int x, y;
    float z;
};

// The fragment operations of one draw on one framebuffer. One per raster task (a tile): it
// keeps the state it needs by value (one load, not two, after each colour store, which the
// compiler must assume can alias anything).
class FragmentOps {
public:
    FragmentOps(Framebuffer& fb, const RenderState& state)
        : fb_(fb), depth_test_(state.depth_test), depth_write_(state.depth_test != DepthTest::off && state.depth_write) {}

    // Whether any test runs before the shader; when not, every covered fragment passes and
    // tile_raster need not compute depth before interpolating.
    bool early_tests_enabled() const { return depth_test_ != DepthTest::off; }

    // The early tests of one covered fragment (only called when early_tests_enabled()).
    bool early_tests(const FragmentSite& s) { return depth_passes(depth_test_, s.z, fb_.depth(s.x, s.y)); }

    // The writes of a fragment that passed the early tests and that the shader kept.
    void write(const FragmentSite& s, const glm::vec4& color) {
        if (depth_write_) fb_.set_depth(s.x, s.y, s.z);
        fb_.write_color(s.x, s.y, color);
    }

private:
    Framebuffer& fb_;
    DepthTest depth_test_;
    bool depth_write_;  // the depth test is on and depth writes are enabled
};

}  // namespace baryviz::detail
