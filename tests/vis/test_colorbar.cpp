// The colour-bar panel (vis/colorbar.hpp) on hostile ranges: values near float's limits must
// give a finite panel, never a NaN histogram index (which crashed `render --colorbar` on data
// of ±3e38).
#include "baryviz/vis/colorbar.hpp"

#include <doctest/doctest.h>

#include <limits>
#include <vector>

using namespace baryviz;

TEST_CASE("colorbar: a range whose width overflows float draws a finite panel") {
    const float big = 3.0e38f;
    const float inf = std::numeric_limits<float>::infinity();
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::vector<float> values = {-big, big, 0.0f, big, -big, nan, inf, -inf, 1.0f};
    const ImageRGBA8 image(64, 256);
    for (const vis::ValueRange range : {vis::ValueRange{-big, big}, vis::ValueRange{-std::numeric_limits<float>::max(),
                                                                                std::numeric_limits<float>::max()}}) {
        vis::ColorBar bar;
        bar.map = &vis::colormap_by_name("coolwarm");
        bar.range = range;
        bar.values = values;
        bar.title = "huge";
        const ImageRGBA8 out = vis::append_colorbar(image, bar);
        CHECK(out.width == 64 + vis::colorbar_panel_width(256));
        CHECK(out.height == 256);
    }
}
