// The golden check from GoogleTest: include gtest first, then baryviz/testing/gtest.hpp.
#include <gtest/gtest.h>

#include <baryviz/testing/gtest.hpp>

#include "golden_options.hpp"
#include "render.hpp"

TEST(Checkerboard, RendersItsGolden) {
    BARYVIZ_EXPECT_GOLDEN("checkerboard", golden_test::render(), golden_test::options());
}
