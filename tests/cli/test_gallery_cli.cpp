// `baryviz gallery`: every image is what the command printed under it makes (the gallery parses
// that command with render's own code), checked by running the printed commands.
#include "cli_run.hpp"

#include <doctest/doctest.h>

#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace baryviz::test;

namespace {

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string html_unescape(std::string s) {
    for (const auto& [entity, c] : std::vector<std::pair<std::string, std::string>>{
             {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&amp;", "&"}}) {
        for (std::size_t i = s.find(entity); i != std::string::npos; i = s.find(entity, i + c.size())) {
            s.replace(i, entity.size(), c);
        }
    }
    return s;
}

}  // namespace

TEST_CASE("gallery: the command under each image renders exactly that image") {
    const ScratchDir dir("gallery");
    const Run run = run_baryviz("gallery -o " + quote(dir.file("g")) + " --size 48 --threads 2");
    REQUIRE_MESSAGE(run.status == 0, run.output);
    const std::string html = read_bytes(dir.file("g/index.html"));
    const std::regex figure("<img src=\"([^\"]+)\"[^>]*><figcaption>[^<]*<br><code>([^<]+)</code>");
    int checked = 0, figures = 0;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), figure); it != std::sregex_iterator(); ++it) {
        ++figures;
        if (figures % 9 != 1) continue;  // a sample across meshes and modes keeps the test short
        const std::string file = (*it)[1], command = html_unescape((*it)[2]);
        CAPTURE(command);
        REQUIRE(command.rfind("baryviz render ", 0) == 0);
        const std::string arguments = command.substr(std::string("baryviz ").size());
        const std::size_t o = arguments.rfind(" -o ");
        REQUIRE(o != std::string::npos);
        const std::string out = dir.file("again.png");
        const Run again = run_baryviz(arguments.substr(0, o) + " -o " + quote(out));
        REQUIRE_MESSAGE(again.status == 0, again.output);
        CHECK(read_bytes(out) == read_bytes(dir.file("g/" + file)));
        ++checked;
    }
    CHECK(figures >= 119);  // 7 shapes x 17 shots, plus the comparisons
    CHECK(checked >= 13);
}
