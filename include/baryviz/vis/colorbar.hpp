#pragma once
// The legend of `--colorbar`: the colour map as a vertical bar over the display range, tick
// values, and the histogram of the data values, in a panel appended to the right of the image
// (the rendered pixels stay exactly as they were, so a render with and without the legend can
// be compared). Backend-independent: it works on the read-back image.
//
// Layout, bottom to top = low to high values: histogram bars growing leftwards from the colour
// bar (length ∝ count in each bin; values beyond the range are counted in the end bins, as the
// colour map clamps them), the bar, tick marks and labels at "nice" values (1, 2 or 5 × 10^k)
// plus the range's two ends, the data's name at the top and, when some values are missing,
// "no data: N" at the bottom. Text is stb_easy_font's (text.hpp), twice as large from 512
// pixels of height up. Labels are printed with %.3g, or with as many more significant digits
// (up to 9) as it takes to print neighbouring ticks differently.
//
// Limits: a range wider than float can hold (hi - lo beyond 3.4e38) is drawn, with its bar and
// histogram computed in double, but the colour map's own normalisation overflows there, as the
// GLSL twin's does, so such values show in the no-data colour.
#include "baryviz/image/image.hpp"
#include "baryviz/vis/colormap.hpp"
#include "baryviz/vis/value_range.hpp"

#include <span>
#include <string_view>
#include <vector>

#include <glm/vec4.hpp>

namespace baryviz::vis {

struct ColorBar {
    const ColorMap* map = nullptr;
    ValueRange range;
    std::span<const float> values;  // the data shown, for the histogram (NaN = no data)
    std::string_view title;
    glm::vec4 background{0.0f, 0.0f, 0.0f, 1.0f};  // the panel's; text is white or black on it
};

// Width in pixels of the panel for an image `height` pixels tall.
int colorbar_panel_width(int height);

// `image` with the panel appended on the right.
ImageRGBA8 append_colorbar(const ImageRGBA8& image, const ColorBar& bar);

// "Nice" tick values strictly inside (lo, hi): multiples of one step from {1, 2, 5}·10^k giving
// at most `max_ticks` of them. Exposed for tests.
std::vector<double> nice_ticks(double lo, double hi, int max_ticks);

}  // namespace baryviz::vis
