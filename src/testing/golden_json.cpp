// GoldenResult::json(): schema "baryviz.golden/1" (documented in golden.hpp).
#include "baryviz/testing/golden.hpp"

#include "baryviz/image/report_json.hpp"

#include <nlohmann/json.hpp>

namespace baryviz::testing {

std::string GoldenResult::json(int indent) const {
    using Json = nlohmann::ordered_json;  // keys in the documented order
    Json j;
    j["schema"] = kGoldenJsonSchema;
    j["name"] = name;
    j["status"] = std::string(status_name(status));
    j["passed"] = passed;
    j["update"] = update;
    j["format"] = std::string(channel_format_name(format));
    j["golden_path"] = golden_path;
    j["golden_file"] = golden_file.empty() ? Json(nullptr) : Json(golden_file);
    j["golden_format"] = golden_format ? Json(std::string(channel_format_name(*golden_format))) : Json(nullptr);
    j["width"] = width;
    j["height"] = height;
    j["golden_width"] = golden_width;
    j["golden_height"] = golden_height;
    j["written"] = written;
    j["problem"] = problem.empty() ? Json(nullptr) : Json(problem);
    j["message"] = message();
    if (verdict) {
        CompareJsonInputs inputs;
        inputs.a = {golden_path, golden_file};
        // The actual image's path, where a failure wrote it.
        for (const std::string& path : written) {
            if (path.find(".actual.") != std::string::npos) inputs.b.path = path;
        }
        j["comparison"] = Json::parse(compare_json(*verdict, tolerance, inputs, -1));
    } else {
        j["comparison"] = nullptr;
    }
    return j.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace baryviz::testing
