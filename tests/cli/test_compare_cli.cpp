// End-to-end tests of `baryviz compare`: exit codes and the report's key lines.
#include "baryviz/image/compare.hpp"
#include "baryviz/image/png.hpp"

#include "cli/cli_run.hpp"

#include <doctest/doctest.h>

#include <array>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

using baryviz::ImageRGBA8;

namespace {

using baryviz::test::contains;
using baryviz::test::quote;
using baryviz::test::Run;
using baryviz::test::ScratchDir;

Run run_compare(const std::string& arguments) { return baryviz::test::run_baryviz("compare " + arguments); }

ImageRGBA8 filled(int width, int height, std::array<std::uint8_t, 4> color) {
    ImageRGBA8 image(width, height);
    for (int i = 0; i < width * height; ++i) std::memcpy(image.pixels.data() + 4 * i, color.data(), 4);
    return image;
}

ImageRGBA8 edge_image(int width, int height, int edge) {
    ImageRGBA8 image = filled(width, height, {0, 0, 0, 255});
    for (int row = 0; row < height; ++row) {
        for (int x = edge; x < width; ++x) std::memset(image.at(x, row), 255, 4);
    }
    return image;
}

}  // namespace

TEST_CASE("compare cli: identical images exit 0 and say so") {
    ScratchDir dir;
    const ImageRGBA8 image = filled(5, 4, {100, 100, 100, 255});
    baryviz::write_png(dir.file("a.png"), image);
    baryviz::write_png(dir.file("b.png"), image);
    const Run run = run_compare(quote(dir.file("a.png")) + " " + quote(dir.file("b.png")));
    CAPTURE(run.output);
    CHECK(run.status == 0);
    CHECK(contains(run.output, "bitwise equal: yes"));
    CHECK(contains(run.output, "pixels differing (any channel > 0): 0 of 20 (0.0000%)"));
    CHECK(contains(run.output, "PSNR (RGB): infinite"));
    CHECK(contains(run.output, "bounding box of differences: none"));
    CHECK(contains(run.output, "result: within tolerance"));
}

TEST_CASE("compare cli: one differing pixel exits 1 with the full report in order") {
    ScratchDir dir;
    const ImageRGBA8 a = filled(5, 4, {100, 100, 100, 255});
    ImageRGBA8 b = a;
    const std::array<std::uint8_t, 4> changed = {112, 95, 100, 255};
    std::memcpy(b.at(3, 1), changed.data(), 4);
    baryviz::write_png(dir.file("a.png"), a);
    baryviz::write_png(dir.file("b.png"), b);
    const std::string files = quote(dir.file("a.png")) + " " + quote(dir.file("b.png"));

    const Run run = run_compare(files);
    CAPTURE(run.output);
    CHECK(run.status == 1);
    const char* const in_order[] = {
        "bitwise equal: no",
        "pixels differing (any channel > 0): 1 of 20 (5.0000%)",
        "max abs diff:  R 12 G 5 B 0 A 0",
        "mean abs diff: R 0.6000 G 0.2500 B 0.0000 A 0.0000",
        "histogram of per-pixel max channel difference:",
        "     9-16: 1",
        "PSNR (RGB): 43.63 dB",
        "bounding box of differences: x 3..3, rows 1..1 from top (1x1)",
        "(3, 1): A (100,100,100,255) B (112,95,100,255) max diff 12",
        "pixels not explained within 0 px: 1 of 1 differing",
        "result: OUTSIDE tolerance",
    };
    std::size_t pos = 0;
    for (const char* line : in_order) {
        CAPTURE(line);
        const std::size_t found = run.output.find(line, pos);
        REQUIRE(found != std::string::npos);
        pos = found;
    }

    const Run loose = run_compare(files + " --threshold 12");
    CAPTURE(loose.output);
    CHECK(loose.status == 0);
    CHECK(contains(loose.output, "pixels differing (any channel > 12): 0 of 20"));
    CHECK(run_compare(files + " --threshold=11").status == 1);
}

TEST_CASE("compare cli: a shifted edge passes with --position-tolerance 1 and the heatmap shows it") {
    ScratchDir dir;
    baryviz::write_png(dir.file("a.png"), edge_image(8, 6, 4));
    baryviz::write_png(dir.file("b.png"), edge_image(8, 6, 5));
    const std::string files = quote(dir.file("a.png")) + " " + quote(dir.file("b.png"));

    const Run strict = run_compare(files + " --heatmap " + quote(dir.file("strict.png")));
    CAPTURE(strict.output);
    CHECK(strict.status == 1);
    CHECK(contains(strict.output, "pixels not explained within 0 px: 6 of 6 differing"));
    const ImageRGBA8 strict_mask = baryviz::read_png(dir.file("strict.png"));
    REQUIRE(strict_mask.width == 8);
    REQUIRE(strict_mask.height == 6);
    CHECK(std::memcmp(strict_mask.at(4, 2), baryviz::kMaskDifferent.data(), 4) == 0);
    CHECK(std::memcmp(strict_mask.at(0, 0), baryviz::kMaskEqual.data(), 4) == 0);

    const Run loose = run_compare(files + " --position-tolerance 1 --heatmap " + quote(dir.file("loose.png")));
    CAPTURE(loose.output);
    CHECK(loose.status == 0);
    CHECK(contains(loose.output, "pixels not explained within 1 px: 0 of 6 differing"));
    CHECK(contains(loose.output, "(explained by position)"));
    CHECK(contains(loose.output, "error mask written to"));
    const ImageRGBA8 loose_mask = baryviz::read_png(dir.file("loose.png"));
    REQUIRE(loose_mask.width == 8);
    CHECK(std::memcmp(loose_mask.at(4, 5), baryviz::kMaskPositionDeviation.data(), 4) == 0);
    CHECK(std::memcmp(loose_mask.at(7, 5), baryviz::kMaskEqual.data(), 4) == 0);
}

TEST_CASE("compare cli: errors exit 2 with a one-line message") {
    ScratchDir dir;
    baryviz::write_png(dir.file("small.png"), filled(4, 4, {0, 0, 0, 255}));
    baryviz::write_png(dir.file("wide.png"), filled(5, 4, {0, 0, 0, 255}));
    const std::string small = quote(dir.file("small.png"));

    SUBCASE("sizes differ") {
        const Run run = run_compare(small + " " + quote(dir.file("wide.png")));
        CAPTURE(run.output);
        CHECK(run.status == 2);
        CHECK(contains(run.output, "baryviz: error: compare: sizes differ"));
        CHECK(contains(run.output, "4x4"));
        CHECK(contains(run.output, "5x4"));
    }
    SUBCASE("missing file") {
        const Run run = run_compare(small + " " + quote(dir.file("nope.png")));
        CAPTURE(run.output);
        CHECK(run.status == 2);
        CHECK(contains(run.output, "nope.png"));
    }
    SUBCASE("not a PNG") {
        { std::FILE* f = std::fopen(dir.file("text.png").c_str(), "w"); std::fputs("not an image\n", f); std::fclose(f); }
        const Run run = run_compare(quote(dir.file("text.png")) + " " + small);
        CAPTURE(run.output);
        CHECK(run.status == 2);
        CHECK(contains(run.output, "not a PNG"));
    }
    SUBCASE("bad flags and arguments") {
        CHECK(run_compare(small + " " + small + " --threshold 256").status == 2);
        CHECK(run_compare(small + " " + small + " --threshold x").status == 2);
        CHECK(run_compare(small + " " + small + " --position-tolerance -1").status == 2);
        CHECK(run_compare(small + " " + small + " --no-such-flag").status == 2);
        CHECK(run_compare(small).status == 2);
    }
    SUBCASE("unwritable heatmap leaves nothing behind") {
        const std::string heatmap = dir.file("missing-dir/mask.png");
        const Run run = run_compare(small + " " + small + " --heatmap " + quote(heatmap));
        CAPTURE(run.output);
        CHECK(run.status == 2);
        CHECK(contains(run.output, heatmap));
        CHECK_FALSE(std::filesystem::exists(heatmap));
    }
}

TEST_CASE("compare cli: --help documents every option and exits 0") {
    const Run run = run_compare("--help");
    CAPTURE(run.output);
    CHECK(run.status == 0);
    CHECK(contains(run.output, "--threshold"));
    CHECK(contains(run.output, "--position-tolerance"));
    CHECK(contains(run.output, "--heatmap"));
}
