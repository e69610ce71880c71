#include "baryviz/pipeline/framebuffer.hpp"

#include "baryviz/util/error.hpp"
#include "baryviz/util/parallel_for.hpp"

#include <algorithm>
#include <utility>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace baryviz {


Framebuffer::Framebuffer(int width, int height, ColorFormat format)
    : Framebuffer(width, height, glm::vec4(0.0f), 1.0f, 1, format) {}

Framebuffer::Framebuffer(int width, int height, const glm::vec4& color, float depth, int threads, ColorFormat format)
    : width_(width), height_(height) {
    pattern_.position[0] = glm::vec2(0.5f);
    allocate({format}, color, depth, threads);
}

Framebuffer::Framebuffer(int width, int height, ColorFormat format, int samples)
    : Framebuffer(width, height, format, standard_sample_pattern(samples)) {}

Framebuffer::Framebuffer(int width, int height, ColorFormat format, const SamplePattern& pattern)
    : width_(width), height_(height), pattern_(pattern), multisampled_(true) {
    validate_sample_pattern(pattern);
    allocate({format}, glm::vec4(0.0f), 1.0f, 1);
}

Framebuffer::Framebuffer(int width, int height, const FramebufferLayout& layout)
    : width_(width), height_(height), depth_format_(layout.depth) {
    if (layout.pattern) {
        if (layout.samples != 0 && layout.samples != layout.pattern->count) {
            throw InputError("framebuffer layout: " + std::to_string(layout.samples) + " samples but a pattern of " +
                             std::to_string(layout.pattern->count));
        }
        validate_sample_pattern(*layout.pattern);
        pattern_ = *layout.pattern;
        multisampled_ = true;
    } else if (layout.samples != 0) {
        pattern_ = standard_sample_pattern(layout.samples);
        multisampled_ = true;
    } else {
        pattern_.position[0] = glm::vec2(0.5f);
    }
    if (static_cast<unsigned>(layout.depth) > static_cast<unsigned>(DepthFormat::depth32f)) {
        throw InputError("framebuffer layout: unknown depth format");
    }
    allocate(layout.color, glm::vec4(0.0f), 1.0f, 1);
}

void Framebuffer::allocate(const std::vector<ColorFormat>& formats, const glm::vec4& color, float depth, int threads) {
    const int width = width_, height = height_, samples = pattern_.count;
    if (formats.empty() || formats.size() > static_cast<std::size_t>(kMaxColorTargets)) {
        throw InputError("a framebuffer has 1 to " + std::to_string(kMaxColorTargets) + " colour targets, not " +
                         std::to_string(formats.size()));
    }
    for (const ColorFormat f : formats) {
        if (static_cast<unsigned>(f) > static_cast<unsigned>(ColorFormat::rgba32ui)) {
            throw InputError("framebuffer: unknown colour format " + std::to_string(static_cast<unsigned>(f)));
        }
    }
    if (width < 1 || height < 1 || width > kMaxFramebufferSide || height > kMaxFramebufferSide ||
        static_cast<long long>(width) * height > kMaxFramebufferPixels) {
        throw InputError("framebuffer size " + std::to_string(width) + "x" + std::to_string(height) +
                         " is out of range (each side 1.." + std::to_string(kMaxFramebufferSide) + ")");
    }
    if (static_cast<long long>(width) * height * samples > kMaxFramebufferPixels) {
        throw InputError("framebuffer " + std::to_string(width) + "x" + std::to_string(height) + " with " +
                         std::to_string(samples) + " samples is too large (samples x pixels at most " +
                         std::to_string(kMaxFramebufferPixels) + ")");
    }
    plane_ = static_cast<std::size_t>(width) * height;
    const std::size_t n = plane_ * static_cast<std::size_t>(samples);
    targets_ = static_cast<int>(formats.size());
    for (int t = 0; t < targets_; ++t) color_[t].allocate(formats[t], n);
    depth_.resize(n);
    clear(color, depth, threads);
}

void Framebuffer::clear(const glm::vec4& color, float depth, std::uint8_t stencil, int threads) {
    stencil_clear_ = stencil;
    const bool has_stencil = !stencil_.empty();
    const float stored_depth = depth_format_ == DepthFormat::depth24_stencil8 ? depth24_clear_value(depth) : depth;
    // Rows in parallel: each row is written by one thread, so the result cannot depend on them.
    // Row r of the planes is row r mod height of sample plane r / height: sample planes are
    // consecutive, so index(0, r) is its start.
    parallel_for(threads, static_cast<long long>(height_) * samples(), [&](long long row) {
        const std::size_t begin = index(0, static_cast<int>(row)), end = begin + static_cast<std::size_t>(width_);
        for (int t = 0; t < targets_; ++t) color_[t].fill(begin, end, color, glm::uvec4(0u));
        std::fill(depth_.begin() + begin, depth_.begin() + end, stored_depth);
        if (has_stencil) std::memset(stencil_.data() + begin, stencil, end - begin);
    });
}

void Framebuffer::check_target(int target, bool integer) const {
    if (target < 0 || target >= targets_) {
        throw InputError("colour target " + std::to_string(target) + " does not exist (the framebuffer has " +
                         std::to_string(targets_) + ")");
    }
    if (is_integer_format(color_[target].format()) != integer) {
        throw InputError("colour target " + std::to_string(target) + " is " +
                         std::string(color_format_name(color_[target].format())) + ", not " +
                         (integer ? "an integer format" : "a float or unorm format"));
    }
}

void Framebuffer::clear_target(int target, const glm::vec4& value, int threads) {
    check_target(target, false);
    parallel_for(threads, static_cast<long long>(height_) * samples(), [&](long long row) {
        const std::size_t begin = index(0, static_cast<int>(row));
        color_[target].fill(begin, begin + static_cast<std::size_t>(width_), value, glm::uvec4(0u));
    });
}

void Framebuffer::clear_target(int target, const glm::uvec4& value, int threads) {
    check_target(target, true);
    parallel_for(threads, static_cast<long long>(height_) * samples(), [&](long long row) {
        const std::size_t begin = index(0, static_cast<int>(row));
        color_[target].fill(begin, begin + static_cast<std::size_t>(width_), glm::vec4(0.0f), value);
    });
}

void Framebuffer::ensure_stencil(int threads) {
    if (!stencil_.empty() || !has_stencil_buffer()) return;
    stencil_.resize(plane_ * static_cast<std::size_t>(samples()));
    const std::uint8_t value = stencil_clear_;
    parallel_for(threads, static_cast<long long>(height_) * samples(), [&](long long row) {
        std::memset(stencil_.data() + index(0, static_cast<int>(row)), value, static_cast<std::size_t>(width_));
    });
}

std::vector<std::uint8_t> Framebuffer::read_stencil(int threads) const {
    if (!has_stencil_buffer()) throw InputError("the framebuffer has no stencil buffer (depth format depth32f)");
    std::vector<std::uint8_t> out(static_cast<std::size_t>(width_) * height_, stencil_clear_);
    if (stencil_.empty()) return out;
    parallel_for(threads, height_, [&](long long row) {
        const int y = static_cast<int>(row);
        std::memcpy(out.data() + static_cast<std::size_t>(height_ - 1 - y) * width_, stencil_.data() + index(0, y),
                    static_cast<std::size_t>(width_));
    });
    return out;
}

glm::vec4 Framebuffer::color(int x, int y) const { return color_[0].load(index(x, y)); }

glm::vec4 Framebuffer::color(int x, int y, int s) const { return color_[0].load(sample_index(x, y, s)); }

ImageRGBA8 Framebuffer::read_rgba8(int threads) const {
    ImageRGBA8 image = ImageRGBA8::uninitialized(width_, height_);
    read_rgba8(image, threads);
    return image;
}

void Framebuffer::read_rgba8(ImageRGBA8& image, int threads) const {
    if (image.width != width_ || image.height != height_) {
        throw std::invalid_argument("Framebuffer::read_rgba8: image size differs from the framebuffer's");
    }
    check_target(0, false);
    if (multisampled_) {
        image = resolve_rgba8(threads);
        return;
    }
    const ColorTarget& c0 = color_[0];
    parallel_for(threads, height_, [&](long long row) {
        const int y = static_cast<int>(row);
        std::uint8_t* out = image.at(0, height_ - 1 - y);  // flip: PNG row 0 is the top
        if (c0.format() == ColorFormat::rgba8) {
            std::memcpy(out, c0.rgba8(index(0, y)), static_cast<std::size_t>(width_) * 4);
        } else {
            for (int x = 0; x < width_; ++x, out += 4) unorm8x4_from_float(c0.load(index(x, y)), out);
        }
    });
}

ImageRGBA8 Framebuffer::take_rgba8(int threads) && {
    if (format() != ColorFormat::rgba8 || multisampled_) return read_rgba8(threads);
    const int half = height_ / 2;
    const std::size_t row_bytes = static_cast<std::size_t>(width_) * 4;
    ImageRGBA8 image;
    image.width = width_;
    image.height = height_;
    image.pixels = color_[0].take_bytes();
    std::uint8_t* const bytes = image.pixels.data();
    // Rows y and height − 1 − y swap: each pair by one thread.
    parallel_for(threads, half, [&](long long y) {
        std::uint8_t* a = bytes + static_cast<std::size_t>(y) * row_bytes;
        std::uint8_t* b = bytes + static_cast<std::size_t>(height_ - 1 - y) * row_bytes;
        std::swap_ranges(a, a + row_bytes, b);
    });
    for (int t = 1; t < targets_; ++t) color_[t].release();
    depth_ = {};
    stencil_ = {};
    width_ = height_ = 0;
    return image;
}

ImageRGBA32F Framebuffer::read_rgba32f(int threads) const { return read_target_rgba32f(0, threads); }

ImageRGBA32F Framebuffer::read_target_rgba32f(int target, int threads) const {
    check_target(target, false);
    if (multisampled_) return resolve_target_rgba32f(target, threads);
    ImageRGBA32F image = ImageRGBA32F::uninitialized(width_, height_);
    const ColorTarget& c = color_[target];
    parallel_for(threads, height_, [&](long long row) {
        const int y = static_cast<int>(row);
        float* out = image.at(0, height_ - 1 - y);  // flip: PNG row 0 is the top
        if (c.format() == ColorFormat::rgba32f) {
            static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
            std::memcpy(out, &c.rgba32f(index(0, y)), static_cast<std::size_t>(width_) * sizeof(glm::vec4));
        } else if (c.format() == ColorFormat::rgba8) {
            const std::uint8_t* in = c.rgba8(index(0, y));
            for (int i = 0; i < width_ * 4; ++i) out[i] = static_cast<float>(in[i]) / 255.0f;
        } else {
            for (int x = 0; x < width_; ++x, out += 4) {
                const glm::vec4 v = c.load(index(x, y));
                std::memcpy(out, &v, sizeof v);
            }
        }
    });
    return image;
}

ImageRGBA32F Framebuffer::read_target_sample_rgba32f(int target, int sample, int threads) const {
    check_target(target, false);
    check_sample(sample);
    ImageRGBA32F image = ImageRGBA32F::uninitialized(width_, height_);
    parallel_for(threads, height_, [&](long long row) {
        const int y = static_cast<int>(row);
        float* out = image.at(0, height_ - 1 - y);
        for (int x = 0; x < width_; ++x, out += 4) {
            const glm::vec4 v = color_[target].load(sample_index(x, y, sample));
            std::memcpy(out, &v, sizeof v);
        }
    });
    return image;
}

std::vector<glm::uvec4> Framebuffer::read_target_uint(int target, int threads) const {
    return read_target_sample_uint(target, 0, threads);
}

std::vector<glm::uvec4> Framebuffer::read_target_sample_uint(int target, int sample, int threads) const {
    check_target(target, true);
    check_sample(sample);
    std::vector<glm::uvec4> out(plane_);
    parallel_for(threads, height_, [&](long long row) {
        const int y = static_cast<int>(row);
        glm::uvec4* o = out.data() + static_cast<std::size_t>(height_ - 1 - y) * width_;
        for (int x = 0; x < width_; ++x) o[x] = color_[target].load_uint(sample_index(x, y, sample));
    });
    return out;
}

ImageRGBA32F Framebuffer::read_depth(int threads) const {
    ImageRGBA32F image = ImageRGBA32F::uninitialized(width_, height_);
    parallel_for(threads, height_, [&](long long row) {
        const int y = static_cast<int>(row);
        float* out = image.at(0, height_ - 1 - y);
        const float* in = &depth_[index(0, y)];
        for (int x = 0; x < width_; ++x, out += 4) {
            const float d = in[x];
            out[0] = d;
            out[1] = d;
            out[2] = d;
            out[3] = 1.0f;
        }
    });
    return image;
}

std::vector<glm::vec4> Framebuffer::read_float() const {
    check_target(0, false);
    std::vector<glm::vec4> out(static_cast<std::size_t>(width_) * height_);
    if (multisampled_) {
        const ImageRGBA32F image = read_rgba32f(1);
        std::memcpy(out.data(), image.pixels.data(), out.size() * sizeof(glm::vec4));
        return out;
    }
    for (int y = 0; y < height_; ++y) {
        const int row = height_ - 1 - y;
        for (int x = 0; x < width_; ++x) out[static_cast<std::size_t>(row) * width_ + x] = color(x, y);
    }
    return out;
}

void Framebuffer::check_sample(int sample) const {
    if (sample < 0 || sample >= samples()) {
        throw InputError("sample " + std::to_string(sample) + " does not exist (the framebuffer has " +
                         std::to_string(samples()) + ")");
    }
}

ImageRGBA8 Framebuffer::resolve_rgba8(int threads) const {
    check_target(0, false);
    ImageRGBA8 image = ImageRGBA8::uninitialized(width_, height_);
    if (format() != ColorFormat::rgba8) {
        // Another unorm format's resolve is k / 255 exactly, which converts back to k.
        const ImageRGBA32F f = resolve_target_rgba32f(0, threads);
        for (std::size_t i = 0; i < f.pixels.size(); ++i) image.pixels[i] = unorm8_from_float(f.pixels[i]);
        return image;
    }
    const int n = samples();
    const std::size_t plane_bytes = plane_ * 4;
    const ColorTarget& c0 = color_[0];
    parallel_for(threads, height_, [&](long long row) {
        const int y = static_cast<int>(row);
        std::uint8_t* out = image.at(0, height_ - 1 - y);
        const std::uint8_t* in = c0.rgba8(index(0, y));
        for (int i = 0; i < width_ * 4; ++i) {
            unsigned sum = 0;
            for (int s = 0; s < n; ++s) sum += in[i + static_cast<std::size_t>(s) * plane_bytes];
            out[i] = static_cast<std::uint8_t>((sum + static_cast<unsigned>(n) / 2) / static_cast<unsigned>(n));
        }
    });
    return image;
}

ImageRGBA32F Framebuffer::resolve_rgba32f(int threads) const { return resolve_target_rgba32f(0, threads); }

ImageRGBA32F Framebuffer::resolve_target_rgba32f(int target, int threads) const {
    check_target(target, false);
    ImageRGBA32F image = ImageRGBA32F::uninitialized(width_, height_);
    const ColorTarget& c = color_[target];
    const ColorFormat f = c.format();
    const int n = samples();
    parallel_for(threads, height_, [&](long long row) {
        const int y = static_cast<int>(row);
        float* out = image.at(0, height_ - 1 - y);
        for (int x = 0; x < width_; ++x, out += 4) {
            glm::vec4 mean;
            if (is_unorm8_format(f)) {
                // The mean of the stored bytes, rounded half up in integers (the header comment).
                for (int ch = 0; ch < 4; ++ch) {
                    unsigned sum = 0;
                    for (int s = 0; s < n; ++s) {
                        sum += static_cast<unsigned>(c.load(sample_index(x, y, s))[ch] * 255.0f + 0.5f);
                    }
                    mean[ch] = static_cast<float>((sum + static_cast<unsigned>(n) / 2) / static_cast<unsigned>(n)) / 255.0f;
                }
            } else {
                glm::vec4 sum = c.load(index(x, y));
                for (int s = 1; s < n; ++s) sum += c.load(sample_index(x, y, s));
                mean = sum / static_cast<float>(n);
                if (f == ColorFormat::rgba16f) {
                    for (int ch = 0; ch < 4; ++ch) mean[ch] = float_from_half(half_from_float(mean[ch]));
                }
            }
            std::memcpy(out, &mean, sizeof mean);
        }
    });
    return image;
}

ImageRGBA8 Framebuffer::read_sample_rgba8(int sample, int threads) const {
    check_target(0, false);
    check_sample(sample);
    ImageRGBA8 image = ImageRGBA8::uninitialized(width_, height_);
    const ColorTarget& c0 = color_[0];
    parallel_for(threads, height_, [&](long long row) {
        const int y = static_cast<int>(row);
        std::uint8_t* out = image.at(0, height_ - 1 - y);
        for (int x = 0; x < width_; ++x, out += 4) {
            const std::size_t i = sample_index(x, y, sample);
            if (c0.format() == ColorFormat::rgba8) {
                std::memcpy(out, c0.rgba8(i), 4);
            } else {
                unorm8x4_from_float(c0.load(i), out);
            }
        }
    });
    return image;
}

ImageRGBA32F Framebuffer::read_sample_rgba32f(int sample, int threads) const {
    return read_target_sample_rgba32f(0, sample, threads);
}

ImageRGBA32F Framebuffer::read_sample_depth(int sample, int threads) const {
    check_sample(sample);
    ImageRGBA32F image = ImageRGBA32F::uninitialized(width_, height_);
    parallel_for(threads, height_, [&](long long row) {
        const int y = static_cast<int>(row);
        float* out = image.at(0, height_ - 1 - y);
        for (int x = 0; x < width_; ++x, out += 4) {
            const float d = depth(x, y, sample);
            out[0] = d;
            out[1] = d;
            out[2] = d;
            out[3] = 1.0f;
        }
    });
    return image;
}

std::vector<std::uint8_t> Framebuffer::read_sample_stencil(int sample, int threads) const {
    check_sample(sample);
    if (!has_stencil_buffer()) throw InputError("the framebuffer has no stencil buffer (depth format depth32f)");
    std::vector<std::uint8_t> out(plane_, stencil_clear_);
    if (stencil_.empty()) return out;
    parallel_for(threads, height_, [&](long long row) {
        const int y = static_cast<int>(row);
        std::memcpy(out.data() + static_cast<std::size_t>(height_ - 1 - y) * width_, stencil_.data() + sample_index(0, y, sample),
                    static_cast<std::size_t>(width_));
    });
    return out;
}

}  // namespace baryviz
