#pragma once
// Small helpers the mesh readers share: reading a whole file, walking its lines with their
// numbers, splitting whitespace tokens and parsing numbers strictly (std::from_chars, no locale).
// Not meant for use outside src/mesh/.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace baryviz::text_scan {

// The whole file, or InputError "PATH: cannot open file".
std::string read_file(const std::string& path);

// Lines one by one, '\n' or "\r\n" terminated; number() is the 1-based line number of the line
// last returned.
class Lines {
public:
    explicit Lines(std::string_view text) : text_(text) {}
    bool next(std::string_view& line);
    std::size_t number() const { return number_; }
    // Byte offset just after the line last returned (where a binary body would start).
    std::size_t offset() const { return pos_; }

private:
    std::string_view text_;
    std::size_t pos_ = 0, number_ = 0;
};

// Removes and returns the next whitespace-separated token of `rest` (empty when none is left).
std::string_view next_token(std::string_view& rest);

// Strict whole-token parses; nullopt when the token is not entirely a number of that kind.
std::optional<double> parse_double(std::string_view token);
std::optional<long long> parse_int(std::string_view token);

}  // namespace baryviz::text_scan
