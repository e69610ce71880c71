// The outlier-budget verdict (image/verdict.hpp): the allowance, and what counts against it.
#include "test_support.hpp"

#include "baryviz/image/verdict.hpp"
#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <limits>

using namespace baryviz;

namespace {
Tolerance per_100px(double rate) { return {.outliers_per_100px = rate}; }
}  // namespace

TEST_CASE("allowed_outliers: floor(R * (width + height) / 100) for the per-side part") {
    CHECK(allowed_outliers(per_100px(10.0), 256, 256) == 51);
    CHECK(allowed_outliers(per_100px(4.0), 256, 256) == 20);
    CHECK(allowed_outliers(per_100px(0.0), 4096, 4096) == 0);
    CHECK(allowed_outliers(per_100px(1.0), 50, 49) == 0);  // 0.99 rounds down
    CHECK(allowed_outliers(per_100px(1.0), 50, 50) == 1);
}

TEST_CASE("allowed_outliers: a fixed count, a share of the area and the per-side part add up") {
    CHECK(allowed_outliers({.max_outlier_pixels = 20}, 256, 256) == 20);
    CHECK(allowed_outliers({.max_outlier_percent = 0.1}, 256, 256) == 65);    // floor(65.536)
    CHECK(allowed_outliers({.max_outlier_percent = 100.0}, 256, 256) == 65536);
    CHECK(allowed_outliers({.max_outlier_pixels = 20, .max_outlier_percent = 0.1, .outliers_per_100px = 4.0}, 256,
                           256) == 20 + 65 + 20);
    // Saturates instead of wrapping.
    CHECK(allowed_outliers({.max_outlier_pixels = std::numeric_limits<std::uint64_t>::max(), .max_outlier_percent = 1.0},
                           256, 256) == std::numeric_limits<std::uint64_t>::max());
}

TEST_CASE("describe_thresholds and describe_budget name only what is set") {
    CHECK(describe_thresholds({.threshold = 2}) == "T=2");
    CHECK(describe_thresholds({.threshold = 0.001, .relative_threshold = 1e-5, .ulp_threshold = 4}) ==
          "T=0.001, relative 1e-05, 4 ULP");
    CHECK(describe_budget({}) == "none");
    CHECK(describe_budget({.outliers_per_100px = 2.0}) == "2 per 100 px of width + height");
    CHECK(describe_budget({.max_outlier_pixels = 20, .max_outlier_percent = 0.5}) == "20 pixels + 0.5% of the area");
}

TEST_CASE("judge: rounding within T is free, each pixel beyond it counts against the budget") {
    ImageRGBA8 reference(100, 100), image(100, 100);
    image.at(10, 10)[0] = 2;  // within T = 2
    for (int x = 0; x < 3; ++x) image.at(x, 50)[1] = 200;
    const Verdict two = judge(reference, image, {.threshold = 2, .outliers_per_100px = 1.5});  // allows 3
    CHECK(two.comparison.unexplained_pixels == 3);
    CHECK(two.allowed == 3);
    CHECK(two.within());
    image.at(3, 50)[1] = 200;
    CHECK_FALSE(judge(reference, image, {.threshold = 2, .outliers_per_100px = 1.5}).within());
    CHECK_FALSE(judge(reference, image, {}).within());
    CHECK(judge(reference, image, {.threshold = 2, .max_outlier_pixels = 4}).within());
    CHECK_FALSE(judge(reference, image, {.threshold = 2, .max_outlier_percent = 0.03}).within());  // 3 allowed
    CHECK(judge(reference, image, {.threshold = 2, .max_outlier_percent = 0.04}).within());        // 4 allowed
}

TEST_CASE("judge: the same model for 16-bit and float images") {
    ImageRGBA16 a16(10, 10), b16(10, 10);
    b16.at(1, 1)[0] = 3;
    b16.at(2, 2)[0] = 300;
    CHECK(judge(a16, b16, {.threshold = 3, .max_outlier_pixels = 1}).within());
    CHECK_FALSE(judge(a16, b16, {.threshold = 3}).within());
    ImageRGBA32F af(10, 10), bf(10, 10);
    bf.at(4, 4)[2] = 1e-6f;
    CHECK(judge(af, bf, {.threshold = 1e-5}).within());
    CHECK_FALSE(judge(af, bf, {.threshold = 1e-7}).within());
}

TEST_CASE("judge: a budget out of range is an InputError") {
    const ImageRGBA8 a(4, 4);
    CHECK_THROWS_AS(judge(a, a, {.max_outlier_percent = 101.0}), InputError);
    CHECK_THROWS_AS(judge(a, a, {.max_outlier_percent = -1.0}), InputError);
    CHECK_THROWS_AS(judge(a, a, {.outliers_per_100px = std::numeric_limits<double>::quiet_NaN()}), InputError);
    CHECK_THROWS_AS(judge(a, a, {.threshold = -1.0}), InputError);
}
