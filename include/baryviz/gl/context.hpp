#pragma once
// Headless OpenGL: an EGL context with no window, for rendering into framebuffer objects.
//
// The context is desktop OpenGL 3.3 core profile (or newer, as the driver gives it), made
// current on the calling thread with no surface (EGL_KHR_surfaceless_context); everything is
// drawn into an OffscreenTarget (offscreen_target.hpp). EGL and GL entry points are loaded
// with libepoxy.
//
// Which EGL platform (environment variable BARYVIZ_EGL_PLATFORM, or the constructor argument):
//   device       the EGL device platform (EGL_EXT_platform_device): the first device that
//                makes a context, hardware devices before Mesa's software device -- how a
//                headless NVIDIA GPU is reached;
//   surfaceless  Mesa's surfaceless platform (EGL_PLATFORM_SURFACELESS_MESA): Mesa's drivers,
//                llvmpipe when GALLIUM_DRIVER=llvmpipe or no GPU is present -- what CI uses;
//   auto         (the default) device first, then surfaceless.
//
// When no context can be made (no libEGL, no driver, no usable device) the constructor throws
// ContextError with one line saying what failed; the command-line tool prints it and exits 2,
// the tests skip with that message.
#include "baryviz/util/error.hpp"

#include <memory>
#include <string>
#include <string_view>

namespace baryviz::gl {

// No OpenGL context could be made (an environment problem, reported like bad input).
class ContextError : public InputError {
public:
    explicit ContextError(const std::string& message) : InputError(message) {}
};

enum class EglPlatform { automatic, device, surfaceless };

// Parses "auto", "device" or "surfaceless"; throws InputError otherwise.
EglPlatform parse_egl_platform(std::string_view text);
// BARYVIZ_EGL_PLATFORM, or automatic when unset.
EglPlatform egl_platform_from_environment();

// What is rendering: glGetString's answers and GL_SUBPIXEL_BITS.
struct GlInfo {
    std::string renderer;      // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string vendor;        // GL_VENDOR
    std::string version;       // GL_VERSION
    std::string glsl_version;  // GL_SHADING_LANGUAGE_VERSION
    std::string platform;      // how the context was made, e.g. "EGL surfaceless (Mesa)"
    int subpixel_bits = 0;     // GL_SUBPIXEL_BITS: compare with RenderState::subpixel_bits

    bool is_llvmpipe() const { return renderer.find("llvmpipe") != std::string::npos; }
};

// The GlInfo of the context current on this thread (platform left empty).
GlInfo query_gl_info();

class HeadlessContext {
public:
    explicit HeadlessContext(EglPlatform platform = egl_platform_from_environment());
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    // Makes the context current on the calling thread (the constructor already did).
    void make_current() const;
    const GlInfo& info() const { return info_; }

private:
    struct Egl;
    std::unique_ptr<Egl> egl_;
    GlInfo info_;
};

}  // namespace baryviz::gl
