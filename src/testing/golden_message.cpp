// GoldenResult::message(): one paragraph a person can act on from a CI log alone.
#include "baryviz/testing/golden.hpp"

#include "baryviz/util/number_text.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>

namespace baryviz::testing {
namespace {

// How many differing pixels a message lists (the comparison keeps a few more).
constexpr std::size_t kListedPixels = 5;

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }


// "D of N pixels differ by more than T=..., U of them ..., A allowed (...)".
std::string counts(const Verdict& v, const Tolerance& t) {
    const CompareResult& c = v.comparison;
    const double max_difference = *std::max_element(c.max_abs_difference.begin(), c.max_abs_difference.end());
    std::string s = std::to_string(c.differing_pixels) + " of " + std::to_string(c.pixel_count) +
                    " pixels differ by more than " + describe_thresholds(t) + " (max channel difference " +
                    number_text(max_difference) + "), " + std::to_string(c.unexplained_pixels) +
                    " of them not explained by a position tolerance of P=" + std::to_string(t.position_tolerance) +
                    " px, " + std::to_string(v.allowed) + " allowed (outlier budget " + describe_budget(t) + ")";
    if (!t.reason.empty()) s += "; tolerance: " + std::string(t.reason);
    return s;
}

std::string first_pixels(const CompareResult& c) {
    if (c.first_differing_pixels.empty()) return {};
    std::string s = " First differing pixels (x, row from the top: expected -> actual):";
    const std::size_t n = std::min(kListedPixels, c.first_differing_pixels.size());
    for (std::size_t i = 0; i < n; ++i) {
        const DifferingPixel& p = c.first_differing_pixels[i];
        s += std::string(i == 0 ? " " : "; ") + "(" + std::to_string(p.x) + "," + std::to_string(p.row) + ") " +
             pixel_text(p.a, c.format) + " -> " + pixel_text(p.b, c.format);
        if (p.explained_by_position) s += " (explained by position)";
    }
    return s + ".";
}

std::string files(const GoldenResult& r) {
    std::string s;
    if (!r.written.empty()) {
        s = " Wrote ";
        for (std::size_t i = 0; i < r.written.size(); ++i) {
            s += (i == 0 ? "" : i + 1 == r.written.size() ? " and " : ", ") + r.written[i];
        }
        if (r.status == GoldenStatus::differs && r.written.size() == 3) {
            s += " (diff: the golden dimmed, differences coloured by size, unexplained pixels ringed; legend below)";
        }
        s += ".";
    }
    if (!r.problem.empty() && r.status != GoldenStatus::error) s += " Could not write the images: " + r.problem + ".";
    return s;
}

// "a 16-bit golden (PNG, 16-bit RGBA)".
std::string golden_type(const GoldenResult& r) {
    std::string s = "a";
    if (r.golden_format) s += std::string(*r.golden_format == ChannelFormat::unorm8 ? "n " : " ") + std::string(channel_format_name(*r.golden_format));
    s += " golden";
    if (!r.golden_file.empty()) s += " (" + r.golden_file + ")";
    return s;
}

std::string update_hint() {
    return std::string(" If the new image is right, run with ") + kUpdateGoldenVariable + "=1 to accept the new image.";
}

std::string update_on() { return std::string("update mode is on (") + kUpdateGoldenVariable + "=1)"; }

}  // namespace

std::string_view status_name(GoldenStatus status) {
    switch (status) {
        case GoldenStatus::matched: return "matched";
        case GoldenStatus::created: return "created";
        case GoldenStatus::updated: return "updated";
        case GoldenStatus::differs: return "differs";
        case GoldenStatus::size_differs: return "size_differs";
        case GoldenStatus::format_differs: return "format_differs";
        case GoldenStatus::missing: return "missing";
        case GoldenStatus::error: return "error";
    }
    return "unknown";
}

std::string GoldenResult::message() const {
    std::string m = "golden '" + name + "' ";
    switch (status) {
        case GoldenStatus::matched:
            if (verdict && verdict->comparison.bitwise_equal) {
                m += "matches " + golden_path + " bit for bit.";
            } else if (verdict) {
                m += "matches " + golden_path + " within tolerance: " + counts(*verdict, tolerance) + ".";
            }
            if (update) m += " Although " + update_on() + ", a golden that matches is left as it is.";
            return m;
        case GoldenStatus::created:
            return m + "created: wrote " + golden_path + " (" + size_text(width, height) + ") because " + update_on() +
                   ". Look at it, then commit it.";
        case GoldenStatus::updated:
            m += "updated: replaced " + golden_path + ", which ";
            if (verdict) {
                m += "differed (" + counts(*verdict, tolerance) + ")";
            } else if (golden_format && *golden_format != format) {
                m += "was " + golden_type(*this) + " (the image is " + std::string(channel_format_name(format)) + ")";
            } else {
                m += "was " + size_text(golden_width, golden_height) + " (the image is " + size_text(width, height) + ")";
            }
            return m + ", because " + update_on() + ". Look at the change, then commit it.";
        case GoldenStatus::differs:
            return m + "differs from " + golden_path + ": " + counts(*verdict, tolerance) + "." +
                   first_pixels(verdict->comparison) + files(*this) + update_hint();
        case GoldenStatus::size_differs:
            return m + "has another size: " + golden_path + " is " + size_text(golden_width, golden_height) +
                   ", the image " + size_text(width, height) + "." + files(*this) + update_hint();
        case GoldenStatus::format_differs:
            return m + "has another channel type: " + golden_path + " is " + golden_type(*this) + ", the image is " +
                   std::string(channel_format_name(format)) + ", whose golden is " +
                   (format == ChannelFormat::float32 ? "a PFM" : format == ChannelFormat::unorm16 ? "a 16-bit PNG" : "an 8-bit PNG") +
                   "; a golden is compared in the image's own type, never converted." + files(*this) + update_hint();
        case GoldenStatus::missing:
            return m + "is missing: there is no " + golden_path + "." + files(*this) + " To create it, run with " +
                   kUpdateGoldenVariable + "=1 (or copy the actual image there), then commit it.";
        case GoldenStatus::error:
            return m + "could not be checked: " + problem + "." + files(*this);
    }
    return m;
}

}  // namespace baryviz::testing
