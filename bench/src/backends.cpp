// The benchmark's renderers (backends.hpp).
#include "backends.hpp"

#include "baryviz/pipeline/instruction_set.hpp"
#include "baryviz/util/error.hpp"

#ifdef BARYVIZ_HAVE_OPENGL
#include "baryviz/gl/headless.hpp"
#endif

namespace baryviz::bench {

namespace {

class CpuSource final : public FrameSource {
public:
    explicit CpuSource(const PreparedScene& p) : p_(p) {}
    ImageRGBA8 frame() override { return vis::render_image(p_.scene, *p_.mode); }
    // Which build of the raster stage ran (pipeline/instruction_set.hpp): the same pixels, not the
    // same speed.
    std::string renderer() const override {
        return raster_uses_avx2(p_.scene.state) ? "baryviz reference (CPU, AVX2 raster build)"
                                                : "baryviz reference (CPU, baseline raster build)";
    }

private:
    const PreparedScene& p_;
};

#ifdef BARYVIZ_HAVE_OPENGL
class GlSource final : public FrameSource {
public:
    explicit GlSource(const PreparedScene& p) : p_(p), renderer_(gl::EglPlatform::surfaceless) {}
    ImageRGBA8 frame() override { return renderer_.render_image(p_.scene, *p_.mode); }
    std::string renderer() const override { return renderer_.info().renderer; }

private:
    const PreparedScene& p_;
    gl::HeadlessRenderer renderer_;
};
#endif

}  // namespace

bool gl_backend_built() {
#ifdef BARYVIZ_HAVE_OPENGL
    return true;
#else
    return false;
#endif
}

std::unique_ptr<FrameSource> make_frame_source(const std::string& backend, const PreparedScene& scene) {
    if (backend == "cpu") return std::make_unique<CpuSource>(scene);
    if (backend != "gl") throw InputError("--backend: expected cpu or gl, got '" + backend + "'");
#ifdef BARYVIZ_HAVE_OPENGL
    return std::make_unique<GlSource>(scene);
#else
    throw InputError("--backend gl: the OpenGL backend is not built");
#endif
}

}  // namespace baryviz::bench
