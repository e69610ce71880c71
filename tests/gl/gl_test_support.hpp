#pragma once
// Helpers for the OpenGL tests: Mesa's llvmpipe in a headless EGL context (the renderer the
// documented tolerances were measured on), skipping with a message where none can be made, and
// scenes of the built-in shapes.
//
// Every test process renders on llvmpipe: GALLIUM_DRIVER=llvmpipe, LIBGL_ALWAYS_SOFTWARE=1 and
// BARYVIZ_EGL_PLATFORM=surfaceless are set before the first context (and inherited by the
// `baryviz` processes the CLI tests start). Without a context the tests pass with a MESSAGE
// saying why -- unless BARYVIZ_REQUIRE_GL=1 (CI sets it), where that is a failure.
#include <doctest/doctest.h>

#include "baryviz/gl/headless.hpp"
#include "baryviz/gl/tolerance.hpp"
#include "baryviz/mesh/shapes.hpp"
#include "baryviz/vis/builtin_data.hpp"
#include "baryviz/vis/mesh_geometry.hpp"
#include "baryviz/vis/scene.hpp"

#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

namespace baryviz::test {

inline void use_llvmpipe_environment() {
    ::setenv("GALLIUM_DRIVER", "llvmpipe", 1);
    ::setenv("LIBGL_ALWAYS_SOFTWARE", "1", 1);
    ::setenv("BARYVIZ_EGL_PLATFORM", "surfaceless", 1);
}

inline bool gl_required() {
    const char* v = std::getenv("BARYVIZ_REQUIRE_GL");
    return v != nullptr && std::string(v) == "1";
}

// Reports why the GL tests cannot run: a skip, or a failure under BARYVIZ_REQUIRE_GL=1.
inline void cannot_run(const std::string& why) {
    if (gl_required()) {
        FAIL_CHECK("OpenGL required (BARYVIZ_REQUIRE_GL=1) but: " << why);
    } else {
        MESSAGE("skipped: " << why);
    }
}

// The process's llvmpipe renderer, or nullptr after cannot_run() (the test then returns). It is
// never destroyed: at exit, Mesa's own clean-up may already have run.
inline gl::HeadlessRenderer* llvmpipe() {
    static gl::HeadlessRenderer* renderer = nullptr;
    static std::string failure;
    if (renderer == nullptr && failure.empty()) {
        use_llvmpipe_environment();
        try {
            auto made = std::make_unique<gl::HeadlessRenderer>(gl::EglPlatform::surfaceless);
            if (made->info().is_llvmpipe()) {
                renderer = made.release();
            } else {
                failure = "the renderer is " + made->info().renderer + ", not llvmpipe (the tolerances are llvmpipe's)";
            }
        } catch (const gl::ContextError& e) {
            failure = e.what();
        }
    }
    if (renderer == nullptr) cannot_run(failure);
    return renderer;
}

// llvmpipe's viewport transform is one fused multiply-add only on a CPU with FMA (x86-64 from
// Haswell on); the reference always fuses (pipeline/fixed_point.hpp). Bit-identical coverage is
// expected only there.
inline bool llvmpipe_fuses_viewport_transform() {
#if defined(__x86_64__) || defined(__i386__)
    if (std::getenv("GALLIUM_OVERRIDE_CPU_CAPS") != nullptr) return false;
    return __builtin_cpu_supports("fma");
#else
    return true;
#endif
}

#define BARYVIZ_REQUIRE_FMA()                                                                        \
    if (!::baryviz::test::llvmpipe_fuses_viewport_transform()) {                                     \
        MESSAGE("skipped: this CPU has no FMA, so llvmpipe's viewport transform rounds twice and "   \
                "coverage may differ by a sub-pixel step from the reference's");                     \
        return;                                                                                      \
    }

#define BARYVIZ_REQUIRE_LLVMPIPE(name)                     \
    gl::HeadlessRenderer* name = ::baryviz::test::llvmpipe(); \
    if (name == nullptr) return

// A built-in shape with its geometry, kept together (Scene points into both).
struct ShapeScene {
    Mesh mesh;
    vis::MeshGeometry geometry;
    vis::Scene defaults;  // made once (copying it is cheaper than building the default lighting)
    explicit ShapeScene(const std::string& spec) : mesh(make_shape(spec)), geometry(vis::build_mesh_geometry(mesh)) {}

    // The default scene of `mode` at width × height: its default data, everything else default.
    vis::Scene scene(const vis::RenderMode& mode, int width, int height) const {
        vis::Scene s = defaults;
        s.mesh = &mesh;
        s.geometry = &geometry;
        s.width = width;
        s.height = height;
        if (!mode.default_data.empty()) s.data = vis::builtin_data(geometry, mode.default_data);
        return s;
    }
};

// The reference and the GL image of one scene, judged with the mode's default tolerance.
struct Judged {
    ImageRGBA8 reference, gl;
    gl::Verdict verdict;
};
inline Judged judge_scene(gl::HeadlessRenderer& r, const vis::Scene& scene, const vis::RenderMode& mode,
                          std::optional<gl::Tolerance> tolerance = std::nullopt) {
    Judged j;
    j.reference = vis::render_image(scene, mode);
    j.gl = r.render_image(scene, mode);
    j.verdict = gl::judge(j.reference, j.gl, tolerance ? *tolerance : gl::default_tolerance(mode.name));
    return j;
}

}  // namespace baryviz::test
