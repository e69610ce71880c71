#include "image/test_support.hpp"

#include "baryviz/image/png.hpp"
#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <cstdint>
#include <filesystem>
#include <random>
#include <string>

using baryviz::ImageRGBA8;
using baryviz::InputError;
using baryviz::test::TempDir;

namespace {

ImageRGBA8 random_image(int width, int height, unsigned seed) {
    ImageRGBA8 image(width, height);
    std::mt19937 rng(seed);
    for (auto& byte : image.pixels) byte = static_cast<std::uint8_t>(rng() & 0xFF);
    return image;
}

// The message of the InputError that `f` throws (fails the test when it throws none).
template <class F>
std::string input_error_message(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    FAIL("no InputError thrown");
    return "";
}

}  // namespace

TEST_CASE("png: write then read is bit-exact, non-square, any alpha") {
    TempDir dir;
    const ImageRGBA8 image = random_image(7, 3, 1);  // random alpha includes 0 and 255-ish values
    const std::string path = dir.file("round.png");
    baryviz::write_png(path, image);
    const ImageRGBA8 back = baryviz::read_png(path);
    CHECK(back.width == 7);
    CHECK(back.height == 3);
    CHECK(back.pixels == image.pixels);

    // Fully transparent pixels keep their colour (no premultiplication anywhere).
    ImageRGBA8 transparent(2, 1);
    transparent.pixels = {10, 20, 30, 0, 200, 100, 50, 0};
    baryviz::write_png(path, transparent);
    CHECK(baryviz::read_png(path).pixels == transparent.pixels);
}

TEST_CASE("png: encoding is deterministic") {
    const ImageRGBA8 image = random_image(33, 17, 2);
    const ImageRGBA8 copy = image;
    const auto first = baryviz::encode_png(image);
    CHECK(first.size() > 8);
    CHECK(baryviz::encode_png(copy) == first);

    TempDir dir;
    baryviz::write_png(dir.file("a.png"), image);
    baryviz::write_png(dir.file("b.png"), copy);
    CHECK(baryviz::test::read_bytes(dir.file("a.png")) == first);
    CHECK(baryviz::test::read_bytes(dir.file("b.png")) == first);
}

TEST_CASE("png: row 0 is the top row of the file (hand-made RGB PNG)") {
    // 2x2 RGB, 8 bits: top row red, green; bottom row blue, white.
    const std::vector<std::uint8_t> rows = {0, 255, 0, 0, 0, 255, 0,  //
                                            0, 0, 0, 255, 255, 255, 255};
    TempDir dir;
    baryviz::test::write_bytes(dir.file("rgb.png"), baryviz::test::make_png(2, 2, 8, 2, rows));
    const ImageRGBA8 image = baryviz::read_png(dir.file("rgb.png"));
    REQUIRE(image.width == 2);
    REQUIRE(image.height == 2);
    const ImageRGBA8::Pixels expected = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    CHECK(image.pixels == expected);
}

TEST_CASE("png: grey, grey+alpha and 16-bit files become RGBA8") {
    TempDir dir;
    SUBCASE("grey 8-bit") {
        baryviz::test::write_bytes(dir.file("g.png"), baryviz::test::make_png(3, 1, 8, 0, {0, 0, 128, 255}));
        const ImageRGBA8 image = baryviz::read_png(dir.file("g.png"));
        const ImageRGBA8::Pixels expected = {0, 0, 0, 255, 128, 128, 128, 255, 255, 255, 255, 255};
        CHECK(image.pixels == expected);
    }
    SUBCASE("grey+alpha 8-bit") {
        baryviz::test::write_bytes(dir.file("ga.png"), baryviz::test::make_png(1, 1, 8, 4, {0, 77, 9}));
        const ImageRGBA8::Pixels expected = {77, 77, 77, 9};
        CHECK(baryviz::read_png(dir.file("ga.png")).pixels == expected);
    }
    SUBCASE("RGBA 16-bit keeps the high byte") {
        baryviz::test::write_bytes(dir.file("16.png"),
                                   baryviz::test::make_png(1, 1, 16, 6, {0, 0x12, 0x34, 0xAB, 0xCD, 0x00, 0xFF, 0xFF, 0x00}));
        const ImageRGBA8::Pixels expected = {0x12, 0xAB, 0x00, 0xFF};
        CHECK(baryviz::read_png(dir.file("16.png")).pixels == expected);
    }
}

TEST_CASE("png: missing, non-PNG, truncated and corrupt files throw InputError naming the file") {
    TempDir dir;
    const std::string missing = dir.file("missing.png");
    CHECK(input_error_message([&] { baryviz::read_png(missing); }).find(missing) != std::string::npos);

    const std::string text = dir.file("notes.png");
    baryviz::test::write_bytes(text, {'h', 'e', 'l', 'l', 'o', '\n'});
    const std::string text_message = input_error_message([&] { baryviz::read_png(text); });
    CHECK(text_message.find(text) != std::string::npos);
    CHECK(text_message.find("not a PNG") != std::string::npos);

    const std::string empty = dir.file("empty.png");
    baryviz::test::write_bytes(empty, {});
    CHECK(input_error_message([&] { baryviz::read_png(empty); }).find(empty) != std::string::npos);

    CHECK(input_error_message([&] { baryviz::read_png(dir.path().string()); }).find("directory") != std::string::npos);

    // A valid PNG cut short anywhere before its IEND chunk.
    const auto full = baryviz::encode_png(random_image(40, 30, 3));
    const std::size_t iend = full.size() - 12;
    const std::string cut = dir.file("cut.png");
    for (std::size_t length : {std::size_t{8}, std::size_t{20}, std::size_t{33}, std::size_t{45}, full.size() / 2,
                               iend - 10, iend - 1, iend}) {
        CAPTURE(length);
        baryviz::test::write_bytes(cut, std::vector<std::uint8_t>(full.begin(), full.begin() + static_cast<std::ptrdiff_t>(length)));
        CHECK(input_error_message([&] { baryviz::read_png(cut); }).find(cut) != std::string::npos);
    }

    // A flipped bit in the image data is caught by the chunk's CRC.
    auto corrupt = full;
    corrupt[full.size() / 2] ^= 0x10;
    const std::string bad = dir.file("bad.png");
    baryviz::test::write_bytes(bad, corrupt);
    CHECK(input_error_message([&] { baryviz::read_png(bad); }).find(bad) != std::string::npos);
}

TEST_CASE("png: absurd sizes are refused") {
    TempDir dir;
    const std::string huge = dir.file("huge.png");
    baryviz::test::write_bytes(huge, baryviz::test::make_png(100000, 1, 8, 0, {0, 0}));
    const std::string message = input_error_message([&] { baryviz::read_png(huge); });
    CHECK(message.find(huge) != std::string::npos);
    CHECK(message.find("100000x1") != std::string::npos);

    CHECK_THROWS_AS(baryviz::encode_png(ImageRGBA8()), InputError);
    ImageRGBA8 inconsistent(4, 4);
    inconsistent.pixels.resize(10);
    CHECK_THROWS_AS(baryviz::encode_png(inconsistent), InputError);
    CHECK_THROWS_AS(baryviz::encode_png(ImageRGBA8(baryviz::kMaxImageSide + 1, 1)), InputError);
}

TEST_CASE("png: a failed write throws and leaves no file and no temporary file") {
    TempDir dir;
    const ImageRGBA8 image = random_image(4, 4, 4);

    const std::string no_dir = dir.file("no/such/dir/out.png");
    CHECK(input_error_message([&] { baryviz::write_png(no_dir, image); }).find(no_dir) != std::string::npos);
    CHECK_FALSE(std::filesystem::exists(no_dir));

    // The target is a directory: the temporary file is written, the rename fails, and the
    // temporary must be removed again.
    std::filesystem::create_directory(dir.file("taken"));
    CHECK_THROWS_AS(baryviz::write_png(dir.file("taken"), image), InputError);
    CHECK(dir.entries() == std::vector<std::string>{"taken"});
    CHECK(std::filesystem::is_empty(dir.file("taken")));

    // An image that cannot be encoded does not touch an existing file.
    const std::string existing = dir.file("existing.png");
    baryviz::write_png(existing, image);
    const auto before = baryviz::test::read_bytes(existing);
    CHECK_THROWS_AS(baryviz::write_png(existing, ImageRGBA8()), InputError);
    CHECK(baryviz::test::read_bytes(existing) == before);
    CHECK(dir.entries() == std::vector<std::string>{"existing.png", "taken"});
}

TEST_CASE("png: empty IDAT chunks before, between and after the image data change nothing") {
    // stb_image copied an empty IDAT met before any image data into a buffer it had not allocated
    // yet (memcpy to NULL, undefined; found by tests/fuzz/fuzz_png.cpp): without the fix this case
    // fails in the ASan+UBSan build, where UBSan halts. Such files are valid PNG.
    const std::vector<std::uint8_t> scanlines = {0, 10, 20, 30, 40, 0, 50, 60, 70, 80};  // 2x2 grey + alpha, 8 bits
    const auto plain = baryviz::test::make_png(2, 2, 8, 4, scanlines);
    const ImageRGBA8 expected = baryviz::decode_png(plain, "plain.png");
    REQUIRE(std::vector<std::uint8_t>(expected.pixels.begin(), expected.pixels.end()) ==
            std::vector<std::uint8_t>{10, 10, 10, 20, 30, 30, 30, 40, 50, 50, 50, 60, 70, 70, 70, 80});
    // `plain` is the signature, IHDR (33 bytes in all), one IDAT, IEND (the last 12 bytes).
    const std::size_t idat = 33, iend = plain.size() - 12;
    const std::vector<std::uint8_t> zlib(plain.begin() + idat + 8, plain.begin() + static_cast<std::ptrdiff_t>(iend) - 4);
    const std::vector<std::uint8_t> head(plain.begin(), plain.begin() + idat);
    const std::vector<std::uint8_t> first_half(zlib.begin(), zlib.begin() + 7), second_half(zlib.begin() + 7, zlib.end());
    for (int where = 0; where < 3; ++where) {  // before, between and after the two halves of the data
        CAPTURE(where);
        auto padded = head;
        if (where == 0) baryviz::test::put_chunk(padded, "IDAT", {});
        baryviz::test::put_chunk(padded, "IDAT", first_half);
        if (where == 1) baryviz::test::put_chunk(padded, "IDAT", {});
        baryviz::test::put_chunk(padded, "IDAT", second_half);
        if (where == 2) baryviz::test::put_chunk(padded, "IDAT", {});
        baryviz::test::put_chunk(padded, "IEND", {});
        CHECK(baryviz::decode_png(padded, "padded.png").pixels == expected.pixels);
        const auto wide = baryviz::decode_png16(padded, "padded.png");
        REQUIRE(wide.pixels.size() == expected.pixels.size());
        for (std::size_t i = 0; i < wide.pixels.size(); ++i) CHECK(wide.pixels[i] == expected.pixels[i] * 257);
    }
}
