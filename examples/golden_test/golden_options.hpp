#pragma once
// Where the goldens are and where a failure's images go: GOLDEN_DIR and GOLDEN_OUTPUT_DIR (one
// per test executable) come from CMakeLists.txt. `update` is on when the environment has
// BARYVIZ_UPDATE_GOLDEN=1.
#include <baryviz/testing/golden.hpp>

namespace golden_test {

inline baryviz::testing::GoldenOptions options() {
    baryviz::testing::GoldenOptions o;
    o.golden_dir = GOLDEN_DIR;
    o.output_dir = GOLDEN_OUTPUT_DIR;
    // The CPU reference is bit-reproducible, so its golden is compared bit for bit (the default
    // tolerance). An image from a GPU would get a measured one, for example
    //   o.tolerance = {.threshold = 2, .position_tolerance = 1, .outliers_per_100px = 0.5,
    //                  .reason = "8-bit rounding of the lighting; edges moved by a pixel"};
    return o;
}

}  // namespace golden_test
