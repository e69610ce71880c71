#pragma once
// Text from files and command lines, made safe to print in a one-line message.
//
// A hostile file can hold any byte: a token quoted in an error message must not carry a newline
// (the message would no longer be one line), a terminal escape sequence (ESC, or the 8-bit CSI
// 0x9B), or a megabyte of text. printable() keeps printable ASCII and well-formed UTF-8 (except
// the C1 controls U+0080..U+009F) and writes every other byte as \xNN (a backslash itself is
// kept). Longer text is cut at about `max_bytes` bytes of output (never inside an escape or a
// UTF-8 sequence) and ends in "...".
#include <cstddef>
#include <string>
#include <string_view>

namespace baryviz {

// Default cap of a quoted value in a message.
inline constexpr std::size_t kMaxQuotedBytes = 200;

// `text` with every non-printable byte as \xNN, cut to about `max_bytes` bytes (+ "...").
std::string printable(std::string_view text, std::size_t max_bytes = kMaxQuotedBytes);

// "'" + printable(text, max_bytes) + "'".
std::string quoted_text(std::string_view text, std::size_t max_bytes = kMaxQuotedBytes);

// A whole message made one printable line: printable() with a larger cap (kMaxMessageBytes).
inline constexpr std::size_t kMaxMessageBytes = 2000;
std::string printable_message(std::string_view message);

}  // namespace baryviz
