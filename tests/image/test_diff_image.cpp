// The diff image (diff_image.hpp): colours computed by hand, the markers, the legend, the crop.
#include "baryviz/image/diff_image.hpp"
#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>

using namespace baryviz;

namespace {

using Px = std::array<std::uint8_t, 4>;

Px px(const ImageRGBA8& image, int x, int row) {
    const std::uint8_t* p = image.at(x, row);
    return {p[0], p[1], p[2], p[3]};
}

ImageRGBA8 uniform(int w, int h, Px colour) {
    ImageRGBA8 image(w, h);
    for (int row = 0; row < h; ++row) {
        for (int x = 0; x < w; ++x) std::copy(colour.begin(), colour.end(), image.at(x, row));
    }
    return image;
}

// All pixels equal; 8-bit buckets (0,1], (1,2], (2,4], ..., (128,255].
DifferenceMap equal_map(int w, int h) {
    DifferenceMap map;
    map.width = w;
    map.height = h;
    map.classes.assign(static_cast<std::size_t>(w) * h, PixelClass::equal);
    map.magnitudes.assign(static_cast<std::size_t>(w) * h, 0);
    const double edges[] = {0, 1, 2, 4, 8, 16, 32, 64, 128, 255};
    for (int i = 0; i < 9; ++i) map.buckets.push_back({edges[i], edges[i + 1]});
    map.unit = "levels of 255";
    return map;
}

void set(DifferenceMap& map, int x, int row, PixelClass c, int magnitude) {
    map.classes[static_cast<std::size_t>(row) * map.width + x] = c;
    map.magnitudes[static_cast<std::size_t>(row) * map.width + x] = static_cast<std::uint8_t>(magnitude);
}

// The reference used below: (200, 100, 50) has luma (77*200 + 150*100 + 29*50) >> 8 = 124;
// dimmed toward the default background (20, 20, 24) with weight 112:
// (20*144 + 124*112) >> 8 = 65, (24*144 + 124*112) >> 8 = 67.
constexpr Px kReference = {200, 100, 50, 255};
constexpr Px kDimmed = {65, 65, 67, 255};
constexpr Px kWhite = {255, 255, 255, 255};

}  // namespace

TEST_CASE("diff image: an equal pixel shows the reference in dimmed grey, alpha ignored") {
    ImageRGBA8 reference = uniform(64, 48, kReference);
    reference.at(3, 4)[3] = 0;  // transparent: the same grey
    const ImageRGBA8 out = diff_image(reference, equal_map(64, 48));
    CHECK(px(out, 10, 10) == kDimmed);
    CHECK(px(out, 3, 4) == kDimmed);
    CHECK(px(out, 63, 47) == kDimmed);

    // With a black background and weight 128: half the luma.
    DiffImageOptions options;
    options.background = {0, 0, 0};
    options.reference_weight = 128;
    const ImageRGBA8 half = diff_image(reference, equal_map(64, 48), options);
    CHECK(px(half, 10, 10) == Px{62, 62, 62, 255});
}

TEST_CASE("diff image: unexplained pixels on the bright ramp by bucket, explained ones on the blue one") {
    const ImageRGBA8 reference = uniform(64, 64, kReference);
    DifferenceMap map = equal_map(64, 64);
    set(map, 10, 10, PixelClass::unexplained, 9);            // (128, 255]: the ramp's end
    set(map, 30, 10, PixelClass::unexplained, 1);            // (0, 1]: its start
    set(map, 50, 10, PixelClass::unexplained, 5);            // (8, 16]: half way
    set(map, 10, 40, PixelClass::explained_by_position, 1);
    set(map, 30, 40, PixelClass::explained_by_position, 9);
    set(map, 50, 40, PixelClass::within_threshold, 1);
    const ImageRGBA8 out = diff_image(reference, map);
    CHECK(px(out, 10, 10) == Px{255, 0, 255, 255});  // magenta
    CHECK(px(out, 30, 10) == Px{255, 255, 0, 255});  // yellow
    // Bucket 4 of 0..8 on the 4-stop ramp: position 4*3*256/8 = 384, orange -> red half way.
    CHECK(px(out, 50, 10) == Px{255, 70, 0, 255});
    CHECK(px(out, 10, 40) == Px{40, 90, 255, 255});   // explained_low
    CHECK(px(out, 30, 40) == Px{0, 240, 255, 255});   // explained_high
    // The dimmed grey mixed toward (60, 200, 110) by 72/256:
    // (65*184 + 60*72) >> 8 = 63, (65*184 + 200*72) >> 8 = 102, (67*184 + 110*72) >> 8 = 79.
    CHECK(px(out, 50, 40) == Px{63, 102, 79, 255});

    DiffImageOptions no_tint;
    no_tint.tint_weight = 0;
    CHECK(px(diff_image(reference, map, no_tint), 50, 40) == kDimmed);
}

TEST_CASE("diff image: a ring at distance 2 around each unexplained pixel, on equal pixels only") {
    const ImageRGBA8 reference = uniform(64, 64, kReference);
    DifferenceMap map = equal_map(64, 64);
    set(map, 20, 20, PixelClass::unexplained, 3);
    set(map, 22, 21, PixelClass::within_threshold, 1);  // on the ring: keeps its tint
    const ImageRGBA8 out = diff_image(reference, map);
    for (int d = -2; d <= 2; ++d) {
        CHECK(px(out, 20 + d, 18) == kWhite);
        CHECK(px(out, 20 + d, 22) == kWhite);
        CHECK(px(out, 18, 20 + d) == kWhite);
        if (d != 1) CHECK(px(out, 22, 20 + d) == kWhite);
    }
    CHECK(px(out, 22, 21) == Px{63, 102, 79, 255});
    // The 8 neighbours and the pixels beyond the ring keep the reference's grey.
    for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
            if (dx != 0 || dy != 0) CHECK(px(out, 20 + dx, 20 + dy) == kDimmed);
        }
    }
    CHECK(px(out, 23, 20) == kDimmed);
    CHECK(px(out, 20, 17) == kDimmed);

    // A cluster gets one outline: the pixel between two unexplained ones 3 apart is not marked.
    DifferenceMap pair = equal_map(64, 64);
    set(pair, 40, 40, PixelClass::unexplained, 9);
    set(pair, 43, 40, PixelClass::unexplained, 9);
    const ImageRGBA8 two = diff_image(reference, pair);
    CHECK(px(two, 41, 40) == kDimmed);
    CHECK(px(two, 42, 40) == kDimmed);
    CHECK(px(two, 41, 38) == kWhite);
    CHECK(px(two, 45, 40) == kWhite);

    DiffImageOptions none;
    none.marker_radius = 0;
    CHECK(px(diff_image(reference, map, none), 18, 18) == kDimmed);
}

TEST_CASE("diff image: a legend below the picture, with text, legible from 32 pixels wide") {
    for (int side : {32, 256}) {
        CAPTURE(side);
        const ImageRGBA8 reference = uniform(side, side, kReference);
        DifferenceMap map = equal_map(side, side);
        set(map, 5, 5, PixelClass::unexplained, 6);
        const ImageRGBA8 out = diff_image(reference, map);
        CHECK(out.height > side + 50);
        CHECK(out.width == std::max(side, DiffImageOptions{}.min_width));
        // The legend is not uniform: swatches and text in several colours.
        std::set<Px> colours;
        for (int row = side; row < out.height; ++row) {
            for (int x = 0; x < out.width; ++x) colours.insert(px(out, x, row));
        }
        CHECK(colours.size() > 10);
        CHECK(colours.count(Px{235, 235, 235, 255}) == 1);  // the text's ink
        // Right of a narrow picture, background.
        if (side == 32) CHECK(px(out, 100, 10) == Px{20, 20, 24, 255});
    }
}

TEST_CASE("diff image: float buckets and an empty map draw a legend too") {
    const ImageRGBA8 reference = uniform(40, 30, kReference);
    DifferenceMap map = equal_map(40, 30);
    map.buckets.clear();
    double low = 0.0;
    for (double high : {1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1, 1.0, std::numeric_limits<double>::infinity()}) {
        map.buckets.push_back({low, high});
        low = high;
    }
    map.unit = "absolute";
    set(map, 3, 3, PixelClass::unexplained, 9);
    const ImageRGBA8 out = diff_image(reference, map);
    CHECK(px(out, 3, 3) == Px{255, 0, 255, 255});
    CHECK(out.height > 30);

    const ImageRGBA8 empty = diff_image(ImageRGBA8{}, DifferenceMap{});
    CHECK(empty.width == DiffImageOptions{}.min_width);
    CHECK(empty.height > 0);
}

TEST_CASE("diff image: the crop magnifies the window with the most unexplained pixels, framed on the picture") {
    const ImageRGBA8 reference = uniform(100, 80, kReference);
    DifferenceMap map = equal_map(100, 80);
    for (int row = 40; row <= 42; ++row) {
        for (int x = 60; x <= 62; ++x) set(map, x, row, PixelClass::unexplained, 8);
    }
    set(map, 5, 5, PixelClass::unexplained, 9);                 // alone: fewer than the cluster
    set(map, 80, 10, PixelClass::explained_by_position, 4);
    DiffImageOptions options;
    options.crop_scale = 4;
    options.crop_size = 16;
    options.min_width = 0;
    const ImageRGBA8 out = diff_image(reference, map, options);
    const ImageRGBA8 plain = diff_image(reference, map, DiffImageOptions{});

    // Picture 100, gap 4, frame 1 + 64 + 1.
    REQUIRE(out.width == 100 + 4 + 64 + 2);
    CHECK(out.height > 80);
    // The window holds the cluster, centred: x = 60 - (16 - 3) / 2 = 54, row = 40 - 6 = 34.
    const int wx = 54, wrow = 34, cx = 105, cy = 1;
    for (int y = 0; y < 64; ++y) {
        for (int x = 0; x < 64; ++x) {
            if (px(out, cx + x, cy + y) != px(plain, wx + x / 4, wrow + y / 4)) {
                FAIL_CHECK("crop pixel " << x << "," << y << " is not the picture's");
                return;
            }
        }
    }
    CHECK(px(out, cx + 4 * 6, cy + 4 * 6) == px(plain, 60, 40));
    CHECK(px(out, cx + 4 * 6, cy + 4 * 6) != kDimmed);
    const Px frame = {0, 255, 160, 255};
    // Around the crop.
    CHECK(px(out, cx - 1, 0) == frame);
    CHECK(px(out, cx + 64, 30) == frame);
    CHECK(px(out, cx + 10, cy + 64) == frame);
    // On the picture, just outside the window [54, 70) x [34, 50).
    CHECK(px(out, wx - 1, 45) == frame);
    CHECK(px(out, wx + 16, 45) == frame);
    CHECK(px(out, 57, wrow - 1) == frame);
    CHECK(px(out, 57, wrow + 16) == frame);
    CHECK(px(out, wx, 45) == kDimmed);
    // Elsewhere the picture is the plain one's.
    CHECK(px(out, 5, 5) == px(plain, 5, 5));
    CHECK(px(out, 80, 10) == px(plain, 80, 10));
    // Right of the picture, above and below the crop's frame: background.
    CHECK(px(out, 102, 40) == Px{20, 20, 24, 255});
}

TEST_CASE("diff image: among windows as bad, the first in reading order") {
    const ImageRGBA8 reference = uniform(120, 90, kReference);
    DifferenceMap map = equal_map(120, 90);
    set(map, 100, 20, PixelClass::unexplained, 9);  // upper right
    set(map, 20, 70, PixelClass::unexplained, 9);   // lower left: later in reading order
    DiffImageOptions options;
    options.crop_scale = 2;
    options.crop_size = 9;
    options.marker_radius = 0;
    const ImageRGBA8 out = diff_image(reference, map, options);
    // Window centred on (100, 20): [96, 105) x [16, 25); the pixel is at crop (4, 4).
    const int cx = 120 + 4 + 1, cy = 1;
    CHECK(px(out, cx + 8, cy + 8) == Px{255, 0, 255, 255});
    CHECK(px(out, cx + 9, cy + 9) == Px{255, 0, 255, 255});
    CHECK(px(out, cx + 7, cy + 8) == kDimmed);
    const Px frame = {0, 255, 160, 255};
    CHECK(px(out, 95, 20) == frame);
    CHECK(px(out, 19, 70) != frame);

    // A window larger than the image is clipped to it, at the origin.
    options.crop_size = 500;
    const ImageRGBA8 whole = diff_image(reference, map, options);
    CHECK(whole.width == 120 + 4 + 240 + 2);
    CHECK(px(whole, cx + 200, cy + 40) == px(out, 100, 20));
}

TEST_CASE("diff image: sizes, maps and options are checked") {
    const ImageRGBA8 reference = uniform(10, 10, kReference);
    CHECK_THROWS_AS(diff_image(reference, equal_map(10, 11)), InputError);
    CHECK_THROWS_AS(diff_image(uniform(11, 10, kReference), equal_map(10, 10)), InputError);
    DifferenceMap short_map = equal_map(10, 10);
    short_map.classes.pop_back();
    CHECK_THROWS_AS(diff_image(reference, short_map), InputError);
    DifferenceMap beyond = equal_map(10, 10);
    set(beyond, 1, 1, PixelClass::unexplained, 10);  // 9 buckets
    CHECK_THROWS_AS(diff_image(reference, beyond), InputError);
    DiffImageOptions bad;
    bad.crop_scale = -1;
    CHECK_THROWS_AS(diff_image(reference, equal_map(10, 10), bad), InputError);
    bad = {};
    bad.reference_weight = 257;
    CHECK_THROWS_AS(diff_image(reference, equal_map(10, 10), bad), InputError);
}

TEST_CASE("diff image: the same inputs give the same bytes") {
    ImageRGBA8 reference(97, 61);
    for (std::size_t i = 0; i < reference.pixels.size(); ++i) reference.pixels[i] = static_cast<std::uint8_t>(i * 37 % 251);
    DifferenceMap map = equal_map(97, 61);
    for (int i = 0; i < 97 * 61; i += 13) {
        map.classes[i] = static_cast<PixelClass>(i % 4);
        map.magnitudes[i] = map.classes[i] == PixelClass::equal ? 0 : static_cast<std::uint8_t>(1 + i % 9);
    }
    DiffImageOptions options;
    options.crop_scale = 3;
    const ImageRGBA8 a = diff_image(reference, map, options);
    const ImageRGBA8 b = diff_image(reference, map, options);
    CHECK(a.width == b.width);
    CHECK(a.height == b.height);
    CHECK(a.pixels == b.pixels);
}
