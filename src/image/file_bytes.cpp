#include "file_bytes.hpp"

#include "baryviz/image/image.hpp"
#include "baryviz/util/error.hpp"

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <fstream>

namespace baryviz::detail {

bool image_size_is_sane(long long width, long long height) {
    return width >= 1 && height >= 1 && width <= kMaxImageSide && height <= kMaxImageSide &&
           width * height <= kMaxImagePixels;
}

std::string size_text(long long width, long long height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

std::string size_out_of_range(long long width, long long height) {
    return "image size " + size_text(width, height) + " is out of range (at most " + std::to_string(kMaxImageSide) +
           " a side and " + std::to_string(kMaxImagePixels) + " pixels)";
}

namespace {

std::ifstream open_for_reading(const std::string& path) {
    std::error_code ignored;
    if (std::filesystem::is_directory(path, ignored)) throw InputError("cannot read " + quoted(path) + ": is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot read " + quoted(path) + ": " + std::strerror(errno));
    return in;
}

std::vector<std::uint8_t> read_up_to(const std::string& path, std::size_t limit) {
    std::ifstream in = open_for_reading(path);
    std::vector<std::uint8_t> bytes;
    char chunk[1 << 16];
    while (in && bytes.size() < limit) {
        in.read(chunk, static_cast<std::streamsize>(std::min<std::size_t>(sizeof chunk, limit - bytes.size())));
        bytes.insert(bytes.end(), chunk, chunk + in.gcount());
    }
    if (in.bad()) throw InputError("cannot read " + quoted(path) + ": read error");
    return bytes;
}

}  // namespace

std::vector<std::uint8_t> read_whole_file(const std::string& path) {
    constexpr std::size_t kLimit = static_cast<std::size_t>(INT_MAX);
    std::vector<std::uint8_t> bytes = read_up_to(path, kLimit + 1);
    if (bytes.size() > kLimit) throw InputError("cannot read " + quoted(path) + ": file larger than 2 GiB");
    return bytes;
}

std::vector<std::uint8_t> read_file_prefix(const std::string& path, std::size_t count) { return read_up_to(path, count); }

}  // namespace baryviz::detail
