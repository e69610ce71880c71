// `baryviz gallery`: every image is what the command printed under it makes (the gallery parses
// that command with render's own code), checked by running the printed commands.
#include "cli_run.hpp"

#include "baryviz/image/png.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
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

// PNG width and height from the IHDR chunk (big-endian, bytes 16..23).
std::pair<unsigned, unsigned> png_size(const std::string& bytes) {
    REQUIRE(bytes.size() >= 24);
    auto be32 = [&](std::size_t at) {
        unsigned v = 0;
        for (std::size_t i = 0; i < 4; ++i) v = v << 8 | static_cast<unsigned char>(bytes[at + i]);
        return v;
    };
    return {be32(16), be32(20)};
}

// Over the top-left side x side pixels of two images (a colour bar, appended on the right, left
// out): how many pixels differ, and by how much at most in a channel.
struct PairDifference {
    int pixels = 0;
    int worst = 0;
};
PairDifference pair_difference(const std::string& a_path, const std::string& b_path, int side) {
    const baryviz::ImageRGBA8 a = baryviz::read_png(a_path), b = baryviz::read_png(b_path);
    REQUIRE(std::min({a.width, a.height, b.width, b.height}) >= side);
    PairDifference d;
    for (int row = 0; row < side; ++row) {
        for (int x = 0; x < side; ++x) {
            int pixel = 0;
            for (int c = 0; c < 3; ++c) pixel = std::max(pixel, std::abs(int(a.at(x, row)[c]) - int(b.at(x, row)[c])));
            d.pixels += pixel > 0;
            d.worst = std::max(d.worst, pixel);
        }
    }
    return d;
}

}  // namespace

TEST_CASE("gallery: the command under each image renders exactly that image -- the shipped armadillo has its row") {
    const ScratchDir dir("gallery");
    const Run run = run_baryviz("gallery -o " + quote(dir.file("g")) + " --size 48 --threads 2");
    REQUIRE_MESSAGE(run.status == 0, run.output);
    const std::string html = read_bytes(dir.file("g/index.html"));
    const std::regex figure("<img src=\"([^\"]+)\"[^>]*><figcaption>[^<]*<br><code>([^<]+)</code>");
    int checked = 0, figures = 0, armadillo_figures = 0;
    for (auto it = std::sregex_iterator(html.begin(), html.end(), figure); it != std::sregex_iterator(); ++it) {
        ++figures;
        const std::string file = (*it)[1], command = html_unescape((*it)[2]);
        const bool armadillo = file.rfind("armadillo/", 0) == 0;
        armadillo_figures += armadillo;
        // A sample across meshes and modes keeps the test short; the shipped mesh's first too.
        if (figures % 9 != 1 && !(armadillo && armadillo_figures == 1)) continue;
        CAPTURE(command);
        REQUIRE(command.rfind("baryviz render ", 0) == 0);
        // The gallery's default for the modes' images: anti-aliased (the averaging-regions and
        // thesis-literal figures are single-sample: their hard borders are the point).
        const bool figure_section = file.rfind("averaging-regions/", 0) == 0 || file.rfind("thesis-literal/", 0) == 0;
        CHECK(figure_section == (command.find(" --samples 4 ") == std::string::npos));
        const std::string arguments = command.substr(std::string("baryviz ").size());
        const std::size_t o = arguments.rfind(" -o ");
        REQUIRE(o != std::string::npos);
        const std::string out = dir.file("again.png");
        const Run again = run_baryviz(arguments.substr(0, o) + " -o " + quote(out));
        REQUIRE_MESSAGE(again.status == 0, again.output);
        CHECK(read_bytes(out) == read_bytes(dir.file("g/" + file)));
        ++checked;
    }
    // 7 shapes x 20 shots and the shipped armadillo's 19 (no texture coordinates: no texture shot),
    // plus 3 comparisons x 3 shots x 8 meshes.
    CHECK(figures >= 7 * 20 + 19 + 3 * 3 * 8);
    CHECK(armadillo_figures == 19 + 3 * 3);
    CHECK(checked >= 24);
    int images = 0, armadillo_images = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir.file("g"))) {
        const bool png = entry.path().extension() == ".png";
        images += png;
        armadillo_images += png && entry.path().parent_path().filename() == "armadillo";
    }
    CHECK(images >= 7 * 20 + 19);
    CHECK(armadillo_images == 19);
    CHECK(std::filesystem::exists(dir.file("g/torus_1_0_4_32_16/texture.png")));
    CHECK_FALSE(std::filesystem::exists(dir.file("g/armadillo/texture.png")));

    // The shipped armadillo's row: credited, each command naming the file where this build finds
    // it (the source tree's data/), its images twice --size high, the shapes' at --size.
    CHECK_FALSE(contains(run.output, "no sample mesh"));
    CHECK(contains(html, "Stanford Computer Graphics Laboratory"));  // the credit its terms ask for
    CHECK(contains(html, "<h3>Armadillo"));
    const std::string mesh = std::string(BARYVIZ_SOURCE_DIR) + "/data/meshes/armadillo.obj";
    for (auto it = std::sregex_iterator(html.begin(), html.end(), figure); it != std::sregex_iterator(); ++it) {
        const std::string file = (*it)[1], command = html_unescape((*it)[2]);
        if (file.rfind("armadillo/", 0) != 0) continue;
        CAPTURE(command);
        CHECK(command.rfind("baryviz render " + mesh + " ", 0) == 0);
        // --colorbar widens an image; the height is --size's.
        const auto [width, height] = png_size(read_bytes(dir.file("g/" + file)));
        CHECK(height == 96);
        CHECK(width >= 96);
    }
    CHECK(png_size(read_bytes(dir.file("g/icosphere_2/flat.png"))) == std::pair<unsigned, unsigned>(48, 48));

    // The thesis-literal section (src/cli/gallery_literal.hpp): its files; the printed variants
    // and difference images captioned as such (no command makes them: the loop above skips them,
    // and re-runs a sample of the section's corrected images like every other); and each printed
    // variant against its correction, by what its printed line must do.
    CHECK(contains(html, "<h2>Thesis literal"));
    const std::string literal = dir.file("g/thesis-literal/");
    for (const char* stem : {"listing5-default", "listing5-thesis-look", "listing5-corrected",
                             "listing5-printed-negative-branch", "listing5-printed-mean-division", "listing5-printed",
                             "mean-corrected", "mean-printed-same-range", "mean-printed-own-range", "mean-diff",
                             "listing3-corrected", "listing3-printed-kept", "listing3-printed-cleared", "route-constant",
                             "route-gouraud", "route-gouraud-colour", "route-diff"}) {
        CAPTURE(stem);
        CHECK(std::filesystem::is_regular_file(literal + stem + ".png"));
        CHECK(contains(html, std::string("thesis-literal/") + stem + ".png"));
    }
    int literal_captions = 0;
    for (std::size_t i = html.find("<figcaption class=\"literal\">"); i != std::string::npos;
         i = html.find("<figcaption class=\"literal\">", i + 1)) {
        ++literal_captions;
    }
    CHECK(literal_captions == 9);  // 6 printed variants, 3 difference images
    auto pair = [&](const char* a, const char* b) { return pair_difference(literal + a + ".png", literal + b + ".png", 48); };
    // Listing 5's line 29 swaps red and green on the negative side: full-scale differences.
    const PairDifference negative = pair("listing5-corrected", "listing5-printed-negative-branch");
    CHECK(negative.worst >= 200);
    CHECK(negative.pixels >= 100);
    // Its division by a fifth of the mean blackens the negative side and saturates the positive one.
    CHECK(pair("listing5-corrected", "listing5-printed-mean-division").worst >= 200);
    // H(E) = theta_E/2 in the corrected image's range: values 1/|E| (several) times too large saturate.
    CHECK(pair("mean-corrected", "mean-printed-same-range").pixels >= 500);
    // In its own range only the edge lengths' pattern is left: smaller, but not nothing.
    const PairDifference own = pair("mean-corrected", "mean-printed-own-range");
    CHECK(own.pixels >= 200);
    CHECK(own.worst >= 8);
    // Listing 3 with outputs kept after EmitVertex() draws the corrected image; cleared, it does not.
    CHECK(read_bytes(literal + "listing3-corrected.png") == read_bytes(literal + "listing3-printed-kept.png"));
    const PairDifference cleared = pair("listing3-corrected", "listing3-printed-cleared");
    CHECK(cleared.pixels >= 500);
    CHECK(cleared.worst >= 64);
    // 3.5.1 with the thesis ramp on the bumpy sphere: the colour route differs visibly from the value route.
    const PairDifference route = pair("route-gouraud", "route-gouraud-colour");
    CHECK(route.worst >= 16);
    CHECK(route.pixels >= 50);
}
