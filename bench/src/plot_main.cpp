// baryviz-bench-plot IN.txt OUT.png: draws the scaling plot that bench/run writes as text.
//
// Input, one item a line ('|' separates fields):
//   title TEXT
//   panel TITLE|X LABEL|Y LABEL
//   series NAME|R,G,B
//   X Y                      a point of the last series (both > 0)
#include "plot.hpp"

#include "baryviz/image/png.hpp"

#include <fstream>
#include <iostream>
#include <sstream>

namespace {

std::vector<std::string> fields(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream in(text);
    for (std::string part; std::getline(in, part, '|');) out.push_back(part);
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace baryviz::bench;
    if (argc != 3) {
        std::cerr << "usage: baryviz-bench-plot IN.txt OUT.png\n";
        return 2;
    }
    std::ifstream in(argv[1]);
    if (!in) {
        std::cerr << "baryviz-bench-plot: cannot read " << argv[1] << "\n";
        return 2;
    }
    std::string title;
    std::vector<PlotPanel> panels;
    for (std::string line; std::getline(in, line);) {
        if (line.rfind("title ", 0) == 0) {
            title = line.substr(6);
        } else if (line.rfind("panel ", 0) == 0) {
            const auto f = fields(line.substr(6));
            panels.push_back({f.size() > 0 ? f[0] : "", f.size() > 1 ? f[1] : "", f.size() > 2 ? f[2] : "", {}});
        } else if (line.rfind("series ", 0) == 0 && !panels.empty()) {
            const auto f = fields(line.substr(7));
            PlotSeries s;
            s.name = f.empty() ? "" : f[0];
            if (f.size() > 1) {
                int r = 0, g = 0, b = 0;
                std::sscanf(f[1].c_str(), "%d,%d,%d", &r, &g, &b);
                s.color = {static_cast<std::uint8_t>(r), static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(b), 255};
            }
            panels.back().series.push_back(s);
        } else if (!line.empty() && !panels.empty() && !panels.back().series.empty()) {
            std::istringstream point(line);
            double x = 0, y = 0;
            if (point >> x >> y && x > 0 && y > 0) panels.back().series.back().points.push_back({x, y});
        }
    }
    try {
        baryviz::write_png(argv[2], plot_panels(panels, title));
    } catch (const std::exception& e) {
        std::cerr << "baryviz-bench-plot: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
