// Headless EGL contexts (context.hpp): the device platform, Mesa's surfaceless platform, and the
// GlInfo query.
#include "baryviz/gl/context.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace baryviz::gl {

namespace {

std::string egl_error_name(EGLint code) {
    switch (code) {
        case EGL_SUCCESS: return "EGL_SUCCESS";
        case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
        case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
        case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
        case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
        case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
        case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
        case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
        case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
        case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
        default: return "EGL error " + std::to_string(code);
    }
}

std::string failed(const char* what) { return std::string(what) + " failed (" + egl_error_name(eglGetError()) + ")"; }

bool has_word(const char* list, std::string_view word) {
    if (list == nullptr) return false;
    const std::string_view s(list);
    for (std::size_t pos = 0; (pos = s.find(word, pos)) != std::string_view::npos; pos += word.size()) {
        const bool starts = pos == 0 || s[pos - 1] == ' ';
        const bool ends = pos + word.size() == s.size() || s[pos + word.size()] == ' ';
        if (starts && ends) return true;
    }
    return false;
}

// eglInitialize/eglTerminate are not reference-counted: a display shared by two contexts is
// terminated when the last one goes.
std::map<EGLDisplay, int>& display_users() {
    static std::map<EGLDisplay, int> users;
    return users;
}

}  // namespace

struct HeadlessContext::Egl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;

    // Initializes `d` and makes a current GL 3.3 core context on it. Returns "" or why not.
    std::string try_display(EGLDisplay d) {
        if (d == EGL_NO_DISPLAY) return failed("eglGetPlatformDisplay");
        EGLint major = 0, minor = 0;
        if (!eglInitialize(d, &major, &minor)) return failed("eglInitialize");
        ++display_users()[d];
        display = d;
        if (!eglBindAPI(EGL_OPENGL_API)) return failed("eglBindAPI(EGL_OPENGL_API)");
        const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                            EGL_NONE};
        EGLConfig config = EGL_NO_CONFIG_KHR;
        EGLint count = 0;
        if (!eglChooseConfig(d, config_attributes, &config, 1, &count) || count < 1) {
            if (!epoxy_has_egl_extension(d, "EGL_KHR_no_config_context")) return "no EGL config renders desktop OpenGL";
            config = EGL_NO_CONFIG_KHR;
        }
        const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                                             3,
                                             EGL_CONTEXT_MINOR_VERSION,
                                             3,
                                             EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                             EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                             EGL_NONE};
        context = eglCreateContext(d, config, EGL_NO_CONTEXT, context_attributes);
        if (context == EGL_NO_CONTEXT) return failed("eglCreateContext(OpenGL 3.3 core)");
        if (!eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) return failed("eglMakeCurrent(no surface)");
        return "";
    }

    void release() {
        if (display == EGL_NO_DISPLAY) return;
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
        if (--display_users()[display] == 0) {
            display_users().erase(display);
            eglTerminate(display);
        }
        display = EGL_NO_DISPLAY;
        context = EGL_NO_CONTEXT;
    }
};

EglPlatform parse_egl_platform(std::string_view text) {
    if (text == "auto") return EglPlatform::automatic;
    if (text == "device") return EglPlatform::device;
    if (text == "surfaceless") return EglPlatform::surfaceless;
    throw InputError("EGL platform: expected auto, device or surfaceless, got '" + std::string(text) + "'");
}

EglPlatform egl_platform_from_environment() {
    const char* value = std::getenv("BARYVIZ_EGL_PLATFORM");
    if (value == nullptr || *value == '\0') return EglPlatform::automatic;
    try {
        return parse_egl_platform(value);
    } catch (const InputError& e) {
        throw InputError(std::string("BARYVIZ_EGL_PLATFORM: ") + e.what());
    }
}

GlInfo query_gl_info() {
    auto text = [](GLenum name) {
        const auto* s = reinterpret_cast<const char*>(glGetString(name));
        return std::string(s ? s : "");
    };
    GlInfo info;
    info.renderer = text(GL_RENDERER);
    info.vendor = text(GL_VENDOR);
    info.version = text(GL_VERSION);
    info.glsl_version = text(GL_SHADING_LANGUAGE_VERSION);
    GLint bits = 0;
    glGetIntegerv(GL_SUBPIXEL_BITS, &bits);
    info.subpixel_bits = bits;
    return info;
}

HeadlessContext::HeadlessContext(EglPlatform platform) : egl_(std::make_unique<Egl>()) {
    if (!epoxy_has_egl()) throw ContextError("no OpenGL context: libEGL.so.1 cannot be loaded (Debian: libegl1 and libegl-mesa0)");
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    std::vector<std::string> reasons;

    auto try_device_platform = [&]() -> bool {
        const bool enumeration =
            has_word(client, "EGL_EXT_device_enumeration") || has_word(client, "EGL_EXT_device_base");
        if (!has_word(client, "EGL_EXT_platform_device") || !enumeration) {
            reasons.push_back("device platform: EGL_EXT_platform_device not offered");
            return false;
        }
        EGLint count = 0;
        if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) {
            reasons.push_back("device platform: no EGL device");
            return false;
        }
        std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
        eglQueryDevicesEXT(count, devices.data(), &count);
        devices.resize(static_cast<std::size_t>(count));
        auto is_software = [](EGLDeviceEXT d) {
            return has_word(eglQueryDeviceStringEXT(d, EGL_EXTENSIONS), "EGL_MESA_device_software");
        };
        std::stable_partition(devices.begin(), devices.end(), [&](EGLDeviceEXT d) { return !is_software(d); });
        for (std::size_t i = 0; i < devices.size(); ++i) {
            const std::string why =
                egl_->try_display(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr));
            if (why.empty()) {
                info_.platform = std::string("EGL device ") + std::to_string(i) + (is_software(devices[i]) ? " (software)" : "");
                return true;
            }
            egl_->release();
            reasons.push_back("device " + std::to_string(i) + ": " + why);
        }
        return false;
    };
    auto try_surfaceless_platform = [&]() -> bool {
        if (!has_word(client, "EGL_MESA_platform_surfaceless")) {
            reasons.push_back("surfaceless platform: EGL_MESA_platform_surfaceless not offered");
            return false;
        }
        const std::string why =
            egl_->try_display(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
        if (why.empty()) {
            info_.platform = "EGL surfaceless (Mesa)";
            return true;
        }
        egl_->release();
        reasons.push_back("surfaceless platform: " + why);
        return false;
    };

    bool made = false;
    if (platform != EglPlatform::surfaceless) made = try_device_platform();
    if (!made && platform != EglPlatform::device) made = try_surfaceless_platform();
    if (!made) {
        std::string all;
        for (const std::string& r : reasons) all += (all.empty() ? "" : "; ") + r;
        throw ContextError("no OpenGL 3.3 context: " + all);
    }
    const std::string platform_name = info_.platform;
    info_ = query_gl_info();
    info_.platform = platform_name;
}

HeadlessContext::~HeadlessContext() { egl_->release(); }

void HeadlessContext::make_current() const {
    if (!eglMakeCurrent(egl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, egl_->context)) {
        throw ContextError(failed("eglMakeCurrent"));
    }
}

}  // namespace baryviz::gl
