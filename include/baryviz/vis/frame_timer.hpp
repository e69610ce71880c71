#pragma once
// Frame timing, shared by `baryviz render --repeat N` and the benchmark (bench/), so both time a
// frame the same way.
//
// A frame is one call of `frame()`: whatever the caller's renderer does from a prepared scene
// (mesh loaded, geometry built) to an RGBA8 image in CPU memory -- for the reference that is
// vis::render_image (mode inputs, framebuffer allocation and clear, the draw, the read-back);
// for the OpenGL backend its render_image (mode inputs, upload, draw, glReadPixels). `warmup`
// frames run first and are not timed; then each of `frames` calls is timed alone with
// std::chrono::steady_clock, from the call to its return. The image is kept until the clock has
// stopped, then handed to `on_frame` (untimed; the benchmark hashes it there) and freed.
#include "baryviz/image/image.hpp"

#include <functional>
#include <string>
#include <vector>

namespace baryviz::vis {

struct FrameTimes {
    int warmup = 0;
    std::vector<double> milliseconds;  // one per timed frame, in order

    double median() const;  // of an even count: the mean of the two middle values
    double min() const;
    double max() const;
};

using FrameFunction = std::function<ImageRGBA8()>;
using FrameCallback = std::function<void(const ImageRGBA8& image, int frame_index)>;

// Throws InputError for frames < 1 or warmup < 0.
FrameTimes time_frames(const FrameFunction& frame, int frames, int warmup = 1, const FrameCallback& on_frame = {});

// "frame time: median 12.3 ms, min 11.9 ms over 10 frames" (3 significant digits, at least one
// decimal below 100 ms).
std::string format_frame_times(const FrameTimes& times);

}  // namespace baryviz::vis
