// Golden names: plain, portable file names that cannot leave golden_dir.
//
// An allow-list rather than a list of forbidden characters: what is left out ('/', '\\', ':',
// spaces, control characters, '*', ...) is either a path separator somewhere, forbidden on
// Windows, or awkward in a shell, and a golden must be checked out by everyone's git.
#include "golden_name.hpp"

namespace baryviz::testing::detail {
namespace {

bool allowed_character(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '+' || c == '.';
}

std::string shown(char c) {
    if (c == '\\') return "'\\\\'";
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F) return "a non-printable or non-ASCII byte";
    return std::string("'") + c + "'";
}

bool ends_with(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

}  // namespace

std::string golden_name_problem(std::string_view name) {
    if (name.empty()) return "is empty";
    if (name.size() > kMaxGoldenNameLength) return "is longer than " + std::to_string(kMaxGoldenNameLength) + " characters";
    for (char c : name) {
        if (!allowed_character(c)) return "contains " + shown(c) + " (allowed: letters, digits, '_', '-', '+', '.')";
    }
    if (name.front() == '.') return "starts with '.'";
    if (name.find("..") != std::string_view::npos) return "contains \"..\"";
    if (ends_with(name, ".png") || ends_with(name, ".PNG")) return "ends with \".png\" (give the name without it)";
    if (ends_with(name, ".pfm") || ends_with(name, ".PFM")) return "ends with \".pfm\" (give the name without it)";
    return {};
}

}  // namespace baryviz::testing::detail
