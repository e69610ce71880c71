// PFM files (pfm.hpp): round trips, row order and byte order against hand-written bytes, every
// malformed header we could think of, and a small fuzz of the parser.
#include "image/test_support.hpp"

#include "baryviz/image/pfm.hpp"
#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>

using baryviz::ImageRGBA32F;
using baryviz::InputError;
using baryviz::PfmChannels;
using baryviz::test::TempDir;

namespace {

std::vector<std::uint8_t> bytes_of(const std::string& text) { return {text.begin(), text.end()}; }

void put_float(std::vector<std::uint8_t>& out, float v, bool little_endian) {
    const auto bits = std::bit_cast<std::uint32_t>(v);
    for (int i = 0; i < 4; ++i) {
        const int shift = little_endian ? 8 * i : 24 - 8 * i;
        out.push_back(static_cast<std::uint8_t>(bits >> shift));
    }
}

ImageRGBA32F random_image(int width, int height, unsigned seed) {
    ImageRGBA32F image(width, height);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> value(-2.0f, 3.0f);
    for (float& v : image.pixels) v = value(rng);
    return image;
}

bool same_bits(float a, float b) { return std::bit_cast<std::uint32_t>(a) == std::bit_cast<std::uint32_t>(b); }

std::string error_of(const std::vector<std::uint8_t>& bytes) {
    try {
        baryviz::decode_pfm(bytes, "x.pfm");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("pfm: rgba, rgb and grey round trips keep the floats bit for bit") {
    ImageRGBA32F image = random_image(5, 3, 1);
    image.at(0, 0)[0] = std::numeric_limits<float>::infinity();
    image.at(1, 0)[1] = -0.0f;
    image.at(2, 0)[2] = std::numeric_limits<float>::quiet_NaN();
    image.at(3, 0)[3] = 1e-40f;  // subnormal
    SUBCASE("rgba") {
        const ImageRGBA32F back = baryviz::decode_pfm(baryviz::encode_pfm(image, PfmChannels::rgba), "m");
        REQUIRE(back.pixels.size() == image.pixels.size());
        for (std::size_t i = 0; i < image.pixels.size(); ++i) CHECK(same_bits(back.pixels[i], image.pixels[i]));
    }
    SUBCASE("rgb: alpha read as 1") {
        baryviz::PfmHeader header;
        const ImageRGBA32F back = baryviz::decode_pfm(baryviz::encode_pfm(image, PfmChannels::rgb), "m", &header);
        CHECK(header.channels == PfmChannels::rgb);
        CHECK(header.little_endian);
        CHECK(header.scale == -1.0f);
        for (std::size_t i = 0; i < image.pixels.size(); ++i) {
            CHECK(same_bits(back.pixels[i], i % 4 == 3 ? 1.0f : image.pixels[i]));
        }
    }
    SUBCASE("grey: R stored, read as (g, g, g, 1)") {
        const ImageRGBA32F back = baryviz::decode_pfm(baryviz::encode_pfm(image, PfmChannels::grey), "m");
        for (int y = 0; y < 3; ++y) {
            for (int x = 0; x < 5; ++x) {
                for (int c = 0; c < 3; ++c) CHECK(same_bits(back.at(x, y)[c], image.at(x, y)[0]));
                CHECK(back.at(x, y)[3] == 1.0f);
            }
        }
    }
    SUBCASE("through a file") {
        TempDir dir;
        baryviz::write_pfm(dir.file("a.pfm"), image, PfmChannels::rgba);
        const ImageRGBA32F back = baryviz::read_pfm(dir.file("a.pfm"));
        for (std::size_t i = 0; i < image.pixels.size(); ++i) CHECK(same_bits(back.pixels[i], image.pixels[i]));
        CHECK(dir.entries() == std::vector<std::string>{"a.pfm"});
    }
}

TEST_CASE("pfm: the bytes written are the documented header and little-endian floats, bottom row first") {
    ImageRGBA32F image(2, 2);
    const float values[2][2] = {{1.0f, 2.0f}, {3.0f, 4.0f}};  // [row][x], row 0 the top
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 2; ++x) {
            for (int c = 0; c < 3; ++c) image.at(x, y)[c] = values[y][x];
            image.at(x, y)[3] = 1.0f;
        }
    }
    std::vector<std::uint8_t> expected = bytes_of("Pf\n2 2\n-1.0\n");
    for (float v : {3.0f, 4.0f, 1.0f, 2.0f}) put_float(expected, v, true);
    CHECK(baryviz::encode_pfm(image, PfmChannels::grey) == expected);
    CHECK(baryviz::pfm_channels_for(image) == PfmChannels::rgb);
    image.at(1, 1)[3] = 0.5f;
    CHECK(baryviz::pfm_channels_for(image) == PfmChannels::rgba);
    CHECK(std::string(baryviz::pfm_magic(PfmChannels::rgba)) == "PF4");
}

TEST_CASE("pfm: a hand-written file: rows bottom to top, either byte order") {
    for (bool little : {true, false}) {
        CAPTURE(little);
        // 2x3 RGB; the file's first row is the image's bottom row.
        std::vector<std::uint8_t> file = bytes_of(std::string("PF\n2 3\n") + (little ? "-1.0" : "1.0") + "\n");
        for (int file_row = 0; file_row < 3; ++file_row) {
            for (int x = 0; x < 2; ++x) {
                for (int c = 0; c < 3; ++c) put_float(file, static_cast<float>(100 * file_row + 10 * x + c), little);
            }
        }
        baryviz::PfmHeader header;
        const ImageRGBA32F image = baryviz::decode_pfm(file, "hand.pfm", &header);
        CHECK(header.little_endian == little);
        REQUIRE(image.width == 2);
        REQUIRE(image.height == 3);
        CHECK(image.at(0, 2)[0] == 0.0f);    // file row 0 = bottom
        CHECK(image.at(1, 2)[2] == 12.0f);
        CHECK(image.at(0, 0)[0] == 200.0f);  // file row 2 = top
        CHECK(image.at(1, 0)[1] == 211.0f);
        CHECK(image.at(1, 0)[3] == 1.0f);
    }
    // Known bytes: 1x1 big-endian grey 0.5 = 0x3F000000.
    const std::vector<std::uint8_t> grey = {'P', 'f', '\n', '1', ' ', '1', '\n', '1', '\n', 0x3F, 0x00, 0x00, 0x00};
    const ImageRGBA32F g = baryviz::decode_pfm(grey, "g.pfm");
    CHECK(g.at(0, 0)[0] == 0.5f);
    CHECK(g.at(0, 0)[1] == 0.5f);
    CHECK(g.at(0, 0)[3] == 1.0f);
    // PF4, little-endian: all four channels.
    std::vector<std::uint8_t> pf4 = bytes_of("PF4\n1 1\n-2.5\n");
    for (float v : {0.25f, 0.5f, 0.75f, 0.125f}) put_float(pf4, v, true);
    const ImageRGBA32F r = baryviz::decode_pfm(pf4, "r.pfm");
    CHECK(r.at(0, 0)[3] == 0.125f);
}

TEST_CASE("pfm: header whitespace, comments and CR LF") {
    auto with_header = [&](const std::string& header) {
        std::vector<std::uint8_t> b = bytes_of(header);
        put_float(b, 0.5f, true);
        return b;
    };
    for (const std::string header : {"Pf\n1 1\n-1\n", "Pf 1 1 -1 ", "Pf\t1\t1\t-1\t", "Pf\r\n1 1\r\n-1\r\n",
                                     "Pf\n# a comment\n1 1\n-1.0\n", "Pf # after the magic\n1#x\n 1 -1e0\n",
                                     "Pf\n\n\n  1   1  \n  -0.001\n"}) {
        CAPTURE(header);
        CHECK(baryviz::decode_pfm(with_header(header), "ok.pfm").at(0, 0)[0] == 0.5f);
    }
}

TEST_CASE("pfm: every malformed header is a one-line InputError naming the file") {
    auto file = [](const std::string& header, std::size_t data_bytes) {
        std::vector<std::uint8_t> b = bytes_of(header);
        b.resize(b.size() + data_bytes, 0);
        return b;
    };
    const struct {
        std::vector<std::uint8_t> bytes;
        const char* expect;
    } cases[] = {
        {{}, "not a PFM"},
        {bytes_of("P"), "not a PFM"},
        {bytes_of("P6\n1 1\n255\n"), "not a PFM"},
        {bytes_of("pf\n1 1\n-1\n"), "not a PFM"},
        {bytes_of("PF3\n1 1\n-1\n"), "not a PFM"},
        {bytes_of("PFx 1 1 -1 "), "not a PFM"},
        {bytes_of("PF"), "truncated"},
        {bytes_of("PF\n"), "truncated"},
        {bytes_of("PF\n1"), "truncated"},
        {bytes_of("PF\n1 1"), "truncated"},
        {bytes_of("PF\n1 1\n-1"), "truncated"},
        {bytes_of("PF\n1 1\n-1\n"), "truncated"},
        {file("PF\n1 1\n-1\n", 11), "truncated"},
        {file("PF4\n2 2\n-1\n", 63), "truncated"},
        {file("PF\n1 1\n-1\n", 13), "trailing"},
        {file("PF\n1 1\n-1\n", 16), "trailing"},  // a PF4's data under a PF header
        {file("PF\n0 1\n-1\n", 0), "out of range"},
        {file("PF\n1 0\n-1\n", 0), "out of range"},
        {file("PF\n40000 1\n-1\n", 12 * 40000), "out of range"},
        {file("PF\n20000 20000\n-1\n", 0), "out of range"},
        {file("PF\n99999999999999999999 1\n-1\n", 12), "out of range"},
        {file("PF\n-1 1\n-1\n", 12), "whole number"},
        {file("PF\n+1 1\n-1\n", 12), "whole number"},
        {file("PF\n1.0 1\n-1\n", 12), "whole number"},
        {file("PF\n0x1 1\n-1\n", 12), "whole number"},
        {file("PF\n1 1\n0\n", 12), "scale"},
        {file("PF\n1 1\n-0.0\n", 12), "scale"},
        {file("PF\n1 1\nnan\n", 12), "scale"},
        {file("PF\n1 1\n-inf\n", 12), "scale"},
        {file("PF\n1 1\n1e99\n", 12), "scale"},
        {file("PF\n1 1\n-1x\n", 12), "scale"},
        {file("PF\n1 1\n--1\n", 12), "scale"},
        {file("PF\n1 1\n-1#c\n", 12), "comment"},
        {file("PF\n1 1\n\n", 12), "scale"},
    };
    for (const auto& c : cases) {
        CAPTURE(std::string(c.bytes.begin(), c.bytes.begin() + std::min<std::ptrdiff_t>(20, c.bytes.size())));
        const std::string m = error_of(c.bytes);
        CHECK(m.find(c.expect) != std::string::npos);
        CHECK(m.find("x.pfm") != std::string::npos);
        CHECK(m.find('\n') == std::string::npos);
    }
}

TEST_CASE("pfm: fuzz -- truncations and byte flips of a valid file give an InputError or a valid image") {
    const ImageRGBA32F image = random_image(6, 4, 7);
    const std::vector<std::uint8_t> good = baryviz::encode_pfm(image, PfmChannels::rgba);
    for (std::size_t n = 0; n < good.size(); ++n) {
        CHECK_FALSE(error_of(std::vector<std::uint8_t>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(n))).empty());
    }
    std::mt19937 rng(11);
    int errors = 0, images = 0;
    for (int i = 0; i < 3000; ++i) {
        std::vector<std::uint8_t> bytes = good;
        const int flips = 1 + static_cast<int>(rng() % 3);
        for (int k = 0; k < flips; ++k) {
            // Mostly in the header, where the parser decides things.
            const std::size_t at = (rng() % 4 != 0) ? rng() % 16 : rng() % bytes.size();
            bytes[at] = static_cast<std::uint8_t>(rng() % 4 == 0 ? rng() : bytes[at] ^ (1u << (rng() % 8)));
        }
        try {
            const ImageRGBA32F out = baryviz::decode_pfm(bytes, "fuzz.pfm");
            CHECK(out.pixels.size() == static_cast<std::size_t>(out.width) * out.height * 4);
            CHECK(out.width >= 1);
            ++images;
        } catch (const InputError& e) {
            CHECK(std::string(e.what()).find('\n') == std::string::npos);
            ++errors;
        }
    }
    CHECK(errors > 0);
    CHECK(images > 0);
}

TEST_CASE("pfm: reading and writing errors name the file and leave nothing behind") {
    TempDir dir;
    CHECK_THROWS_WITH_AS(baryviz::read_pfm(dir.file("none.pfm")), doctest::Contains("none.pfm"), InputError);
    CHECK_THROWS_WITH_AS(baryviz::read_pfm(dir.path().string()), doctest::Contains("is a directory"), InputError);
    CHECK_THROWS_AS(baryviz::encode_pfm(ImageRGBA32F(), PfmChannels::rgb), InputError);
    ImageRGBA32F short_buffer(2, 2);
    short_buffer.pixels.pop_back();
    CHECK_THROWS_WITH_AS(baryviz::encode_pfm(short_buffer, PfmChannels::rgb), doctest::Contains("pixel buffer"), InputError);
    CHECK_THROWS_AS(baryviz::write_pfm(dir.file("no/dir/a.pfm"), ImageRGBA32F(1, 1), PfmChannels::grey), InputError);
    CHECK(dir.entries().empty());
}
