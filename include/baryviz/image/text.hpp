#pragma once
// Text in images (the colour bar's labels, the diff image's legend), with Sean Barrett's
// public-domain stb_easy_font (Debian's libstb-dev, /usr/include/stb/stb_easy_font.h): ASCII
// glyphs made of axis-aligned quads on an integer grid, drawn here as filled pixel rectangles
// scaled by an integer factor, so text is crisp and bit-reproducible. Glyphs are 7 units tall
// above the baseline (plus descenders); a line advances 12 units.
#include "baryviz/image/image.hpp"

#include <array>
#include <cstdint>
#include <string_view>

namespace baryviz {

// Draws `text` with its top-left at pixel (x, top) (PNG layout, row 0 at the top), `scale`
// image pixels per font unit; pixels outside the image are skipped.
void draw_text(ImageRGBA8& image, int x, int top, std::string_view text, int scale,
               const std::array<std::uint8_t, 4>& color);

// Width and height in pixels of `text` drawn at `scale`.
int text_width(std::string_view text, int scale);
int text_height(std::string_view text, int scale);

}  // namespace baryviz
