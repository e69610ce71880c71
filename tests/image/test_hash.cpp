#include "image/test_support.hpp"

#include "baryviz/image/hash.hpp"
#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <cstdio>
#include <random>
#include <string>

namespace {

// coreutils' sha256sum of a file: an independent implementation to check against.
std::string sha256sum(const std::string& path) {
    const std::string command = "sha256sum '" + path + "'";
    FILE* pipe = ::popen(command.c_str(), "r");
    REQUIRE(pipe != nullptr);
    char buffer[128] = {};
    const std::size_t n = std::fread(buffer, 1, 64, pipe);
    ::pclose(pipe);
    return std::string(buffer, n);
}

}  // namespace

TEST_CASE("sha256: FIPS 180-2 example vectors and the empty message") {
    CHECK(baryviz::sha256_hex(std::string_view("abc")) ==
          "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    CHECK(baryviz::sha256_hex(std::string_view("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")) ==
          "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
    CHECK(baryviz::sha256_hex(std::string(1000000, 'a')) ==
          "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
    CHECK(baryviz::sha256_hex(std::string_view("")) ==
          "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST_CASE("sha256: incremental updates in any pieces equal one update") {
    std::string message;
    for (int i = 0; i < 300; ++i) message += static_cast<char>(i * 7 + 3);
    const std::string whole = baryviz::sha256_hex(message);
    for (std::size_t piece : {1, 3, 63, 64, 65, 200}) {
        CAPTURE(piece);
        baryviz::Sha256 hash;
        for (std::size_t pos = 0; pos < message.size(); pos += piece) {
            hash.update(message.data() + pos, std::min(piece, message.size() - pos));
        }
        const auto digest = hash.digest();
        static const char kDigits[] = "0123456789abcdef";
        std::string hex;
        for (auto byte : digest) {
            hex += kDigits[byte >> 4];
            hex += kDigits[byte & 15];
        }
        CHECK(hex == whole);
    }
}

TEST_CASE("sha256: agrees with coreutils sha256sum around the block and padding boundaries") {
    baryviz::test::TempDir dir;
    std::mt19937 rng(5);
    for (std::size_t length : {1, 55, 56, 57, 63, 64, 65, 119, 120, 128, 1000, 70000}) {
        CAPTURE(length);
        std::vector<std::uint8_t> bytes(length);
        for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
        const std::string path = dir.file("data.bin");
        baryviz::test::write_bytes(path, bytes);
        const std::string expected = sha256sum(path);
        REQUIRE(expected.size() == 64);
        CHECK(baryviz::sha256_hex(std::span<const std::uint8_t>(bytes)) == expected);
        CHECK(baryviz::sha256_hex_of_file(path) == expected);
    }
}

TEST_CASE("sha256: an image hashes its raw RGBA bytes, top row first") {
    baryviz::ImageRGBA8 image(1, 1);
    image.pixels = {'a', 'b', 'c', 'd'};
    CHECK(baryviz::sha256_hex(image) == "88d4266fd4e6338d13b845fcf289579d209c897823b9217da3e161936f031589");

    baryviz::ImageRGBA8 two(1, 2);
    two.pixels = {'a', 'b', 'c', 'd', 'e', 'f', 'g', 'h'};
    CHECK(baryviz::sha256_hex(two) == baryviz::sha256_hex(std::string_view("abcdefgh")));
}

TEST_CASE("sha256: unreadable files throw InputError naming the file") {
    baryviz::test::TempDir dir;
    const std::string missing = dir.file("missing.bin");
    CHECK_THROWS_WITH_AS(baryviz::sha256_hex_of_file(missing), doctest::Contains(missing.c_str()), baryviz::InputError);
    CHECK_THROWS_AS(baryviz::sha256_hex_of_file(dir.path().string()), baryviz::InputError);
}
