// check_golden_file: check_golden with the golden's path given (a manifest's `file`).
#include "baryviz/image/png.hpp"
#include "baryviz/testing/golden.hpp"

#include "testing/golden_test_support.hpp"

#include <doctest/doctest.h>

#include <filesystem>

namespace test = baryviz::test;
using baryviz::testing::GoldenStatus;

TEST_CASE("check_golden_file: the golden where the path says, the failure images under the name") {
    test::ScratchDir dir;
    const std::string path = dir.golden_file("sub/picture.png");
    std::filesystem::create_directories(dir.golden() + "/sub");
    baryviz::ImageRGBA8 image = test::gradient();
    baryviz::write_png(path, image);
    baryviz::testing::GoldenOptions options = dir.options();
    options.golden_dir.clear();  // not used
    CHECK(baryviz::testing::check_golden_file("case", path, image, options).status == GoldenStatus::matched);

    image.at(3, 2)[0] ^= 0x40;
    const baryviz::testing::GoldenResult r = baryviz::testing::check_golden_file("case", path, image, options);
    CHECK(r.status == GoldenStatus::differs);
    CHECK(r.golden_path == path);
    CHECK(test::ScratchDir::entries(dir.output()) ==
          std::vector<std::string>{"case.actual.png", "case.diff.png", "case.expected.png"});

    options.output_dir = dir.golden() + "/sub";
    const baryviz::testing::GoldenResult same = baryviz::testing::check_golden_file("case", path, image, options);
    CHECK(same.status == GoldenStatus::error);
    CHECK(test::contains(same.problem, "output_dir is the golden's directory"));
    CHECK(baryviz::testing::check_golden_file("case", "", image, options).status == GoldenStatus::error);
}
