// PNG reading and writing with stb_image and stb_image_write, and 16-bit writing with libpng.
// stb's implementations come compiled from Debian's libstb (linked PRIVATE into baryviz_image),
// so this file only includes the declarations and must not define STB_IMAGE_IMPLEMENTATION /
// STB_IMAGE_WRITE_IMPLEMENTATION.
#include "baryviz/image/png.hpp"

#include "file_bytes.hpp"

#include "baryviz/util/atomic_file.hpp"
#include "baryviz/util/error.hpp"
#include "baryviz/util/message.hpp"

#include <png.h>
#include <stb_image.h>
#include <stb_image_write.h>
#include <zlib.h>

#include <array>
#include <climits>
#include <cstdlib>
#include <csetjmp>
#include <initializer_list>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string_view>
#include <vector>

namespace baryviz {
namespace {

// Names in messages: printable (control bytes as \xNN) and capped (util/message.hpp).
std::string quoted(const std::string& name) { return quoted_text(name); }
using detail::size_text;

constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};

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

// stb_image's failure reasons are terse internal strings ("outofmem", "bad png sig", even "no
// SOI", a JPEG one, left over from its format probing): said here as what they mean for a PNG.
std::string stb_failure_message(const std::string& name) {
    const char* raw = stbi_failure_reason();
    const std::string reason = raw != nullptr ? raw : "";
    const std::string file = quoted(name);
    const auto is = [&](std::initializer_list<const char*> list) {
        for (const char* r : list) {
            if (reason == r) return true;
        }
        return false;
    };
    if (is({"outofmem"})) return file + " is too large to decode (out of memory)";
    if (is({"too large"})) return file + " is too large to decode";
    if (is({"bad png sig", "no SOI", "unknown image type", "not PNG"})) {
        return file + " is not a PNG file stb_image can read (unrecognised header)";
    }
    if (is({"first not IHDR", "multiple IHDR", "bad IHDR len", "1/2/4/8/16-bit only", "bad ctype", "bad comp method",
            "bad filter method", "bad interlace method", "0-pixel image", "invalid width"})) {
        return file + ": corrupt PNG (invalid IHDR header: " + reason + ")";
    }
    if (is({"invalid PLTE", "no PLTE", "tRNS after IDAT", "tRNS before PLTE", "bad tRNS len", "tRNS with alpha"})) {
        return file + ": corrupt PNG (invalid palette or transparency chunk: " + reason + ")";
    }
    if (is({"no IDAT", "outofdata", "not enough pixels", "read past buffer", "output buffer limit"})) {
        return file + ": corrupt PNG (image data too short for the header's size: " + reason + ")";
    }
    if (is({"invalid filter"})) return file + ": corrupt PNG (invalid row filter type)";
    if (is({"bad zlib header", "no preset dict", "bad compression", "bad codelengths", "bad sizes", "bad huffman code",
            "bad dist", "zlib corrupt", "unexpected end", "bad block type"})) {
        return file + ": corrupt PNG (invalid compressed image data: " + reason + ")";
    }
    if (reason.size() > 4 && reason.compare(4, std::string::npos, " PNG chunk not known") == 0) {
        return file + ": unsupported PNG (unknown critical chunk " + quoted_text(reason.substr(0, 4)) + ")";
    }
    return file + ": corrupt PNG (stb_image: " + printable(reason) + ")";
}

struct StbFree {
    void operator()(unsigned char* p) const { stbi_image_free(p); }
};
struct StbFree16 {
    void operator()(stbi_us* p) const { stbi_image_free(p); }
};

void append_to_vector(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

// The passes of a PNG's image data: the whole image, or Adam7's seven sub-images (PNG §8.2).
struct Pass {
    std::uint32_t x0, y0, dx, dy;
};
constexpr Pass kWhole[] = {{0, 0, 1, 1}};
constexpr Pass kAdam7[] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                           {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};

// Bytes of the image data once inflated: per pass and row, a filter byte and the row's samples
// at `bits_per_pixel` (PNG §7.2, §8.2).
std::size_t filtered_size(std::uint32_t width, std::uint32_t height, int bits_per_pixel, bool interlaced) {
    const Pass* passes = interlaced ? kAdam7 : kWhole;
    const int pass_count = interlaced ? 7 : 1;
    std::size_t size = 0;
    for (int i = 0; i < pass_count; ++i) {
        const std::size_t w = (width - passes[i].x0 + passes[i].dx - 1) / passes[i].dx;
        const std::size_t h = (height - passes[i].y0 + passes[i].dy - 1) / passes[i].dy;
        if (w > 0 && h > 0) size += h * (1 + (w * static_cast<std::size_t>(bits_per_pixel) + 7) / 8);
    }
    return size;
}

// Deflate cannot expand its input more than 1032 times (a length-258 match costs at least 2 bits
// of a dynamic-Huffman block: 258 · 8 / 2 = 1032; RFC 1951 §3.2.5), so image data of C
// compressed bytes inflates to at most 1032 · C bytes. A header whose size needs more cannot be
// decoded whole -- the file is truncated or lies -- and is refused before stb_image allocates
// the image the header declares (a few hundred bytes could otherwise ask for gigabytes).
constexpr std::uint64_t kMaxDeflateRatio = 1032;

void check_image_data_size(const std::vector<std::uint8_t>& bytes, const std::string& name) {
    const std::uint32_t width = be32(bytes.data() + 16), height = be32(bytes.data() + 20);
    const int depth = bytes[24], color_type = bytes[25];
    const bool interlaced = bytes[28] == 1;
    int channels = 0;
    switch (color_type) {
        case 0: channels = 1; break;  // grey
        case 2: channels = 3; break;  // RGB
        case 3: channels = 1; break;  // palette index
        case 4: channels = 2; break;  // grey + alpha
        case 6: channels = 4; break;  // RGBA
        default: return;               // stb_image reports the colour type
    }
    if (!detail::image_size_is_sane(width, height) || depth < 1 || depth > 16) return;
    std::uint64_t compressed = 0;
    for (std::size_t pos = sizeof kPngSignature; bytes.size() - pos >= 12;) {  // the chunks are checked already
        const std::uint32_t length = be32(bytes.data() + pos);
        if (std::memcmp(bytes.data() + pos + 4, "IDAT", 4) == 0) compressed += length;
        if (std::memcmp(bytes.data() + pos + 4, "IEND", 4) == 0) break;
        pos += 12 + std::size_t{length};
    }
    const std::uint64_t needed = filtered_size(width, height, depth * channels, interlaced);
    if (needed > kMaxDeflateRatio * compressed) {
        throw InputError(quoted(name) + ": corrupt PNG (" + std::to_string(compressed) +
                         " bytes of compressed image data cannot inflate to the " + std::to_string(needed) + " bytes " +
                         size_text(width, height) + " needs; deflate expands at most 1032 times)");
    }
}

// stb_image maps a palette index past the PLTE chunk's last entry to whatever its uninitialised
// palette array holds (stb_image 2.27: `stbi_uc palette[1024]` on the stack, never cleared), so
// such a file would decode to undefined pixels. For a palette image the image data is inflated
// and unfiltered here and every index checked first; the file is refused when one is out of
// range. Data that does not inflate or unfilter cleanly is left to stb_image, which reports it.
void check_palette_indices(const std::vector<std::uint8_t>& bytes, const std::string& name) {
    if (bytes.size() < 33 || bytes[25] != 3) return;  // not a palette image (IHDR is checked already)
    const std::uint32_t width = be32(bytes.data() + 16), height = be32(bytes.data() + 20);
    const int depth = bytes[24];
    const bool interlaced = bytes[28] == 1;
    if (!detail::image_size_is_sane(width, height) || (depth != 1 && depth != 2 && depth != 4 && depth != 8)) return;
    std::size_t entries = 0;
    std::vector<std::uint8_t> compressed;
    for (std::size_t pos = sizeof kPngSignature; bytes.size() - pos >= 12;) {
        const std::uint32_t length = be32(bytes.data() + pos);
        const std::uint8_t* type = bytes.data() + pos + 4;
        if (std::memcmp(type, "PLTE", 4) == 0) entries = length / 3;
        if (std::memcmp(type, "IDAT", 4) == 0) compressed.insert(compressed.end(), type + 4, type + 4 + length);
        if (std::memcmp(type, "IEND", 4) == 0) break;
        pos += 12 + std::size_t{length};
    }
    if (entries == 0 || entries >= (std::size_t{1} << depth)) return;  // no PLTE (stb says so), or every index fits
    const Pass* passes = interlaced ? kAdam7 : kWhole;
    const int pass_count = interlaced ? 7 : 1;
    std::vector<std::uint8_t> raw(filtered_size(width, height, depth, interlaced));
    z_stream z{};
    if (inflateInit(&z) != Z_OK) return;
    z.next_in = compressed.data();
    z.avail_in = static_cast<uInt>(compressed.size());
    z.next_out = raw.data();
    z.avail_out = static_cast<uInt>(raw.size());
    const int status = inflate(&z, Z_FINISH);
    const bool complete = z.avail_out == 0 && (status == Z_STREAM_END || status == Z_OK || status == Z_BUF_ERROR);
    inflateEnd(&z);
    if (!complete) return;
    std::size_t at = 0;
    for (int i = 0; i < pass_count; ++i) {
        const std::size_t w = (width - passes[i].x0 + passes[i].dx - 1) / passes[i].dx;
        const std::size_t h = (height - passes[i].y0 + passes[i].dy - 1) / passes[i].dy;
        if (w == 0 || h == 0) continue;
        const std::size_t row_bytes = (w * static_cast<std::size_t>(depth) + 7) / 8;
        std::vector<std::uint8_t> prior(row_bytes, 0), row(row_bytes);
        for (std::size_t y = 0; y < h; ++y, at += 1 + row_bytes) {
            const std::uint8_t filter = raw[at];
            const std::uint8_t* in = raw.data() + at + 1;
            for (std::size_t k = 0; k < row_bytes; ++k) {  // a filter unit of 1 byte (bit depth <= 8)
                const int a = k > 0 ? row[k - 1] : 0, b = prior[k], c = k > 0 ? prior[k - 1] : 0;
                int predictor = 0;
                switch (filter) {
                    case 0: predictor = 0; break;
                    case 1: predictor = a; break;
                    case 2: predictor = b; break;
                    case 3: predictor = (a + b) / 2; break;
                    case 4: {
                        const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
                        predictor = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
                        break;
                    }
                    default: return;  // stb_image reports the invalid filter
                }
                row[k] = static_cast<std::uint8_t>(in[k] + predictor);
            }
            for (std::size_t x = 0; x < w; ++x) {
                const std::size_t bit = x * static_cast<std::size_t>(depth);
                const unsigned index = (row[bit / 8] >> (8 - depth - bit % 8)) & ((1u << depth) - 1);
                if (index >= entries) {
                    throw InputError(quoted(name) + ": corrupt PNG (palette index " + std::to_string(index) +
                                     " at pixel (" + std::to_string(passes[i].x0 + x * passes[i].dx) + ", " +
                                     std::to_string(passes[i].y0 + y * passes[i].dy) + ") is past the palette's " +
                                     std::to_string(entries) + " entries)");
                }
            }
            prior.swap(row);
        }
    }
}

// stb_image 2.27 copies a zero-length IDAT chunk met before any image data into its image-data
// buffer before it has allocated one: memcpy(NULL, p, 0), undefined behaviour that UBSan reports
// (found by tests/fuzz/fuzz_png.cpp in CI). An empty IDAT adds nothing to the zlib stream, which
// PNG splits across IDAT chunks at arbitrary boundaries (PNG §10.1), so stb_image is handed the
// file without its empty IDAT chunks: the same image. `storage` holds that copy when one is
// needed; the chunk list is checked already (check_chunks).
const std::vector<std::uint8_t>& without_empty_idat(const std::vector<std::uint8_t>& bytes,
                                                    std::vector<std::uint8_t>& storage) {
    const auto is_empty_idat = [&](std::size_t pos) {
        return be32(bytes.data() + pos) == 0 && std::memcmp(bytes.data() + pos + 4, "IDAT", 4) == 0;
    };
    bool any = false;
    std::size_t end = sizeof kPngSignature;
    for (; bytes.size() - end >= 12; end += 12 + std::size_t{be32(bytes.data() + end)}) {
        any = any || is_empty_idat(end);
        if (std::memcmp(bytes.data() + end + 4, "IEND", 4) == 0) break;
    }
    if (!any) return bytes;
    storage.assign(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(sizeof kPngSignature));
    for (std::size_t pos = sizeof kPngSignature; pos <= end; pos += 12 + std::size_t{be32(bytes.data() + pos)}) {
        if (is_empty_idat(pos)) continue;
        storage.insert(storage.end(), bytes.begin() + static_cast<std::ptrdiff_t>(pos),
                       bytes.begin() + static_cast<std::ptrdiff_t>(pos + 12 + be32(bytes.data() + pos)));
    }
    storage.insert(storage.end(), bytes.begin() + static_cast<std::ptrdiff_t>(end + 12), bytes.end());
    return storage;
}

// The checks both decoders make before stb_image sees the bytes: signature, chunks, size, the
// budget, the image data's size, the palette indices.
void check_png(const std::vector<std::uint8_t>& bytes, const std::string& name, const PngReadLimits& limits) {
    if (bytes.size() < sizeof kPngSignature || std::memcmp(bytes.data(), kPngSignature, sizeof kPngSignature) != 0) {
        throw InputError(quoted(name) + " is not a PNG file (bad signature)");
    }
    if (bytes.size() > static_cast<std::size_t>(INT_MAX)) {
        throw InputError(quoted(name) + ": PNG larger than 2 GiB");
    }
    check_chunks(bytes, name);
    // The bit depth and colour type must be a pair PNG allows (PNG §11.2.2): stb_image decodes
    // some it does not, e.g. grey + alpha at 2 bits, which parse_png_header -- and so every other
    // reader -- refuses (found by tests/fuzz/fuzz_png.cpp).
    (void)parse_png_header(bytes, name);
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(bytes.data(), static_cast<int>(bytes.size()), &width, &height, &channels)) {
        throw InputError(stb_failure_message(name));
    }
    if (!detail::image_size_is_sane(width, height)) {
        throw InputError(quoted(name) + ": " + detail::size_out_of_range(width, height));
    }
    const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
    if (pixels > limits.max_pixels) {
        throw InputError(quoted(name) + ": " + size_text(width, height) + " is " + std::to_string(pixels) +
                         " pixels, more than the limit of " + std::to_string(limits.max_pixels) +
                         " for a PNG (PngReadLimits::max_pixels, or baryviz --max-image-pixels N)");
    }
    check_image_data_size(bytes, name);
    check_palette_indices(bytes, name);
    // Row 0 of the PNG stays row 0 of the image, whatever another caller set globally.
    stbi_set_flip_vertically_on_load_thread(0);
}

}  // namespace

ImageRGBA8 decode_png(const std::vector<std::uint8_t>& bytes, const std::string& name, const PngReadLimits& limits) {
    check_png(bytes, name, limits);
    std::vector<std::uint8_t> storage;
    const std::vector<std::uint8_t>& input = without_empty_idat(bytes, storage);
    int width = 0, height = 0, channels = 0;
    std::unique_ptr<unsigned char, StbFree> decoded(
        stbi_load_from_memory(input.data(), static_cast<int>(input.size()), &width, &height, &channels, 4));
    if (!decoded) {
        throw InputError(stb_failure_message(name));
    }
    ImageRGBA8 image(width, height);
    std::memcpy(image.pixels.data(), decoded.get(), image.pixels.size());
    return image;
}

ImageRGBA8 read_png(const std::string& path, const PngReadLimits& limits) {
    return decode_png(detail::read_whole_file(path), path, limits);
}

std::vector<std::uint8_t> encode_png(const ImageRGBA8& image, const std::string& name) {
    detail::check_writable(image, name, "bytes");
    const std::size_t expected = image.pixels.size();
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

// --- 16 bits a channel ----------------------------------------------------------------------

ImageRGBA16 decode_png16(const std::vector<std::uint8_t>& bytes, const std::string& name, const PngReadLimits& limits) {
    check_png(bytes, name, limits);
    std::vector<std::uint8_t> storage;
    const std::vector<std::uint8_t>& input = without_empty_idat(bytes, storage);
    int width = 0, height = 0, channels = 0;
    // stb_image widens samples of fewer bits exactly: to 8 bits by replication (×255, ×85, ×17
    // for 1, 2, 4 bits), then 8 -> 16 as (v << 8) | v = v × 257.
    std::unique_ptr<stbi_us, StbFree16> decoded(
        stbi_load_16_from_memory(input.data(), static_cast<int>(input.size()), &width, &height, &channels, 4));
    if (!decoded) {
        throw InputError(stb_failure_message(name));
    }
    ImageRGBA16 image(width, height);
    std::memcpy(image.pixels.data(), decoded.get(), image.pixels.size() * sizeof(std::uint16_t));
    return image;
}

ImageRGBA16 read_png16(const std::string& path, const PngReadLimits& limits) {
    return decode_png16(detail::read_whole_file(path), path, limits);
}

namespace {

// libpng reports errors through a callback that must not return: it records the message and
// longjmps back to write_png16_rows's setjmp. No C++ exception ever crosses libpng's C frames.
struct PngWriteContext {
    std::vector<std::uint8_t>* out = nullptr;
    char message[200] = {};
};

void png_error_longjmp(png_structp png, png_const_charp message) {
    auto* context = static_cast<PngWriteContext*>(png_get_error_ptr(png));
    std::snprintf(context->message, sizeof context->message, "%s", message != nullptr ? message : "unknown error");
    for (char& c : context->message) {
        if (c == '\n' || c == '\r') c = ' ';  // one line
    }
    png_longjmp(png, 1);
}

void png_ignore_warning(png_structp, png_const_charp) {}

void png_append(png_structp png, png_bytep data, png_size_t length) {
    auto* context = static_cast<PngWriteContext*>(png_get_io_ptr(png));
    try {
        context->out->insert(context->out->end(), data, data + length);
    } catch (...) {
        png_error(png, "out of memory");
    }
}

void png_no_flush(png_structp) {}

// Everything between setjmp and a possible longjmp: only trivially destructible locals, so
// nothing is skipped when libpng jumps back. Returns false after an error.
bool write_png16_rows(png_structp png, png_infop info, const ImageRGBA16& image, bool grey, std::uint8_t* row) {
    if (setjmp(png_jmpbuf(png))) return false;
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 16,
                 grey ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // Fixed settings (not libpng's defaults, which a distribution could change).
    png_set_compression_level(png, 6);
    png_set_compression_strategy(png, Z_DEFAULT_STRATEGY);
    png_set_compression_mem_level(png, 8);
    png_set_compression_window_bits(png, 15);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_ALL_FILTERS);
    png_write_info(png, info);
    const std::size_t samples = static_cast<std::size_t>(image.width) * (grey ? 1 : 4);
    const std::size_t stride = grey ? 4 : 1;  // grey: the R of every pixel
    for (int y = 0; y < image.height; ++y) {
        const std::uint16_t* in = image.at(0, y);
        for (std::size_t i = 0; i < samples; ++i) {  // PNG samples are big-endian
            const std::uint16_t v = in[i * stride];
            row[2 * i] = static_cast<std::uint8_t>(v >> 8);
            row[2 * i + 1] = static_cast<std::uint8_t>(v & 0xFF);
        }
        png_write_row(png, row);
    }
    png_write_end(png, nullptr);
    return true;
}

struct PngWriteStruct {
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngWriteStruct() { png_destroy_write_struct(&png, info != nullptr ? &info : nullptr); }
};

}  // namespace

std::vector<std::uint8_t> encode_png16(const ImageRGBA16& image, const std::string& name, Png16Channels channels) {
    detail::check_writable(image, name, "samples");
    const std::size_t expected = image.pixels.size();
    std::vector<std::uint8_t> out;
    out.reserve(expected + 1024);
    std::vector<std::uint8_t> row(static_cast<std::size_t>(image.width) * 8);
    PngWriteContext context;
    context.out = &out;
    PngWriteStruct s;
    s.png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &context, png_error_longjmp, png_ignore_warning);
    if (s.png == nullptr) throw InputError("cannot write " + quoted(name) + ": libpng could not be initialised");
    s.info = png_create_info_struct(s.png);
    if (s.info == nullptr) throw InputError("cannot write " + quoted(name) + ": libpng could not be initialised");
    png_set_write_fn(s.png, &context, png_append, png_no_flush);
    if (!write_png16_rows(s.png, s.info, image, channels == Png16Channels::grey, row.data())) {
        throw InputError("cannot write " + quoted(name) + ": 16-bit PNG encoding failed (" + context.message + ")");
    }
    return out;
}

void write_png16(const std::string& path, const ImageRGBA16& image, Png16Channels channels) {
    const std::vector<std::uint8_t> bytes = encode_png16(image, path, channels);
    write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

// --- The header -------------------------------------------------------------------------------

int PngHeader::channels() const {
    switch (color_type) {
        case 0: return 1;
        case 4: return 2;
        case 6: return 4;
        default: return 3;  // 2 RGB, 3 palette
    }
}

PngHeader parse_png_header(const std::vector<std::uint8_t>& bytes, const std::string& name) {
    if (bytes.size() < sizeof kPngSignature || std::memcmp(bytes.data(), kPngSignature, sizeof kPngSignature) != 0) {
        throw InputError(quoted(name) + " is not a PNG file (bad signature)");
    }
    if (bytes.size() < 33) throw InputError(quoted(name) + ": truncated PNG (no complete IHDR chunk)");
    if (be32(bytes.data() + 8) != 13 || std::memcmp(bytes.data() + 12, "IHDR", 4) != 0) {
        throw InputError(quoted(name) + ": corrupt PNG (first chunk is not a 13-byte IHDR)");
    }
    const std::uint32_t width = be32(bytes.data() + 16), height = be32(bytes.data() + 20);
    if (width == 0 || height == 0 || width > 0x7FFFFFFFu || height > 0x7FFFFFFFu) {
        throw InputError(quoted(name) + ": corrupt PNG (IHDR size " + size_text(width, height) + ")");
    }
    PngHeader h;
    h.width = static_cast<int>(width);
    h.height = static_cast<int>(height);
    h.bit_depth = bytes[24];
    h.color_type = bytes[25];
    const int d = h.bit_depth;
    bool valid = false;
    switch (h.color_type) {
        case 0: valid = d == 1 || d == 2 || d == 4 || d == 8 || d == 16; break;
        case 3: valid = d == 1 || d == 2 || d == 4 || d == 8; break;
        case 2: case 4: case 6: valid = d == 8 || d == 16; break;
        default: break;
    }
    if (!valid) {
        throw InputError(quoted(name) + ": corrupt PNG (bit depth " + std::to_string(d) + " with colour type " +
                         std::to_string(h.color_type) + ")");
    }
    return h;
}

PngHeader read_png_header(const std::string& path) { return parse_png_header(detail::read_file_prefix(path, 33), path); }

}  // namespace baryviz
