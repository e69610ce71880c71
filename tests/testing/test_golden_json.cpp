// GoldenResult::json(): schema baryviz.golden/1 (golden.hpp), parsed back with nlohmann::json.
#include "golden_test_support.hpp"

#include "baryviz/image/png.hpp"
#include "baryviz/testing/golden.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

using namespace baryviz;
using baryviz::testing::check_golden;
using baryviz::testing::GoldenResult;
using test::ScratchDir;

TEST_CASE("GoldenResult::json of a failure: every field, and the comparison of compare_json") {
    ScratchDir dir;
    std::filesystem::create_directories(dir.golden());
    write_png(dir.golden_file("scene.png"), test::gradient());
    ImageRGBA8 wrong = test::gradient();
    wrong.at(5, 3)[0] = 0;  // was 40
    testing::GoldenOptions o = dir.options();
    o.tolerance = {.threshold = 2, .reason = "rounding"};
    const GoldenResult r = check_golden("scene", wrong, o);
    const nlohmann::json j = nlohmann::json::parse(r.json());
    CHECK(j["schema"] == "baryviz.golden/1");
    CHECK(j["name"] == "scene");
    CHECK(j["status"] == "differs");
    CHECK(j["passed"] == false);
    CHECK(j["update"] == false);
    CHECK(j["format"] == "8-bit");
    CHECK(j["golden_path"] == dir.golden_file("scene.png"));
    CHECK(j["golden_file"] == "PNG, 8-bit RGBA");
    CHECK(j["golden_format"] == "8-bit");
    CHECK(j["width"] == 32);
    CHECK(j["height"] == 24);
    CHECK(j["golden_width"] == 32);
    CHECK(j["golden_height"] == 24);
    CHECK(j["written"] == nlohmann::json::array({dir.output_file("scene.actual.png"), dir.output_file("scene.expected.png"),
                                                 dir.output_file("scene.diff.png")}));
    CHECK(j["problem"].is_null());
    CHECK(j["message"] == r.message());
    const nlohmann::json& c = j["comparison"];
    REQUIRE(c.is_object());
    CHECK(c["schema"] == "baryviz.compare/1");
    CHECK(c["compared_as"] == "8-bit");
    CHECK(c["a"]["path"] == dir.golden_file("scene.png"));
    CHECK(c["b"]["path"] == dir.output_file("scene.actual.png"));
    CHECK(c["differing_pixels"] == 1);
    CHECK(c["unexplained_pixels"] == 1);
    CHECK(c["within_tolerance"] == false);
    CHECK(c["tolerance"]["threshold"] == 2);
    CHECK(c["tolerance"]["reason"] == "rounding");
    CHECK(c["first_differing_pixels"][0]["x"] == 5);
    // The documented key order.
    std::vector<std::string> keys;
    const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(r.json(-1));
    for (auto it = ordered.begin(); it != ordered.end(); ++it) keys.push_back(it.key());
    CHECK(keys == std::vector<std::string>{"schema", "name", "status", "passed", "update", "format", "golden_path",
                                           "golden_file", "golden_format", "width", "height", "golden_width",
                                           "golden_height", "written", "problem", "message", "comparison"});
    CHECK(r.json(-1).find('\n') == std::string::npos);
}

TEST_CASE("GoldenResult::json without a comparison: missing, rejected, matched") {
    ScratchDir dir;
    const nlohmann::json missing = nlohmann::json::parse(check_golden("scene", test::gradient(), dir.options()).json());
    CHECK(missing["status"] == "missing");
    CHECK(missing["comparison"].is_null());
    CHECK(missing["golden_file"].is_null());
    CHECK(missing["golden_format"].is_null());
    CHECK(missing["golden_width"] == 0);
    CHECK(missing["written"].size() == 1);

    const nlohmann::json rejected = nlohmann::json::parse(check_golden("a/b", test::gradient(), dir.options()).json());
    CHECK(rejected["status"] == "error");
    CHECK(rejected["golden_path"] == "");
    CHECK(rejected["problem"].get<std::string>().find("the name contains '/'") != std::string::npos);

    testing::GoldenOptions update = dir.options();
    update.update = true;
    check_golden("scene", test::gradient(), update);
    const nlohmann::json matched = nlohmann::json::parse(check_golden("scene", test::gradient(), dir.options()).json());
    CHECK(matched["status"] == "matched");
    CHECK(matched["passed"] == true);
    CHECK(matched["comparison"]["bitwise_equal"] == true);
    CHECK(matched["written"].empty());
}
