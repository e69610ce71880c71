// End-to-end tests of `baryviz reference check|regenerate`: reference_images/manifest.tsv is a
// golden manifest; check counts the cases it lacks, and sends other manifests to `golden check`.
#include "cli/cli_run.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using baryviz::test::contains;
using baryviz::test::quote;
using baryviz::test::Run;
using baryviz::test::ScratchDir;

namespace {

const fs::path kReference = fs::path(BARYVIZ_SOURCE_DIR) / "reference_images";

std::string read_text(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// The rows of a manifest that are not comments.
std::vector<std::string> rows(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line[0] != '#') lines.push_back(line);
    }
    return lines;
}

}  // namespace

TEST_CASE("reference cli: a manifest that is not the project's is sent to golden check") {
    ScratchDir dir("reference");
    std::ofstream(dir.file("manifest.tsv")) << "name\tcommand\n"
                                               "checker-icosphere\tbaryviz render --shape icosphere:1 -o checker-icosphere.png\n";
    const Run run = baryviz::test::run_baryviz("reference check " + quote(dir.path().string()));
    CAPTURE(run.output);
    CHECK(run.status == 2);
    CHECK(baryviz::test::line_count(run.output) == 1);
    CHECK(contains(run.output, "not this program's reference manifest"));
    CHECK(contains(run.output, "'baryviz golden check " + dir.path().string() + "'"));
}

TEST_CASE("reference cli: a case missing from the manifest is counted once, and regenerate gives the same rows") {
    ScratchDir dir("reference");
    fs::copy(kReference, dir.path(), fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    const std::vector<std::string> all = rows(read_text(kReference / "manifest.tsv"));
    REQUIRE(all.size() > 3);
    const std::string dropped = all[2].substr(0, all[2].find('\t'));
    std::string text = read_text(kReference / "manifest.tsv");
    text.erase(text.find(all[2]), all[2].size() + 1);
    std::ofstream(dir.file("manifest.tsv"), std::ios::binary) << text;
    const std::string cases = std::to_string(all.size() - 1);  // without the header row

    const Run run = baryviz::test::run_baryviz("reference check " + quote(dir.path().string()) + " --jobs 2 --output " +
                                               quote(dir.file("out")));
    CAPTURE(run.output);
    CHECK(run.status == 1);
    CHECK(contains(run.output, "FAIL " + dropped + ": a case of this program missing from the manifest (regenerate)"));
    CHECK(baryviz::test::line_count(run.output) == static_cast<int>(all.size()) + 1);  // every case, the hint, the summary
    CHECK(contains(run.output, "reference check: 1 of " + cases + " cases failed (" + std::to_string(all.size() - 2) +
                                   " in the manifest, 1 missing from it)\n"));

    const Run regenerated = baryviz::test::run_baryviz("reference regenerate " + quote(dir.path().string()));
    CAPTURE(regenerated.output);
    CHECK(regenerated.status == 0);
    CHECK(rows(read_text(dir.file("manifest.tsv"))) == all);
    const Run again = baryviz::test::run_baryviz("reference check " + quote(dir.path().string()) + " --output " +
                                                 quote(dir.file("out")));
    CHECK(again.status == 0);
    CHECK(contains(again.output, "reference check: 0 of " + cases + " cases failed\n"));
}
