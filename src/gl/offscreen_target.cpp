// Framebuffer objects and read-back (offscreen_target.hpp).
#include "baryviz/gl/offscreen_target.hpp"

#include "baryviz/util/error.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

namespace baryviz::gl {

OffscreenTarget::OffscreenTarget(int width, int height) : width_(width), height_(height) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width < 1 || height < 1 || width > max_size || height > max_size) {
        throw InputError("OpenGL: image size " + std::to_string(width) + "x" + std::to_string(height) +
                         " outside 1.." + std::to_string(max_size) + " (GL_MAX_RENDERBUFFER_SIZE)");
    }
    glGenRenderbuffers(1, &color_);
    glBindRenderbuffer(GL_RENDERBUFFER, color_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH32F_STENCIL8, width, height);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("OpenGL: RGBA8 + DEPTH32F_STENCIL8 framebuffer incomplete (status " +
                                 std::to_string(status) + ")");
    }
}

OffscreenTarget::OffscreenTarget(int width, int height, int samples) : width_(width), height_(height) {
    GLint max_size = 0, max_samples = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    if (width < 1 || height < 1 || width > max_size || height > max_size) {
        throw InputError("OpenGL: image size " + std::to_string(width) + "x" + std::to_string(height) +
                         " outside 1.." + std::to_string(max_size) + " (GL_MAX_RENDERBUFFER_SIZE)");
    }
    if (samples < 1 || samples > max_samples) {
        throw InputError("OpenGL: " + std::to_string(samples) + " samples outside 1.." + std::to_string(max_samples) +
                         " (GL_MAX_SAMPLES)");
    }
    glGenTextures(1, &color_texture_);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, color_texture_);
    glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, width, height, GL_TRUE);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH32F_STENCIL8, width, height);
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE, color_texture_, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, depth_);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("OpenGL: multisampled RGBA8 + DEPTH32F_STENCIL8 framebuffer incomplete (status " +
                                 std::to_string(status) + ")");
    }
    GLint got = 0;
    glGetIntegerv(GL_SAMPLES, &got);
    if (got != samples) {
        throw std::runtime_error("OpenGL: asked for " + std::to_string(samples) + " samples, got " + std::to_string(got));
    }
    samples_ = got;
}

namespace {

GLenum internal_format(ColorFormat f) {
    switch (f) {
        case ColorFormat::rgba8: return GL_RGBA8;
        case ColorFormat::rgba32f: return GL_RGBA32F;
        case ColorFormat::r8: return GL_R8;
        case ColorFormat::rg8: return GL_RG8;
        case ColorFormat::r32f: return GL_R32F;
        case ColorFormat::rg32f: return GL_RG32F;
        case ColorFormat::rgba16f: return GL_RGBA16F;
        case ColorFormat::r32ui: return GL_R32UI;
        case ColorFormat::rgba32ui: return GL_RGBA32UI;
    }
    throw InputError("OpenGL: unknown colour format " + std::to_string(static_cast<int>(f)));
}

GLenum depth_internal_format(DepthFormat f) {
    switch (f) {
        case DepthFormat::depth32f_stencil8: return GL_DEPTH32F_STENCIL8;
        case DepthFormat::depth24_stencil8: return GL_DEPTH24_STENCIL8;
        case DepthFormat::depth32f: return GL_DEPTH_COMPONENT32F;
    }
    throw InputError("OpenGL: unknown depth format " + std::to_string(static_cast<int>(f)));
}

void check_size(int width, int height) {
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
    if (width < 1 || height < 1 || width > max_size || height > max_size) {
        throw InputError("OpenGL: image size " + std::to_string(width) + "x" + std::to_string(height) +
                         " outside 1.." + std::to_string(max_size) + " (GL_MAX_RENDERBUFFER_SIZE)");
    }
}

void check_gl(const char* what) {
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) throw std::runtime_error(std::string("OpenGL: ") + what + " failed (error " + std::to_string(error) + ")");
}

}  // namespace

OffscreenTarget::OffscreenTarget(int width, int height, const FramebufferLayout& layout)
    : width_(width), height_(height), formats_(layout.color), depth_format_(layout.depth) {
    check_size(width, height);
    GLint max_draw_buffers = 0, max_samples = 0, max_integer_samples = 0;
    glGetIntegerv(GL_MAX_DRAW_BUFFERS, &max_draw_buffers);
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    glGetIntegerv(GL_MAX_INTEGER_SAMPLES, &max_integer_samples);
    const int targets = static_cast<int>(layout.color.size());
    if (targets < 1 || targets > kMaxColorTargets || targets > max_draw_buffers) {
        throw InputError("OpenGL: " + std::to_string(targets) + " colour targets outside 1.." +
                         std::to_string(std::min<int>(kMaxColorTargets, max_draw_buffers)) + " (GL_MAX_DRAW_BUFFERS)");
    }
    const int samples = layout.pattern ? layout.pattern->count : layout.samples;
    if (layout.pattern && layout.samples != 0 && layout.samples != layout.pattern->count) {
        throw InputError("OpenGL: layout of " + std::to_string(layout.samples) + " samples with a pattern of " +
                         std::to_string(layout.pattern->count));
    }
    bool any_integer = false;
    for (const ColorFormat f : layout.color) {
        internal_format(f);  // an unknown format: InputError
        any_integer = any_integer || is_integer_format(f);
    }
    depth_internal_format(layout.depth);
    if (samples < 0 || samples > max_samples || (any_integer && samples > max_integer_samples)) {
        throw InputError("OpenGL: " + std::to_string(samples) + " samples outside 0.." +
                         std::to_string(any_integer ? std::min(max_samples, max_integer_samples) : max_samples) +
                         (any_integer ? " (GL_MAX_INTEGER_SAMPLES)" : " (GL_MAX_SAMPLES)"));
    }
    glGenFramebuffers(1, &framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    colors_.assign(static_cast<std::size_t>(targets), 0u);
    std::vector<GLenum> draw_buffers;
    for (int i = 0; i < targets; ++i) {
        const GLenum format = internal_format(layout.color[static_cast<std::size_t>(i)]);
        unsigned& name = colors_[static_cast<std::size_t>(i)];
        if (samples > 0) {
            glGenTextures(1, &name);
            glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, name);
            glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, format, width, height, GL_TRUE);
            glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
            glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), GL_TEXTURE_2D_MULTISAMPLE,
                                   name, 0);
        } else {
            glGenRenderbuffers(1, &name);
            glBindRenderbuffer(GL_RENDERBUFFER, name);
            glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
            glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i), GL_RENDERBUFFER, name);
        }
        draw_buffers.push_back(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i));
    }
    glDrawBuffers(targets, draw_buffers.data());
    glGenRenderbuffers(1, &depth_);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_);
    if (samples > 0) {
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, depth_internal_format(layout.depth), width, height);
    } else {
        glRenderbufferStorage(GL_RENDERBUFFER, depth_internal_format(layout.depth), width, height);
    }
    glFramebufferRenderbuffer(GL_FRAMEBUFFER,
                              layout.depth == DepthFormat::depth32f ? GL_DEPTH_ATTACHMENT : GL_DEPTH_STENCIL_ATTACHMENT,
                              GL_RENDERBUFFER, depth_);
    check_gl("making the framebuffer of a layout");
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        throw std::runtime_error("OpenGL: framebuffer of " + std::to_string(targets) + " targets incomplete (status " +
                                 std::to_string(status) + ")");
    }
    if (samples > 0) {
        GLint got = 0;
        glGetIntegerv(GL_SAMPLES, &got);
        if (got != samples) {
            throw std::runtime_error("OpenGL: asked for " + std::to_string(samples) + " samples, got " + std::to_string(got));
        }
        samples_ = got;
    }
}

OffscreenTarget::~OffscreenTarget() {
    glDeleteFramebuffers(1, &framebuffer_);
    if (color_ != 0) glDeleteRenderbuffers(1, &color_);
    if (color_texture_ != 0) glDeleteTextures(1, &color_texture_);
    for (unsigned name : colors_) {
        if (samples_ > 0) {
            glDeleteTextures(1, &name);
        } else {
            glDeleteRenderbuffers(1, &name);
        }
    }
    glDeleteRenderbuffers(1, &depth_);
}

void OffscreenTarget::bind() const {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
    glViewport(0, 0, width_, height_);
}

ImageRGBA8 OffscreenTarget::read_rgba8() const {
    check_target(0, false);
    if (samples_ > 0) {
        // The resolve: a blit into a single-sample target (GL 4.6 §18.3.1).
        const OffscreenTarget resolved(width_, height_);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved.framebuffer());
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        const GLenum error = glGetError();
        if (error != GL_NO_ERROR) throw std::runtime_error("OpenGL: resolve blit failed (error " + std::to_string(error) + ")");
        return resolved.read_rgba8();
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    return read_bound_framebuffer(width_, height_);
}

namespace {

GLuint compile_stage(GLenum stage, const char* text) {
    const GLuint shader = glCreateShader(stage);
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        char log[1024] = {};
        glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
        glDeleteShader(shader);
        throw std::runtime_error(std::string("OpenGL: sample read-back shader: ") + log);
    }
    return shader;
}

// The pass of the sample read-backs: a full-window triangle writing texelFetch of one sample,
// as a vec4 (sampler2DMS) or, for an integer texture, a uvec4 (usampler2DMS).
GLuint sample_fetch_program(bool integer) {
    static GLuint programs[2] = {0, 0};
    GLuint& program = programs[integer ? 1 : 0];
    if (program != 0) return program;
    const GLuint vs = compile_stage(GL_VERTEX_SHADER, R"(#version 330 core
void main() {
    vec2 p = vec2(float((gl_VertexID & 1) * 4 - 1), float((gl_VertexID & 2) * 2 - 1));
    gl_Position = vec4(p, 0.0, 1.0);
}
)");
    const GLuint fs = compile_stage(GL_FRAGMENT_SHADER, integer ? R"(#version 330 core
uniform usampler2DMS image;
uniform int sample_index;
out uvec4 color;
void main() { color = texelFetch(image, ivec2(gl_FragCoord.xy), sample_index); }
)"
                                                                : R"(#version 330 core
uniform sampler2DMS image;
uniform int sample_index;
out vec4 color;
void main() { color = texelFetch(image, ivec2(gl_FragCoord.xy), sample_index); }
)");
    const GLuint p = glCreateProgram();
    glAttachShader(p, vs);
    glAttachShader(p, fs);
    glLinkProgram(p);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(p, GL_LINK_STATUS, &ok);
    if (!ok) throw std::runtime_error("OpenGL: sample read-back program does not link");
    program = p;
    return program;
}

// Draws sample `sample` of multisample texture `texture` into the bound single-sample target.
void fetch_sample(unsigned texture, int sample, bool integer, int width, int height) {
    glViewport(0, 0, width, height);
    for (GLenum cap : {GL_DEPTH_TEST, GL_STENCIL_TEST, GL_SCISSOR_TEST, GL_BLEND, GL_CULL_FACE}) glDisable(cap);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    const GLuint program = sample_fetch_program(integer);
    glUseProgram(program);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, texture);
    glUniform1i(glGetUniformLocation(program, "image"), 0);
    glUniform1i(glGetUniformLocation(program, "sample_index"), sample);
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDeleteVertexArrays(1, &vao);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glUseProgram(0);
    check_gl("sample read-back");
}

// glReadPixels of the bound read framebuffer's read buffer, `channels` values of T a pixel,
// flipped to PNG layout.
template <class T>
std::vector<T> read_rows(int width, int height, int channels, GLenum format, GLenum type) {
    const std::size_t row = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
    std::vector<T> bottom_up(row * static_cast<std::size_t>(height)), rows(bottom_up.size());
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glReadPixels(0, 0, width, height, format, type, bottom_up.data());
    check_gl("glReadPixels");
    for (int r = 0; r < height; ++r) {
        std::memcpy(rows.data() + static_cast<std::size_t>(r) * row,
                    bottom_up.data() + static_cast<std::size_t>(height - 1 - r) * row, row * sizeof(T));
    }
    return rows;
}

ImageRGBA32F to_image(int width, int height, std::vector<float> rgba) {
    ImageRGBA32F image(width, height);
    std::memcpy(image.pixels.data(), rgba.data(), rgba.size() * sizeof(float));
    return image;
}

std::vector<glm::uvec4> to_uvec4(const std::vector<std::uint32_t>& rgba) {
    std::vector<glm::uvec4> out(rgba.size() / 4);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = glm::uvec4(rgba[4 * i], rgba[4 * i + 1], rgba[4 * i + 2], rgba[4 * i + 3]);
    return out;
}

// A single-sample framebuffer of one renderbuffer (colour of `format`, or a depth format when
// `depth`), deleted with it.
struct ScratchTarget {
    GLuint framebuffer = 0, renderbuffer = 0;
    ScratchTarget(GLenum format, bool depth, bool stencil, int width, int height) {
        glGenRenderbuffers(1, &renderbuffer);
        glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
        glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
        glGenFramebuffers(1, &framebuffer);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        const GLenum attachment = !depth ? GL_COLOR_ATTACHMENT0 : stencil ? GL_DEPTH_STENCIL_ATTACHMENT : GL_DEPTH_ATTACHMENT;
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, renderbuffer);
        if (!depth) {
            const GLenum buffer = GL_COLOR_ATTACHMENT0;
            glDrawBuffers(1, &buffer);
            glReadBuffer(GL_COLOR_ATTACHMENT0);
        }
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            glDeleteFramebuffers(1, &framebuffer);
            glDeleteRenderbuffers(1, &renderbuffer);
            throw std::runtime_error("OpenGL: read-back framebuffer incomplete (status " + std::to_string(status) + ")");
        }
    }
    ~ScratchTarget() {
        glDeleteFramebuffers(1, &framebuffer);
        glDeleteRenderbuffers(1, &renderbuffer);
    }
    ScratchTarget(const ScratchTarget&) = delete;
    ScratchTarget& operator=(const ScratchTarget&) = delete;
};

}  // namespace

unsigned OffscreenTarget::multisample_texture(int target) const {
    return colors_.empty() ? color_texture_ : colors_[static_cast<std::size_t>(target)];
}

void OffscreenTarget::check_target(int target, bool integer) const {
    if (target < 0 || target >= color_targets()) {
        throw InputError("OpenGL: colour target " + std::to_string(target) + " does not exist (the target has " +
                         std::to_string(color_targets()) + ")");
    }
    const ColorFormat f = format(target);
    if (is_integer_format(f) != integer) {
        throw InputError("OpenGL: colour target " + std::to_string(target) + " is " + std::string(color_format_name(f)) +
                         (integer ? ", not an integer format" : ", an integer format: read it as unsigned integers"));
    }
}

ImageRGBA8 OffscreenTarget::read_sample_rgba8(int sample) const {
    if (samples_ == 0 || sample < 0 || sample >= samples_) {
        throw InputError("OpenGL: sample " + std::to_string(sample) + " does not exist (the target has " +
                         std::to_string(samples_) + " samples)");
    }
    check_target(0, false);
    const OffscreenTarget out(width_, height_);
    out.bind();
    fetch_sample(multisample_texture(0), sample, false, width_, height_);
    return out.read_rgba8();
}

ImageRGBA32F OffscreenTarget::read_target_rgba32f(int target) const {
    check_target(target, false);
    if (samples_ > 0) {
        // The resolve: a blit into a single-sample target of the same format (GL 4.6 §18.3.1).
        const ScratchTarget resolved(internal_format(format(target)), false, false, width_, height_);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
        glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(target));
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved.framebuffer);
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        check_gl("resolve blit");
        glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved.framebuffer);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        return to_image(width_, height_, read_rows<float>(width_, height_, 4, GL_RGBA, GL_FLOAT));
    }
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(target));
    return to_image(width_, height_, read_rows<float>(width_, height_, 4, GL_RGBA, GL_FLOAT));
}

std::vector<glm::uvec4> OffscreenTarget::read_target_uint(int target) const {
    check_target(target, true);
    if (samples_ > 0) return read_target_sample_uint(target, 0);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    glReadBuffer(GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(target));
    return to_uvec4(read_rows<std::uint32_t>(width_, height_, 4, GL_RGBA_INTEGER, GL_UNSIGNED_INT));
}

ImageRGBA32F OffscreenTarget::read_target_sample_rgba32f(int target, int sample) const {
    check_target(target, false);
    if (samples_ == 0 || sample < 0 || sample >= samples_) {
        throw InputError("OpenGL: sample " + std::to_string(sample) + " does not exist (the target has " +
                         std::to_string(samples_) + " samples)");
    }
    const ScratchTarget out(GL_RGBA32F, false, false, width_, height_);
    fetch_sample(multisample_texture(target), sample, false, width_, height_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, out.framebuffer);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    return to_image(width_, height_, read_rows<float>(width_, height_, 4, GL_RGBA, GL_FLOAT));
}

std::vector<glm::uvec4> OffscreenTarget::read_target_sample_uint(int target, int sample) const {
    check_target(target, true);
    if (samples_ == 0 || sample < 0 || sample >= samples_) {
        throw InputError("OpenGL: sample " + std::to_string(sample) + " does not exist (the target has " +
                         std::to_string(samples_) + " samples)");
    }
    const ScratchTarget out(GL_RGBA32UI, false, false, width_, height_);
    fetch_sample(multisample_texture(target), sample, true, width_, height_);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, out.framebuffer);
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    return to_uvec4(read_rows<std::uint32_t>(width_, height_, 4, GL_RGBA_INTEGER, GL_UNSIGNED_INT));
}

ImageRGBA32F OffscreenTarget::read_depth() const {
    std::vector<float> d;
    if (samples_ > 0) {
        const ScratchTarget resolved(depth_internal_format(depth_format_), true, depth_format_ != DepthFormat::depth32f,
                                     width_, height_);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved.framebuffer);
        glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_DEPTH_BUFFER_BIT, GL_NEAREST);
        check_gl("depth resolve blit");
        glBindFramebuffer(GL_READ_FRAMEBUFFER, resolved.framebuffer);
        d = read_rows<float>(width_, height_, 1, GL_DEPTH_COMPONENT, GL_FLOAT);
    } else {
        glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
        d = read_rows<float>(width_, height_, 1, GL_DEPTH_COMPONENT, GL_FLOAT);
    }
    ImageRGBA32F image(width_, height_);
    for (std::size_t i = 0; i < d.size(); ++i) {
        float* p = &image.pixels[4 * i];
        p[0] = p[1] = p[2] = d[i];
        p[3] = 1.0f;
    }
    return image;
}

namespace {

// Lifts the scissor test and every write mask for a clear and puts them back after it.
class ClearState {
public:
    explicit ClearState(int targets) : targets_(targets) {
        for (int i = 0; i < targets_; ++i) glGetBooleani_v(GL_COLOR_WRITEMASK, static_cast<GLuint>(i), color_mask_[i]);
        glGetBooleanv(GL_DEPTH_WRITEMASK, &depth_mask_);
        glGetIntegerv(GL_STENCIL_WRITEMASK, &stencil_front_);
        glGetIntegerv(GL_STENCIL_BACK_WRITEMASK, &stencil_back_);
        scissor_ = glIsEnabled(GL_SCISSOR_TEST);
        glDisable(GL_SCISSOR_TEST);
        glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        glDepthMask(GL_TRUE);
        glStencilMask(0xFF);
    }
    ~ClearState() {
        for (int i = 0; i < targets_; ++i) {
            const GLboolean* m = color_mask_[i];
            glColorMaski(static_cast<GLuint>(i), m[0], m[1], m[2], m[3]);
        }
        glDepthMask(depth_mask_);
        glStencilMaskSeparate(GL_FRONT, static_cast<GLuint>(stencil_front_));
        glStencilMaskSeparate(GL_BACK, static_cast<GLuint>(stencil_back_));
        if (scissor_) glEnable(GL_SCISSOR_TEST);
    }
    ClearState(const ClearState&) = delete;
    ClearState& operator=(const ClearState&) = delete;

private:
    int targets_;
    GLboolean color_mask_[kMaxColorTargets][4] = {};
    GLboolean depth_mask_ = GL_TRUE, scissor_ = GL_FALSE;
    GLint stencil_front_ = 0xFF, stencil_back_ = 0xFF;
};

}  // namespace

void OffscreenTarget::clear(const glm::vec4& color, float depth, std::uint8_t stencil) const {
    bind();
    const ClearState lifted(color_targets());
    const GLuint zero[4] = {0, 0, 0, 0};
    const GLfloat value[4] = {color.r, color.g, color.b, color.a};
    for (int i = 0; i < color_targets(); ++i) {
        if (is_integer_format(format(i))) {
            glClearBufferuiv(GL_COLOR, i, zero);
        } else {
            glClearBufferfv(GL_COLOR, i, value);
        }
    }
    if (depth_format_ == DepthFormat::depth32f) {
        glClearBufferfv(GL_DEPTH, 0, &depth);
    } else {
        glClearBufferfi(GL_DEPTH_STENCIL, 0, depth, stencil);
    }
    check_gl("clear");
}

void OffscreenTarget::clear_target(int target, const glm::vec4& v) const {
    check_target(target, false);
    bind();
    const ClearState lifted(color_targets());
    const GLfloat value[4] = {v.r, v.g, v.b, v.a};
    glClearBufferfv(GL_COLOR, target, value);
    check_gl("glClearBufferfv");
}

void OffscreenTarget::clear_target(int target, const glm::uvec4& v) const {
    check_target(target, true);
    bind();
    const ClearState lifted(color_targets());
    const GLuint value[4] = {v.r, v.g, v.b, v.a};
    glClearBufferuiv(GL_COLOR, target, value);
    check_gl("glClearBufferuiv");
}

std::vector<std::uint8_t> OffscreenTarget::read_stencil() const {
    if (depth_format_ == DepthFormat::depth32f) throw InputError("OpenGL: a DEPTH_COMPONENT32F target has no stencil buffer");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
    std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width_) * height_);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glReadPixels(0, 0, width_, height_, GL_STENCIL_INDEX, GL_UNSIGNED_BYTE, bottom_up.data());
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        throw std::runtime_error("OpenGL: glReadPixels of the stencil buffer failed (error " + std::to_string(error) + ")");
    }
    std::vector<std::uint8_t> rows(bottom_up.size());
    const std::size_t row_bytes = static_cast<std::size_t>(width_);
    for (int row = 0; row < height_; ++row) {
        std::memcpy(rows.data() + row * row_bytes, bottom_up.data() + (height_ - 1 - row) * row_bytes, row_bytes);
    }
    return rows;
}

ImageRGBA8 read_bound_framebuffer(int width, int height) {
    ImageRGBA8 bottom_up(width, height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glPixelStorei(GL_PACK_ROW_LENGTH, 0);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.pixels.data());
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) throw std::runtime_error("OpenGL: glReadPixels failed (error " + std::to_string(error) + ")");
    ImageRGBA8 image(width, height);
    const std::size_t row_bytes = static_cast<std::size_t>(width) * 4;
    for (int row = 0; row < height; ++row) std::memcpy(image.at(0, row), bottom_up.at(0, height - 1 - row), row_bytes);
    return image;
}

}  // namespace baryviz::gl
