#pragma once
// The files of one golden check: the images of a failure in output_dir, written atomically, and
// the removal of those a check did not write (so that none is left over from an earlier run).
#include "baryviz/image/image.hpp"

#include <string>
#include <string_view>

namespace baryviz::testing {
struct GoldenResult;
}

namespace baryviz::testing::detail {

// <output_dir>/<name>.actual.png, .expected.png, .diff.png
struct FailureImagePaths {
    std::string actual, expected, diff;
};
FailureImagePaths failure_image_paths(const std::string& output_dir, std::string_view name);

// Writes the images given (expected and diff may be null) into output_dir, creating it, and
// appends each path to result.written. A file that cannot be written stops there: the returned
// text says why (empty when all were written). The others of the three are removed either way.
std::string write_failure_images(GoldenResult& result, const std::string& output_dir, const ImageRGBA8& actual,
                          const ImageRGBA8* expected, const ImageRGBA8* diff);

// Removes whichever of the three are not in result.written (errors ignored: nothing to report).
void remove_stale_failure_images(const GoldenResult& result, const std::string& output_dir);

// Writes `image` as the golden (result.golden_path), creating golden_dir, and appends the path to
// result.written; returns false, with the reason in result.problem, when it cannot.
bool write_golden(GoldenResult& result, const std::string& golden_dir, const ImageRGBA8& image);

}  // namespace baryviz::testing::detail
