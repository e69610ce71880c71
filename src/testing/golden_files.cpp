// Writing and removing the files of a golden check (golden_files.hpp).
#include "golden_files.hpp"

#include "baryviz/image/pfm.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/testing/golden.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>

namespace baryviz::testing::detail {
namespace fs = std::filesystem;

FailureImagePaths failure_image_paths(const std::string& output_dir, std::string_view name, std::string_view extension) {
    const std::string base = (fs::path(output_dir) / std::string(name)).string();
    return {base + ".actual" + std::string(extension), base + ".expected" + std::string(extension), base + ".diff.png"};
}

void write_image_file(const std::string& path, const ImageRGBA8& image) { write_png(path, image); }
void write_image_file(const std::string& path, const ImageRGBA16& image) { write_png16(path, image); }
void write_image_file(const std::string& path, const ImageRGBA32F& image) {
    write_pfm(path, image, pfm_channels_for(image));
}

template <class Image>
std::string write_failure_images(GoldenResult& result, const std::string& output_dir, const Image& actual,
                                 const Image* expected, const ImageRGBA8* diff) {
    const FailureImagePaths paths = failure_image_paths(output_dir, result.name, golden_extension(format_of<Image>()));
    std::string problem;
    try {
        fs::create_directories(output_dir);
        write_image_file(paths.actual, actual);
        result.written.push_back(paths.actual);
        if (expected) {
            write_image_file(paths.expected, *expected);
            result.written.push_back(paths.expected);
        }
        if (diff) {
            write_png(paths.diff, *diff);
            result.written.push_back(paths.diff);
        }
    } catch (const std::exception& e) {  // InputError from the writers, filesystem_error
        problem = e.what();
    }
    remove_stale_failure_images(result, output_dir);
    return problem;
}

void remove_stale_failure_images(const GoldenResult& result, const std::string& output_dir) {
    for (std::string_view extension : {".png", ".pfm"}) {
        const FailureImagePaths paths = failure_image_paths(output_dir, result.name, extension);
        for (const std::string* path : {&paths.actual, &paths.expected, &paths.diff}) {
            if (std::find(result.written.begin(), result.written.end(), *path) != result.written.end()) continue;
            std::error_code ignored;
            fs::remove(*path, ignored);
        }
    }
}

template <class Image>
bool write_golden(GoldenResult& result, const std::string& golden_dir, const Image& image) {
    try {
        fs::create_directories(golden_dir);
        write_image_file(result.golden_path, image);
        result.written.push_back(result.golden_path);
        return true;
    } catch (const std::exception& e) {
        result.problem = std::string("could not write the golden: ") + e.what();
        return false;
    }
}

#define BARYVIZ_GOLDEN_FILES_FOR_(Image)                                                                        \
    template std::string write_failure_images<Image>(GoldenResult&, const std::string&, const Image&, const Image*, \
                                                     const ImageRGBA8*);                                        \
    template bool write_golden<Image>(GoldenResult&, const std::string&, const Image&);
BARYVIZ_GOLDEN_FILES_FOR_(ImageRGBA8)
BARYVIZ_GOLDEN_FILES_FOR_(ImageRGBA16)
BARYVIZ_GOLDEN_FILES_FOR_(ImageRGBA32F)
#undef BARYVIZ_GOLDEN_FILES_FOR_

}  // namespace baryviz::testing::detail
