// Reading and writing golden-image manifests (manifest.hpp).
#include "baryviz/testing/manifest.hpp"

#include "golden_name.hpp"

#include "baryviz/util/atomic_file.hpp"
#include "baryviz/util/error.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>

namespace baryviz::testing {
namespace {

bool allowed_character(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ||
           c == '+' || c == '.';
}

bool ends_with(std::string_view s, std::string_view suffix) {
    return s.size() >= suffix.size() && s.substr(s.size() - suffix.size()) == suffix;
}

bool is_digest(std::string_view s) {
    return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) { return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'); });
}

std::vector<std::string_view> split_tabs(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    for (;;) {
        const std::size_t tab = line.find('\t', start);
        fields.push_back(line.substr(start, tab == std::string_view::npos ? std::string_view::npos : tab - start));
        if (tab == std::string_view::npos) return fields;
        start = tab + 1;
    }
}

std::string known_columns() {
    std::string s;
    for (std::string_view c : kManifestColumns) s += (s.empty() ? "" : ", ") + std::string(c);
    return s;
}

// Why a case cannot be in a manifest (empty when it can); the name and file must be unique too,
// which the callers check.
std::string case_problem(const ManifestCase& c) {
    if (std::string problem = detail::golden_name_problem(c.name); !problem.empty()) {
        return "the name '" + c.name + "' " + problem;
    }
    if (std::string problem = manifest_file_problem(c.file); !problem.empty()) {
        return "the file '" + c.file + "' " + problem;
    }
    try {
        parse_tolerance(c.tolerance);
    } catch (const InputError& e) {
        return e.what();
    }
    if (c.sha256 != kNoDigest && !is_digest(c.sha256)) {
        return "sha256 '" + c.sha256 + "' is not 64 lower-case hexadecimal digits (or '-' when not recorded)";
    }
    for (const std::string* field : {&c.name, &c.file, &c.tolerance, &c.sha256, &c.command}) {
        if (field->find_first_of("\t\r\n") != std::string::npos) return "a field contains a tab or a line end";
    }
    return {};
}

struct Index {
    std::set<std::string> names, files;
};

void add_checked(Manifest& m, ManifestCase c, Index& index, const std::string& where) {
    if (m.cases.size() >= kMaxManifestCases) {
        throw InputError(where + ": more than " + std::to_string(kMaxManifestCases) + " cases");
    }
    if (std::string problem = case_problem(c); !problem.empty()) throw InputError(where + ": " + problem);
    if (!index.names.insert(c.name).second) throw InputError(where + ": the name '" + c.name + "' is already a case");
    if (!index.files.insert(c.file).second) throw InputError(where + ": the file '" + c.file + "' is already a case's");
    m.lines.push_back({ManifestLine::Kind::case_row, {}, m.cases.size()});
    m.cases.push_back(std::move(c));
}

std::string field_of(const ManifestCase& c, std::string_view column) {
    if (column == "name") return c.name;
    if (column == "file") return c.file;
    if (column == "tolerance") return c.tolerance;
    if (column == "sha256") return c.sha256;
    return c.command;
}

}  // namespace

std::string Manifest::where(const ManifestCase& c) const {
    return c.line > 0 ? path + ":" + std::to_string(c.line) : path;
}

std::string manifest_file_problem(std::string_view file) {
    if (file.empty()) return "is empty";
    if (file.size() > kMaxManifestFileLength) return "is longer than " + std::to_string(kMaxManifestFileLength) + " bytes";
    if (file.front() == '/') return "is an absolute path (give it relative to the manifest's directory)";
    std::size_t start = 0;
    while (start <= file.size()) {
        const std::size_t slash = std::min(file.find('/', start), file.size());
        const std::string_view part = file.substr(start, slash - start);
        if (part.empty()) return "has an empty path part ('//' or a trailing '/')";
        if (part == ".." || part.find("..") != std::string_view::npos) return "contains \"..\"";
        if (part.front() == '.') return "has a part starting with '.'";
        for (char c : part) {
            if (!allowed_character(c)) {
                return "contains a character other than letters, digits, '_', '-', '+', '.' and '/'";
            }
        }
        start = slash + 1;
    }
    for (std::string_view extension : kManifestImageExtensions) {
        if (ends_with(file, extension)) return {};
    }
    std::string extensions;
    for (std::string_view extension : kManifestImageExtensions) extensions += (extensions.empty() ? "" : ", ") + std::string(extension);
    return "does not end in an image extension (" + extensions + ")";
}

Manifest new_manifest(const std::vector<std::string>& comments, std::vector<std::string> columns) {
    Manifest m;
    m.path = "(new manifest)";
    for (const std::string& comment : comments) m.lines.push_back({ManifestLine::Kind::text, comment.empty() ? "#" : "# " + comment, 0});
    if (columns.empty()) columns.assign(std::begin(kManifestColumns), std::end(kManifestColumns));
    m.columns = std::move(columns);
    m.lines.push_back({ManifestLine::Kind::header, {}, 0});
    return m;
}

// A case without a `file`: the command's output (its last `-o FILE`) when it has a command,
// otherwise <name>.png.
static std::string default_file(const ManifestCase& c) {
    std::string output;
    std::size_t pos = 0;
    std::string previous;
    while (pos < c.command.size()) {
        const std::size_t start = c.command.find_first_not_of(" \t", pos);
        if (start == std::string::npos) break;
        const std::size_t end = std::min(c.command.find_first_of(" \t", start), c.command.size());
        std::string word = c.command.substr(start, end - start);
        if (previous == "-o") output = word;
        previous = std::move(word);
        pos = end;
    }
    return output.empty() ? c.name + ".png" : output;
}

void add_case(Manifest& manifest, ManifestCase c) {
    Index index;
    for (const ManifestCase& existing : manifest.cases) {
        index.names.insert(existing.name);
        index.files.insert(existing.file);
    }
    if (c.file.empty()) c.file = default_file(c);
    add_checked(manifest, std::move(c), index, manifest.path);
}

Manifest parse_manifest(std::string_view text, const std::string& path) {
    Manifest m;
    m.path = path;
    Index index;
    bool header_seen = false;
    std::vector<std::string_view> columns;
    int number = 0;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t newline = std::min(text.find('\n', start), text.size());
        std::string_view line = text.substr(start, newline - start);
        start = newline + 1;
        ++number;
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        const std::string where = path + ":" + std::to_string(number);
        if (line.size() > kMaxManifestLineLength) {
            throw InputError(where + ": line longer than " + std::to_string(kMaxManifestLineLength) + " bytes");
        }
        if (line.find('\0') != std::string_view::npos || line.find('\r') != std::string_view::npos) {
            throw InputError(where + ": a NUL byte or a CR inside the line");
        }
        if (line.empty() || line.front() == '#') {
            m.lines.push_back({ManifestLine::Kind::text, std::string(line), 0});
            continue;
        }
        const std::vector<std::string_view> fields = split_tabs(line);
        if (!header_seen) {
            if (is_digest(fields.front())) {
                throw InputError(where + ": no header row: this is the old reference-image manifest (sha256, size, "
                                 "file, command); rewrite it with 'baryviz reference regenerate'");
            }
            std::set<std::string_view> seen;
            for (std::string_view column : fields) {
                if (std::find(std::begin(kManifestColumns), std::end(kManifestColumns), column) == std::end(kManifestColumns)) {
                    throw InputError(where + ": unknown column '" + std::string(column) + "' in the header row (known: " +
                                     known_columns() + ")");
                }
                if (!seen.insert(column).second) throw InputError(where + ": column '" + std::string(column) + "' given twice");
                m.columns.emplace_back(column);
            }
            if (!seen.count("name")) throw InputError(where + ": the header row has no 'name' column");
            columns = fields;
            header_seen = true;
            m.lines.push_back({ManifestLine::Kind::header, {}, 0});
            continue;
        }
        if (fields.size() != columns.size()) {
            throw InputError(where + ": " + std::to_string(fields.size()) + " tab-separated fields, but the header row has " +
                             std::to_string(columns.size()) + " columns (" + [&] {
                                 std::string s;
                                 for (std::string_view c : columns) s += (s.empty() ? "" : ", ") + std::string(c);
                                 return s;
                             }() + ")");
        }
        ManifestCase c;
        c.line = number;
        bool file_given = false;
        for (std::size_t i = 0; i < columns.size(); ++i) {
            const std::string value(fields[i]);
            if (columns[i] == "name") c.name = value;
            else if (columns[i] == "file") c.file = value, file_given = true;
            else if (columns[i] == "tolerance") c.tolerance = value;
            else if (columns[i] == "sha256") c.sha256 = value;
            else c.command = value;
        }
        if (!file_given && detail::golden_name_problem(c.name).empty()) c.file = default_file(c);
        add_checked(m, std::move(c), index, where);
    }
    if (!header_seen) throw InputError(path + ": no header row (expected the columns, e.g. '" + known_columns() + "', tab-separated)");
    return m;
}

Manifest read_manifest(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot read");
    // Bounded before it is parsed: the longest lines of the most cases, and as many comments.
    constexpr std::size_t kMaxBytes = 2 * kMaxManifestCases * (kMaxManifestLineLength + 2);
    std::string text;
    char buffer[65536];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        text.append(buffer, static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxBytes) throw InputError(path + ": larger than " + std::to_string(kMaxBytes) + " bytes");
    }
    if (in.bad()) throw InputError(path + ": read error");
    return parse_manifest(text, path);
}

std::string manifest_text(Manifest m) {
    const bool needs_sha256 = std::any_of(m.cases.begin(), m.cases.end(), [](const ManifestCase& c) { return c.sha256 != kNoDigest; });
    const bool needs_command = std::any_of(m.cases.begin(), m.cases.end(), [](const ManifestCase& c) { return !c.command.empty(); });
    const bool needs_tolerance = std::any_of(m.cases.begin(), m.cases.end(), [](const ManifestCase& c) { return c.tolerance != "exact"; });
    const bool needs_file = std::any_of(m.cases.begin(), m.cases.end(), [](const ManifestCase& c) { return c.file != default_file(c); });
    auto ensure = [&](bool needed, const char* column) {
        if (needed && std::find(m.columns.begin(), m.columns.end(), column) == m.columns.end()) m.columns.emplace_back(column);
    };
    ensure(true, "name");
    ensure(needs_file, "file");
    ensure(needs_tolerance, "tolerance");
    ensure(needs_sha256, "sha256");
    ensure(needs_command, "command");
    std::ostringstream out;
    for (const ManifestLine& line : m.lines) {
        if (line.kind == ManifestLine::Kind::text) {
            out << line.text << '\n';
            continue;
        }
        const ManifestCase* c = line.kind == ManifestLine::Kind::case_row ? &m.cases.at(line.case_index) : nullptr;
        for (std::size_t i = 0; i < m.columns.size(); ++i) {
            out << (i ? "\t" : "") << (c ? field_of(*c, m.columns[i]) : m.columns[i]);
        }
        out << '\n';
    }
    return out.str();
}

void write_manifest(const std::string& path, const Manifest& manifest) { write_file_atomically(path, manifest_text(manifest)); }

}  // namespace baryviz::testing
