#include "baryviz/image/compare.hpp"
#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>

using baryviz::CompareOptions;
using baryviz::CompareResult;
using baryviz::ImageRGBA8;

namespace {

using Color = std::array<std::uint8_t, 4>;

ImageRGBA8 filled(int width, int height, Color color) {
    ImageRGBA8 image(width, height);
    for (int row = 0; row < height; ++row) {
        for (int x = 0; x < width; ++x) std::memcpy(image.at(x, row), color.data(), 4);
    }
    return image;
}

void set(ImageRGBA8& image, int x, int row, Color color) { std::memcpy(image.at(x, row), color.data(), 4); }

Color get(const ImageRGBA8& image, int x, int row) {
    Color c;
    std::memcpy(c.data(), image.at(x, row), 4);
    return c;
}

// Black left of column `edge`, white from it on.
ImageRGBA8 edge_image(int width, int height, int edge) {
    ImageRGBA8 image = filled(width, height, {0, 0, 0, 255});
    for (int row = 0; row < height; ++row) {
        for (int x = edge; x < width; ++x) set(image, x, row, {255, 255, 255, 255});
    }
    return image;
}

int count_mask(const CompareResult& r, Color color) {
    int n = 0;
    const ImageRGBA8 mask = r.error_mask();
    for (int row = 0; row < mask.height; ++row) {
        for (int x = 0; x < mask.width; ++x) n += get(mask, x, row) == color ? 1 : 0;
    }
    return n;
}

}  // namespace

TEST_CASE("compare: identical images") {
    const ImageRGBA8 a = filled(6, 5, {10, 20, 30, 40});
    const CompareResult r = baryviz::compare_images(a, a);
    CHECK(r.bitwise_equal);
    CHECK(r.pixel_count == 30);
    CHECK(r.differing_pixels == 0);
    CHECK(r.unexplained_pixels == 0);
    CHECK(r.within_tolerance());
    CHECK(std::isinf(r.psnr_rgb_db));
    CHECK(r.psnr_rgb_db > 0);
    CHECK_FALSE(r.difference_box.has_value());
    CHECK(r.first_differing_pixels.empty());
    CHECK(r.max_abs_difference == std::array<double, 4>{0, 0, 0, 0});
    for (auto count : r.histogram) CHECK(count == 0);
    CHECK(r.error_mask().width == 6);
    CHECK(r.error_mask().height == 5);
    CHECK(count_mask(r, baryviz::kMaskEqual) == 30);
}

TEST_CASE("compare: a single changed pixel") {
    const ImageRGBA8 a = filled(5, 4, {100, 100, 100, 255});
    ImageRGBA8 b = a;
    set(b, 3, 1, {112, 95, 100, 255});  // R +12, G -5
    const CompareResult r = baryviz::compare_images(a, b);
    CHECK_FALSE(r.bitwise_equal);
    CHECK(r.differing_pixels == 1);
    CHECK(r.differing_share() == doctest::Approx(1.0 / 20.0));
    REQUIRE(r.difference_box.has_value());
    CHECK(r.difference_box->x_min == 3);
    CHECK(r.difference_box->x_max == 3);
    CHECK(r.difference_box->row_min == 1);
    CHECK(r.difference_box->row_max == 1);
    CHECK(r.max_abs_difference == std::array<double, 4>{12, 5, 0, 0});
    CHECK(r.mean_abs_difference[0] == doctest::Approx(12.0 / 20.0));
    CHECK(r.mean_abs_difference[1] == doctest::Approx(5.0 / 20.0));
    CHECK(r.mean_abs_difference[2] == 0.0);
    CHECK(r.mean_abs_difference[3] == 0.0);
    // One pixel with max difference 12: bucket 9..16, nothing else.
    for (std::size_t i = 0; i < r.histogram.size(); ++i) {
        CAPTURE(i);
        CHECK(r.histogram[i] == (i == 4 ? 1u : 0u));
    }
    // PSNR from its definition: MSE over 20 pixels x 3 channels.
    const double mse = (12.0 * 12.0 + 5.0 * 5.0) / 60.0;
    CHECK(r.psnr_rgb_db == doctest::Approx(20.0 * std::log10(255.0) - 10.0 * std::log10(mse)).epsilon(1e-12));
    CHECK(r.psnr_rgb_db == doctest::Approx(43.6334).epsilon(1e-5));
    REQUIRE(r.first_differing_pixels.size() == 1);
    const auto& p = r.first_differing_pixels[0];
    CHECK(p.x == 3);
    CHECK(p.row == 1);
    CHECK(p.a == std::array<double, 4>{100, 100, 100, 255});
    CHECK(p.b == std::array<double, 4>{112, 95, 100, 255});
    CHECK(p.max_difference == 12);
    CHECK_FALSE(p.explained_by_position);
    CHECK(r.unexplained_pixels == 1);
    CHECK_FALSE(r.within_tolerance());
    CHECK(get(r.error_mask(), 3, 1) == baryviz::kMaskDifferent);
    CHECK(count_mask(r, baryviz::kMaskEqual) == 19);
}

TEST_CASE("compare: a difference of exactly the threshold passes, one more fails") {
    const ImageRGBA8 a = filled(3, 3, {50, 50, 50, 200});
    ImageRGBA8 b = a;
    set(b, 0, 2, {50, 50, 50, 203});  // alpha only, +3
    set(b, 2, 0, {47, 50, 50, 200});  // red only, -3

    CompareOptions options;
    options.threshold = 3;
    const CompareResult pass = baryviz::compare_images(a, b, options);
    CHECK_FALSE(pass.bitwise_equal);
    CHECK(pass.differing_pixels == 0);
    CHECK(pass.within_tolerance());
    CHECK(count_mask(pass, baryviz::kMaskEqual) == 9);
    CHECK(pass.max_abs_difference == std::array<double, 4>{3, 0, 0, 3});
    CHECK(pass.histogram[2] == 2);  // bucket 3..4 counts regardless of the threshold

    options.threshold = 2;
    const CompareResult fail = baryviz::compare_images(a, b, options);
    CHECK(fail.differing_pixels == 2);
    CHECK(fail.unexplained_pixels == 2);
    CHECK_FALSE(fail.within_tolerance());
    REQUIRE(fail.difference_box.has_value());
    CHECK(fail.difference_box->x_min == 0);
    CHECK(fail.difference_box->x_max == 2);
    CHECK(fail.difference_box->row_min == 0);
    CHECK(fail.difference_box->row_max == 2);
    // Reading order: row 0 first.
    REQUIRE(fail.first_differing_pixels.size() == 2);
    CHECK(fail.first_differing_pixels[0].row == 0);
    CHECK(fail.first_differing_pixels[0].x == 2);
    CHECK(fail.first_differing_pixels[1].row == 2);
    CHECK(fail.first_differing_pixels[1].x == 0);
}

TEST_CASE("compare: an edge moved by one pixel is explained by P=1, not by P=0") {
    const ImageRGBA8 a = edge_image(8, 6, 4);
    const ImageRGBA8 b = edge_image(8, 6, 5);

    const CompareResult strict = baryviz::compare_images(a, b);
    CHECK(strict.differing_pixels == 6);
    CHECK(strict.unexplained_pixels == 6);
    CHECK_FALSE(strict.within_tolerance());
    CHECK(count_mask(strict, baryviz::kMaskDifferent) == 6);
    CHECK(get(strict.error_mask(), 4, 0) == baryviz::kMaskDifferent);

    CompareOptions options;
    options.position_tolerance = 1;
    const CompareResult loose = baryviz::compare_images(a, b, options);
    CHECK(loose.differing_pixels == 6);
    CHECK(loose.unexplained_pixels == 0);
    CHECK(loose.explained_by_position() == 6);
    CHECK(loose.within_tolerance());
    CHECK(count_mask(loose, baryviz::kMaskPositionDeviation) == 6);
    CHECK(count_mask(loose, baryviz::kMaskEqual) == 42);
    for (int row = 0; row < 6; ++row) CHECK(get(loose.error_mask(), 4, row) == baryviz::kMaskPositionDeviation);
    REQUIRE_FALSE(loose.first_differing_pixels.empty());
    CHECK(loose.first_differing_pixels[0].explained_by_position);

    // Moved by two pixels: P=1 is not enough, P=2 is.
    const ImageRGBA8 c = edge_image(8, 6, 6);
    CHECK(baryviz::compare_images(a, c, options).unexplained_pixels == 12);
    options.position_tolerance = 2;
    CHECK(baryviz::compare_images(a, c, options).unexplained_pixels == 0);
}

TEST_CASE("compare: a missing or extra feature is never explained by position (both directions)") {
    const ImageRGBA8 black = filled(5, 5, {0, 0, 0, 255});
    ImageRGBA8 dot = black;
    set(dot, 2, 2, {255, 255, 255, 255});
    CompareOptions options;
    options.position_tolerance = 2;
    // A has the dot: A's white pixel has no match in B.
    const CompareResult extra = baryviz::compare_images(dot, black, options);
    CHECK(extra.unexplained_pixels == 1);
    CHECK(get(extra.error_mask(), 2, 2) == baryviz::kMaskDifferent);
    // B has the dot: A's black pixel matches B's neighbours, but B's white pixel has no match in A.
    const CompareResult missing = baryviz::compare_images(black, dot, options);
    CHECK(missing.unexplained_pixels == 1);
    CHECK(get(missing.error_mask(), 2, 2) == baryviz::kMaskDifferent);
}

TEST_CASE("compare: the window is clipped at the image border") {
    ImageRGBA8 a = filled(1, 1, {0, 0, 0, 255});
    ImageRGBA8 b = filled(1, 1, {9, 0, 0, 255});
    CompareOptions options;
    options.position_tolerance = 3;
    CHECK(baryviz::compare_images(a, b, options).unexplained_pixels == 1);

    // An edge at the right border moved by one: explained, with the window sticking out.
    const ImageRGBA8 c = edge_image(4, 3, 3);
    const ImageRGBA8 d = edge_image(4, 3, 4);  // all black
    options.position_tolerance = 1;
    const CompareResult r = baryviz::compare_images(c, d, options);
    CHECK(r.differing_pixels == 3);
    CHECK(r.unexplained_pixels == 3);  // c's white column has no white in d at all
    const CompareResult r2 = baryviz::compare_images(edge_image(4, 3, 2), c, options);
    CHECK(r2.differing_pixels == 3);
    CHECK(r2.unexplained_pixels == 0);
}

TEST_CASE("compare: the list of differing pixels is capped") {
    const ImageRGBA8 a = filled(10, 10, {0, 0, 0, 0});
    const ImageRGBA8 b = filled(10, 10, {1, 1, 1, 1});
    const CompareResult r = baryviz::compare_images(a, b);
    CHECK(r.differing_pixels == 100);
    CHECK(r.first_differing_pixels.size() == 10);
    CHECK(r.first_differing_pixels[9].x == 9);
    CHECK(r.first_differing_pixels[9].row == 0);
    CHECK(r.histogram[0] == 100);
    CompareOptions options;
    options.max_listed_pixels = 3;
    CHECK(baryviz::compare_images(a, b, options).first_differing_pixels.size() == 3);
}

TEST_CASE("compare: histogram buckets are powers of two of the levels up to 255") {
    // One pixel per difference 1..255 in the red channel.
    ImageRGBA8 a(255, 1), b(255, 1);
    for (int d = 1; d <= 255; ++d) set(b, d - 1, 0, {static_cast<std::uint8_t>(d), 0, 0, 0});
    const CompareResult r = baryviz::compare_images(a, b);
    REQUIRE(r.map.buckets.size() == 9);
    REQUIRE(r.histogram.size() == 9);
    CHECK(r.map.unit == "levels of 255");
    const std::array<std::uint64_t, 9> expected = {1, 1, 2, 4, 8, 16, 32, 64, 127};
    for (std::size_t i = 0; i < expected.size(); ++i) CHECK(r.histogram[i] == expected[i]);
    CHECK(r.map.buckets[2].low == 2);
    CHECK(r.map.buckets[2].high == 4);
    CHECK(r.map.buckets.back().high == 255);
    CHECK(r.map.magnitude(0, 0) == 1);     // difference 1: bucket 0
    CHECK(r.map.magnitude(3, 0) == 3);     // difference 4: bucket 2, (2,4]
    CHECK(r.map.magnitude(4, 0) == 4);     // difference 5: bucket 3, (4,8]
    CHECK(r.map.magnitude(254, 0) == 9);   // difference 255: the last bucket
}

TEST_CASE("compare: sizes that differ and bad options throw InputError") {
    const ImageRGBA8 a = filled(4, 4, {0, 0, 0, 255});
    const ImageRGBA8 b = filled(4, 5, {0, 0, 0, 255});
    CHECK_THROWS_WITH_AS(baryviz::compare_images(a, b), doctest::Contains("4x4 vs 4x5"), baryviz::InputError);
    CompareOptions options;
    options.threshold = 256;
    CHECK_THROWS_AS(baryviz::compare_images(a, a, options), baryviz::InputError);
    options.threshold = 0;
    options.position_tolerance = -1;
    CHECK_THROWS_AS(baryviz::compare_images(a, a, options), baryviz::InputError);
}

TEST_CASE("compare: the difference map classifies every pixel like the error mask") {
    ImageRGBA8 a = edge_image(8, 4, 4);
    ImageRGBA8 b = edge_image(8, 4, 5);  // edge moved: explained by P = 1
    set(b, 0, 0, {2, 0, 0, 255});         // within T = 2
    set(b, 1, 3, {200, 0, 0, 255});       // unexplained
    CompareOptions options;
    options.threshold = 2;
    options.position_tolerance = 1;
    const CompareResult r = baryviz::compare_images(a, b, options);
    CHECK(r.map.pixel_class(0, 0) == baryviz::PixelClass::within_threshold);
    CHECK(r.map.pixel_class(2, 0) == baryviz::PixelClass::equal);
    CHECK(r.map.pixel_class(4, 1) == baryviz::PixelClass::explained_by_position);
    CHECK(r.map.pixel_class(1, 3) == baryviz::PixelClass::unexplained);
    CHECK(r.unexplained_pixels == 1);
    CHECK(r.differing_pixels == 5);  // column 4 of 4 rows, and (1, 3)
}

TEST_CASE("compare: 16-bit images are compared at 16 bits") {
    baryviz::ImageRGBA16 a(2, 1), b(2, 1);
    a.at(0, 0)[0] = 0x1234;
    b.at(0, 0)[0] = 0x1235;  // the same high byte: identical if reduced to 8 bits
    a.at(1, 0)[3] = 1000;
    b.at(1, 0)[3] = 1300;
    const CompareResult r = baryviz::compare_images(a, b);
    CHECK(r.format == baryviz::ChannelFormat::unorm16);
    CHECK_FALSE(r.bitwise_equal);
    CHECK(r.differing_pixels == 2);
    CHECK(r.max_abs_difference[0] == 1);
    CHECK(r.max_abs_difference[3] == 300);
    CHECK(r.map.buckets.size() == 17);  // (0,1] ... (32768,65535]
    CHECK(r.map.buckets.back().high == 65535);
    CHECK(r.histogram[0] == 1);
    CHECK(r.histogram[9] == 1);  // 300 in (256,512]
    CHECK(r.first_differing_pixels[0].a[0] == 0x1234);
    CompareOptions options;
    options.threshold = 300;
    CHECK(baryviz::compare_images(a, b, options).within_tolerance());
    options.threshold = 65536;
    CHECK_THROWS_AS(baryviz::compare_images(a, b, options), baryviz::InputError);
    options.threshold = 0;
    options.relative_threshold = 0.1;  // float images only
    CHECK_THROWS_WITH_AS(baryviz::compare_images(a, b, options), doctest::Contains("float images only"),
                         baryviz::InputError);
}

TEST_CASE("compare: float images, absolute, relative and ULP thresholds") {
    baryviz::ImageRGBA32F a(4, 1), b(4, 1);
    a.at(0, 0)[0] = 1.0f;
    b.at(0, 0)[0] = std::nextafter(std::nextafter(1.0f, 2.0f), 2.0f);  // 2 ULP above
    a.at(1, 0)[1] = 1000.0f;
    b.at(1, 0)[1] = 1000.5f;  // relative 0.0004998
    a.at(2, 0)[2] = 0.0f;
    b.at(2, 0)[2] = -0.0f;    // equal as values, not bit for bit
    a.at(3, 0)[0] = 0.25f;
    b.at(3, 0)[0] = 0.2500001f;
    const CompareResult exact = baryviz::compare_images(a, b);
    CHECK(exact.format == baryviz::ChannelFormat::float32);
    CHECK_FALSE(exact.bitwise_equal);
    CHECK(exact.differing_pixels == 3);
    CHECK(exact.map.pixel_class(2, 0) == baryviz::PixelClass::equal);
    CHECK(exact.max_ulp_difference[0] == 3);  // 0.2500001f is 3 ULP above 0.25 (1.0 + 2 ULP is the other)
    CHECK(exact.max_abs_difference[1] == doctest::Approx(0.5));
    CHECK(exact.max_relative_difference[1] == doctest::Approx(0.5 / 1000.5));
    CHECK(exact.map.unit == "absolute");

    CompareOptions ulp;
    ulp.ulp_threshold = 4;  // 2 ULP at 1, and 0.2500001f is 3 ULP above 0.25
    CHECK(baryviz::compare_images(a, b, ulp).differing_pixels == 1);  // only the relative one is left
    CompareOptions relative;
    relative.relative_threshold = 1e-3;  // also covers 2 ULP at 1 and 0.25 + 1e-7
    CHECK(baryviz::compare_images(a, b, relative).within_tolerance());
    CompareOptions absolute;
    absolute.threshold = 0.5;
    CHECK(baryviz::compare_images(a, b, absolute).within_tolerance());
    absolute.threshold = 0.25;
    const CompareResult r = baryviz::compare_images(a, b, absolute);
    CHECK(r.differing_pixels == 1);
    CHECK(r.first_differing_pixels[0].x == 1);
    // 0.5 falls in the decade (0.1, 1]; 2 ULP at 1 (2.4e-7) in (1e-7, 1e-6].
    CHECK(r.map.magnitude(1, 0) == 8);
    CHECK(r.map.magnitude(0, 0) == 2);
}

TEST_CASE("compare: float NaN equals NaN, and differs from any number by infinity") {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    baryviz::ImageRGBA32F a(3, 1), b(3, 1);
    a.at(0, 0)[0] = nan;
    b.at(0, 0)[0] = nan;
    a.at(1, 0)[0] = nan;
    b.at(1, 0)[0] = 0.5f;
    a.at(2, 0)[0] = std::numeric_limits<float>::infinity();
    b.at(2, 0)[0] = std::numeric_limits<float>::infinity();
    CompareOptions generous;
    generous.threshold = 1e30;
    generous.ulp_threshold = 0xffffffffu;
    const CompareResult r = baryviz::compare_images(a, b, generous);
    CHECK(r.differing_pixels == 1);
    CHECK(r.first_differing_pixels[0].x == 1);
    CHECK(std::isinf(r.max_abs_difference[0]));
    CHECK(r.psnr_rgb_db == 0.0);
    CHECK(r.map.magnitude(1, 0) == static_cast<int>(r.map.buckets.size()));
    CHECK(r.map.pixel_class(0, 0) == baryviz::PixelClass::equal);
    CHECK(r.map.pixel_class(2, 0) == baryviz::PixelClass::equal);
    CompareOptions nan_threshold;
    nan_threshold.threshold = nan;
    CHECK_THROWS_AS(baryviz::compare_images(a, b, nan_threshold), baryviz::InputError);
}
