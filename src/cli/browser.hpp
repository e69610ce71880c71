#pragma once
// The headless browser `baryviz report --pdf` prints with (browser.cpp), and how both it and
// tests/cli/test_report.cpp find it: one place, so the test loads the page in the browser the
// report prints with.
//
// The browser is Debian's Chromium (apt-get install chromium): /usr/bin/chromium, or the file the
// environment variable BARYVIZ_CHROMIUM names when it is set and not empty (another build of
// Chromium or Chrome: any binary that takes Chromium's --headless --print-to-pdf flags).
//
// What it does NOT do: look along PATH, download a browser, or fall back to another tool: without
// that file, --pdf fails in one line.
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace baryviz::cli {

inline constexpr const char* kDefaultChromium = "/usr/bin/chromium";

// $BARYVIZ_CHROMIUM when set and not empty, else /usr/bin/chromium.
inline std::string chromium_path() {
    const char* env = std::getenv("BARYVIZ_CHROMIUM");
    return env != nullptr && *env != '\0' ? std::string(env) : std::string(kDefaultChromium);
}

// Whether `path` names a file this process may execute.
inline bool is_executable_file(const std::string& path) { return ::access(path.c_str(), X_OK) == 0; }

// Prints the page `html_path` (a local file) to `pdf_path` with `chromium`:
//   chromium --headless --no-sandbox --disable-gpu --no-pdf-header-footer --print-to-pdf=TMP
//            [quiet flags] --user-data-dir=TMPDIR file://ABSOLUTE_HTML_PATH
// run with fork/execv (an argv, no shell) in its own process group, stdin from /dev/null and its
// output to a log file in a fresh temporary folder; killed, with everything it started, after
// `timeout_seconds`. The printed file is checked to start with "%PDF-" and then written to
// `pdf_path` by write_file_atomically (util/atomic_file.hpp): a print that fails, times out or
// writes something else leaves no `pdf_path`, and an earlier one untouched. The temporary folder
// (profile, log, unchecked PDF) is removed in every case.
// Throws InputError, one line: not executable, cannot start, timed out, exit status non-zero (with
// the last line of its output that is not D-Bus noise), no PDF.
// Limits: the PDF is not byte-reproducible (Chromium writes its creation date into it).
void print_to_pdf(const std::string& chromium, const std::string& html_path, const std::string& pdf_path,
                  int timeout_seconds);

}  // namespace baryviz::cli
