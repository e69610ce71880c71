// The log-log plotter (plot.hpp).
#include "plot.hpp"

#include "baryviz/image/text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace baryviz::bench {

namespace {

using Color = std::array<std::uint8_t, 4>;
constexpr Color kBlack{0, 0, 0, 255}, kGrid{225, 225, 225, 255}, kGuide{150, 150, 150, 255};

void dot(ImageRGBA8& image, int x, int y, int radius, const Color& c) {
    for (int dy = -radius; dy <= radius; ++dy) {
        for (int dx = -radius; dx <= radius; ++dx) {
            if (dx * dx + dy * dy > radius * radius + radius) continue;
            const int px = x + dx, py = y + dy;
            if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
            std::copy(c.begin(), c.end(), image.at(px, py));
        }
    }
}

// A line of `radius`, drawn as dots along it; `dash` > 0 leaves gaps of that many pixels.
void line(ImageRGBA8& image, double x0, double y0, double x1, double y1, int radius, const Color& c, int dash = 0) {
    const double length = std::hypot(x1 - x0, y1 - y0);
    const int steps = std::max(1, static_cast<int>(std::ceil(length)));
    for (int i = 0; i <= steps; ++i) {
        if (dash > 0 && (i / dash) % 2 == 1) continue;
        const double t = static_cast<double>(i) / steps;
        dot(image, static_cast<int>(std::lround(x0 + t * (x1 - x0))), static_cast<int>(std::lround(y0 + t * (y1 - y0))),
            radius, c);
    }
}

std::string decade_label(double value) {
    const int e = static_cast<int>(std::lround(std::log10(value)));
    if (e >= 0 && e <= 3) {
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, "%.0f", value);
        return buffer;
    }
    if (e < 0 && e >= -2) {
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, "%.*f", -e, value);
        return buffer;
    }
    return "1e" + std::to_string(e);
}

void draw_panel(ImageRGBA8& image, const PlotPanel& panel, int left, int top, int width, int height) {
    const int ml = 90, mr = 20, mt = 70, mb = 70;  // margins
    const int x0 = left + ml, x1 = left + width - mr, y0 = top + mt, y1 = top + height - mb;
    double lo_x = std::numeric_limits<double>::max(), hi_x = 0, lo_y = lo_x, hi_y = 0;
    for (const PlotSeries& s : panel.series) {
        for (const auto& p : s.points) {
            lo_x = std::min(lo_x, p[0]), hi_x = std::max(hi_x, p[0]);
            lo_y = std::min(lo_y, p[1]), hi_y = std::max(hi_y, p[1]);
        }
    }
    if (hi_x <= 0) return;
    const double ax0 = std::floor(std::log10(lo_x)), ax1 = std::ceil(std::log10(hi_x));
    const double ay0 = std::floor(std::log10(lo_y)), ay1 = std::ceil(std::log10(hi_y));
    auto sx = [&](double x) { return x0 + (std::log10(x) - ax0) / std::max(ax1 - ax0, 1.0) * (x1 - x0); };
    auto sy = [&](double y) { return y1 - (std::log10(y) - ay0) / std::max(ay1 - ay0, 1.0) * (y1 - y0); };

    for (int e = static_cast<int>(ax0); e <= static_cast<int>(ax1); ++e) {
        const double gx = sx(std::pow(10.0, e));
        line(image, gx, y0, gx, y1, 0, kGrid);
        const std::string label = decade_label(std::pow(10.0, e));
        draw_text(image, static_cast<int>(gx) - text_width(label, 2) / 2, y1 + 8, label, 2, kBlack);
    }
    for (int e = static_cast<int>(ay0); e <= static_cast<int>(ay1); ++e) {
        const double gy = sy(std::pow(10.0, e));
        line(image, x0, gy, x1, gy, 0, kGrid);
        const std::string label = decade_label(std::pow(10.0, e));
        draw_text(image, x0 - 8 - text_width(label, 2), static_cast<int>(gy) - 7, label, 2, kBlack);
    }
    line(image, x0, y0, x0, y1, 0, kBlack);
    line(image, x0, y1, x1, y1, 0, kBlack);
    line(image, x0, y0, x1, y0, 0, kBlack);
    line(image, x1, y0, x1, y1, 0, kBlack);
    draw_text(image, left + (width - text_width(panel.title, 2)) / 2, top + 10, panel.title, 2, kBlack);
    draw_text(image, x0 + (x1 - x0 - text_width(panel.x_label, 2)) / 2, y1 + 36, panel.x_label, 2, kBlack);
    draw_text(image, left + 6, top + 38, panel.y_label, 2, kBlack);

    // Slope-1 guide (cost proportional to x) through the first series' first point.
    if (!panel.series.empty() && !panel.series[0].points.empty()) {
        const auto& p = panel.series[0].points.front();
        const double gx_hi = hi_x, gy_hi = p[1] * hi_x / p[0];
        line(image, sx(p[0]), sy(p[1]), sx(gx_hi), sy(std::min(gy_hi, std::pow(10.0, ay1))) , 0, kGuide, 6);
    }
    int legend_y = y0 + 10;
    for (const PlotSeries& s : panel.series) {
        for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
            line(image, sx(s.points[i][0]), sy(s.points[i][1]), sx(s.points[i + 1][0]), sy(s.points[i + 1][1]), 1, s.color);
        }
        for (const auto& p : s.points) dot(image, static_cast<int>(sx(p[0])), static_cast<int>(sy(p[1])), 4, s.color);
        line(image, x0 + 12, legend_y + 7, x0 + 40, legend_y + 7, 1, s.color);
        draw_text(image, x0 + 48, legend_y, s.name, 2, kBlack);
        legend_y += 24;
    }
    line(image, x0 + 12, legend_y + 7, x0 + 40, legend_y + 7, 0, kGuide, 6);
    draw_text(image, x0 + 48, legend_y, "linear (slope 1)", 2, kBlack);
}

}  // namespace

ImageRGBA8 plot_panels(const std::vector<PlotPanel>& panels, const std::string& title, int panel_width,
                       int panel_height) {
    const int title_height = 40;
    ImageRGBA8 image(panel_width * static_cast<int>(std::max<std::size_t>(panels.size(), 1)), panel_height + title_height);
    std::fill(image.pixels.begin(), image.pixels.end(), std::uint8_t{255});
    draw_text(image, (image.width - text_width(title, 2)) / 2, 10, title, 2, kBlack);
    for (std::size_t i = 0; i < panels.size(); ++i) {
        draw_panel(image, panels[i], static_cast<int>(i) * panel_width, title_height, panel_width, panel_height);
    }
    return image;
}

}  // namespace baryviz::bench
