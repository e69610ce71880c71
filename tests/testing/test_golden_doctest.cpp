// The one-line doctest form (testing/doctest.hpp): a pass is silent, a failure fails the test
// case with the result's message.
#include <doctest/doctest.h>

#include "baryviz/testing/doctest.hpp"

#include "golden_test_support.hpp"

#include "baryviz/image/png.hpp"

#include <filesystem>

using namespace baryviz;
using test::ScratchDir;

namespace {

// A scratch directory with the golden "scene" = gradient().
struct WithGolden {
    ScratchDir dir;
    WithGolden() {
        std::filesystem::create_directories(dir.golden());
        write_png(dir.golden_file("scene.png"), test::gradient());
    }
};

ImageRGBA8 wrong() {
    ImageRGBA8 image = test::gradient();
    image.at(4, 4)[0] = 1;
    return image;
}

}  // namespace

TEST_CASE("BARYVIZ_CHECK_GOLDEN passes for the golden's pixels") {
    WithGolden g;
    BARYVIZ_CHECK_GOLDEN("scene", test::gradient(), g.dir.options());
    BARYVIZ_REQUIRE_GOLDEN("scene", test::gradient(), g.dir.options());
}

TEST_CASE("BARYVIZ_CHECK_GOLDEN fails for other pixels and goes on" * doctest::should_fail()) {
    WithGolden g;
    bool went_on = false;
    BARYVIZ_CHECK_GOLDEN("scene", wrong(), g.dir.options());
    went_on = true;
    CHECK(went_on);
    CHECK(ScratchDir::entries(g.dir.output()).size() == 3);
}

TEST_CASE("BARYVIZ_REQUIRE_GOLDEN fails for other pixels" * doctest::should_fail()) {
    WithGolden g;
    BARYVIZ_REQUIRE_GOLDEN("scene", wrong(), g.dir.options());
}

TEST_CASE("BARYVIZ_CHECK_GOLDEN in update mode creates the golden and passes") {
    ScratchDir dir;
    testing::GoldenOptions update = dir.options();
    update.update = true;
    BARYVIZ_CHECK_GOLDEN("scene", test::gradient(), update);
    CHECK(std::filesystem::exists(dir.golden_file("scene.png")));
}
