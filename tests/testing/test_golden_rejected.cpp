// check_golden refuses names that could leave golden_dir, and options or images it cannot use:
// a failed result with a message (never an exception), and nothing read, written or created.
#include "golden_test_support.hpp"

#include "baryviz/testing/golden.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <limits>

using namespace baryviz;
using baryviz::testing::check_golden;
using baryviz::testing::GoldenResult;
using baryviz::testing::GoldenStatus;
using test::contains;
using test::ScratchDir;

TEST_CASE("plain names are accepted") {
    ScratchDir dir;
    testing::GoldenOptions update = dir.options();
    update.update = true;
    for (const char* name : {"scene", "lit-sphere_2", "mode.phong+wire", "A0", "a.b.c"}) {
        CAPTURE(name);
        CHECK(check_golden(name, test::gradient(), update).status == GoldenStatus::created);
    }
    CHECK(check_golden(std::string(200, 'n'), test::gradient(), update).passed);
}

TEST_CASE("a name that could leave golden_dir, or is no portable file name, is rejected") {
    ScratchDir dir;
    testing::GoldenOptions update = dir.options();
    update.update = true;  // not even update mode writes anything
    const std::string names[] = {"",      "..",     ".",      "../scene", "a/../../b", "sub/scene", "/etc/passwd",
                                 "a\\b", "..\\x", ".hidden", "a..b",     "scene.png", "scene.PNG", "a b",
                                 "c:x",   "x\n",    "é",      std::string(201, 'n'), std::string("a\0b", 3)};
    for (const std::string& name : names) {
        CAPTURE(name);
        const GoldenResult r = check_golden(name, test::gradient(), update);
        CHECK_FALSE(r.passed);
        CHECK(r.status == GoldenStatus::error);
        CHECK(r.golden_path.empty());
        CHECK(r.written.empty());
        CHECK(contains(r.message(), "could not be checked: the name "));
    }
    CHECK_FALSE(std::filesystem::exists(dir.golden()));
    CHECK_FALSE(std::filesystem::exists(dir.output()));
    CHECK(contains(check_golden("a/b", test::gradient(), update).message(), "the name contains '/'"));
    CHECK(contains(check_golden("..", test::gradient(), update).message(), "the name starts with '.'"));
    CHECK(contains(check_golden("x.png", test::gradient(), update).message(), "give the name without it"));
}

TEST_CASE("options and images that cannot be used are rejected with a message") {
    ScratchDir dir;
    auto problem = [](const ImageRGBA8& image, const testing::GoldenOptions& options) {
        const GoldenResult r = check_golden("scene", image, options);
        CHECK_FALSE(r.passed);
        CHECK(r.status == GoldenStatus::error);
        CHECK(r.written.empty());
        return r.message();
    };
    testing::GoldenOptions o = dir.options();
    o.golden_dir.clear();
    CHECK(contains(problem(test::gradient(), o), "GoldenOptions::golden_dir is empty"));
    o = dir.options();
    o.output_dir.clear();
    CHECK(contains(problem(test::gradient(), o), "GoldenOptions::output_dir is empty"));
    o = dir.options();
    o.output_dir = o.golden_dir + "/./";
    CHECK(contains(problem(test::gradient(), o), "output_dir is golden_dir"));
    o = dir.options();
    o.tolerance.threshold = 256;
    CHECK(contains(problem(test::gradient(), o), "threshold 256 is not in 0..255"));
    o = dir.options();
    o.tolerance.position_tolerance = -1;
    CHECK(contains(problem(test::gradient(), o), "position tolerance -1 is not in 0..64"));
    o = dir.options();
    o.tolerance.outliers_per_100px = std::numeric_limits<double>::quiet_NaN();
    CHECK(contains(problem(test::gradient(), o), "outliers per 100 px nan is not a finite number"));

    CHECK(contains(problem(ImageRGBA8{}, dir.options()), "the image's size 0x0 is empty or too large"));
    ImageRGBA8 short_buffer = test::gradient();
    short_buffer.pixels.resize(10);
    CHECK(contains(problem(short_buffer, dir.options()), "pixel buffer"));
    CHECK_FALSE(std::filesystem::exists(dir.golden()));
    CHECK_FALSE(std::filesystem::exists(dir.output()));
}
