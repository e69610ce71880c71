#pragma once
// Internal to baryviz_image (not installed): what the PNG and PFM readers and writers share --
// reading a whole file, the size limits of image.hpp, and the quoting of names in messages.
#include "baryviz/util/error.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace baryviz::detail {

// "'name'", as every message of the image readers names its file.
inline std::string quoted(const std::string& name) { return "'" + name + "'"; }

// Each side in [1, kMaxImageSide] and at most kMaxImagePixels pixels (image.hpp).
bool image_size_is_sane(long long width, long long height);
std::string size_text(long long width, long long height);  // "WxH"
// "image size WxH is out of range (at most S a side and P pixels)"
std::string size_out_of_range(long long width, long long height);

// What every writer checks first: a size within the limits, and a pixel buffer of
// width * height * 4 channels. Throws InputError "cannot write 'name': ..." naming `unit`
// ("bytes", "samples", "floats") otherwise.
template <class Image>
void check_writable(const Image& image, const std::string& name, const char* unit) {
    if (!image_size_is_sane(image.width, image.height)) {
        throw InputError("cannot write " + quoted(name) + ": image size " + size_text(image.width, image.height) +
                         " is out of range");
    }
    const std::size_t expected = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4;
    if (image.pixels.size() != expected) {
        throw InputError("cannot write " + quoted(name) + ": pixel buffer holds " + std::to_string(image.pixels.size()) +
                         " " + unit + ", " + size_text(image.width, image.height) + " RGBA needs " +
                         std::to_string(expected));
    }
}

// The whole file; InputError (one line, naming the file) when it is missing, a directory,
// unreadable or larger than 2 GiB.
std::vector<std::uint8_t> read_whole_file(const std::string& path);
// At most the first `count` bytes of the file (fewer when it is shorter); the same errors.
std::vector<std::uint8_t> read_file_prefix(const std::string& path, std::size_t count);

}  // namespace baryviz::detail
