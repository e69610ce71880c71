#include "baryviz/util/message.hpp"

namespace baryviz {

namespace {

// The length of the well-formed UTF-8 sequence at text[i] that is printable (not a C1 control,
// not an overlong form or a surrogate), or 0.
std::size_t printable_utf8_length(std::string_view text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char b0 = byte(i);
    std::size_t n = 0;
    char32_t cp = 0;
    if (b0 >= 0xC2 && b0 <= 0xDF) {
        n = 2;
        cp = b0 & 0x1F;
    } else if (b0 >= 0xE0 && b0 <= 0xEF) {
        n = 3;
        cp = b0 & 0x0F;
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
        n = 4;
        cp = b0 & 0x07;
    } else {
        return 0;
    }
    if (text.size() - i < n) return 0;
    for (std::size_t k = 1; k < n; ++k) {
        if ((byte(i + k) & 0xC0) != 0x80) return 0;
        cp = (cp << 6) | (byte(i + k) & 0x3F);
    }
    if ((n == 3 && cp < 0x800) || (n == 4 && (cp < 0x10000 || cp > 0x10FFFF))) return 0;  // overlong / too big
    if (cp >= 0xD800 && cp <= 0xDFFF) return 0;                                             // surrogates
    if (cp >= 0x80 && cp <= 0x9F) return 0;                                                 // C1 controls
    if (cp == 0x2028 || cp == 0x2029 || cp == 0x85) return 0;                               // line separators
    return n;
}

}  // namespace

std::string printable(std::string_view text, std::size_t max_bytes) {
    static const char* const kHex = "0123456789abcdef";
    std::string out;
    out.reserve(text.size() < max_bytes ? text.size() : max_bytes);
    for (std::size_t i = 0; i < text.size();) {
        if (out.size() >= max_bytes) {
            out += "...";
            break;
        }
        const auto c = static_cast<unsigned char>(text[i]);
        if (c >= 0x20 && c < 0x7F) {
            out += static_cast<char>(c);
            ++i;
            continue;
        }
        if (const std::size_t n = c >= 0x80 ? printable_utf8_length(text, i) : 0; n != 0) {
            out.append(text.substr(i, n));
            i += n;
            continue;
        }
        out += "\\x";
        out += kHex[c >> 4];
        out += kHex[c & 0xF];
        ++i;
    }
    return out;
}

std::string quoted_text(std::string_view text, std::size_t max_bytes) {
    std::string out(1, '\'');
    out += printable(text, max_bytes);
    out += '\'';
    return out;
}

std::string printable_message(std::string_view message) { return printable(message, kMaxMessageBytes); }

}  // namespace baryviz
