#pragma once
// SHA-256 (FIPS 180-4), for the reference-image manifest.
//
// A small self-contained implementation (src/image/hash.cpp), checked in the tests against the
// FIPS 180-2 example vectors and against coreutils' sha256sum. It avoids a dependency on
// OpenSSL's libcrypto for the few kilobytes a manifest hashes. Digests are written as 64
// lower-case hexadecimal digits, exactly as `sha256sum` prints them.
#include "baryviz/image/image.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace baryviz {

// Incremental hashing: update() any number of times, then digest() once.
class Sha256 {
public:
    Sha256();
    void update(const void* data, std::size_t size);
    // Finishes the hash and returns the 32-byte digest. The object must not be updated afterwards.
    std::array<std::uint8_t, 32> digest();

private:
    void compress(const std::uint8_t* block);

    std::array<std::uint32_t, 8> state_;
    std::array<std::uint8_t, 64> buffer_{};
    std::size_t buffered_ = 0;
    std::uint64_t total_bytes_ = 0;
};

// Lower-case hexadecimal digest of a byte string (e.g. the bytes of a PNG file).
std::string sha256_hex(std::span<const std::uint8_t> bytes);
std::string sha256_hex(std::string_view bytes);

// Digest of an image's raw pixels: the width*height*4 RGBA bytes, top row first, nothing else
// (no width, height or header, so a manifest records the size beside it) -- what any tool that
// dumps the decoded RGBA8 samples gets, e.g. `convert IMAGE.png -depth 8 rgba:- | sha256sum`.
// Unlike the digest of the PNG file, it does not change when another zlib or stb version
// encodes the same pixels differently.
std::string sha256_hex(const ImageRGBA8& image);
// The same for 16-bit and float images: the width*height*4 samples, top row first, each as its
// little-endian bytes (2 for a 16-bit level, the 4 bytes of the IEEE-754 binary32 value for a
// float, NaN payloads and -0 included), e.g. `convert IMAGE.png -depth 16 -endian LSB rgba:- |
// sha256sum` for a 16-bit PNG. (The golden manifests record these for 16-bit and PFM goldens.)
std::string sha256_hex(const ImageRGBA16& image);
std::string sha256_hex(const ImageRGBA32F& image);

// Hexadecimal digest of a whole file's bytes; throws InputError naming the file if it cannot be read.
std::string sha256_hex_of_file(const std::string& path);

}  // namespace baryviz
