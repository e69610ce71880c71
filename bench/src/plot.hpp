#pragma once
// A tiny log-log line plotter for the scaling figure: panels side by side, each with series of
// (x, y) points drawn as lines with markers, a dotted slope-1 guide ("linear") through the first
// point of the first series, decade grid lines and labels (draw_text). Pixels are written
// directly into an ImageRGBA8; no plotting package is needed.
#include "baryviz/image/image.hpp"

#include <array>
#include <string>
#include <vector>

namespace baryviz::bench {

struct PlotSeries {
    std::string name;
    std::array<std::uint8_t, 4> color{0, 0, 0, 255};
    std::vector<std::array<double, 2>> points;  // (x, y), both > 0
};

struct PlotPanel {
    std::string title, x_label, y_label;
    std::vector<PlotSeries> series;
};

ImageRGBA8 plot_panels(const std::vector<PlotPanel>& panels, const std::string& title, int panel_width = 720,
                       int panel_height = 560);

}  // namespace baryviz::bench
