// The stage concepts draw() requires (shader.hpp): they accept well-formed stages, and reject a
// stage of the wrong shape at draw()'s call rather than deep inside the pipeline.
#include "window_triangles.hpp"

#include <doctest/doctest.h>

#include <set>
#include <vector>

using namespace baryviz;

// README's "Writing your own shaders" listing, at global scope as there: a user's
// `struct VertexShader` beside `using namespace baryviz;` must not collide with the library's
// names (it did while the concepts were called VertexShader, GeometryShader, FragmentShader).
namespace readme {
struct Color {
    glm::vec4 color;
};
struct Coords {
    glm::vec3 coords;
};
struct Wedges {
    std::array<glm::vec4, 3> wedge;
};
using VsOut = ShaderVertex<Color>;
using GsOut = ShaderVertex<Coords, None, Wedges>;
}  // namespace readme

struct VertexShader {
    struct Input {
        glm::vec3 position;
        glm::vec4 color;
    };
    using Output = readme::VsOut;
    glm::mat4 mvp;
    Output operator()(const Input& in) const { return {mvp * glm::vec4(in.position, 1), {in.color}}; }
};
struct GeometryShader {
    using Output = readme::GsOut;
    void operator()(const std::array<readme::VsOut, 3>& in, std::uint32_t, Emitter<readme::GsOut>& out) const {
        const readme::Wedges w{{in[0].smooth.color, in[1].smooth.color, in[2].smooth.color}};
        const glm::vec3 corner[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        for (int i = 0; i < 3; ++i) out.emit_vertex({in[i].position, {corner[i]}, {}, w});
        out.end_primitive();
    }
};
struct FragmentShader {
    FragmentResult operator()(const Fragment<readme::GsOut>& f, glm::vec4& color) const {
        const glm::vec3& c = f.smooth.coords;
        color = f.flat.wedge[c.x > c.y ? (c.x > c.z ? 0 : 2) : (c.y > c.z ? 1 : 2)];
        return FragmentResult::keep;
    }
};

namespace {

// --- Accepted -------------------------------------------------------------------------------
static_assert(ShaderOutput<ShaderVertex<>>);
static_assert(ShaderOutput<readme::VsOut> && ShaderOutput<readme::GsOut>);
static_assert(VertexStage<::VertexShader>);
static_assert(GeometryStage<::GeometryShader, ::VertexShader::Output>);
static_assert(FragmentStage<::FragmentShader, ::GeometryShader::Output>);
static_assert(VertexStage<test::WindowSpaceVertexShader>);
static_assert(GeometryStage<PassThroughGeometry<ShaderVertex<>>, ShaderVertex<>>);
static_assert(FragmentStage<test::CountingFragmentShader, test::WindowSpaceVertexShader::Output>);

// --- Rejected: fragment stages --------------------------------------------------------------
// The old convention (`return false` = discard): a bool is not reinterpreted.
struct BoolFragment {
    bool operator()(const Fragment<ShaderVertex<>>&, glm::vec4&) const;
};
static_assert(!FragmentStage<BoolFragment, ShaderVertex<>>);
struct IntFragment {
    int operator()(const Fragment<ShaderVertex<>>&, glm::vec4&) const;
};
static_assert(!FragmentStage<IntFragment, ShaderVertex<>>);
// A fragment stage for another vertex type than the one it is given.
static_assert(!FragmentStage<::FragmentShader, readme::VsOut>);

// --- Rejected: vertex stages ----------------------------------------------------------------
// Output is not a ShaderVertex: a bare position...
struct PositionOnlyVertex {
    using Input = glm::vec3;
    using Output = glm::vec4;
    Output operator()(const Input& p) const;
};
static_assert(!ShaderOutput<glm::vec4>);
static_assert(!VertexStage<PositionOnlyVertex>);
// ...or a look-alike with the same members.
struct LookAlike {
    using Smooth = None;
    using NoPerspective = None;
    using Flat = None;
    glm::vec4 position;
    Smooth smooth;
    NoPerspective noperspective;
    Flat flat;
};
struct LookAlikeVertex {
    using Input = glm::vec3;
    using Output = LookAlike;
    Output operator()(const Input& p) const;
};
static_assert(!ShaderOutput<LookAlike>);
static_assert(!VertexStage<LookAlikeVertex>);
// A ShaderVertex whose blocks break the rules fails the concept (not ShaderVertex's static_assert,
// which would fire only on instantiating it).
struct NotTriviallyCopyable {
    std::vector<float> values;
};
struct NotFloats {
    char c;
};
static_assert(!ShaderOutput<ShaderVertex<NotTriviallyCopyable>>);
static_assert(!ShaderOutput<ShaderVertex<None, NotFloats>>);
static_assert(!ShaderOutput<ShaderVertex<None, None, NotTriviallyCopyable>>);
// operator() returns something else than its Output, or there is no Output.
struct WrongReturnVertex {
    using Input = glm::vec3;
    using Output = ShaderVertex<>;
    glm::vec4 operator()(const Input& p) const;
};
static_assert(!VertexStage<WrongReturnVertex>);
struct NoOutputVertex {
    using Input = glm::vec3;
    ShaderVertex<> operator()(const Input& p) const;
};
static_assert(!VertexStage<NoOutputVertex>);

// --- Rejected: geometry stages --------------------------------------------------------------
// Emits through an Emitter of another type than its Output.
struct WrongEmitterGeometry {
    using Output = readme::GsOut;
    void operator()(const std::array<readme::VsOut, 3>&, std::uint32_t, Emitter<readme::VsOut>&) const;
};
static_assert(!GeometryStage<WrongEmitterGeometry, readme::VsOut>);
// Its Output is not a ShaderVertex (with a matching emitter, so only the Output is wrong).
struct PositionOnlyGeometry {
    using Output = glm::vec4;
    void operator()(const std::array<readme::VsOut, 3>&, std::uint32_t, Emitter<glm::vec4>&) const;
};
static_assert(!GeometryStage<PositionOnlyGeometry, readme::VsOut>);
// Takes triangles of another vertex type than the vertex stage's Output.
static_assert(!GeometryStage<::GeometryShader, ShaderVertex<>>);

}  // namespace

TEST_CASE("README's listing draws the max diagram: every pixel is one of the three vertex colours") {
    constexpr int size = 32;
    Framebuffer fb(size, size);
    RenderState state;
    state.viewport = {0, 0, size, size};
    const std::vector<::VertexShader::Input> vertices = {{{-1.0f, -1.0f, 0.0f}, {1, 0, 0, 1}},
                                                         {{1.0f, -1.0f, 0.0f}, {0, 1, 0, 1}},
                                                         {{-1.0f, 1.0f, 0.0f}, {0, 0, 1, 1}}};
    const std::vector<std::uint32_t> indices = {0, 1, 2};
    draw(fb, state, ::VertexShader{glm::mat4(1.0f)}, ::GeometryShader{}, ::FragmentShader{},
         std::span<const ::VertexShader::Input>(vertices), std::span<const std::uint32_t>(indices));
    const ImageRGBA8 image = fb.read_rgba8();
    const auto& rgba = image.pixels;
    std::set<std::uint32_t> colors;
    for (std::size_t i = 0; i < rgba.size(); i += 4) {
        colors.insert(std::uint32_t{rgba[i]} << 16 | std::uint32_t{rgba[i + 1]} << 8 | rgba[i + 2]);
    }
    CHECK(colors == std::set<std::uint32_t>{0x000000, 0xFF0000, 0x00FF00, 0x0000FF});  // background and the three
}
