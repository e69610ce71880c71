// Bitmap text with stb_easy_font (text.hpp).
#include "baryviz/image/text.hpp"

#include <algorithm>
#include <string>
#include <vector>

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#endif
#include <stb/stb_easy_font.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace baryviz {

namespace {

// stb_easy_font indexes its glyph table by (c − 32): keep printable ASCII, '?' for the rest.
std::string printable(std::string_view text) {
    std::string s(text);
    for (char& c : s) {
        if (c != '\n' && (c < 32 || c > 126)) c = '?';
    }
    return s;
}

struct FontVertex {
    float x, y, z;
    unsigned char color[4];
};

}  // namespace

void draw_text(ImageRGBA8& image, int x, int top, std::string_view text, int scale,
               const std::array<std::uint8_t, 4>& color) {
    if (text.empty() || scale < 1) return;
    std::string buffer = printable(text);
    // About 270 bytes a character (stb_easy_font's documentation); 4 vertices a quad.
    std::vector<FontVertex> vertices(buffer.size() * 80 + 64);
    const int quads = stb_easy_font_print(0.0f, 0.0f, buffer.data(), nullptr, vertices.data(),
                                          static_cast<int>(vertices.size() * sizeof(FontVertex)));
    for (int q = 0; q < quads; ++q) {
        const FontVertex* v = &vertices[4 * q];
        // The quad's corners are on the integer grid (we print at the origin); v[0] and v[2]
        // are opposite corners.
        const int x0 = x + scale * static_cast<int>(std::min(v[0].x, v[2].x));
        const int x1 = x + scale * static_cast<int>(std::max(v[0].x, v[2].x));
        const int y0 = top + scale * static_cast<int>(std::min(v[0].y, v[2].y));
        const int y1 = top + scale * static_cast<int>(std::max(v[0].y, v[2].y));
        for (int row = std::max(y0, 0); row < std::min(y1, image.height); ++row) {
            for (int col = std::max(x0, 0); col < std::min(x1, image.width); ++col) {
                std::uint8_t* p = image.at(col, row);
                for (int c = 0; c < 4; ++c) p[c] = color[c];
            }
        }
    }
}

int text_width(std::string_view text, int scale) {
    std::string buffer = printable(text);
    return scale * stb_easy_font_width(buffer.data());
}

int text_height(std::string_view text, int scale) {
    std::string buffer = printable(text);
    return scale * stb_easy_font_height(buffer.data());
}

}  // namespace baryviz
