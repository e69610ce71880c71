// `baryviz compare A.png B.png`: the report of image/compare.hpp, printed for a person and a CI log.
//
// Exit status: 0 when every differing pixel is within the threshold or explained by a position
// deviation within P, 1 otherwise, 2 on bad input (through InputError: unreadable file, sizes
// that differ, bad flag, unwritable heatmap).
#include "args.hpp"
#include "commands.hpp"

#include "baryviz/image/compare.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/util/error.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <iostream>
#include <string>

namespace baryviz::cli {
namespace {

std::string format(const char* pattern, ...) {
    char buffer[512];
    va_list args;
    va_start(args, pattern);
    std::vsnprintf(buffer, sizeof buffer, pattern, args);
    va_end(args);
    return buffer;
}

std::string rgba(const std::array<std::uint8_t, 4>& p) { return format("(%d,%d,%d,%d)", p[0], p[1], p[2], p[3]); }

std::string size_text(const ImageRGBA8& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

void print_report(std::ostream& out, const CompareResult& r, const CompareOptions& options) {
    static const char* const kChannels[4] = {"R", "G", "B", "A"};
    out << "bitwise equal: " << (r.bitwise_equal ? "yes" : "no") << "\n";
    out << format("pixels differing (any channel > %d): %llu of %llu (%.4f%%)\n", options.threshold,
                  static_cast<unsigned long long>(r.differing_pixels), static_cast<unsigned long long>(r.pixel_count),
                  100.0 * r.differing_share());
    out << "max abs diff: ";
    for (int c = 0; c < 4; ++c) out << format(" %s %d", kChannels[c], r.max_abs_difference[c]);
    out << "\nmean abs diff:";
    for (int c = 0; c < 4; ++c) out << format(" %s %.4f", kChannels[c], r.mean_abs_difference[c]);
    out << "\nhistogram of per-pixel max channel difference:\n";
    for (std::size_t i = 0; i < kDifferenceBuckets.size(); ++i) {
        const auto& bucket = kDifferenceBuckets[i];
        const std::string range = bucket.low == bucket.high ? std::to_string(bucket.low)
                                                            : format("%d-%d", bucket.low, bucket.high);
        out << format("  %7s: %llu\n", range.c_str(), static_cast<unsigned long long>(r.histogram[i]));
    }
    if (std::isinf(r.psnr_rgb_db)) {
        out << "PSNR (RGB): infinite (RGB identical)\n";
    } else {
        out << format("PSNR (RGB): %.2f dB\n", r.psnr_rgb_db);
    }
    if (r.difference_box) {
        const PixelBox& b = *r.difference_box;
        out << format("bounding box of differences: x %d..%d, rows %d..%d from top (%dx%d)\n", b.x_min, b.x_max,
                      b.row_min, b.row_max, b.width(), b.height());
    } else {
        out << "bounding box of differences: none\n";
    }
    if (!r.first_differing_pixels.empty()) {
        out << format("first %zu differing pixels (x, row from top):\n", r.first_differing_pixels.size());
        for (const DifferingPixel& p : r.first_differing_pixels) {
            out << format("  (%d, %d): A %s B %s max diff %d%s\n", p.x, p.row, rgba(p.a).c_str(), rgba(p.b).c_str(),
                          p.max_difference, p.explained_by_position ? " (explained by position)" : "");
        }
    }
    out << format("pixels not explained within %d px: %llu of %llu differing\n", options.position_tolerance,
                  static_cast<unsigned long long>(r.unexplained_pixels),
                  static_cast<unsigned long long>(r.differing_pixels));
    out << "result: " << (r.within_tolerance() ? "within tolerance" : "OUTSIDE tolerance") << "\n";
}

}  // namespace

int run_compare(int argc, char** argv) {
    ArgParser args("compare", "A.png B.png [--threshold N] [--position-tolerance P] [--heatmap OUT.png]",
                   "Compares two PNG images of the same size: bitwise, then with a per-channel threshold N (a\n"
                   "pixel differs when some channel differs by more than N), then with a position tolerance P\n"
                   "(a differing pixel is explained when each image's pixel matches the other image within a\n"
                   "(2P+1)x(2P+1) window, as in the Khronos CTS). Coordinates are (x, row from the top).\n"
                   "Exit status: 0 within tolerance, 1 outside, 2 on an error (unreadable file, sizes differ).");
    args.positional("A.png", "first image (the reference, say)")
        .positional("B.png", "second image")
        .option("--threshold", "N", "largest per-channel difference still counted as equal, 0..255", "0")
        .option("--position-tolerance", "P",
                "pixels an edge may move, 0.." + std::to_string(kMaxPositionTolerance), "0")
        .option("--heatmap", "OUT.png",
                "write the error mask: green equal, yellow explained by position, red different");
    if (!args.parse(argc, argv)) return 0;

    CompareOptions options;
    options.threshold = static_cast<int>(args.get_int("--threshold", 0, 255));
    options.position_tolerance = static_cast<int>(args.get_int("--position-tolerance", 0, kMaxPositionTolerance));
    const std::string path_a = *args.positional_value("A.png");
    const std::string path_b = *args.positional_value("B.png");

    const ImageRGBA8 a = read_png(path_a);
    const ImageRGBA8 b = read_png(path_b);
    if (a.width != b.width || a.height != b.height) {
        throw InputError("compare: sizes differ: '" + path_a + "' is " + size_text(a) + ", '" + path_b + "' is " +
                         size_text(b));
    }
    const CompareResult result = compare_images(a, b, options);

    std::cout << "A: " << path_a << " (" << size_text(a) << ")\nB: " << path_b << " (" << size_text(b) << ")\n";
    print_report(std::cout, result, options);
    if (args.has("--heatmap")) {
        const std::string heatmap = args.get("--heatmap");
        write_png(heatmap, result.error_mask);
        std::cout << "error mask written to " << heatmap << "\n";
    }
    std::cout.flush();
    return result.within_tolerance() ? 0 : 1;
}

}  // namespace baryviz::cli
