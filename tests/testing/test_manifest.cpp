// Golden manifests (testing/manifest.hpp): the format, its strict errors, the writer's round trip.
#include "baryviz/testing/manifest.hpp"

#include "baryviz/util/error.hpp"

#include <doctest/doctest.h>

#include <string>

using baryviz::InputError;
using baryviz::testing::Manifest;
using baryviz::testing::ManifestCase;
using baryviz::testing::parse_manifest;
using baryviz::testing::parse_tolerance;

namespace {

const std::string kDigest(64, 'a');

// The message of the InputError parsing `text` throws ("" when it parses).
std::string error_of(const std::string& text) {
    try {
        parse_manifest(text, "m.tsv");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

TEST_CASE("manifest: columns by name, in any order, optional ones defaulted") {
    const std::string text = "# comment\n"
                             "\n"
                             "command\tname\n"
                             "baryviz render --shape cube -o a.png\ta\n"
                             "# between\n"
                             "\tb\n";
    const Manifest m = parse_manifest(text, "m.tsv");
    REQUIRE(m.cases.size() == 2);
    CHECK(m.cases[0].name == "a");
    CHECK(m.cases[0].file == "a.png");
    CHECK(m.cases[0].tolerance == "exact");
    CHECK(m.cases[0].sha256 == "-");
    CHECK(m.cases[0].command == "baryviz render --shape cube -o a.png");
    CHECK(m.cases[0].line == 4);
    CHECK(m.cases[1].command.empty());
    CHECK(m.where(m.cases[1]) == "m.tsv:6");
    // Unchanged, it is written back byte for byte.
    CHECK(baryviz::testing::manifest_text(m) == text);
}

TEST_CASE("manifest: the writer keeps comments and order and changes only what changed") {
    const std::string text = "# top\nname\tfile\tsha256\n# a\na\tsub/a.png\t-\nb\tb.png\t" + kDigest + "\n# end\n";
    Manifest m = parse_manifest(text, "m.tsv");
    m.cases[0].sha256 = std::string(64, 'b');
    const std::string written = baryviz::testing::manifest_text(m);
    CHECK(written == "# top\nname\tfile\tsha256\n# a\na\tsub/a.png\t" + std::string(64, 'b') + "\nb\tb.png\t" + kDigest + "\n# end\n");
    CHECK(baryviz::testing::manifest_text(parse_manifest(written, "again")) == written);
}

TEST_CASE("manifest: a digest recorded in a manifest without the column adds it") {
    Manifest m = parse_manifest("name\na\n", "m.tsv");
    m.cases[0].sha256 = kDigest;
    CHECK(baryviz::testing::manifest_text(m) == "name\tsha256\na\t" + kDigest + "\n");
}

TEST_CASE("manifest: CRLF line ends are read") {
    const Manifest m = parse_manifest("name\tfile\r\na\ta.png\r\n", "m.tsv");
    REQUIRE(m.cases.size() == 1);
    CHECK(m.cases[0].file == "a.png");
}

TEST_CASE("manifest: a new manifest made in code") {
    Manifest m = baryviz::testing::new_manifest({"Made by a test.", ""});
    ManifestCase c;
    c.name = "x";
    c.sha256 = kDigest;
    c.command = "baryviz render --shape cube -o x.png";
    baryviz::testing::add_case(m, c);
    CHECK(baryviz::testing::manifest_text(m) ==
          "# Made by a test.\n#\nname\tfile\ttolerance\tsha256\tcommand\nx\tx.png\texact\t" + kDigest +
              "\tbaryviz render --shape cube -o x.png\n");
    CHECK_THROWS_AS(baryviz::testing::add_case(m, c), InputError);  // the name again
    c.name = "../up";
    CHECK_THROWS_AS(baryviz::testing::add_case(m, c), InputError);
}

TEST_CASE("manifest: strict errors name the file and line") {
    CHECK(starts_with(error_of("name\tcolour\n"), "m.tsv:1: unknown column 'colour'"));
    CHECK(starts_with(error_of("name\tname\n"), "m.tsv:1: column 'name' given twice"));
    CHECK(starts_with(error_of("file\n"), "m.tsv:1: the header row has no 'name' column"));
    CHECK(starts_with(error_of("# only comments\n"), "m.tsv: no header row"));
    CHECK(starts_with(error_of(kDigest + "\t256x256\ta.png\tbaryviz render\n"), "m.tsv:1: no header row: this is the old"));
    CHECK(starts_with(error_of("name\tfile\n#\na\n"), "m.tsv:3: 1 tab-separated fields, but the header row has 2"));
    CHECK(starts_with(error_of("name\na\na\n"), "m.tsv:3: the name 'a' is already a case"));
    CHECK(starts_with(error_of("name\tfile\na\tx.png\nb\tx.png\n"), "m.tsv:3: the file 'x.png' is already a case's"));
    CHECK(starts_with(error_of("name\n../a\n"), "m.tsv:2: the name '../a' contains '/'"));
    CHECK(starts_with(error_of("name\n.a\n"), "m.tsv:2: the name '.a' starts with '.'"));
    CHECK(starts_with(error_of("name\tfile\na\t../a.png\n"), "m.tsv:2: the file '../a.png' contains \"..\""));
    CHECK(starts_with(error_of("name\tfile\na\t/etc/a.png\n"), "m.tsv:2: the file '/etc/a.png' is an absolute path"));
    CHECK(starts_with(error_of("name\tfile\na\tsub//a.png\n"), "m.tsv:2: the file 'sub//a.png' has an empty path part"));
    CHECK(starts_with(error_of("name\tfile\na\tsub\\\\a.png\n"), "m.tsv:2: the file 'sub\\\\a.png' contains a character"));
    CHECK(starts_with(error_of("name\tfile\na\ta.jpg\n"), "m.tsv:2: the file 'a.jpg' does not end in an image extension"));
    CHECK(starts_with(error_of("name\tsha256\na\tABC\n"), "m.tsv:2: sha256 'ABC' is not 64 lower-case"));
    CHECK(starts_with(error_of("name\ttolerance\na\tfuzzy=1\n"), "m.tsv:2: unknown tolerance key 'fuzzy' (known: threshold"));
    CHECK(starts_with(error_of("name\ttolerance\na\tthreshold=-3\n"), "m.tsv:2: tolerance threshold: expected a number >= 0"));
    CHECK(starts_with(error_of("name\ttolerance\na\t\n"), "m.tsv:2: empty tolerance"));
    CHECK(starts_with(error_of("name\n" + std::string(5000, 'a') + "\n"), "m.tsv:2: line longer than 4096 bytes"));
    std::string many = "name\n";
    for (std::size_t i = 0; i <= baryviz::testing::kMaxManifestCases; ++i) {
        many += std::to_string(i);
        many += "c\n";
    }
    CHECK(starts_with(error_of(many), "m.tsv:10002: more than 10000 cases"));
}

TEST_CASE("manifest: tolerances") {
    const baryviz::Tolerance exact = parse_tolerance("exact");
    CHECK(exact.threshold == 0);
    CHECK(exact.position_tolerance == 0);
    CHECK(exact.outliers_per_100px == 0.0);
    const baryviz::Tolerance f = parse_tolerance("threshold=0.001,relative=1e-5,ulp=4,max-diff-pixels=0.5%");
    CHECK(f.threshold == 0.001);
    CHECK(f.relative_threshold == 1e-5);
    CHECK(f.ulp_threshold == 4);
    CHECK(f.max_outlier_percent == 0.5);
    CHECK(parse_tolerance("max-diff-pixels=20").max_outlier_pixels == 20);
    const baryviz::Tolerance t = parse_tolerance("threshold=2,position=1,per-100px=2.5");
    CHECK(t.threshold == 2);
    CHECK(t.position_tolerance == 1);
    CHECK(t.outliers_per_100px == 2.5);
    for (const char* bad : {"threshold=2,threshold=3", "threshold=", "threshold=-1", "threshold=1e", "position=65", "ulp=-1", "ulp=1.5",
                            "relative=x", "max-diff-pixels=101%", "max-diff-pixels=-2", "max-diff-pixels=%",
                            "per-100px=-1", "per-100px=nan", "per-100px=inf", "threshold=2,", ",threshold=2", "threshold"}) {
        CAPTURE(bad);
        CHECK_THROWS_AS(parse_tolerance(bad), InputError);
    }
}

TEST_CASE("manifest: without a file column, a case's file is its command's -o output, else NAME.png") {
    const std::string text =
        "name\tcommand\n"
        "hdr\tbaryviz render --shape torus --format pfm -o hdr.pfm\n"
        "plain\t\n";
    const Manifest m = parse_manifest(text, "m.tsv");
    REQUIRE(m.cases.size() == 2);
    CHECK(m.cases[0].file == "hdr.pfm");
    CHECK(m.cases[1].file == "plain.png");
    // The writer needs no file column for defaults, so the text comes back unchanged.
    CHECK(baryviz::testing::manifest_text(m) == text);
}
