// The colour-bar legend (colorbar.hpp).
#include "baryviz/vis/colorbar.hpp"

#include "baryviz/pipeline/framebuffer.hpp"
#include "baryviz/image/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

namespace baryviz::vis {

namespace {

using Rgba = std::array<std::uint8_t, 4>;

Rgba rgba8(const glm::vec3& c) { return {unorm8_from_float(c.x), unorm8_from_float(c.y), unorm8_from_float(c.z), 255}; }

void fill(ImageRGBA8& image, int x0, int y0, int x1, int y1, const Rgba& color) {
    for (int y = std::max(y0, 0); y < std::min(y1, image.height); ++y) {
        for (int x = std::max(x0, 0); x < std::min(x1, image.width); ++x) {
            std::uint8_t* p = image.at(x, y);
            for (int c = 0; c < 4; ++c) p[c] = color[c];
        }
    }
}

std::string label(double v, int digits) {
    if (v == 0.0) return "0";
    char buffer[48];
    std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
    return buffer;
}

// The fewest significant digits (3 to 9) that print every value differently.
int label_digits(const std::vector<double>& values) {
    for (int digits = 3; digits < 9; ++digits) {
        bool distinct = true;
        for (std::size_t i = 1; i < values.size() && distinct; ++i) {
            distinct = label(values[i], digits) != label(values[i - 1], digits);
        }
        if (distinct) return digits;
    }
    return 9;
}

// Words of `text` in at most two lines of at most `width` pixels (the second one cut short).
std::vector<std::string> wrap_title(const std::string& text, int width, int scale) {
    std::vector<std::string> lines(1);
    std::string word;
    std::istringstream in(text);
    while (in >> word) {
        std::string& line = lines.back();
        const std::string joined = line.empty() ? word : line + " " + word;
        if (text_width(joined, scale) <= width || line.empty()) {
            line = joined;
        } else if (lines.size() < 2) {
            lines.push_back(word);
        } else {
            line = joined;
        }
    }
    for (std::string& line : lines) {
        while (line.size() > 1 && text_width(line, scale) > width) line.pop_back();
    }
    return lines;
}

int text_scale(int height) { return height >= 512 ? 2 : 1; }

}  // namespace

int colorbar_panel_width(int height) { return 112 * text_scale(height); }

namespace {

// The value at height t in [0, 1] of the bar, lo + t (hi - lo). When hi - lo overflows float
// (a range near ±3.4e38) the same is computed in double, so it stays finite; otherwise the float
// expression is kept as it is, so that no pixel of an ordinary bar changes.
float bar_value(float lo, float hi, float t) {
    const float span = hi - lo;
    if (std::isfinite(span)) return lo + t * span;
    return static_cast<float>(static_cast<double>(lo) + static_cast<double>(t) * (static_cast<double>(hi) - lo));
}

// The histogram bin of a finite value, clamped into [lo, hi] as the map clamps it; an overflowing
// span is handled in double (as bar_value), and the index is always in [0, bins).
int histogram_bin(float v, float lo, float hi, int bins) {
    float t = 0.5f;
    if (hi > lo) {
        const float span = hi - lo;
        t = std::isfinite(span) ? (std::clamp(v, lo, hi) - lo) / span
                                : static_cast<float>((static_cast<double>(std::clamp(v, lo, hi)) - lo) /
                                                     (static_cast<double>(hi) - lo));
    }
    if (!(t >= 0.0f)) t = 0.0f;  // also NaN
    return std::min(static_cast<int>(std::min(t, 1.0f) * static_cast<float>(bins)), bins - 1);
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int max_ticks) {
    std::vector<double> ticks;
    if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || max_ticks < 1) return ticks;
    const double raw = (hi - lo) / max_ticks;
    double p = 1.0;
    for (int i = 0; i < 400 && p > raw; ++i) p /= 10.0;
    for (int i = 0; i < 400 && p * 10.0 <= raw; ++i) p *= 10.0;
    for (double step : {p, 2.0 * p, 5.0 * p, 10.0 * p, 20.0 * p}) {
        const double first = std::ceil(lo / step), last = std::floor(hi / step);
        if (last - first + 1.0 > max_ticks) continue;
        for (double k = first; k <= last; k += 1.0) {
            const double v = k * step;
            if (v > lo && v < hi) ticks.push_back(v == 0.0 ? 0.0 : v);
        }
        break;
    }
    return ticks;
}

ImageRGBA8 append_colorbar(const ImageRGBA8& image, const ColorBar& bar) {
    const int s = text_scale(image.height);
    const int panel = colorbar_panel_width(image.height);
    ImageRGBA8 out(image.width + panel, image.height);
    for (int row = 0; row < image.height; ++row) {
        std::copy(image.at(0, row), image.at(0, row) + 4 * image.width, out.at(0, row));
    }
    const glm::vec3 bg(bar.background);
    fill(out, image.width, 0, out.width, out.height,
         {unorm8_from_float(bg.x), unorm8_from_float(bg.y), unorm8_from_float(bg.z), unorm8_from_float(bar.background.w)});
    const bool dark = 0.2126f * bg.x + 0.7152f * bg.y + 0.0722f * bg.z < 0.5f;
    const Rgba ink = dark ? Rgba{235, 235, 235, 255} : Rgba{20, 20, 20, 255};
    const Rgba faint = dark ? Rgba{150, 150, 150, 255} : Rgba{110, 110, 110, 255};
    const int x0 = image.width;

    // Title, in one or two lines.
    const std::vector<std::string> title = wrap_title(std::string(bar.title), panel - 8 * s, s);
    for (std::size_t i = 0; i < title.size(); ++i) draw_text(out, x0 + 4 * s, (5 + 11 * static_cast<int>(i)) * s, title[i], s, ink);

    std::size_t missing = 0;
    for (float v : bar.values) missing += v != v ? 1 : 0;
    const int top = (11 + 11 * static_cast<int>(title.size())) * s, bottom = image.height - (missing ? 18 : 10) * s;
    const int bar_height = bottom - top;
    if (bar_height < 8 || bar.map == nullptr) return out;
    const float lo = bar.range.lo, hi = bar.range.hi;

    // The bar: row r (from the top) shows the value at its centre.
    const int hist_x0 = x0 + 4 * s, hist_x1 = x0 + 30 * s, bar_x0 = x0 + 32 * s, bar_x1 = x0 + 44 * s;
    for (int row = top; row < bottom; ++row) {
        const float t = (static_cast<float>(bottom - row) - 0.5f) / static_cast<float>(bar_height);
        const float v = bar_value(lo, hi, t);
        fill(out, bar_x0, row, bar_x1, row + 1, rgba8(bar.map->map(v, bar.range)));
    }

    // Histogram of the values, clamped into the range as the map clamps them.
    const int bins = std::clamp(bar_height / (3 * s), 4, 64);
    std::vector<std::size_t> counts(bins, 0);
    for (float v : bar.values) {
        if (v != v) continue;
        counts[histogram_bin(v, lo, hi, bins)] += 1;
    }
    const std::size_t most = *std::max_element(counts.begin(), counts.end());
    for (int k = 0; k < bins && most > 0; ++k) {
        const int row_low = bottom - (k * bar_height) / bins;         // exclusive
        const int row_high = bottom - ((k + 1) * bar_height) / bins;  // inclusive
        const int length = static_cast<int>((counts[k] * static_cast<std::size_t>(hist_x1 - hist_x0) + most / 2) / most);
        if (counts[k] > 0) fill(out, hist_x1 - std::max(length, 1), row_high, hist_x1, row_low, faint);
    }

    // Ticks: both ends, and nice values between them that keep clear of the ends.
    auto row_of = [&](double v) {
        const double t = (v - lo) / (static_cast<double>(hi) - lo);
        return bottom - static_cast<int>(t * bar_height + 0.5);
    };
    std::vector<double> values = {lo};
    std::vector<int> rows = {bottom - s};
    for (double v : nice_ticks(lo, hi, std::max(1, bar_height / (20 * s)))) {
        const int row = row_of(v);
        if (row - top < 11 * s || bottom - row < 11 * s) continue;
        values.push_back(v);
        rows.push_back(row);
    }
    values.push_back(hi);
    rows.push_back(top);
    const int digits = label_digits(values);
    for (std::size_t i = 0; i < values.size(); ++i) {
        fill(out, bar_x1, rows[i], bar_x1 + 4 * s, rows[i] + s, ink);
        draw_text(out, bar_x1 + 6 * s, rows[i] - 3 * s, label(values[i], digits), s, ink);
    }
    if (missing) draw_text(out, x0 + 4 * s, image.height - 12 * s, "no data: " + std::to_string(missing), s, faint);
    return out;
}

}  // namespace baryviz::vis
