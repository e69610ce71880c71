// The golden_test example (examples/golden_test), built inside the library's own tree: its scene
// still renders the golden committed in examples/golden_test/golden/, which the consumer build
// of CI (scripts/check-consumers) checks again from doctest, GoogleTest and Catch2.
#include "golden_test/render.hpp"

#include "baryviz/testing/golden.hpp"

#include <doctest/doctest.h>

TEST_CASE("the golden_test example renders its committed golden") {
    baryviz::testing::GoldenOptions options;
    options.golden_dir = BARYVIZ_SOURCE_DIR "/examples/golden_test/golden";
    options.output_dir = "golden_test-out";  // in the tests' build directory
    options.update = false;  // the golden changes only through the example's own tests
    const baryviz::testing::GoldenResult result =
        baryviz::testing::check_golden("checkerboard", golden_test::render(), options);
    INFO(result.message());
    INFO("an intended change of the pipeline's pixels rewrites examples/golden_test/golden/ with "
         "BARYVIZ_UPDATE_GOLDEN=1 (examples/README.md) and says why in its commit message");
    CHECK(result.passed);
}
