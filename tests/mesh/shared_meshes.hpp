#pragma once
// Reads the "Counts and topology" table of ../shared/meshes/README.md, so that tests compare
// against the facts stated there (measured independently of this code), not against numbers
// copied from our own output.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace shared_meshes {

inline std::filesystem::path directory() { return std::filesystem::path(BARYVIZ_SOURCE_DIR "/../shared/meshes"); }

// row label -> mesh name -> cell text
using Table = std::map<std::string, std::map<std::string, std::string>>;

inline std::string trim(std::string s) {
    const auto a = s.find_first_not_of(" \t");
    if (a == std::string::npos) return "";
    const auto b = s.find_last_not_of(" \t");
    return s.substr(a, b - a + 1);
}

inline std::vector<std::string> cells(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    std::istringstream in(line);
    std::getline(in, cell, '|');  // before the first '|'
    while (std::getline(in, cell, '|')) out.push_back(trim(cell));
    if (!out.empty() && out.back().empty()) out.pop_back();
    return out;
}

// The table whose header row is "| | armadillo | horse | ... |"; empty when the file is missing.
inline Table read_table() {
    Table table;
    std::ifstream in(directory() / "README.md");
    std::string line;
    std::vector<std::string> names;
    bool in_table = false;
    while (std::getline(in, line)) {
        if (line.rfind("## Counts and topology", 0) == 0) in_table = true;
        if (!in_table || line.empty() || line[0] != '|') {
            if (in_table && !names.empty() && (line.empty() || line[0] != '|')) {
                if (!table.empty()) break;
            }
            continue;
        }
        const auto c = cells(line);
        if (names.empty()) {
            for (std::size_t i = 1; i < c.size(); ++i) names.push_back(c[i]);
            continue;
        }
        if (c.empty() || c[0].find("---") != std::string::npos) continue;
        for (std::size_t i = 1; i < c.size() && i - 1 < names.size(); ++i) table[c[0]][names[i - 1]] = c[i];
    }
    return table;
}

// The numbers in a cell such as "**1 113**", "223 / 5", "1110 / −3", "+2.378e5", "0 (sphere...)":
// bold marks and parenthesized remarks dropped, Unicode minus signs read as '-', digit-group
// spaces removed, parts split at " / ".
inline std::vector<double> numbers(std::string cell) {
    if (const auto p = cell.find('('); p != std::string::npos) cell = cell.substr(0, p);
    std::string clean;
    for (std::size_t i = 0; i < cell.size(); ++i) {
        if (cell.compare(i, 3, "\xE2\x88\x92") == 0) {  // U+2212 MINUS SIGN
            clean += '-';
            i += 2;
        } else if (cell[i] != '*') {
            clean += cell[i];
        }
    }
    std::vector<double> out;
    std::size_t start = 0;
    for (;;) {
        const auto slash = clean.find('/', start);
        std::string part = clean.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
        std::string compact;
        for (char ch : part) {
            if (ch != ' ') compact += ch;
        }
        if (!compact.empty()) out.push_back(std::stod(compact));
        if (slash == std::string::npos) break;
        start = slash + 1;
    }
    return out;
}

inline std::string word(const std::string& cell) {
    std::string out;
    for (char ch : cell) {
        if (ch != '*') out += ch;
    }
    return trim(out);
}

}  // namespace shared_meshes
