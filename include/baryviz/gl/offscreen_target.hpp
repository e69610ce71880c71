#pragma once
// A framebuffer object to render into: an RGBA8 colour and a DEPTH32F_STENCIL8 depth-stencil
// renderbuffer (32-bit float depth, 8-bit stencil), one sample, the same formats as the CPU
// reference's Framebuffer (pipeline/framebuffer.hpp). llvmpipe (Mesa 22.3.6) reports it complete.
//
// read_rgba8() and read_stencil() read it back with glReadPixels (GL's row 0 is the bottom) and
// flip the rows, so row 0 is at the top: the PNG layout of Framebuffer::read_rgba8() and
// Framebuffer::read_stencil().
// A MULTISAMPLED target (the constructor with a sample count) has an RGBA8 multisample texture
// (glTexImage2DMultisample, fixed sample locations) and a DEPTH32F_STENCIL8 multisample
// renderbuffer of that many samples; read_rgba8() gives its resolve, glBlitFramebuffer into a
// single-sample RGBA8 target (the driver's box filter), and read_sample_rgba8(s) one sample, read
// by a pass that writes texelFetch(sampler2DMS, pixel, s) into a single-sample target (a unorm8
// value k comes back as k exactly: k/255 converted back to unorm8 rounds to k).
//
// A target made with a FramebufferLayout (pipeline/framebuffer.hpp) is the GL twin of a
// Framebuffer(w, h, layout): colour target i is attached at GL_COLOR_ATTACHMENT0 + i with the
// sized internal format of the layout's ColorFormat (GL_RGBA8, GL_RG8, GL_R8, GL_RGBA32F,
// GL_RG32F, GL_R32F, GL_RGBA16F, GL_R32UI, GL_RGBA32UI; GL 4.6 table 8.12) and enabled with
// glDrawBuffers (GL 4.6 §17.4.1: fragment output `layout(location = i)` writes draw buffer i);
// the depth attachment is GL_DEPTH32F_STENCIL8, GL_DEPTH24_STENCIL8 (GL_DEPTH_STENCIL_ATTACHMENT)
// or GL_DEPTH_COMPONENT32F (GL_DEPTH_ATTACHMENT, no stencil buffer). layout.samples 0 (and no
// pattern) makes single-sample renderbuffers; otherwise every colour target is a multisample
// texture (glTexImage2DMultisample, fixed sample locations) and the depth a multisample
// renderbuffer, of layout.samples (or layout.pattern->count) samples at the DRIVER's positions:
// GL has no call to place them, so a pattern's positions are not used, only its count.
// Read-back of target i, PNG layout, as Framebuffer's functions of the same names:
//   read_target_rgba32f  glReadBuffer(COLOR_ATTACHMENT0 + i) + glReadPixels(GL_RGBA, GL_FLOAT): a
//                        format's missing channels come back as 0, 0, 0, 1 (GL 4.6 §8.4.4.2);
//                        multisampled, after a glBlitFramebuffer resolve into a single-sample
//                        renderbuffer of the same format (the driver's filter);
//   read_target_uint     glReadPixels(GL_RGBA_INTEGER, GL_UNSIGNED_INT); multisampled, sample 0
//                        (read_target_sample_uint), as the reference, where GL's blit of an
//                        integer buffer leaves the sample to the implementation;
//   read_target_sample_* one sample, by a pass that writes texelFetch(sampler2DMS / usampler2DMS,
//                        pixel, s) into a single-sample GL_RGBA32F / GL_RGBA32UI target (exact:
//                        every stored value is a float or a uint);
//   read_depth           glReadPixels(GL_DEPTH_COMPONENT, GL_FLOAT), as (d, d, d, 1);
//                        multisampled, after a NEAREST depth blit (GL picks one sample).
// clear() / clear_target() are Framebuffer::clear's and clear_target's twins through
// glClearBufferfv / glClearBufferuiv / glClearBufferfi (integer targets to 0 by clear(), as the
// reference: glClear's effect on them is undefined), with the scissor test and every write mask
// lifted for the clear and restored.
// Does NOT: signed integer, sRGB or packed formats (the reference has none), nor set sample
// positions. Limits: GL_MAX_DRAW_BUFFERS must be at least the layout's target count (8 on
// llvmpipe; a GL 4.6 implementation offers 8); the read-back of a unorm target as GL_FLOAT is the
// driver's k -> float conversion (Mesa: k · (1 / 255) rounded, which may differ from k / 255 in
// the last bit -- measured in tests/gl/test_render_targets_vs_reference.cpp).
// Needs a current OpenGL 3.3 context (context.hpp, or a window's).
#include "baryviz/image/image.hpp"
#include "baryviz/pipeline/framebuffer.hpp"

#include <cstdint>
#include <vector>

#include <glm/vec4.hpp>

namespace baryviz::gl {

class OffscreenTarget {
public:
    // Throws InputError for a side outside [1, GL_MAX_RENDERBUFFER_SIZE], std::runtime_error
    // when the driver reports the framebuffer incomplete.
    OffscreenTarget(int width, int height);
    // A multisampled target of `samples` samples; InputError for a count below 1 or above
    // GL_MAX_SAMPLES, std::runtime_error when incomplete or when the driver gives another count.
    OffscreenTarget(int width, int height, int samples);
    // The layout's colour targets, depth format and samples (the header comment). InputError for
    // no target, more than GL_MAX_DRAW_BUFFERS / kMaxColorTargets, a sample count outside
    // 1..GL_MAX_SAMPLES (or beyond the integer formats' GL_MAX_INTEGER_SAMPLES), a size as above;
    // std::runtime_error when incomplete or the driver gives another sample count.
    OffscreenTarget(int width, int height, const FramebufferLayout& layout);
    ~OffscreenTarget();
    OffscreenTarget(const OffscreenTarget&) = delete;
    OffscreenTarget& operator=(const OffscreenTarget&) = delete;

    int width() const { return width_; }
    int height() const { return height_; }
    unsigned framebuffer() const { return framebuffer_; }
    // 0 for a single-sample target, else GL_SAMPLES.
    int samples() const { return samples_; }

    // Binds it as GL_FRAMEBUFFER and sets the viewport to the whole of it.
    void bind() const;
    ImageRGBA8 read_rgba8() const;  // a multisampled target: its resolve
    // One sample of a multisampled target, PNG layout. Changes the bound program, vertex array,
    // framebuffers and viewport, and leaves depth, stencil, scissor and blending disabled.
    ImageRGBA8 read_sample_rgba8(int sample) const;
    // The stencil values, width × height bytes, PNG layout (glReadPixels of GL_STENCIL_INDEX).
    // InputError for a depth32f target (no stencil buffer).
    std::vector<std::uint8_t> read_stencil() const;

    // The layout (the two older constructors: one rgba8 target, depth32f_stencil8, their samples).
    int color_targets() const { return static_cast<int>(formats_.size()); }
    ColorFormat format(int target) const { return formats_[static_cast<std::size_t>(target)]; }
    DepthFormat depth_format() const { return depth_format_; }

    // Target `target` read back (the header comment). InputError for a target or sample that
    // does not exist, or a target of the other kind (integer / float); they change the bound
    // framebuffers (and the _sample_ ones what read_sample_rgba8 changes).
    ImageRGBA32F read_target_rgba32f(int target) const;
    std::vector<glm::uvec4> read_target_uint(int target) const;
    ImageRGBA32F read_target_sample_rgba32f(int target, int sample) const;
    std::vector<glm::uvec4> read_target_sample_uint(int target, int sample) const;
    // The depth buffer, d as (d, d, d, 1), PNG layout (multisampled: one sample, the blit's).
    ImageRGBA32F read_depth() const;

    // Binds it and clears every float and unorm target to `color`, every integer target to 0,
    // the depth to `depth` and the stencil (if any) to `stencil`.
    void clear(const glm::vec4& color, float depth = 1.0f, std::uint8_t stencil = 0) const;
    // glClearBufferfv / glClearBufferuiv of one target (binds it); InputError for a target that
    // does not exist or a value of the other kind.
    void clear_target(int target, const glm::vec4& value) const;
    void clear_target(int target, const glm::uvec4& value) const;

private:
    void check_target(int target, bool integer) const;
    unsigned multisample_texture(int target) const;  // of a multisampled target
    int width_, height_, samples_ = 0;
    unsigned framebuffer_ = 0, color_ = 0, depth_ = 0, color_texture_ = 0;
    // The layout constructor's colour attachments (renderbuffers, or multisample textures); the
    // older constructors keep theirs in color_ / color_texture_.
    std::vector<unsigned> colors_;
    std::vector<ColorFormat> formats_{ColorFormat::rgba8};
    DepthFormat depth_format_ = DepthFormat::depth32f_stencil8;
};

// glReadPixels of the whole of the framebuffer bound for reading, flipped to PNG layout.
ImageRGBA8 read_bound_framebuffer(int width, int height);

}  // namespace baryviz::gl
