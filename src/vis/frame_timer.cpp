// Frame timing (frame_timer.hpp).
#include "baryviz/vis/frame_timer.hpp"

#include "baryviz/util/error.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

namespace baryviz::vis {

namespace {

std::vector<double> sorted(const std::vector<double>& v) {
    if (v.empty()) throw InputError("frame timer: no frames were timed");
    std::vector<double> s = v;
    std::sort(s.begin(), s.end());
    return s;
}

std::string format_ms(double ms) {
    char buffer[32];
    if (ms >= 100.0) {
        std::snprintf(buffer, sizeof buffer, "%.0f", ms);
    } else if (ms >= 10.0) {
        std::snprintf(buffer, sizeof buffer, "%.1f", ms);
    } else if (ms >= 1.0) {
        std::snprintf(buffer, sizeof buffer, "%.2f", ms);
    } else {
        std::snprintf(buffer, sizeof buffer, "%.3f", ms);
    }
    return buffer;
}

}  // namespace

double FrameTimes::median() const {
    const std::vector<double> s = sorted(milliseconds);
    const std::size_t n = s.size();
    return n % 2 == 1 ? s[n / 2] : 0.5 * (s[n / 2 - 1] + s[n / 2]);
}

double FrameTimes::min() const { return sorted(milliseconds).front(); }
double FrameTimes::max() const { return sorted(milliseconds).back(); }

FrameTimes time_frames(const FrameFunction& frame, int frames, int warmup, const FrameCallback& on_frame) {
    if (frames < 1) throw InputError("frame timer: at least one frame must be timed, got " + std::to_string(frames));
    if (warmup < 0) throw InputError("frame timer: negative warm-up count " + std::to_string(warmup));
    FrameTimes times;
    times.warmup = warmup;
    times.milliseconds.reserve(static_cast<std::size_t>(frames));
    for (int i = 0; i < warmup; ++i) (void)frame();
    using Clock = std::chrono::steady_clock;
    for (int i = 0; i < frames; ++i) {
        const Clock::time_point start = Clock::now();
        const ImageRGBA8 image = frame();
        const Clock::time_point stop = Clock::now();
        times.milliseconds.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
        if (on_frame) on_frame(image, i);
    }
    return times;
}

std::string format_frame_times(const FrameTimes& times) {
    const int n = static_cast<int>(times.milliseconds.size());
    return "frame time: median " + format_ms(times.median()) + " ms, min " + format_ms(times.min()) + " ms over " +
           std::to_string(n) + (n == 1 ? " frame" : " frames");
}

}  // namespace baryviz::vis
