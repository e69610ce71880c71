// PNG reading and writing with stb_image and stb_image_write. Their implementations come
// compiled from Debian's libstb (linked PRIVATE into baryviz_image), so this file only includes
// the declarations and must not define STB_IMAGE_IMPLEMENTATION / STB_IMAGE_WRITE_IMPLEMENTATION.
#include "baryviz/image/png.hpp"

#include "baryviz/util/atomic_file.hpp"
#include "baryviz/util/error.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <array>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string_view>

namespace baryviz {
namespace {

constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

std::string quoted(const std::string& name) { return "'" + name + "'"; }

bool size_is_sane(long long width, long long height) {
    return width >= 1 && height >= 1 && width <= kMaxImageSide && height <= kMaxImageSide &&
           width * height <= kMaxImagePixels;
}

std::string size_text(long long width, long long height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

std::vector<std::uint8_t> read_whole_file(const std::string& path) {
    std::error_code ignored;
    if (std::filesystem::is_directory(path, ignored)) throw InputError("cannot read " + quoted(path) + ": is a directory");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot read " + quoted(path) + ": " + std::strerror(errno));
    std::vector<std::uint8_t> bytes;
    char chunk[1 << 16];
    while (in) {
        in.read(chunk, sizeof chunk);
        bytes.insert(bytes.end(), chunk, chunk + in.gcount());
        if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
            throw InputError("cannot read " + quoted(path) + ": file larger than 2 GiB");
        }
    }
    if (in.bad()) throw InputError("cannot read " + quoted(path) + ": read error");
    return bytes;
}

// CRC-32 as PNG uses it (ISO 3309 / ITU-T V.42, reflected polynomial 0xEDB88320).
std::uint32_t crc32(const std::uint8_t* data, std::size_t size) {
    static const auto table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t n = 0; n < 256; ++n) {
            std::uint32_t c = n;
            for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[n] = c;
        }
        return t;
    }();
    std::uint32_t crc = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < size; ++i) crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
    return crc ^ 0xFFFFFFFFu;
}

std::uint32_t be32(const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | p[3];
}

// stb_image checks neither chunk CRCs nor that the file reaches IEND, so a truncated or
// bit-flipped file could decode to wrong pixels silently. Walk the chunk list first: every
// chunk complete with a matching CRC, IHDR first, IEND present (bytes after IEND are ignored).
void check_chunks(const std::vector<std::uint8_t>& bytes, const std::string& name) {
    std::size_t pos = sizeof kPngSignature;
    bool first = true;
    while (true) {
        if (bytes.size() - pos < 12) throw InputError(quoted(name) + ": truncated PNG (no IEND chunk)");
        const std::uint32_t length = be32(bytes.data() + pos);
        if (length > bytes.size() - pos - 12) {
            throw InputError(quoted(name) + ": truncated PNG (chunk at byte " + std::to_string(pos) + " is cut off)");
        }
        const std::uint8_t* type = bytes.data() + pos + 4;
        const std::string type_name(reinterpret_cast<const char*>(type), 4);
        if (be32(type + 4 + length) != crc32(type, 4 + std::size_t{length})) {
            throw InputError(quoted(name) + ": corrupt PNG (CRC mismatch in chunk at byte " + std::to_string(pos) + ")");
        }
        if (first && type_name != "IHDR") throw InputError(quoted(name) + ": corrupt PNG (first chunk is not IHDR)");
        first = false;
        if (type_name == "IEND") return;
        pos += 12 + std::size_t{length};
    }
}

struct StbFree {
    void operator()(unsigned char* p) const { stbi_image_free(p); }
};

void append_to_vector(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

ImageRGBA8 decode_png(const std::vector<std::uint8_t>& bytes, const std::string& name) {
    if (bytes.size() < sizeof kPngSignature || std::memcmp(bytes.data(), kPngSignature, sizeof kPngSignature) != 0) {
        throw InputError(quoted(name) + " is not a PNG file (bad signature)");
    }
    if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
        throw InputError(quoted(name) + ": PNG larger than 2 GiB");
    }
    check_chunks(bytes, name);
    const int length = static_cast<int>(bytes.size());
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(bytes.data(), length, &width, &height, &channels)) {
        throw InputError(quoted(name) + ": corrupt PNG (" + stbi_failure_reason() + ")");
    }
    if (!size_is_sane(width, height)) {
        throw InputError(quoted(name) + ": image size " + size_text(width, height) + " is out of range (at most " +
                         std::to_string(kMaxImageSide) + " a side and " + std::to_string(kMaxImagePixels) +
                         " pixels)");
    }
    // Row 0 of the PNG stays row 0 of the image, whatever another caller set globally.
    stbi_set_flip_vertically_on_load_thread(0);
    std::unique_ptr<unsigned char, StbFree> decoded(
        stbi_load_from_memory(bytes.data(), length, &width, &height, &channels, 4));
    if (!decoded) {
        throw InputError(quoted(name) + ": corrupt or truncated PNG (" + stbi_failure_reason() + ")");
    }
    ImageRGBA8 image(width, height);
    std::memcpy(image.pixels.data(), decoded.get(), image.pixels.size());
    return image;
}

ImageRGBA8 read_png(const std::string& path) { return decode_png(read_whole_file(path), path); }

std::vector<std::uint8_t> encode_png(const ImageRGBA8& image, const std::string& name) {
    if (!size_is_sane(image.width, image.height)) {
        throw InputError("cannot write " + quoted(name) + ": image size " + size_text(image.width, image.height) +
                         " is out of range");
    }
    const std::size_t expected = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4;
    if (image.pixels.size() != expected) {
        throw InputError("cannot write " + quoted(name) + ": pixel buffer holds " +
                         std::to_string(image.pixels.size()) + " bytes, " + size_text(image.width, image.height) +
                         " RGBA needs " + std::to_string(expected));
    }
    // stb_image_write's zlib and filter choice are deterministic, and this project never calls
    // stbi_flip_vertically_on_write or changes stbi_write_png_compression_level, so the bytes
    // are a function of the pixels alone.
    std::vector<std::uint8_t> out;
    out.reserve(expected / 4 + 1024);
    if (!stbi_write_png_to_func(append_to_vector, &out, image.width, image.height, 4, image.pixels.data(),
                                image.width * 4)) {
        throw InputError("cannot write " + quoted(name) + ": PNG encoding failed");
    }
    return out;
}

void write_png(const std::string& path, const ImageRGBA8& image) {
    const std::vector<std::uint8_t> bytes = encode_png(image, path);
    write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

}  // namespace baryviz
