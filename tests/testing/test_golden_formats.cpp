// check_golden for 16-bit and float images: goldens in their own format (16-bit PNG, PFM), the
// comparison in the image's own units, failure images without loss, another channel type refused.
#include "golden_test_support.hpp"

#include "baryviz/image/image_file.hpp"
#include "baryviz/image/pfm.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/testing/golden.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

using namespace baryviz;
using baryviz::testing::check_golden;
using baryviz::testing::check_golden_file;
using baryviz::testing::GoldenResult;
using baryviz::testing::GoldenStatus;
using test::contains;
using test::ScratchDir;

namespace {

// Every pixel different, alpha 1 unless `alpha` says otherwise.
ImageRGBA32F float_image(float alpha = 1.0f, int width = 16, int height = 12) {
    ImageRGBA32F image(width, height);
    for (int row = 0; row < height; ++row) {
        for (int x = 0; x < width; ++x) {
            float* p = image.at(x, row);
            p[0] = 0.01f * static_cast<float>(x) + 0.5f;
            p[1] = 0.003f * static_cast<float>(row);
            p[2] = 1.75f;  // beyond [0, 1]: kept
            p[3] = alpha;
        }
    }
    return image;
}

ImageRGBA16 levels_image(int width = 16, int height = 12) {
    ImageRGBA16 image(width, height);
    for (int row = 0; row < height; ++row) {
        for (int x = 0; x < width; ++x) {
            std::uint16_t* p = image.at(x, row);
            p[0] = static_cast<std::uint16_t>(4000 * x + 3);
            p[1] = static_cast<std::uint16_t>(5000 * row + 1);
            p[2] = 32769;
            p[3] = 65535;
        }
    }
    return image;
}

template <class Image>
bool same_pixels(const Image& a, const AnyImage& b) {
    const Image* other = std::get_if<Image>(&b);
    return other && a.width == other->width && a.height == other->height &&
           std::equal(a.pixels.begin(), a.pixels.end(), other->pixels.begin(), other->pixels.end(),
                      [](auto u, auto v) { return std::memcmp(&u, &v, sizeof u) == 0; });
}

}  // namespace

TEST_CASE("a float golden is a PFM: created in update mode, matched bit for bit, RGB when alpha is 1 and RGBA otherwise") {
    ScratchDir dir;
    testing::GoldenOptions update = dir.options();
    update.update = true;
    const GoldenResult created = check_golden("hdr", float_image(), update);
    CHECK(created.status == GoldenStatus::created);
    CHECK(created.golden_path == dir.golden_file("hdr.pfm"));
    PfmHeader header;
    const ImageRGBA32F read = read_pfm(dir.golden_file("hdr.pfm"), &header);
    CHECK(header.channels == PfmChannels::rgb);
    CHECK(same_pixels(float_image(), AnyImage(read)));
    const GoldenResult matched = check_golden("hdr", float_image(), dir.options());
    CHECK(matched.status == GoldenStatus::matched);
    CHECK(matched.format == ChannelFormat::float32);
    CHECK(matched.golden_file == "PFM (PF), 32-bit float RGB");

    CHECK(check_golden("translucent", float_image(0.25f), update).status == GoldenStatus::created);
    read_pfm(dir.golden_file("translucent.pfm"), &header);
    CHECK(header.channels == PfmChannels::rgba);
    CHECK(check_golden("translucent", float_image(0.25f), dir.options()).passed);
}

TEST_CASE("a float golden passes within an absolute, relative or ULP tolerance and fails outside with .pfm evidence") {
    ScratchDir dir;
    testing::GoldenOptions update = dir.options();
    update.update = true;
    REQUIRE(check_golden("hdr", float_image(), update).passed);

    ImageRGBA32F image = float_image();
    image.at(3, 2)[2] = std::nextafter(std::nextafter(1.75f, 2.0f), 2.0f);  // 2 ULP above 1.75
    testing::GoldenOptions o = dir.options();
    const GoldenResult exact = check_golden("hdr", image, o);
    CHECK(exact.status == GoldenStatus::differs);
    o.tolerance = {.ulp_threshold = 2};
    CHECK(check_golden("hdr", image, o).status == GoldenStatus::matched);
    o.tolerance = {.ulp_threshold = 1};
    CHECK(check_golden("hdr", image, o).status == GoldenStatus::differs);
    o.tolerance = {.threshold = 1e-6};
    CHECK(check_golden("hdr", image, o).status == GoldenStatus::matched);
    o.tolerance = {.relative_threshold = 1e-6};
    CHECK(check_golden("hdr", image, o).status == GoldenStatus::matched);
    o.tolerance = {.relative_threshold = 1e-8};

    const GoldenResult r = check_golden("hdr", image, o);
    CHECK_FALSE(r.passed);
    CHECK(r.status == GoldenStatus::differs);
    const std::string m = r.message();
    INFO(m);
    CHECK(contains(m, "golden 'hdr' differs from " + dir.golden_file("hdr.pfm")));
    CHECK(contains(m, "relative 1e-08"));
    CHECK(contains(m, "(3,2) 0.53,0.006,1.75,1 -> 0.53,0.006,1.7500002,1"));  // floats as they read back
    CHECK(ScratchDir::entries(dir.output()) == std::vector<std::string>{"hdr.actual.pfm", "hdr.diff.png", "hdr.expected.pfm"});
    CHECK(same_pixels(image, read_image(dir.output_file("hdr.actual.pfm"))));
    CHECK(same_pixels(float_image(), read_image(dir.output_file("hdr.expected.pfm"))));
    const AnyImage diff = read_image(dir.output_file("hdr.diff.png"));
    REQUIRE(std::holds_alternative<ImageRGBA8>(diff));
    CHECK(image_height(diff) > image.height);  // the legend below the picture

    // A pass removes the evidence of every format.
    o.tolerance = {.ulp_threshold = 2};
    CHECK(check_golden("hdr", image, o).passed);
    CHECK(ScratchDir::entries(dir.output()).empty());
}

TEST_CASE("a 16-bit golden is a 16-bit PNG: one level of 65535 fails at T=0 and passes at T=1") {
    ScratchDir dir;
    testing::GoldenOptions update = dir.options();
    update.update = true;
    REQUIRE(check_golden("deep", levels_image(), update).status == GoldenStatus::created);
    CHECK(read_png_header(dir.golden_file("deep.png")).bit_depth == 16);
    CHECK(check_golden("deep", levels_image(), dir.options()).status == GoldenStatus::matched);

    ImageRGBA16 image = levels_image();
    image.at(5, 5)[0] += 1;  // the same 8-bit value: only a 16-bit comparison sees it
    testing::GoldenOptions o = dir.options();
    const GoldenResult r = check_golden("deep", image, o);
    CHECK(r.status == GoldenStatus::differs);
    INFO(r.message());
    CHECK(contains(r.message(), "1 of 192 pixels differ by more than T=0 (max channel difference 1)"));
    CHECK(ScratchDir::entries(dir.output()) == std::vector<std::string>{"deep.actual.png", "deep.diff.png", "deep.expected.png"});
    CHECK(same_pixels(image, read_image(dir.output_file("deep.actual.png"))));  // 16 bits, nothing lost
    CHECK(same_pixels(levels_image(), read_image(dir.output_file("deep.expected.png"))));
    CHECK(read_png_header(dir.output_file("deep.diff.png")).bit_depth == 8);
    o.tolerance = {.threshold = 1};
    CHECK(check_golden("deep", image, o).status == GoldenStatus::matched);
    // The tolerance is checked for 16-bit images: 65535 levels, no float keys.
    o.tolerance = {.threshold = 300};
    CHECK(check_golden("deep", image, o).passed);
    o.tolerance = {.threshold = 70000};
    CHECK(check_golden("deep", image, o).status == GoldenStatus::error);
    o.tolerance = {.ulp_threshold = 1};
    const GoldenResult ulp = check_golden("deep", image, o);
    CHECK(ulp.status == GoldenStatus::error);
    CHECK(contains(ulp.message(), "could not be checked: the tolerance's "));
}

TEST_CASE("a golden of another channel type fails clearly, is never converted, and is replaced in update mode") {
    ScratchDir dir;
    std::filesystem::create_directories(dir.golden());
    ImageRGBA8 eight(16, 12);
    for (std::size_t i = 0; i < eight.pixels.size(); ++i) eight.pixels[i] = static_cast<std::uint8_t>(levels_image().pixels[i] >> 8);
    write_png(dir.golden_file("deep.png"), eight);
    const GoldenResult r = check_golden("deep", levels_image(), dir.options());
    CHECK_FALSE(r.passed);
    CHECK(r.status == GoldenStatus::format_differs);
    CHECK_FALSE(r.verdict);
    CHECK(r.golden_format == ChannelFormat::unorm8);
    const std::string m = r.message();
    INFO(m);
    CHECK(contains(m, "golden 'deep' has another channel type: " + dir.golden_file("deep.png") +
                          " is an 8-bit golden (PNG, 8-bit RGBA), the image is 16-bit, whose golden is a 16-bit PNG; "
                          "a golden is compared in the image's own type, never converted."));
    CHECK(ScratchDir::entries(dir.output()) == std::vector<std::string>{"deep.actual.png"});

    // And the other way round: a 16-bit golden for an 8-bit image.
    write_png16(dir.golden_file("eight.png"), levels_image());
    CHECK(check_golden("eight", eight, dir.options()).status == GoldenStatus::format_differs);

    testing::GoldenOptions update = dir.options();
    update.update = true;
    const GoldenResult updated = check_golden("deep", levels_image(), update);
    CHECK(updated.status == GoldenStatus::updated);
    CHECK(contains(updated.message(), "which was an 8-bit golden (PNG, 8-bit RGBA) (the image is 16-bit)"));
    CHECK(read_png_header(dir.golden_file("deep.png")).bit_depth == 16);

    // A path with the other format's extension can never match: rejected up front.
    const GoldenResult wrong_path = check_golden_file("deep", dir.golden_file("deep.pfm"), levels_image(), dir.options());
    CHECK(wrong_path.status == GoldenStatus::error);
    CHECK(contains(wrong_path.problem, "ends in .pfm, but the golden of a 16-bit image is a PNG (.png)"));
    CHECK(contains(check_golden_file("hdr", dir.golden_file("hdr.png"), float_image(), dir.options()).problem,
                   "ends in .png, but the golden of a float image is a PFM (.pfm)"));
    CHECK(contains(check_golden("x.pfm", float_image(), dir.options()).problem, "ends with \".pfm\""));
}
