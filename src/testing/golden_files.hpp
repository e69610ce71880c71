#pragma once
// The files of one golden check: the images of a failure in output_dir, written atomically, and
// the removal of those a check did not write (so that none is left over from an earlier run).
// Each image is written in its own format: an 8-bit or a 16-bit PNG, or a PFM (golden.hpp).
#include "baryviz/image/compare.hpp"
#include "baryviz/image/image.hpp"

#include <string>
#include <string_view>
#include <type_traits>

namespace baryviz::testing {
struct GoldenResult;
}

namespace baryviz::testing::detail {

// The channel format of an image type.
template <class Image>
constexpr ChannelFormat format_of() {
    using Channel = typename Image::channel_type;
    if constexpr (std::is_same_v<Channel, float>) return ChannelFormat::float32;
    else if constexpr (std::is_same_v<Channel, std::uint16_t>) return ChannelFormat::unorm16;
    else return ChannelFormat::unorm8;
}

// <output_dir>/<name>.actual<ext>, .expected<ext>, .diff.png (ext: ".png" or ".pfm")
struct FailureImagePaths {
    std::string actual, expected, diff;
};
FailureImagePaths failure_image_paths(const std::string& output_dir, std::string_view name, std::string_view extension);

// Writes `image` to `path` atomically in its own format: write_png, write_png16 (RGBA), or
// write_pfm with pfm_channels_for's choice. Throws InputError.
void write_image_file(const std::string& path, const ImageRGBA8& image);
void write_image_file(const std::string& path, const ImageRGBA16& image);
void write_image_file(const std::string& path, const ImageRGBA32F& image);

// Writes the images given (expected and diff may be null) into output_dir, creating it, and
// appends each path to result.written. A file that cannot be written stops there: the returned
// text says why (empty when all were written). The others of the failure files are removed
// either way.
template <class Image>
std::string write_failure_images(GoldenResult& result, const std::string& output_dir, const Image& actual,
                                 const Image* expected, const ImageRGBA8* diff);

// Removes whichever of the failure files of every format (.actual.png, .actual.pfm,
// .expected.png, .expected.pfm, .diff.png) are not in result.written (errors ignored).
void remove_stale_failure_images(const GoldenResult& result, const std::string& output_dir);

// Writes `image` as the golden (result.golden_path), creating golden_dir, and appends the path to
// result.written; returns false, with the reason in result.problem, when it cannot.
template <class Image>
bool write_golden(GoldenResult& result, const std::string& golden_dir, const Image& image);

}  // namespace baryviz::testing::detail
