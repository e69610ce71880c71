// `baryviz report`: the thesis companion. Every file the page references exists and decodes, each
// technique names implementing files that exist in this source tree, the known answers it prints
// hold, the output is the same bytes for every thread count, bad flags fail in one line, and --
// where Debian's Chromium is installed -- a real browser loads every image and --pdf prints a PDF
// with a page or more per section; with no Chromium, --pdf fails in one line and writes nothing.
#include "cli_run.hpp"

#include "../../src/cli/browser.hpp"

#include "baryviz/image/png.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <regex>
#include <set>
#include <string>
#include <vector>

using namespace baryviz::test;
namespace fs = std::filesystem;

namespace {

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<std::string> all_matches(const std::string& text, const std::regex& re, int group = 1) {
    std::vector<std::string> out;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
        out.push_back((*it)[group]);
    }
    return out;
}

// The rows of the first <table> after `marker`, each row's cells with tags stripped.
std::vector<std::vector<std::string>> table_after(const std::string& html, const std::string& marker) {
    const std::size_t at = html.find(marker);
    REQUIRE_MESSAGE(at != std::string::npos, marker);
    const std::size_t begin = html.find("<table>", at), end = html.find("</table>", begin);
    REQUIRE(begin != std::string::npos);
    REQUIRE(end != std::string::npos);
    const std::string table = html.substr(begin, end - begin);
    std::vector<std::vector<std::string>> rows;
    const std::regex tr("<tr>(.*?)</tr>"), td("<td>(.*?)</td>"), tag("<[^>]*>");
    for (const std::string& r : all_matches(table, tr)) {
        std::vector<std::string> cells;
        for (const std::string& c : all_matches(r, td)) cells.push_back(std::regex_replace(c, tag, ""));
        if (!cells.empty()) rows.push_back(cells);
    }
    return rows;
}

const std::string& report_dir() {
    // One report for the tests below (rendering it is most of their time).
    static const ScratchDir dir("report");
    static const std::string out = dir.file("r");
    static const Run run = run_baryviz("report -o " + quote(out) + " --size 64 --threads 1");
    REQUIRE_MESSAGE(run.status == 0, run.output);
    return out;
}

}  // namespace

TEST_CASE("report: every file the page references exists, every PNG decodes, nothing comes from the net") {
    const std::string dir = report_dir();
    const std::string html = read_bytes(dir + "/index.html");
    const std::vector<std::string> sources = all_matches(html, std::regex("<img src=\"([^\"]+)\""));
    CHECK(sources.size() >= 27);  // 25 figures and 2 plots
    int pngs = 0, svgs = 0;
    for (const std::string& src : sources) {
        CAPTURE(src);
        const std::string path = dir + "/" + src;
        REQUIRE(fs::is_regular_file(path));
        if (src.size() > 4 && src.substr(src.size() - 4) == ".png") {
            const baryviz::ImageRGBA8 image = baryviz::read_png(path);
            CHECK(image.height == 64);  // --size; a colour bar widens an image, never heightens it
            CHECK(image.width >= 64);
            ++pngs;
        } else {
            const std::string svg = read_bytes(path);
            CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
            CHECK(contains(svg, "</svg>"));
            CHECK(contains(svg, "<path d=\"M"));  // at least one curve drawn
            ++svgs;
        }
    }
    CHECK(pngs >= 25);
    CHECK(svgs == 2);
    // Offline: no script, style sheet, image or font from anywhere else.
    CHECK_FALSE(contains(html, "<script src"));
    CHECK_FALSE(contains(html, "<link"));
    CHECK_FALSE(contains(html, "src=\"http"));
    CHECK_FALSE(contains(html, "url(http"));
    // Every in-page link has its target.
    for (const std::string& target : all_matches(html, std::regex("href=\"#([^\"]+)\""))) {
        CAPTURE(target);
        CHECK(contains(html, "id=\"" + target + "\""));
    }
}

TEST_CASE("report: each thesis section names functor and GLSL files that exist in the source tree") {
    const std::string html = read_bytes(report_dir() + "/index.html");
    // Split by hand: std::regex recurses per character and would overflow on a long section.
    const std::string open = "<section class=\"technique\" id=\"";
    std::set<std::string> headings;
    int sections = 0;
    for (std::size_t at = html.find(open); at != std::string::npos; at = html.find(open, at + 1)) {
        ++sections;
        const std::size_t id_end = html.find('"', at + open.size());
        const std::size_t h2 = html.find("<h2>", at), h2_end = html.find("</h2>", at), end = html.find("</section>", at);
        REQUIRE(id_end != std::string::npos);
        REQUIRE(h2_end != std::string::npos);
        REQUIRE(end != std::string::npos);
        const std::string id = html.substr(at + open.size(), id_end - at - open.size());
        const std::string heading = html.substr(h2 + 4, h2_end - h2 - 4), body = html.substr(h2_end, end - h2_end);
        CAPTURE(id);
        headings.insert(heading.substr(0, heading.find(' ')));
        const auto functors = all_matches(body, std::regex("<code class=\"functor\">([^<]+)</code>"));
        const auto glsl = all_matches(body, std::regex("<code class=\"glsl\">([^<]+)</code>"));
        CHECK(!functors.empty());
        CHECK(!glsl.empty());
        for (const std::string& f : functors) {
            CAPTURE(f);
            CHECK(f.rfind("include/baryviz/vis/shaders/", 0) == 0);
            CHECK(fs::is_regular_file(std::string(BARYVIZ_SOURCE_DIR) + "/" + f));
        }
        for (const std::string& g : glsl) {
            CAPTURE(g);
            CHECK(g.rfind("src/gl/shaders/", 0) == 0);
            CHECK(fs::is_regular_file(std::string(BARYVIZ_SOURCE_DIR) + "/" + g));
        }
        for (const std::string& l : all_matches(body, std::regex("<code class=\"library\">([^<]+)</code>"))) {
            CAPTURE(l);
            CHECK(fs::is_regular_file(std::string(BARYVIZ_SOURCE_DIR) + "/" + l));
        }
        CHECK(contains(body, "<img src=\"fig/"));  // a figure rendered now
    }
    CHECK(sections >= 14);
    for (const char* number : {"1.3", "1.4", "1.5", "1.6", "2.1", "2.2", "2.3", "3.1", "3.2", "3.3,", "3.4", "3.5", "3.5.1"}) {
        CAPTURE(number);
        CHECK(headings.count(number) == 1);
    }
    // The corrections the README lists, each stated where its section is.
    CHECK(contains(html, "The thesis prints <var>H</var>(<var>E</var>) = &theta;<sub><var>E</var></sub>/2"));
    CHECK(contains(html, "only before the first <code>EmitVertex()</code>"));
    CHECK(contains(html, "<code>mean_negative_gc/5</code>"));
    CHECK(contains(html, "puts green at the minimum"));
}

TEST_CASE("report: its known answers hold -- Gauss-Bonnet, K on the sphere, the edge formula, second-order convergence") {
    const std::string html = read_bytes(report_dir() + "/index.html");
    // Gauss-Bonnet: Σ K(V) = 2πχ on every shape, closed or open (boundary term π − Σθ).
    const auto gauss_bonnet = table_after(html, "Gauss&ndash;Bonnet on the built-in shapes");
    REQUIRE(gauss_bonnet.size() >= 9);
    for (const auto& r : gauss_bonnet) {
        CAPTURE(r[0]);
        REQUIRE(r.size() == 8);
        const double total = std::stod(r[5]), chi = std::stod(r[4]);
        CHECK(std::abs(total - 2.0 * std::numbers::pi * chi) < 1e-4);  // printed to 6 digits
        CHECK(std::abs(std::stod(r[7])) < 1e-9);
    }
    // K on the sphere r = 2.5 tends to 1/r² = 0.16 with the mixed area, not with the barycentric.
    const auto sphere = table_after(html, "Icosphere scaled to");
    REQUIRE(sphere.size() == 5);
    CHECK(std::stod(sphere.back()[2]) == doctest::Approx(0.16).epsilon(1e-3));
    CHECK(std::stod(sphere.back()[3]) == doctest::Approx(0.16).epsilon(1e-3));
    CHECK(std::stod(sphere.back()[4]) < 1e-3);
    CHECK(std::stod(sphere.back()[6]) > 0.05);
    // H(E) = θ_E|E|/2 gives H = 1/(2r) on the cylinder; the printed θ_E/2 does not, and diverges.
    const auto edge = table_after(html, "Open cylinder");
    REQUIRE(edge.size() == 3);
    double previous_thesis = 0.0;
    for (const auto& r : edge) {
        CAPTURE(r[0]);
        const std::string ours = r[1], thesis = r[2];
        const double ours_min = std::stod(ours.substr(0, ours.find(" .. "))), ours_max = std::stod(ours.substr(ours.find(" .. ") + 4));
        CHECK(ours_min == doctest::Approx(1.0 / 1.5).epsilon(2e-3));
        CHECK(ours_max == doctest::Approx(1.0 / 1.5).epsilon(2e-3));
        const double thesis_min = std::stod(thesis.substr(0, thesis.find(" .. ")));
        CHECK(thesis_min > 1.5 * previous_thesis);  // grows with the refinement
        previous_thesis = thesis_min;
    }
    // Second order: each halving of h divides the sphere's K error by about 4.
    const auto ratios = table_after(html, "Successive ratios");
    REQUIRE(ratios.size() >= 5);
    for (const auto& r : ratios) {
        CAPTURE(r[0]);
        if (!r[1].empty()) CHECK(std::stod(r[1]) > 3.5);
        if (!r[3].empty()) CHECK(std::stod(r[3]) > 3.5);
    }
}

TEST_CASE("report: the same bytes for every thread count") {
    const std::string a = report_dir();
    const ScratchDir dir("report-threads");
    // OpenMP's idle threads spin by default: on a loaded 2-core machine that multiplies the run's
    // time several fold. Passive waiting changes nothing but the speed.
    const Run run = run_shell("OMP_WAIT_POLICY=passive '" + std::string(BARYVIZ_CLI_PATH) + "' report -o " +
                              quote(dir.file("r")) + " --size 64 --threads 2");
    REQUIRE_MESSAGE(run.status == 0, run.output);
    int files = 0;
    for (const auto& entry : fs::recursive_directory_iterator(a)) {
        if (!entry.is_regular_file()) continue;
        const std::string relative = fs::relative(entry.path(), a).string();
        CAPTURE(relative);
        CHECK(read_bytes(entry.path().string()) == read_bytes(dir.file("r/" + relative)));
        ++files;
    }
    CHECK(files >= 28);  // index.html, 2 plots, 25 figures
}

TEST_CASE("report: bad flags and an output that is a file fail with exit 2 and one line") {
    const ScratchDir dir("report-bad");
    { std::ofstream(dir.file("file")) << "x"; }
    for (const std::string& arguments :
         {std::string("report"), "report -o " + quote(dir.file("file")), "report -o " + quote(dir.file("d")) + " --size 3",
          "report -o " + quote(dir.file("d")) + " --bogus", "report -o " + quote(dir.file("d")) + " --threads -1"}) {
        CAPTURE(arguments);
        const Run run = run_baryviz(arguments);
        CHECK(run.status == 2);
        CHECK(line_count(run.output) == 1);
    }
    CHECK(read_bytes(dir.file("file")) == "x");
}

TEST_CASE("report: headless Chromium loads every image of the page") {
    const std::string chromium = baryviz::cli::chromium_path();  // the one report --pdf uses
    if (!baryviz::cli::is_executable_file(chromium)) {
        MESSAGE("skipped: " << chromium << " is not installed (Debian: apt-get install -y chromium)");
        return;
    }
    const std::string dir = report_dir();
    const std::string html = read_bytes(dir + "/index.html");
    const std::size_t images = all_matches(html, std::regex("<img ")).size();
    REQUIRE(images >= 27);
    const ScratchDir profile("report-chromium");
    const Run run = run_shell(
        "timeout 60 " + quote(chromium) + " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync --user-data-dir=" +
        quote(profile.path().string()) + " --dump-dom " +
        quote("file://" + fs::absolute(dir + "/index.html").string()));
    REQUIRE_MESSAGE(run.status == 0, run.output);
    // The page's own script sets the mark once every image has loaded with naturalWidth > 0.
    CHECK_MESSAGE(contains(run.output, "data-images-loaded=\"" + std::to_string(images) + "\""), run.output.substr(0, 2000));
}

namespace {

// "/Type /Page" objects (a page each), not "/Type /Pages" (the page tree's nodes).
int pdf_page_count(const std::string& pdf) {
    int pages = 0;
    for (const std::string key : {"/Type /Page", "/Type/Page"}) {
        for (std::size_t at = pdf.find(key); at != std::string::npos; at = pdf.find(key, at + 1)) {
            const std::size_t next = at + key.size();
            if (next < pdf.size() && pdf[next] != 's') ++pages;
        }
    }
    return pages;
}

int count_of(const std::string& text, const std::string& part) {
    int n = 0;
    for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
}

// No temporary file of an atomic write (name.tmp.PID.N) left anywhere under `dir`.
bool no_temporaries(const std::string& dir) {
    for (const auto& entry : fs::recursive_directory_iterator(dir)) {
        if (contains(entry.path().filename().string(), ".tmp.")) return false;
    }
    return true;
}

}  // namespace

TEST_CASE("report --pdf: a PDF with a page or more per section, the HTML unchanged") {
    const std::string chromium = baryviz::cli::chromium_path();
    if (!baryviz::cli::is_executable_file(chromium)) {
        MESSAGE("skipped: " << chromium << " is not installed (Debian: apt-get install -y chromium)");
        return;
    }
    const ScratchDir dir("report-pdf");
    const Run run = run_baryviz("report -o " + quote(dir.file("r")) + " --size 64 --threads 1 --pdf");
    REQUIRE_MESSAGE(run.status == 0, run.output);
    CHECK(contains(run.output, "report.pdf"));
    const std::string pdf = read_bytes(dir.file("r/report.pdf"));
    CHECK(pdf.rfind("%PDF-", 0) == 0);
    CHECK(contains(pdf.substr(pdf.size() > 64 ? pdf.size() - 64 : 0), "%%EOF"));  // complete, not cut off
    const std::string html = read_bytes(dir.file("r/index.html"));
    const int sections = count_of(html, "<section ");
    CHECK(sections >= 16);  // 14 techniques and 2 appendices
    const int pages = pdf_page_count(pdf);
    CAPTURE(pages);
    CHECK(pages >= sections);  // @media print starts each section on a new page
    // A4 (595.28 x 841.89 pt, @page size; Chromium writes 594.96 x 841.92), not its default US
    // Letter (612 x 792): every page's media box.
    const std::string box = "/MediaBox [0 0 ";
    int a4 = 0, boxes = 0;
    for (std::size_t at = pdf.find(box); at != std::string::npos; at = pdf.find(box, at + 1)) {
        ++boxes;
        std::size_t used = 0;
        const double width = std::stod(pdf.substr(at + box.size(), 20), &used);
        const double height = std::stod(pdf.substr(at + box.size() + used, 20));
        a4 += std::abs(width - 595.28) < 1.0 && std::abs(height - 841.89) < 1.0 ? 1 : 0;
    }
    CHECK(boxes >= pages);
    CHECK(a4 == boxes);
    // --pdf adds a file; the page is the same bytes as without it.
    CHECK(html == read_bytes(report_dir() + "/index.html"));
    CHECK(no_temporaries(dir.file("r")));
}

TEST_CASE("report --pdf without Chromium fails in one line and writes nothing -- a failed print leaves no report.pdf") {
    const ScratchDir dir("report-pdf-missing");
    const std::string cli = "'" + std::string(BARYVIZ_CLI_PATH) + "'";
    // No such binary: refused before any work.
    const Run missing = run_shell("BARYVIZ_CHROMIUM=" + quote(dir.file("no-such-chromium")) + " " + cli + " report -o " +
                                  quote(dir.file("r")) + " --size 16 --threads 1 --pdf");
    CHECK(missing.status == 2);
    CHECK(line_count(missing.output) == 1);
    CHECK(contains(missing.output, "--pdf needs Debian's chromium (apt-get install chromium)"));
    CHECK_FALSE(fs::exists(dir.file("r/report.pdf")));
    CHECK_FALSE(fs::exists(dir.file("r/index.html")));

    // A "browser" that runs and writes half a file where it was told to print: the report is
    // written, the print is rejected in one line on stderr, and no report.pdf (nor a temporary) is left.
    const std::string fake = dir.file("fake-chromium");
    {
        std::ofstream script(fake);
        script << "#!/bin/sh\nfor a in \"$@\"; do case \"$a\" in --print-to-pdf=*) printf 'PD' > \"${a#--print-to-pdf=}\";; "
                  "esac; done\nexit 0\n";
    }
    fs::permissions(fake, fs::perms::owner_all);
    const Run half = run_shell("( BARYVIZ_CHROMIUM=" + quote(fake) + " " + cli + " report -o " + quote(dir.file("r")) +
                               " --size 16 --threads 1 --pdf > /dev/null )");  // stderr alone
    CHECK(half.status == 2);
    CHECK(line_count(half.output) == 1);
    CHECK(contains(half.output, "not a PDF"));
    CHECK(fs::is_regular_file(dir.file("r/index.html")));
    CHECK_FALSE(fs::exists(dir.file("r/report.pdf")));
    CHECK(no_temporaries(dir.file("r")));

    // One that fails: its exit status is reported, an earlier report.pdf is left as it was.
    { std::ofstream(dir.file("r/report.pdf")) << "%PDF-earlier"; }
    const Run fails = run_shell("( BARYVIZ_CHROMIUM=/bin/false " + cli + " report -o " + quote(dir.file("r")) +
                                " --size 16 --threads 1 --pdf > /dev/null )");
    CHECK(fails.status == 2);
    CHECK(line_count(fails.output) == 1);
    CHECK(contains(fails.output, "exited with status 1"));
    CHECK(read_bytes(dir.file("r/report.pdf")) == "%PDF-earlier");
}
