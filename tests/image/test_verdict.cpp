// The outlier-budget verdict (image/verdict.hpp): the allowance, and what counts against it.
#include "test_support.hpp"

#include "baryviz/image/verdict.hpp"

#include <doctest/doctest.h>

using namespace baryviz;

TEST_CASE("allowed_outliers is floor(R * (width + height) / 100)") {
    CHECK(allowed_outliers({2, 0, 10.0, ""}, 256, 256) == 51);
    CHECK(allowed_outliers({2, 0, 4.0, ""}, 256, 256) == 20);
    CHECK(allowed_outliers({0, 0, 0.0, ""}, 4096, 4096) == 0);
    CHECK(allowed_outliers({0, 0, 1.0, ""}, 50, 49) == 0);  // 0.99 rounds down
    CHECK(allowed_outliers({0, 0, 1.0, ""}, 50, 50) == 1);
}

TEST_CASE("judge: rounding within T is free, each pixel beyond it counts against the budget") {
    ImageRGBA8 reference(100, 100), image(100, 100);
    image.at(10, 10)[0] = 2;  // within T = 2
    for (int x = 0; x < 3; ++x) image.at(x, 50)[1] = 200;
    const Verdict two = judge(reference, image, {2, 0, 1.5, ""});  // allows 3
    CHECK(two.comparison.unexplained_pixels == 3);
    CHECK(two.allowed == 3);
    CHECK(two.within());
    image.at(3, 50)[1] = 200;
    CHECK_FALSE(judge(reference, image, {2, 0, 1.5, ""}).within());
    CHECK_FALSE(judge(reference, image, {0, 0, 0.0, ""}).within());
}
