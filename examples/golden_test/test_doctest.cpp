// The golden check from doctest: include doctest first, then baryviz/testing/doctest.hpp.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

#include <baryviz/testing/doctest.hpp>

#include "golden_options.hpp"
#include "render.hpp"

TEST_CASE("the checkerboard scene renders its golden") {
    BARYVIZ_CHECK_GOLDEN("checkerboard", golden_test::render(), golden_test::options());
}
