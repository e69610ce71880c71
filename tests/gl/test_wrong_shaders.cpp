// The comparison catches wrong shaders: GLSL programs with a deliberate mistake (given as source
// overrides, as `--glsl-dir` does) fall outside the tolerance of their mode, while the correct
// ones pass on the same scenes.
#include "gl_test_support.hpp"

#include "baryviz/gl/shader_sources.hpp"

#include <string>

using namespace baryviz;

namespace {

// The embedded file with one piece of text replaced (which must occur exactly once).
std::string edited(const std::string& file, const std::string& from, const std::string& to) {
    std::string text(gl::shader_source(file));
    const std::size_t at = text.find(from);
    REQUIRE(at != std::string::npos);
    REQUIRE(text.find(from, at + 1) == std::string::npos);
    return text.replace(at, from.size(), to);
}

// The verdicts of a correct and a wrong renderer on the same scene of `mode`.
struct Pair {
    gl::Verdict correct, wrong;
};
Pair judge_both(gl::HeadlessRenderer& correct, gl::HeadlessRenderer& wrong, const vis::Scene& s, const vis::RenderMode& mode) {
    const ImageRGBA8 reference = vis::render_image(s, mode);
    const gl::Tolerance t = gl::default_tolerance(mode.name);
    return {gl::judge(reference, correct.render_image(s, mode), t), gl::judge(reference, wrong.render_image(s, mode), t)};
}

gl::HeadlessRenderer* wrong_renderer(const gl::SourceOverrides& overrides) {
    try {
        return new gl::HeadlessRenderer(gl::EglPlatform::surfaceless, overrides);
    } catch (const gl::ContextError& e) {
        test::cannot_run(e.what());
        return nullptr;
    }
}

}  // namespace

TEST_CASE("a fragment shader with two barycentric coordinates swapped is caught") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    std::unique_ptr<gl::HeadlessRenderer> wrong(wrong_renderer(
        {{"barycentric.frag.glsl", edited("barycentric.frag.glsl", "vec4(f.barycentric, 1.0)", "vec4(f.barycentric.yxz, 1.0)")}}));
    if (!wrong) return;
    for (const char* shape_name : {"icosphere", "torus", "cube"}) {
        const test::ShapeScene shape(shape_name);
        const vis::RenderMode& mode = vis::render_mode_by_name("barycentric");
        const Pair p = judge_both(*renderer, *wrong, shape.scene(mode, 128, 128), mode);
        CAPTURE(shape_name);
        CHECK(p.correct.within());
        CHECK_FALSE(p.wrong.within());
        CHECK(p.wrong.comparison.differing_share() > 0.2);  // most covered pixels, not a few
    }
}

TEST_CASE("a geometry stage emitting the corners' coordinates in the wrong order is caught in every region mode") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    // Listing 3 with corner i given e_(2-i): the max diagram's regions land on the wrong vertices.
    std::unique_ptr<gl::HeadlessRenderer> wrong(wrong_renderer(
        {{"wedge.geom.glsl", edited("wedge.geom.glsl", "gs_out.varyings.coords = corner;", "gs_out.varyings.coords = corner.zyx;")}}));
    if (!wrong) return;
    const test::ShapeScene shape("bumpy-sphere");
    for (const char* name : {"max-diagram", "vertex-flat", "curvature-constant", "edge-regions", "edge-linear"}) {
        const vis::RenderMode& mode = vis::render_mode_by_name(name);
        const Pair p = judge_both(*renderer, *wrong, shape.scene(mode, 128, 128), mode);
        CAPTURE(name);
        CHECK(p.correct.within());
        CHECK_FALSE(p.wrong.within());
    }
}

TEST_CASE("lighting without the two-sided normal and a primitive id off by one are caught") {
    BARYVIZ_REQUIRE_LLVMPIPE(renderer);
    std::unique_ptr<gl::HeadlessRenderer> wrong(wrong_renderer({
        {"phong_model.glsl", edited("phong_model.glsl", "return dot3(n, u.eye - p) < 0.0 ? -n : n;", "return n;")},
        {"primitive_id.frag.glsl", edited("primitive_id.frag.glsl", "uint v = id + 1u;", "uint v = id;")},
    }));
    if (!wrong) return;
    // Seen down its axis, the open cylinder shows its inside, whose normals face away from the eye.
    const test::ShapeScene shape("cylinder");
    for (const char* name : {"phong", "primitive-id"}) {
        const vis::RenderMode& mode = vis::render_mode_by_name(name);
        vis::Scene s = shape.scene(mode, 128, 128);
        const Pair p = judge_both(*renderer, *wrong, s, mode);
        CAPTURE(name);
        CHECK(p.correct.within());
        CHECK_FALSE(p.wrong.within());
    }
}
