#pragma once
// Reading and writing PNG files (stb_image / stb_image_write).
//
// Conventions (see image.hpp): row 0 of an ImageRGBA8 is the TOP row of the PNG, pixels are
// RGBA with 8 bits a channel. No vertical flip happens here; the framebuffer's bottom-up rows
// are converted once, when it is read back.
//
// Errors caused by the file (missing, unreadable, not a PNG, truncated or corrupt, too large,
// unwritable path) are thrown as baryviz::InputError with a one-line message naming the file.
#include "baryviz/image/image.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace baryviz {

// Largest image read_png accepts or write_png writes: each side at most kMaxImageSide pixels and
// at most kMaxImagePixels pixels in all (1 GiB of RGBA8). Anything bigger is refused as absurd.
inline constexpr int kMaxImageSide = 32768;
inline constexpr long long kMaxImagePixels = 1LL << 28;

// Reads a PNG of any colour type (grey, grey+alpha, RGB, RGBA, palette) and converts it to RGBA8:
// grey g becomes (g, g, g, 255), a missing alpha channel becomes 255, 16-bit channels keep their
// high byte. Only PNG files are accepted (the 8-byte signature is checked), even though
// stb_image could decode other formats.
ImageRGBA8 read_png(const std::string& path);

// Decodes PNG bytes already in memory; `name` is the file name used in error messages.
ImageRGBA8 decode_png(const std::vector<std::uint8_t>& bytes, const std::string& name);

// Encodes an image as an 8-bit RGBA PNG. The bytes depend only on the pixels (and on the stb
// version linked): the same image always gives the same bytes. Throws InputError when the image
// is empty, larger than the limits above, or its pixel buffer does not hold width*height*4 bytes.
std::vector<std::uint8_t> encode_png(const ImageRGBA8& image, const std::string& name = "image");

// Writes encode_png(image) to `path` atomically (util/atomic_file.hpp): on any failure no file,
// and no temporary file, is left behind, and an existing file at `path` is untouched.
void write_png(const std::string& path, const ImageRGBA8& image);

}  // namespace baryviz
