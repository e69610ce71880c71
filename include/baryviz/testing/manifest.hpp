#pragma once
// A golden-image manifest: the list of a directory's golden images, the tolerance each is
// checked with, the SHA-256 of its pixels and the command that makes it. `baryviz golden check
// DIR` and `baryviz golden update DIR` work from DIR/manifest.tsv; reference_images/manifest.tsv
// is one too. This header parses and writes the file; it renders and compares nothing.
//
// The format: UTF-8 text, one line per row, fields separated by single TABs.
//
//   # Golden images of my renderer.         <- '#' lines (and blank lines) are comments
//   name	file	tolerance	sha256	command   <- the header row: the columns, by name
//   ico	ico.png	exact	9db3f9...	baryviz render --shape icosphere:1 --size 64x64 -o ico.png
//   lit	lit/sphere.png	threshold=2,per-100px=1	-	baryviz render --shape icosphere:2 --mode phong -o lit/sphere.png
//
// The first line that is not a comment is the header row; every later non-comment line is a
// case with exactly as many fields as the header has columns. Columns may come in any order;
// all but `name` may be left out:
//   name       the case's name: letters, digits, '_', '-', '+', '.', not starting with '.', without
//              "..", at most 200 characters (check_golden's rule, golden.hpp); unique. The
//              images of a failure are OUT_DIR/<name>.actual.EXT, .expected.EXT (EXT the
//              golden's: png or pfm) and .diff.png.
//   file       the golden, relative to the manifest's directory: '/'-separated parts, each made
//              of the name characters and not starting with '.', ending in an image extension
//              (kManifestImageExtensions: .png for an 8-bit or 16-bit PNG, .pfm for a float
//              image); unique. Default: the command's -o FILE, or <name>.png without a command.
//              The actual image must have the golden's channel type (golden.hpp).
//   tolerance  `exact` (default: every channel of every pixel equal), or a comma-separated list
//              of KEY=VALUE (kToleranceKeys, each at most once), for baryviz::Tolerance
//              (image/verdict.hpp):
//                threshold=X   channel difference still counted as equal (T): levels, 0..255
//                              for 8-bit and 0..65535 for 16-bit images, a value for float ones
//                relative=X    float images: |a - b| <= X * max(|a|, |b|) is equal too
//                ulp=N         float images: values N representable floats apart are equal too
//                position=N    pixels an edge may move (P), 0..64
//                max-diff-pixels=N or =P%   unexplained pixels allowed: a count or a share of the area
//                per-100px=X   unexplained pixels allowed per 100 px of width + height, >= 0
//              (the budget's parts add up; a threshold out of range for the image's format is
//              reported when the case is checked)
//   sha256     the SHA-256 of the golden's decoded pixels (baryviz::sha256_hex of the image,
//              image/hash.hpp: 64 lower-case hex digits), or `-` when not recorded (default).
//              A check fails when the golden's pixels no longer have it: a golden edited
//              without updating the manifest.
//   command    how the golden is made: a `baryviz render ... -o FILE` command, run as if in the
//              manifest's directory. Empty or left out: the case needs the actual image from
//              elsewhere (`baryviz golden check --actual DIR`).
//
// Parsing is strict: an unknown or repeated column, a row with another number of fields, a bad
// name, file or tolerance, a repeated name or file, a line longer than kMaxManifestLineLength or
// more than kMaxManifestCases cases is an InputError "PATH:LINE: message". A trailing CR (a
// file checked out with CRLF line ends) is ignored; a manifest is written with LF.
//
// The writer keeps a manifest as it was read -- its comments, blank lines, column order and case
// order -- and writes each field as the Manifest holds it, so that reading and writing an
// unchanged manifest gives the same bytes (up to CRLF), and `golden update` changes only the
// fields of the cases it updates.
#include "baryviz/image/verdict.hpp"

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace baryviz::testing {

// The file `baryviz golden` reads in a directory.
inline constexpr const char* kManifestFileName = "manifest.tsv";
inline constexpr std::size_t kMaxManifestLineLength = 4096;  // bytes, without the line end
inline constexpr std::size_t kMaxManifestCases = 10000;
inline constexpr std::size_t kMaxManifestFileLength = 400;   // the `file` field, in bytes

// The extensions a golden's file may have (the loader decides what it can read).
// ".png": an 8-bit or 16-bit PNG; ".pfm": a float image (golden.hpp).
inline constexpr std::string_view kManifestImageExtensions[] = {".png", ".pfm"};

// The columns, in the order a new manifest has them.
inline constexpr std::string_view kManifestColumns[] = {"name", "file", "tolerance", "sha256", "command"};

// `sha256` when not recorded.
inline constexpr std::string_view kNoDigest = "-";

struct ManifestCase {
    std::string name;
    std::string file;                 // relative to the manifest's directory
    std::string tolerance = "exact";  // as written
    std::string sha256 = std::string(kNoDigest);
    std::string command;              // empty: none
    int line = 0;                     // where it was read (0: made in code)
};

// One line of the file, for the writer.
struct ManifestLine {
    enum class Kind { text, header, case_row };
    Kind kind = Kind::text;
    std::string text;            // Kind::text: the comment or blank line as it was
    std::size_t case_index = 0;  // Kind::case_row: index into Manifest::cases
};

struct Manifest {
    std::string path;                  // where it was read, for messages
    std::vector<std::string> columns;  // the header row's columns, in file order
    std::vector<ManifestCase> cases;   // in file order
    std::vector<ManifestLine> lines;   // every line, in file order

    // "PATH:LINE" of a case (just PATH for a case made in code).
    std::string where(const ManifestCase& c) const;
};

// A manifest with `comments` (each written as "# " + text, or "#" for an empty one), the header
// row of `columns` (empty: kManifestColumns) and no cases yet; add them with add_case.
Manifest new_manifest(const std::vector<std::string>& comments, std::vector<std::string> columns = {});
// Appends a case (its row after the last line). Throws InputError when the case is invalid or
// its name or file is already there, as the parser would.
void add_case(Manifest& manifest, ManifestCase c);

// Parses manifest text; `path` names it in errors. Throws InputError "PATH:LINE: message".
Manifest parse_manifest(std::string_view text, const std::string& path);
// Reads and parses a file (InputError when it cannot be read, too).
Manifest read_manifest(const std::string& path);

// The text of a manifest (see above); makes sure every field a case needs has a column (a
// sha256 recorded in a manifest without that column adds it, at the end).
std::string manifest_text(Manifest manifest);
// Writes manifest_text(manifest) to `path` atomically (util/atomic_file.hpp).
void write_manifest(const std::string& path, const Manifest& manifest);

// Parses a tolerance field (`exact` or KEY=VALUE,...). Throws InputError with a message naming
// the key or value (without a file and line: parse_manifest adds them). The returned reason is
// empty.
Tolerance parse_tolerance(std::string_view text);

// A tolerance key, for documentation and error messages.
struct ToleranceKey {
    std::string_view key;
    std::string_view values;  // what it takes, in words
    void (*apply)(Tolerance&, std::string_view value);  // throws InputError for a bad value
};
// Every key parse_tolerance knows, in the order of the documentation above.
std::vector<ToleranceKey> tolerance_keys();

// Empty when `file` is an acceptable `file` field; otherwise why not ("contains \"..\"").
std::string manifest_file_problem(std::string_view file);

}  // namespace baryviz::testing
