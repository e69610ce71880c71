// The diff image (diff_image.hpp): integer arithmetic only, so the bytes are reproducible.
#include "baryviz/image/diff_image.hpp"

#include "baryviz/image/text.hpp"
#include "baryviz/util/error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace baryviz {

namespace {

using Rgb = DiffImageOptions::Rgb;
using Rgba = std::array<std::uint8_t, 4>;

Rgba rgba(const Rgb& c) { return {c[0], c[1], c[2], 255}; }

// (a * (256 - w) + b * w) >> 8, per channel, w in 0..256.
Rgb mix(const Rgb& a, const Rgb& b, int w) {
    Rgb out{};
    for (int c = 0; c < 3; ++c) out[c] = static_cast<std::uint8_t>((a[c] * (256 - w) + b[c] * w) >> 8);
    return out;
}

// Position k of n (0 <= k < n) along a ramp through `stops`, in integer steps of 1/256.
template <std::size_t N>
Rgb ramp(const std::array<Rgb, N>& stops, int k, int n) {
    if constexpr (N == 1) return stops[0];
    if (n <= 1) return stops[0];
    const long long p = static_cast<long long>(k) * (N - 1) * 256 / (n - 1);  // 0 .. (N-1)*256
    const int segment = static_cast<int>(std::min<long long>(p >> 8, N - 2));
    const int w = static_cast<int>(p - 256LL * segment);                     // 0..256
    return mix(stops[segment], stops[segment + 1], w);
}

struct Palette {
    const DiffImageOptions& o;
    int buckets;

    Rgb dimmed(const std::uint8_t* p) const {
        const int luma = (77 * p[0] + 150 * p[1] + 29 * p[2]) >> 8;
        const Rgb grey = {static_cast<std::uint8_t>(luma), static_cast<std::uint8_t>(luma), static_cast<std::uint8_t>(luma)};
        return mix(o.background, grey, o.reference_weight);
    }
    Rgb tinted(const Rgb& dim) const { return mix(dim, o.within_threshold_tint, o.tint_weight); }
    // Bucket index k in 0..buckets-1.
    Rgb explained(int k) const { return ramp(std::array<Rgb, 2>{o.explained_low, o.explained_high}, k, buckets); }
    Rgb unexplained(int k) const { return ramp(o.unexplained_ramp, k, buckets); }
};

void fill(ImageRGBA8& image, int x0, int y0, int x1, int y1, const Rgb& color) {
    for (int row = std::max(y0, 0); row < std::min(y1, image.height); ++row) {
        for (int x = std::max(x0, 0); x < std::min(x1, image.width); ++x) {
            std::uint8_t* p = image.at(x, row);
            p[0] = color[0], p[1] = color[1], p[2] = color[2], p[3] = 255;
        }
    }
}

void set(ImageRGBA8& image, int x, int row, const Rgb& color) { fill(image, x, row, x + 1, row + 1, color); }

// Marks of a square dilation by `radius` (Chebyshev distance <= radius) of `in`.
std::vector<std::uint8_t> dilate(const std::vector<std::uint8_t>& in, int width, int height, int radius) {
    if (radius <= 0) return in;
    std::vector<std::uint8_t> rows(in.size()), out(in.size());
    std::vector<int> prefix(static_cast<std::size_t>(std::max(width, height)) + 1);
    for (int row = 0; row < height; ++row) {
        for (int x = 0; x < width; ++x) prefix[x + 1] = prefix[x] + in[static_cast<std::size_t>(row) * width + x];
        for (int x = 0; x < width; ++x) {
            const int lo = std::max(x - radius, 0), hi = std::min(x + radius, width - 1);
            rows[static_cast<std::size_t>(row) * width + x] = prefix[hi + 1] - prefix[lo] > 0;
        }
    }
    for (int x = 0; x < width; ++x) {
        for (int row = 0; row < height; ++row) prefix[row + 1] = prefix[row] + rows[static_cast<std::size_t>(row) * width + x];
        for (int row = 0; row < height; ++row) {
            const int lo = std::max(row - radius, 0), hi = std::min(row + radius, height - 1);
            out[static_cast<std::size_t>(row) * width + x] = prefix[hi + 1] - prefix[lo] > 0;
        }
    }
    return out;
}

struct Window {
    int x = 0, row = 0, width = 0, height = 0;
};

// The window with the most unexplained pixels, then the most explained ones; the first in
// reading order among equals.
Window worst_window(const DifferenceMap& map, int size) {
    const int w = std::min(size, map.width), h = std::min(size, map.height);
    const std::size_t stride = static_cast<std::size_t>(map.width) + 1;
    // Summed-area tables, (width + 1) x (height + 1).
    std::vector<long long> unexplained(stride * (map.height + 1)), explained(stride * (map.height + 1));
    for (int row = 0; row < map.height; ++row) {
        for (int x = 0; x < map.width; ++x) {
            const PixelClass c = map.pixel_class(x, row);
            const std::size_t i = (row + 1) * stride + x + 1;
            unexplained[i] = (c == PixelClass::unexplained) + unexplained[i - 1] + unexplained[i - stride] - unexplained[i - stride - 1];
            explained[i] = (c == PixelClass::explained_by_position) + explained[i - 1] + explained[i - stride] - explained[i - stride - 1];
        }
    }
    auto sum = [&](const std::vector<long long>& t, int x, int row) {
        return t[(row + h) * stride + x + w] - t[row * stride + x + w] - t[(row + h) * stride + x] + t[row * stride + x];
    };
    Window best{0, 0, w, h};
    long long best_u = -1, best_e = -1;
    for (int row = 0; row + h <= map.height; ++row) {
        for (int x = 0; x + w <= map.width; ++x) {
            const long long u = sum(unexplained, x, row), e = sum(explained, x, row);
            if (u > best_u || (u == best_u && e > best_e)) {
                best_u = u, best_e = e;
                best.x = x, best.row = row;
            }
        }
    }
    // Then centred on the unexplained pixels it holds (explained ones when it holds none): their
    // box fits in the window, so the centred window still holds all of them.
    if (best_u > 0 || best_e > 0) {
        const PixelClass wanted = best_u > 0 ? PixelClass::unexplained : PixelClass::explained_by_position;
        int x0 = map.width, x1 = -1, r0 = map.height, r1 = -1;
        for (int row = best.row; row < best.row + h; ++row) {
            for (int x = best.x; x < best.x + w; ++x) {
                if (map.pixel_class(x, row) != wanted) continue;
                x0 = std::min(x0, x), x1 = std::max(x1, x), r0 = std::min(r0, row), r1 = std::max(r1, row);
            }
        }
        best.x = std::clamp(x0 - (w - (x1 - x0 + 1)) / 2, 0, map.width - w);
        best.row = std::clamp(r0 - (h - (r1 - r0 + 1)) / 2, 0, map.height - h);
    }
    return best;
}

// A number for a label, 3 significant digits, without exponent padding: 1e-07 -> "1e-7".
std::string number(double v) {
    if (std::isinf(v)) return "inf";
    char buffer[64];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 3);
    std::string s(buffer, r.ptr);
    const std::size_t e = s.find('e');
    if (e != std::string::npos) {
        std::string mantissa = s.substr(0, e), exponent = s.substr(e + 1);
        std::string sign;
        if (!exponent.empty() && (exponent[0] == '-' || exponent[0] == '+')) {
            if (exponent[0] == '-') sign = "-";
            exponent.erase(0, 1);
        }
        while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
        s = mantissa + "e" + sign + exponent;
    }
    return s;
}

bool integral(double v) { return std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15; }

std::vector<std::string> bucket_labels(const std::vector<DifferenceBucket>& buckets) {
    bool integer = true;
    for (const DifferenceBucket& b : buckets) integer = integer && integral(b.low) && integral(b.high);
    std::vector<std::string> labels;
    for (std::size_t i = 0; i < buckets.size(); ++i) {
        const DifferenceBucket& b = buckets[i];
        if (integer) {
            const long long lo = static_cast<long long>(b.low) + 1, hi = static_cast<long long>(b.high);
            if (i == 0 && b.low <= 0.0) labels.push_back(std::string("<=").append(std::to_string(hi)));
            else if (lo >= hi) labels.push_back(std::to_string(hi));
            else labels.push_back(std::to_string(lo) + "-" + std::to_string(hi));
        } else if (i == 0 && b.low <= 0.0) {
            labels.push_back(std::string("<=").append(number(b.high)));
        } else if (std::isinf(b.high)) {
            labels.push_back(std::string(">").append(number(b.low)));
        } else {
            labels.push_back(number(b.low) + ".." + number(b.high));
        }
    }
    return labels;
}

// Words of `text` on lines no wider than `width` (a word wider than that gets a line of its own).
std::vector<std::string> wrap(const std::string& text, int width, int scale) {
    std::vector<std::string> lines;
    std::string line;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(' ', start);
        if (end == std::string::npos) end = text.size();
        const std::string word = text.substr(start, end - start);
        start = end + 1;
        if (word.empty()) continue;
        const std::string joined = line.empty() ? word : line + " " + word;
        if (line.empty() || text_width(joined, scale) <= width) {
            line = joined;
        } else {
            lines.push_back(line);
            line = word;
        }
    }
    if (!line.empty()) lines.push_back(line);
    return lines;
}

// One legend entry: swatches then text fields at fixed column offsets (shared by a table).
struct Field {
    std::string text;
    Rgb ink;
};
struct Entry {
    std::vector<std::vector<Rgb>> swatches;  // each a ramp of columns (one colour: plain)
    std::vector<Field> fields;
};

// A table of entries flowed into columns, top to bottom then left to right. With `image`
// null it only measures; returns the height it takes.
int draw_table(ImageRGBA8* image, int left, int top, int width, const std::vector<Entry>& entries, int s,
               const Rgb& swatch_edge) {
    if (entries.empty()) return 0;
    const int swatch = 8 * s, gap = 4 * s, field_gap = 7 * s, line = 11 * s, column_gap = 12 * s;
    std::size_t swatches = 0, fields = 0;
    for (const Entry& e : entries) swatches = std::max(swatches, e.swatches.size()), fields = std::max(fields, e.fields.size());
    std::vector<int> field_width(fields, 0);
    for (const Entry& e : entries) {
        for (std::size_t f = 0; f < e.fields.size(); ++f) field_width[f] = std::max(field_width[f], text_width(e.fields[f].text, s));
    }
    int cell = static_cast<int>(swatches) * (swatch + gap);
    for (int fw : field_width) cell += fw + field_gap;
    cell -= field_gap;
    const int n = static_cast<int>(entries.size());
    const int columns = std::clamp((width + column_gap) / (cell + column_gap), 1, n);
    const int rows = (n + columns - 1) / columns;
    if (image) {
        for (int i = 0; i < n; ++i) {
            const Entry& e = entries[i];
            int x = left + (i / rows) * (cell + column_gap);
            const int y = top + (i % rows) * line;
            for (std::size_t k = 0; k < swatches; ++k, x += swatch + gap) {
                if (k >= e.swatches.size() || e.swatches[k].empty()) continue;
                fill(*image, x - 1, y - 1, x + swatch + 1, y + swatch - 1 + 1, swatch_edge);
                const auto& colours = e.swatches[k];
                for (int c = 0; c < swatch; ++c) {
                    const std::size_t j = colours.size() == 1 ? 0 : c * (colours.size() - 1) / (swatch - 1);
                    fill(*image, x + c, y, x + c + 1, y + swatch - 1, colours[j]);
                }
            }
            for (std::size_t f = 0; f < fields; ++f) {
                if (f < e.fields.size()) draw_text(*image, x, y, e.fields[f].text, s, rgba(e.fields[f].ink));
                x += field_width[f] + field_gap;
            }
        }
    }
    return rows * line;
}

int check_range(const char* name, int value, int lo, int hi) {
    if (value < lo || value > hi) {
        throw InputError(std::string("diff image: ") + name + " must be in [" + std::to_string(lo) + ", " +
                         std::to_string(hi) + "], got " + std::to_string(value));
    }
    return value;
}

}  // namespace

ImageRGBA8 diff_image(const ImageRGBA8& reference, const DifferenceMap& map, const DiffImageOptions& options) {
    const DiffImageOptions& o = options;
    if (reference.width != map.width || reference.height != map.height) {
        throw InputError("diff image: the reference is " + std::to_string(reference.width) + "x" +
                         std::to_string(reference.height) + ", the difference map " + std::to_string(map.width) + "x" +
                         std::to_string(map.height));
    }
    const std::size_t count = static_cast<std::size_t>(map.width) * map.height;
    if (map.width < 0 || map.height < 0 || map.classes.size() != count || map.magnitudes.size() != count ||
        reference.pixels.size() != count * 4) {
        throw InputError("diff image: the difference map's per-pixel vectors are not " + std::to_string(map.width) +
                         "x" + std::to_string(map.height) + " long");
    }
    for (std::uint8_t m : map.magnitudes) {
        if (m > map.buckets.size()) {
            throw InputError("diff image: a magnitude " + std::to_string(m) + " beyond the map's " +
                             std::to_string(map.buckets.size()) + " buckets");
        }
    }
    check_range("reference_weight", o.reference_weight, 0, 256);
    check_range("tint_weight", o.tint_weight, 0, 256);
    check_range("marker_radius", o.marker_radius, 0, 16);
    check_range("crop_scale", o.crop_scale, 0, 16);
    check_range("crop_size", o.crop_size, 1, 4096);
    check_range("crop_gap", o.crop_gap, 0, 4096);
    check_range("legend_scale", o.legend_scale, 0, 8);
    check_range("min_width", o.min_width, 0, 1 << 15);

    const int W = map.width, H = map.height;
    const int buckets = static_cast<int>(map.buckets.size());
    const Palette palette{o, std::max(buckets, 1)};
    auto bucket_of = [&](int m) { return std::clamp(m - 1, 0, std::max(buckets - 1, 0)); };

    // The picture.
    ImageRGBA8 picture(W, H);
    for (int row = 0; row < H; ++row) {
        for (int x = 0; x < W; ++x) {
            const Rgb dim = palette.dimmed(reference.at(x, row));
            Rgb c = dim;
            switch (map.pixel_class(x, row)) {
                case PixelClass::equal: break;
                case PixelClass::within_threshold: c = palette.tinted(dim); break;
                case PixelClass::explained_by_position: c = palette.explained(bucket_of(map.magnitude(x, row))); break;
                case PixelClass::unexplained: c = palette.unexplained(bucket_of(map.magnitude(x, row))); break;
            }
            set(picture, x, row, c);
        }
    }
    auto is_equal = [&](int x, int row) { return map.pixel_class(x, row) == PixelClass::equal; };

    // Rings around unexplained pixels.
    std::uint64_t class_count[4] = {0, 0, 0, 0};
    std::vector<std::uint64_t> unexplained_in(buckets, 0), explained_in(buckets, 0);
    std::vector<std::uint8_t> unexplained(count);
    for (std::size_t i = 0; i < count; ++i) {
        const PixelClass c = map.classes[i];
        class_count[static_cast<int>(c)]++;
        unexplained[i] = c == PixelClass::unexplained;
        if (buckets > 0 && c == PixelClass::unexplained) unexplained_in[bucket_of(map.magnitudes[i])]++;
        if (buckets > 0 && c == PixelClass::explained_by_position) explained_in[bucket_of(map.magnitudes[i])]++;
    }
    if (o.marker_radius > 0 && class_count[static_cast<int>(PixelClass::unexplained)] > 0) {
        const auto outer = dilate(unexplained, W, H, o.marker_radius);
        const auto inner = dilate(unexplained, W, H, o.marker_radius - 1);
        for (int row = 0; row < H; ++row) {
            for (int x = 0; x < W; ++x) {
                const std::size_t i = static_cast<std::size_t>(row) * W + x;
                if (outer[i] && !inner[i] && is_equal(x, row)) set(picture, x, row, o.marker_color);
            }
        }
    }

    // Layout.
    const bool crop = o.crop_scale > 0 && W > 0 && H > 0;
    Window window;
    int crop_w = 0, crop_h = 0;
    if (crop) {
        window = worst_window(map, o.crop_size);
        crop_w = window.width * o.crop_scale;
        crop_h = window.height * o.crop_scale;
    }
    const int picture_part = crop ? W + o.crop_gap + crop_w + 2 : W;
    const int top_height = crop ? std::max(H, crop_h + 2) : H;
    int canvas_w = std::max(picture_part, o.min_width);
    const int s = o.legend_scale > 0 ? o.legend_scale : (canvas_w >= 512 ? 2 : 1);
    const int pad = 6 * s;

    // The legend's entries.
    const Rgb ink = {235, 235, 235}, faint = {130, 130, 135}, edge = {90, 90, 96};
    const Rgb explained_ink = mix(o.explained_low, o.explained_high, 128);
    auto ramp_of = [&](bool unexplained_class) {
        std::vector<Rgb> r;
        for (int k = 0; k < std::max(buckets, 1); ++k) r.push_back(unexplained_class ? palette.unexplained(k) : palette.explained(k));
        return r;
    };
    const std::uint8_t mid[4] = {160, 160, 160, 255};
    const Rgb equal_swatch = palette.dimmed(mid);
    auto count_field = [&](std::uint64_t n, const Rgb& colour) { return Field{std::to_string(n), n ? colour : faint}; };
    std::vector<Entry> classes = {
        {{{equal_swatch}}, {{"equal", ink}, count_field(class_count[0], ink)}},
        {{{palette.tinted(equal_swatch)}}, {{"within threshold", ink}, count_field(class_count[1], ink)}},
        {{ramp_of(false)}, {{"explained by position", ink}, count_field(class_count[2], explained_ink)}},
        {{ramp_of(true)}, {{"unexplained", ink}, count_field(class_count[3], ink)}},
    };
    const std::vector<std::string> labels = bucket_labels(map.buckets);
    std::vector<Entry> rows;
    for (int k = 0; k < buckets; ++k) {
        const bool any = unexplained_in[k] + explained_in[k] > 0;
        Entry e{{{palette.unexplained(k)}, {palette.explained(k)}}, {{labels[k], any ? ink : faint}}};
        e.fields.push_back({unexplained_in[k] ? std::to_string(unexplained_in[k]) : "-", unexplained_in[k] ? ink : faint});
        e.fields.push_back({explained_in[k] ? std::to_string(explained_in[k]) : "-", explained_in[k] ? explained_ink : faint});
        rows.push_back(std::move(e));
    }
    const std::string heading = "largest channel difference" + (map.unit.empty() ? std::string() : " (" + map.unit + ")");
    const std::string subheading = "pixels per bucket: unexplained, explained";
    // A canvas wide enough for the widest entry.
    auto widest = [&](const std::vector<Entry>& entries) {
        int w = 0;
        for (const Entry& e : entries) {
            int cell = static_cast<int>(e.swatches.size()) * 12 * s;
            for (const Field& f : e.fields) cell += text_width(f.text, s) + 7 * s;
            w = std::max(w, cell);
        }
        return w;
    };
    canvas_w = std::max({canvas_w, widest(classes) + 2 * pad, widest(rows) + 2 * pad});
    const int text_w = canvas_w - 2 * pad;
    std::vector<std::string> heading_lines = wrap(heading, text_w, s);
    for (std::string& l : wrap(subheading, text_w, s)) heading_lines.push_back(std::move(l));
    const int line = 11 * s;

    auto legend = [&](ImageRGBA8* image, int top) {
        int y = top + pad;
        y += draw_table(image, pad, y, text_w, classes, s, edge);
        if (!rows.empty()) {
            y += 5 * s;
            for (const std::string& l : heading_lines) {
                if (image) draw_text(*image, pad, y, l, s, rgba(faint));
                y += line;
            }
            y += 2 * s;
            y += draw_table(image, pad, y, text_w, rows, s, edge);
        }
        return y - top + pad - 3 * s;
    };
    const int legend_h = legend(nullptr, 0);

    ImageRGBA8 out(canvas_w, top_height + legend_h);
    fill(out, 0, 0, out.width, out.height, o.background);
    for (int row = 0; row < H; ++row) std::copy_n(picture.at(0, row), 4 * W, out.at(0, row));
    if (crop) {
        const int cx = W + o.crop_gap + 1, cy = 1;
        for (int row = 0; row < crop_h; ++row) {
            for (int x = 0; x < crop_w; ++x) {
                std::copy_n(picture.at(window.x + x / o.crop_scale, window.row + row / o.crop_scale), 4, out.at(cx + x, cy + row));
            }
        }
        // Frames: around the crop, and just outside the window on the picture (equal pixels only).
        auto frame = [&](int x0, int y0, int x1, int y1, auto&& may_draw) {  // inclusive outer bounds
            for (int x = x0; x <= x1; ++x) {
                for (int y : {y0, y1}) {
                    if (may_draw(x, y)) set(out, x, y, o.frame_color);
                }
            }
            for (int y = y0; y <= y1; ++y) {
                for (int x : {x0, x1}) {
                    if (may_draw(x, y)) set(out, x, y, o.frame_color);
                }
            }
        };
        frame(cx - 1, cy - 1, cx + crop_w, cy + crop_h, [](int, int) { return true; });
        frame(window.x - 1, window.row - 1, window.x + window.width, window.row + window.height,
              [&](int x, int y) { return x >= 0 && y >= 0 && x < W && y < H && is_equal(x, y); });
    }
    legend(&out, top_height);
    return out;
}

}  // namespace baryviz
