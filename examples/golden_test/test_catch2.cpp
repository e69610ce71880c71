// The golden check from Catch2: include Catch2 first, then baryviz/testing/catch2.hpp.
#ifdef GOLDEN_TEST_CATCH2_V3
#include <catch2/catch_test_macros.hpp>  // main() comes from Catch2::Catch2WithMain
#else
#define CATCH_CONFIG_MAIN  // Catch2 v2 (Debian's catch2): this file has main()
#include <catch2/catch.hpp>
#endif

#include <baryviz/testing/catch2.hpp>

#include "golden_options.hpp"
#include "render.hpp"

TEST_CASE("the checkerboard scene renders its golden") {
    BARYVIZ_CHECK_GOLDEN("checkerboard", golden_test::render(), golden_test::options());
}
