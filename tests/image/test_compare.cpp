#include "baryviz/image/compare.hpp"
#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstring>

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
    for (int row = 0; row < r.error_mask.height; ++row) {
        for (int x = 0; x < r.error_mask.width; ++x) n += get(r.error_mask, x, row) == color ? 1 : 0;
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
    CHECK(r.max_abs_difference == std::array<int, 4>{0, 0, 0, 0});
    for (auto count : r.histogram) CHECK(count == 0);
    CHECK(r.error_mask.width == 6);
    CHECK(r.error_mask.height == 5);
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
    CHECK(r.max_abs_difference == std::array<int, 4>{12, 5, 0, 0});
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
    CHECK(p.a == Color{100, 100, 100, 255});
    CHECK(p.b == Color{112, 95, 100, 255});
    CHECK(p.max_difference == 12);
    CHECK_FALSE(p.explained_by_position);
    CHECK(r.unexplained_pixels == 1);
    CHECK_FALSE(r.within_tolerance());
    CHECK(get(r.error_mask, 3, 1) == baryviz::kMaskDifferent);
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
    CHECK(pass.max_abs_difference == std::array<int, 4>{3, 0, 0, 3});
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
    CHECK(get(strict.error_mask, 4, 0) == baryviz::kMaskDifferent);

    CompareOptions options;
    options.position_tolerance = 1;
    const CompareResult loose = baryviz::compare_images(a, b, options);
    CHECK(loose.differing_pixels == 6);
    CHECK(loose.unexplained_pixels == 0);
    CHECK(loose.explained_by_position() == 6);
    CHECK(loose.within_tolerance());
    CHECK(count_mask(loose, baryviz::kMaskPositionDeviation) == 6);
    CHECK(count_mask(loose, baryviz::kMaskEqual) == 42);
    for (int row = 0; row < 6; ++row) CHECK(get(loose.error_mask, 4, row) == baryviz::kMaskPositionDeviation);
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
    CHECK(get(extra.error_mask, 2, 2) == baryviz::kMaskDifferent);
    // B has the dot: A's black pixel matches B's neighbours, but B's white pixel has no match in A.
    const CompareResult missing = baryviz::compare_images(black, dot, options);
    CHECK(missing.unexplained_pixels == 1);
    CHECK(get(missing.error_mask, 2, 2) == baryviz::kMaskDifferent);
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

TEST_CASE("compare: histogram buckets") {
    CHECK(baryviz::difference_bucket(1) == 0);
    CHECK(baryviz::difference_bucket(2) == 1);
    CHECK(baryviz::difference_bucket(3) == 2);
    CHECK(baryviz::difference_bucket(4) == 2);
    CHECK(baryviz::difference_bucket(5) == 3);
    CHECK(baryviz::difference_bucket(8) == 3);
    CHECK(baryviz::difference_bucket(9) == 4);
    CHECK(baryviz::difference_bucket(16) == 4);
    CHECK(baryviz::difference_bucket(17) == 5);
    CHECK(baryviz::difference_bucket(64) == 6);
    CHECK(baryviz::difference_bucket(65) == 7);
    CHECK(baryviz::difference_bucket(128) == 7);
    CHECK(baryviz::difference_bucket(129) == 8);
    CHECK(baryviz::difference_bucket(255) == 8);
    for (std::size_t i = 0; i < baryviz::kDifferenceBuckets.size(); ++i) {
        CHECK(baryviz::difference_bucket(baryviz::kDifferenceBuckets[i].low) == static_cast<int>(i));
        CHECK(baryviz::difference_bucket(baryviz::kDifferenceBuckets[i].high) == static_cast<int>(i));
    }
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
