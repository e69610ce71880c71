#pragma once
// A picture of a comparison that a person can read: where the images differ, how badly, and
// which differences the verdict counts, drawn over the reference so that one can see WHAT
// differs (an edge, a face, the background). Made for `baryviz compare --diff` and the golden
// checks' failure reports; it works on a DifferenceMap (difference_map.hpp) and does not
// compare anything itself.
//
// What it draws, top-left first (PNG layout, row 0 at the top):
//  - THE PICTURE, at (0, 0), exactly the map's size, so that pixel (x, row) of the output is
//    pixel (x, row) of the comparison:
//      equal pixels                the reference dimmed to grey: integer luma
//                                  (77 R + 150 G + 29 B) >> 8, mixed toward `background` as
//                                  (background * (256 - w) + luma * w) >> 8, w =
//                                  reference_weight; alpha is ignored (the output is opaque);
//      within_threshold            that grey mixed toward `within_threshold_tint` by
//                                  tint_weight / 256: a faint tint, forgiven but visible;
//      explained_by_position       a blue-to-cyan ramp by magnitude bucket;
//      unexplained                 a bright yellow -> orange -> red -> magenta ramp by
//                                  magnitude bucket (bucket 1 yellow, the last bucket magenta);
//    Ramps run over ALL of map.buckets, so one colour means one bucket in every diff image of
//    the same kind of map (8-bit maps have 9 buckets).
//  - MARKERS: a 1-pixel square ring in `marker_color` at Chebyshev distance `marker_radius`
//    from the nearest unexplained pixel, so an isolated wrong pixel becomes a 5x5 target at
//    the default radius 2 with its ring of dimmed pixels around it (the pixel keeps its own
//    colour and its 8 neighbours keep theirs). A cluster gets one outline around the whole
//    cluster, not a ring per pixel. Why rings and not a bounding box: a box says "somewhere in
//    here", which at 256x256 with two distant wrong pixels is most of the image; a ring marks
//    each place and costs nothing where nothing is wrong. Markers are drawn on EQUAL pixels
//    only: they never hide a difference.
//  - THE CROP, when crop_scale > 0: the crop_size x crop_size window (clipped to the image)
//    holding the most unexplained pixels (then the most explained ones; ties go to the first
//    window in reading order, top row first, then leftmost), then centred on the unexplained
//    pixels it holds (explained ones if it holds none; it still holds them all, so the worst
//    cluster sits in the middle of the crop, not in its corner), taken from the picture above
//    (with its markers) and magnified crop_scale times by pixel replication, with its top-left
//    at (map.width + crop_gap + 1, 1) and a 1-pixel `frame_color` frame around it; the same
//    frame is drawn on the picture just outside the window (clipped to the image, on equal
//    pixels only).
//  - THE LEGEND, below the picture (and the crop), on `background`: a swatch, name and pixel
//    count for each class; then "largest channel difference (<map.unit>)" and one row per
//    bucket of map.buckets: the unexplained and the explained swatch, the bucket's range and
//    how many unexplained pixels (white) and explained ones (in the explained hue) it holds
//    ("-" and a faint range for none; within_threshold pixels are only counted in the class
//    row).
//    Ranges are half-open (low, high]: with integer bounds they are written as the levels they
//    hold ("<=1", "2", "3-4", ..., "129-255"), otherwise with 3 significant digits as
//    "<=1e-7", "1e-7..1e-6", ..., "0.1..1", ">1" (an infinite upper end).
//    Rows flow into as many columns as the width allows, top to bottom then left to right;
//    the canvas is at least `min_width` wide so that the legend of a 32-pixel image stays
//    legible (the extra width right of a narrow picture is background).
//
// Every pixel comes from integer arithmetic on the inputs and the options (the labels'
// numbers are printed with std::to_chars, which does not depend on the locale): the same
// inputs give the same bytes on every machine. Text is text.hpp's, at legend_scale pixels per
// font unit (0: 1 below 512 pixels of canvas width, 2 from there).
//
// What it does not do: compare (a DifferenceMap says what was found), show the test image
// (only the reference, greyed, and the classes over it), scale the picture itself, or pick a
// threshold. Vertical and horizontal positions of the legend's contents are not part of the
// interface; the picture's and the crop's positions above are.
#include "baryviz/image/difference_map.hpp"
#include "baryviz/image/image.hpp"

#include <array>
#include <cstdint>

namespace baryviz {

struct DiffImageOptions {
    using Rgb = std::array<std::uint8_t, 3>;

    Rgb background = {20, 20, 24};      // canvas, legend, and what the reference is dimmed toward
    int reference_weight = 112;         // share of the reference's luma in equal pixels, 0..256
    Rgb within_threshold_tint = {60, 200, 110};
    int tint_weight = 72;               // 0..256; 0 draws within_threshold pixels as equal ones
    Rgb explained_low = {40, 90, 255};  // explained_by_position, bucket 1 ...
    Rgb explained_high = {0, 240, 255}; // ... to the last bucket
    std::array<Rgb, 4> unexplained_ramp = {{{255, 255, 0}, {255, 140, 0}, {255, 0, 0}, {255, 0, 255}}};

    int marker_radius = 2;              // 0 draws no markers; at most 16
    Rgb marker_color = {255, 255, 255};

    int crop_scale = 0;                 // 0: no crop; else 1..16 output pixels per map pixel
    int crop_size = 32;                 // side of the window, >= 1 (clipped to the image)
    int crop_gap = 4;                   // background between the picture and the crop's frame, >= 0
    Rgb frame_color = {0, 255, 160};

    int legend_scale = 0;               // 0: automatic (see above); else 1..8
    int min_width = 176;                // the canvas's least width, >= 0
};

// The diff image of `map` over `reference`, the reference image converted to 8 bits for
// display (the golden image, not the one under test). Throws InputError when the reference's
// size is not the map's, the map is inconsistent (vectors not width * height long, a
// magnitude beyond map.buckets), or an option is out of range.
ImageRGBA8 diff_image(const ImageRGBA8& reference, const DifferenceMap& map, const DiffImageOptions& options = {});

}  // namespace baryviz
