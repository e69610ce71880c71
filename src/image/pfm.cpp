// PFM reading and writing (pfm.hpp): a hand-written parser, since no Debian package reads PFM.
#include "baryviz/image/pfm.hpp"

#include "file_bytes.hpp"

#include "baryviz/util/atomic_file.hpp"
#include "baryviz/util/error.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <string_view>

namespace baryviz {
namespace {

using detail::quoted;

bool is_space(std::uint8_t c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
bool ends_token(std::uint8_t c) { return is_space(c) || c == '#'; }

// A token for a message: printable ASCII as is, anything else as \xNN, at most 16 bytes.
std::string printable(std::string_view token) {
    std::string out;
    for (std::size_t i = 0; i < token.size() && i < 16; ++i) {
        const auto c = static_cast<unsigned char>(token[i]);
        if (c >= 0x20 && c < 0x7F && c != '\'') {
            out += static_cast<char>(c);
        } else {
            static const char* hex = "0123456789abcdef";
            out += "\\x";
            out += hex[c >> 4];
            out += hex[c & 15];
        }
    }
    if (token.size() > 16) out += "...";
    return out;
}

class HeaderReader {
public:
    HeaderReader(const std::vector<std::uint8_t>& bytes, const std::string& name) : bytes_(bytes), name_(name) {}

    [[noreturn]] void fail(const std::string& what) const { throw InputError(quoted(name_) + ": " + what); }

    // Whitespace and '#' comments (to the end of their line) before the next token.
    void skip_separators(const char* before) {
        const std::size_t start = pos_;
        while (pos_ < bytes_.size()) {
            if (is_space(bytes_[pos_])) {
                ++pos_;
            } else if (bytes_[pos_] == '#') {
                while (pos_ < bytes_.size() && bytes_[pos_] != '\n' && bytes_[pos_] != '\r') ++pos_;
            } else {
                break;
            }
        }
        if (pos_ == bytes_.size()) fail(std::string("truncated PFM header (file ends before the ") + before + ")");
        if (pos_ == start) fail(std::string("bad PFM header (no whitespace before the ") + before + ")");
    }

    // Bytes up to the next whitespace, '#' or the end of the data.
    std::string_view token() {
        const std::size_t start = pos_;
        while (pos_ < bytes_.size() && !ends_token(bytes_[pos_])) ++pos_;
        return {reinterpret_cast<const char*>(bytes_.data()) + start, pos_ - start};
    }

    int dimension(const char* what) {
        const std::string_view t = token();
        bool digits = !t.empty();
        for (char c : t) digits = digits && c >= '0' && c <= '9';
        if (!digits) fail(std::string("bad PFM header (") + what + " '" + printable(t) + "' is not a whole number)");
        if (t.size() > 9) fail(std::string("PFM ") + what + " " + printable(t) + " is out of range");
        int value = 0;
        std::from_chars(t.data(), t.data() + t.size(), value);
        return value;
    }

    std::size_t pos_ = 0;
    const std::vector<std::uint8_t>& bytes_;
    const std::string& name_;
};

std::uint32_t load32(const std::uint8_t* p, bool little_endian) {
    if (little_endian) {
        return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[3]} << 24);
    }
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) | std::uint32_t{p[3]};
}

}  // namespace

const char* pfm_magic(PfmChannels channels) {
    switch (channels) {
        case PfmChannels::grey: return "Pf";
        case PfmChannels::rgb: return "PF";
        case PfmChannels::rgba: return "PF4";
    }
    return "PF";
}

int pfm_channel_count(PfmChannels channels) {
    switch (channels) {
        case PfmChannels::grey: return 1;
        case PfmChannels::rgb: return 3;
        case PfmChannels::rgba: return 4;
    }
    return 3;
}

PfmHeader parse_pfm_header(const std::vector<std::uint8_t>& bytes, const std::string& name) {
    HeaderReader r(bytes, name);
    PfmHeader h;
    const std::string_view magic = r.token();
    if (magic == "PF") {
        h.channels = PfmChannels::rgb;
    } else if (magic == "Pf") {
        h.channels = PfmChannels::grey;
    } else if (magic == "PF4") {
        h.channels = PfmChannels::rgba;
    } else {
        throw InputError(quoted(name) + " is not a PFM file (magic '" + printable(magic) + "', expected PF, Pf or PF4)");
    }
    r.skip_separators("width");
    h.width = r.dimension("width");
    r.skip_separators("height");
    h.height = r.dimension("height");
    if (!detail::image_size_is_sane(h.width, h.height)) r.fail(detail::size_out_of_range(h.width, h.height));
    r.skip_separators("scale");
    const std::string_view scale = r.token();
    float value = 0.0f;
    const auto [end, ec] = std::from_chars(scale.data(), scale.data() + scale.size(), value);
    if (ec != std::errc() || end != scale.data() + scale.size() || !std::isfinite(value) || value == 0.0f) {
        r.fail("bad PFM scale '" + printable(scale) + "' (expected a finite, non-zero number: negative for "
               "little-endian, positive for big-endian)");
    }
    h.scale = value;
    h.little_endian = value < 0.0f;
    std::size_t pos = r.pos_;
    if (pos == bytes.size()) r.fail("truncated PFM (no pixel data after the header)");
    if (!is_space(bytes[pos])) r.fail("bad PFM header (the scale must be followed by one whitespace byte, not a comment)");
    const std::size_t needed = static_cast<std::size_t>(h.width) * static_cast<std::size_t>(h.height) *
                               static_cast<std::size_t>(pfm_channel_count(h.channels)) * 4;
    ++pos;
    // CR LF after the scale (a file written in text mode on Windows) when the sizes say so.
    if (bytes[pos - 1] == '\r' && pos < bytes.size() && bytes[pos] == '\n' && bytes.size() - pos == needed + 1) ++pos;
    const std::size_t available = bytes.size() - pos;
    if (available < needed) {
        r.fail("truncated PFM (" + std::string(pfm_magic(h.channels)) + " " + detail::size_text(h.width, h.height) +
               " needs " + std::to_string(needed) + " bytes of pixel data, the file has " + std::to_string(available) + ")");
    }
    if (available > needed) {
        r.fail(std::to_string(available - needed) + " trailing bytes after the pixel data of " +
               std::string(pfm_magic(h.channels)) + " " + detail::size_text(h.width, h.height) +
               " (wrong size or channel count in the header?)");
    }
    h.data_offset = pos;
    return h;
}

ImageRGBA32F decode_pfm(const std::vector<std::uint8_t>& bytes, const std::string& name, PfmHeader* header) {
    const PfmHeader h = parse_pfm_header(bytes, name);
    if (header != nullptr) *header = h;
    const int n = pfm_channel_count(h.channels);
    ImageRGBA32F image = ImageRGBA32F::uninitialized(h.width, h.height);
    const std::uint8_t* in = bytes.data() + h.data_offset;
    for (int file_row = 0; file_row < h.height; ++file_row) {  // bottom row first
        float* out = image.at(0, h.height - 1 - file_row);
        for (int x = 0; x < h.width; ++x, out += 4) {
            float v[4] = {0.0f, 0.0f, 0.0f, 1.0f};
            for (int c = 0; c < n; ++c, in += 4) v[c] = std::bit_cast<float>(load32(in, h.little_endian));
            if (n == 1) v[1] = v[2] = v[0];
            for (int c = 0; c < 4; ++c) out[c] = v[c];
        }
    }
    return image;
}

ImageRGBA32F read_pfm(const std::string& path, PfmHeader* header) {
    return decode_pfm(detail::read_whole_file(path), path, header);
}

std::vector<std::uint8_t> encode_pfm(const ImageRGBA32F& image, PfmChannels channels, const std::string& name) {
    detail::check_writable(image, name, "floats");
    const std::size_t pixels = image.pixels.size() / 4;
    const std::string head = std::string(pfm_magic(channels)) + "\n" + std::to_string(image.width) + " " +
                             std::to_string(image.height) + "\n-1.0\n";
    const int n = pfm_channel_count(channels);
    std::vector<std::uint8_t> out(head.size() + pixels * static_cast<std::size_t>(n) * 4);
    std::copy(head.begin(), head.end(), out.begin());
    std::uint8_t* p = out.data() + head.size();
    for (int file_row = 0; file_row < image.height; ++file_row) {
        const float* in = image.at(0, image.height - 1 - file_row);
        for (int x = 0; x < image.width; ++x, in += 4) {
            for (int c = 0; c < n; ++c, p += 4) {
                const auto bits = std::bit_cast<std::uint32_t>(in[c]);
                p[0] = static_cast<std::uint8_t>(bits);
                p[1] = static_cast<std::uint8_t>(bits >> 8);
                p[2] = static_cast<std::uint8_t>(bits >> 16);
                p[3] = static_cast<std::uint8_t>(bits >> 24);
            }
        }
    }
    return out;
}

void write_pfm(const std::string& path, const ImageRGBA32F& image, PfmChannels channels) {
    const std::vector<std::uint8_t> bytes = encode_pfm(image, channels, path);
    write_file_atomically(path, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
}

PfmChannels pfm_channels_for(const ImageRGBA32F& image) {
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) {
        if (!(image.pixels[i] == 1.0f)) return PfmChannels::rgba;
    }
    return PfmChannels::rgb;
}

}  // namespace baryviz
