// Writing and removing the files of a golden check (golden_files.hpp).
#include "golden_files.hpp"

#include "baryviz/image/png.hpp"
#include "baryviz/testing/golden.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>

namespace baryviz::testing::detail {
namespace fs = std::filesystem;

FailureImagePaths failure_image_paths(const std::string& output_dir, std::string_view name) {
    const fs::path base = fs::path(output_dir) / std::string(name);
    return {base.string() + ".actual.png", base.string() + ".expected.png", base.string() + ".diff.png"};
}

std::string write_failure_images(GoldenResult& result, const std::string& output_dir, const ImageRGBA8& actual,
                                 const ImageRGBA8* expected, const ImageRGBA8* diff) {
    const FailureImagePaths paths = failure_image_paths(output_dir, result.name);
    std::string problem;
    try {
        fs::create_directories(output_dir);
        const std::pair<const std::string*, const ImageRGBA8*> images[] = {
            {&paths.actual, &actual}, {&paths.expected, expected}, {&paths.diff, diff}};
        for (const auto& [path, image] : images) {
            if (image == nullptr) continue;
            write_png(*path, *image);
            result.written.push_back(*path);
        }
    } catch (const std::exception& e) {  // InputError from write_png, filesystem_error
        problem = e.what();
    }
    remove_stale_failure_images(result, output_dir);
    return problem;
}

void remove_stale_failure_images(const GoldenResult& result, const std::string& output_dir) {
    const FailureImagePaths paths = failure_image_paths(output_dir, result.name);
    for (const std::string* path : {&paths.actual, &paths.expected, &paths.diff}) {
        if (std::find(result.written.begin(), result.written.end(), *path) != result.written.end()) continue;
        std::error_code ignored;
        fs::remove(*path, ignored);
    }
}

bool write_golden(GoldenResult& result, const std::string& golden_dir, const ImageRGBA8& image) {
    try {
        fs::create_directories(golden_dir);
        write_png(result.golden_path, image);
        result.written.push_back(result.golden_path);
        return true;
    } catch (const std::exception& e) {
        result.problem = std::string("could not write the golden: ") + e.what();
        return false;
    }
}

}  // namespace baryviz::testing::detail
