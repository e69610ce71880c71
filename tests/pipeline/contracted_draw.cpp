// A translation unit compiled WITH fused multiply-adds (-ffp-contract=fast -mfma -O2, set in
// tests/CMakeLists.txt), as a user's file built with -march=native and no baryviz flags would be:
// its draw() must refuse to run (determinism.hpp). Call only on a CPU with FMA.
//
// The shaders are this file's own (an unnamed namespace), so this draw<> instantiation is not
// merged by the linker with one compiled with the library's flags in another test file.
#include "contracted_draw.hpp"

#include "baryviz/pipeline/draw.hpp"

#include <vector>

namespace baryviz::test {

namespace {

struct ContractedVertexShader {
    using Input = glm::vec4;
    using Output = ShaderVertex<>;
    Output operator()(const glm::vec4& p) const { return {p}; }
};

struct ContractedFragmentShader {
    FragmentResult operator()(const Fragment<ShaderVertex<>>&, glm::vec4& color) const {
        color = glm::vec4(1.0f);
        return FragmentResult::keep;
    }
};

}  // namespace

void draw_in_contracted_translation_unit() {
    Framebuffer fb(16, 16);
    RenderState state;
    state.viewport = {0, 0, 16, 16};
    const std::vector<glm::vec4> vertices = {{-0.5f, -0.5f, 0, 1}, {0.5f, -0.5f, 0, 1}, {0, 0.5f, 0, 1}};
    const std::vector<std::uint32_t> indices = {0, 1, 2};
    draw(fb, state, ContractedVertexShader{}, ContractedFragmentShader{}, std::span<const glm::vec4>(vertices),
         std::span<const std::uint32_t>(indices));
}

}  // namespace baryviz::test
