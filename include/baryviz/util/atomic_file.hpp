#pragma once
// Writing output files so that a failure never leaves a half-written one.
//
// The content goes to "<path>.tmp.<pid>" in the same directory, is flushed and closed, and is
// then renamed over <path> (rename(2) is atomic within a file system). On any error the
// temporary file is removed and an InputError naming <path> is thrown.
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>

namespace baryviz {

// Writes bytes produced by `produce` (which streams into the given std::ostream) to `path`.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& produce);

// Convenience overload for content already in memory.
void write_file_atomically(const std::string& path, std::string_view bytes);

}  // namespace baryviz
