#pragma once
// Reading and writing PFM (Portable Float Map) files: 32-bit float pixels, as HDR tools, depth
// dumps and GPU capture tools write them (https://pauldebevec.com/Research/HDR/PFM/).
//
// A PFM file is a text header and raw floats:
//   "PF" (RGB) | "Pf" (grey) | "PF4" (RGBA), whitespace, width, whitespace, height, whitespace,
//   scale, ONE whitespace byte (usually a newline), then width * height * channels floats.
// "PF4" is an EXTENSION of the format (libcgt and a few renderers write it); other readers may
// refuse it. The sign of the scale gives the byte order of the floats: negative little-endian,
// positive big-endian; its magnitude is kept in PfmHeader but not applied to the pixels.
//
// Conventions (see image.hpp): PFM stores rows BOTTOM to top; they are flipped on reading and on
// writing, so row 0 of the ImageRGBA32F is always the top row. Grey g is read as (g, g, g, 1),
// RGB as (r, g, b, 1). Float values are kept exactly as stored: NaN, infinities and values
// outside [0, 1] pass through (to_rgba8 / to_rgba16 in convert.hpp clamp them for display).
//
// What the reader accepts (everything else is an InputError with a one-line message naming the
// file): the magic token exactly "PF", "Pf" or "PF4"; between header tokens any run of spaces,
// tabs, CR and LF, and '#' comments up to the end of their line (as netpbm's PNM headers allow);
// width and height plain decimal digits within the limits of image.hpp; a scale that is a finite,
// non-zero decimal number; after the scale exactly one whitespace byte (or CR LF); then exactly
// the pixel data: a file that stops early is "truncated", bytes after the data are refused as
// "trailing bytes" (they usually mean a wrong channel count or size in the header).
#include "baryviz/image/image.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace baryviz {

// Which channels a PFM file stores.
enum class PfmChannels : std::uint8_t {
    grey,  // "Pf": one float a pixel (depth images); written from the R channel
    rgb,   // "PF": three floats a pixel; alpha dropped on writing, read as 1
    rgba,  // "PF4": four floats a pixel (an extension, see above)
};

// "Pf", "PF" or "PF4".
const char* pfm_magic(PfmChannels channels);
// 1, 3 or 4.
int pfm_channel_count(PfmChannels channels);

// What a PFM header says.
struct PfmHeader {
    PfmChannels channels = PfmChannels::rgb;
    int width = 0;
    int height = 0;
    float scale = -1.0f;        // as written; its sign is the byte order
    bool little_endian = true;  // scale < 0
    std::size_t data_offset = 0;  // where the floats start
};

// Parses and checks the header of PFM bytes, and that the rest of the bytes is exactly the pixel
// data it announces. Throws InputError otherwise (see the rules above).
PfmHeader parse_pfm_header(const std::vector<std::uint8_t>& bytes, const std::string& name);

// Decodes PFM bytes in memory (either byte order); `name` is the file name used in error
// messages. When `header` is given, it receives the parsed header.
ImageRGBA32F decode_pfm(const std::vector<std::uint8_t>& bytes, const std::string& name,
                        PfmHeader* header = nullptr);

// Reads a PFM file: "PF", "Pf" or "PF4", either byte order.
ImageRGBA32F read_pfm(const std::string& path, PfmHeader* header = nullptr);

// Encodes an image as PFM: the header "<magic>\n<width> <height>\n-1\n" and little-endian floats,
// bottom row first. `channels` picks what is stored: grey stores R (a depth image has the depth
// in R, G and B), rgb drops alpha, rgba keeps all four. Floats are stored bit for bit (NaN
// payloads included). Throws InputError when the image is empty, beyond the limits of image.hpp,
// or its pixel buffer does not hold width*height*4 floats.
std::vector<std::uint8_t> encode_pfm(const ImageRGBA32F& image, PfmChannels channels, const std::string& name = "image");

// Writes encode_pfm(image, channels) to `path` atomically (util/atomic_file.hpp), as write_png.
void write_pfm(const std::string& path, const ImageRGBA32F& image, PfmChannels channels);

// rgba when some alpha differs from 1 (NaN included), rgb otherwise: the smallest file that keeps
// every channel of the image.
PfmChannels pfm_channels_for(const ImageRGBA32F& image);

}  // namespace baryviz
