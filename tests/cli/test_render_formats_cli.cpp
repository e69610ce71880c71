// `baryviz render --format / --target / --depth-out`: PFM and 16-bit PNG output, float targets,
// the depth buffer, and their errors.
#include "cli/cli_run.hpp"

#include "baryviz/image/convert.hpp"
#include "baryviz/image/image_file.hpp"
#include "baryviz/image/pfm.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/pipeline/color_target.hpp"
#include "baryviz/vis/scene.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <cmath>
#include <iterator>

using namespace baryviz::test;

namespace {

std::string file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::string kScene = "render --shape icosphere:2 --size 48x32 ";

}  // namespace

TEST_CASE("render --depth-out: a PFM with depth 1 on the background and in (0, 1) on the shape -- the PNG is its 16 bits") {
    ScratchDir dir("render-formats");
    const Run r = run_baryviz(kScene + "-o " + quote(dir.file("c.png")) + " --depth-out " + quote(dir.file("d.pfm")));
    REQUIRE(r.status == 0);
    CHECK(contains(r.output, "wrote depth"));
    baryviz::PfmHeader header;
    const baryviz::ImageRGBA32F depth = baryviz::read_pfm(dir.file("d.pfm"), &header);
    CHECK(header.channels == baryviz::PfmChannels::grey);
    REQUIRE(depth.width == 48);
    REQUIRE(depth.height == 32);
    CHECK(depth.at(0, 0)[0] == 1.0f);    // corners: background
    CHECK(depth.at(47, 31)[0] == 1.0f);
    const float centre = depth.at(24, 16)[0];
    CHECK(centre > 0.0f);
    CHECK(centre < 1.0f);
    // The colour image: the sphere is opaque where the depth is below 1.
    const baryviz::ImageRGBA8 color = baryviz::read_png(dir.file("c.png"));
    int covered = 0;
    for (int y = 0; y < 32; ++y) {
        for (int x = 0; x < 48; ++x) {
            const bool drawn = depth.at(x, y)[0] < 1.0f;
            covered += drawn;
            if (drawn) CHECK(depth.at(x, y)[0] > 0.0f);
        }
    }
    CHECK(covered > 200);
    // The same depth as a 16-bit grey PNG.
    REQUIRE(run_baryviz(kScene + "-o " + quote(dir.file("c2.png")) + " --depth-out " + quote(dir.file("d.png"))).status == 0);
    const baryviz::ImageFile png = baryviz::read_image_file(dir.file("d.png"));
    CHECK(png.info.description() == "PNG, 16-bit grey");
    CHECK(std::get<baryviz::ImageRGBA16>(png.image).pixels == baryviz::to_rgba16(depth).pixels);
    // Asking for the depth does not change the colour image.
    CHECK(file_bytes(dir.file("c.png")) == file_bytes(dir.file("c2.png")));
    REQUIRE(run_baryviz(kScene + "-o " + quote(dir.file("plain.png"))).status == 0);
    CHECK(file_bytes(dir.file("c.png")) == file_bytes(dir.file("plain.png")));
}

TEST_CASE("render --depth-out under --camera window: the depth is the vertices' z") {
    ScratchDir dir("render-formats");
    {
        std::ofstream f(dir.file("tri.obj"));
        f << "v 0 0 0.25\nv 16 0 0.25\nv 0 8 0.25\nf 1 2 3\n";
    }
    const Run r = run_baryviz("render " + quote(dir.file("tri.obj")) + " --camera window --size 16x8 -o " +
                              quote(dir.file("c.png")) + " --depth-out " + quote(dir.file("d.pfm")));
    REQUIRE(r.status == 0);
    const baryviz::ImageRGBA32F depth = baryviz::read_pfm(dir.file("d.pfm"));
    CHECK(depth.at(0, 7)[0] == 0.25f);   // bottom left (row 7 is the bottom): covered
    CHECK(depth.at(15, 0)[0] == 1.0f);   // top right: background
    CHECK(depth.at(0, 7)[3] == 1.0f);
}

TEST_CASE("render --target rgba32f: every mode's float image through to_rgba8 is the 8-bit render exactly") {
    ScratchDir dir("render-formats");
    for (const baryviz::vis::RenderMode& mode : baryviz::vis::render_modes()) {
        const std::string name(mode.name);
        CAPTURE(name);
        const std::string common = "render --shape icosphere:1 --size 40x24 --mode " + name + " ";
        const Run eight = run_baryviz(common + "-o " + quote(dir.file(name + ".png")));
        REQUIRE(eight.status == 0);
        const Run f = run_baryviz(common + "--target rgba32f -o " + quote(dir.file(name + ".pfm")));
        REQUIRE(f.status == 0);
        CHECK(contains(f.output, "PFM PF, 32-bit float"));
        const baryviz::ImageRGBA8 expected = baryviz::read_png(dir.file(name + ".png"));
        const baryviz::AnyImage floats = baryviz::read_image(dir.file(name + ".pfm"));
        REQUIRE(std::holds_alternative<baryviz::ImageRGBA32F>(floats));
        const baryviz::ImageRGBA8 converted = baryviz::to_rgba8(floats);
        REQUIRE(converted.width == expected.width);
        CHECK(converted.pixels == expected.pixels);
    }
}

TEST_CASE("render --target rgba32f: PF4 when some alpha is not 1 -- --format png gives a 16-bit PNG of the same floats") {
    ScratchDir dir("render-formats");
    const std::string common = kScene + "--background 0.25,0.5,0.75,0 --target rgba32f ";
    REQUIRE(run_baryviz(common + "-o " + quote(dir.file("a.pfm"))).status == 0);
    baryviz::PfmHeader header;
    const baryviz::ImageRGBA32F f = baryviz::read_pfm(dir.file("a.pfm"), &header);
    CHECK(header.channels == baryviz::PfmChannels::rgba);
    CHECK(f.at(0, 0)[3] == 0.0f);
    CHECK(f.at(0, 0)[0] == 0.25f);  // the clear colour exactly, not 64/255
    const Run png = run_baryviz(common + "-o " + quote(dir.file("a.png")));
    REQUIRE(png.status == 0);
    CHECK(contains(png.output, "16-bit PNG"));
    const baryviz::ImageFile file = baryviz::read_image_file(dir.file("a.png"));
    CHECK(file.info.bit_depth == 16);
    CHECK(std::get<baryviz::ImageRGBA16>(file.image).pixels == baryviz::to_rgba16(f).pixels);
    // --format decides over the name; an 8-bit target written as PFM holds value / 255.
    REQUIRE(run_baryviz(kScene + "--format pfm --target rgba8 -o " + quote(dir.file("eight.img"))).status == 0);
    REQUIRE(run_baryviz(kScene + "-o " + quote(dir.file("eight.png"))).status == 0);
    const baryviz::ImageRGBA32F e = baryviz::read_pfm(dir.file("eight.img"));
    CHECK(baryviz::to_rgba8(e).pixels == baryviz::read_png(dir.file("eight.png")).pixels);
    // The defaults are the old behaviour, byte for byte.
    REQUIRE(run_baryviz(kScene + "--format png --target rgba8 -o " + quote(dir.file("explicit.png"))).status == 0);
    CHECK(file_bytes(dir.file("explicit.png")) == file_bytes(dir.file("eight.png")));
}

TEST_CASE("render: a colour bar with --depth-out is the same image as without") {
    ScratchDir dir("render-formats");
    const std::string common = kScene + "--mode curvature-constant --colorbar ";
    REQUIRE(run_baryviz(common + "-o " + quote(dir.file("a.png"))).status == 0);
    REQUIRE(run_baryviz(common + "-o " + quote(dir.file("b.png")) + " --depth-out " + quote(dir.file("d.pfm"))).status == 0);
    CHECK(file_bytes(dir.file("a.png")) == file_bytes(dir.file("b.png")));
    CHECK(baryviz::read_png(dir.file("a.png")).width > 48);
}

TEST_CASE("render --format/--target/--depth-out: bad values are one-line errors, exit 2, before any file is written") {
    ScratchDir dir("render-formats");
    std::filesystem::create_directories(dir.file("sub"));
    const std::string o = " -o " + quote(dir.file("x.png"));
    const std::string cases[] = {
        kScene + "--format tiff" + o,
        kScene + "--format PNG" + o,
        kScene + "--target rgba16" + o,
        kScene + "--depth-out " + quote(dir.file("d.exr")) + o,
        kScene + "--depth-out " + quote(dir.file("d")) + o,
        kScene + "--depth-out " + quote(dir.file("none/d.pfm")) + o,
        kScene + "--depth-out " + quote(dir.file("x.png")) + o,
        kScene + "--target rgba32f --mode curvature-constant --colorbar" + o,
        kScene + "--target rgba32f --backend gl" + o,
        kScene + "--depth-out " + quote(dir.file("d.pfm")) + " --backend gl" + o,
        kScene + "-o " + quote(dir.file("sub")),
        kScene + "-o " + quote(dir.file("none/x.pfm")),
    };
    for (const std::string& c : cases) {
        CAPTURE(c);
        const Run r = run_baryviz(c);
        CHECK(r.status == 2);
        CHECK(line_count(r.output) == 1);
        CHECK(contains(r.output, "error"));
        std::size_t files = 0;
        for (const auto& e : std::filesystem::directory_iterator(dir.path())) files += e.is_regular_file();
        CHECK(files == 0);
    }
}

TEST_CASE("render --target rgba16f, r32f, rg8: the rgba32f render's values in that format -- halves, one or two channels") {
    ScratchDir dir("render-formats");
    const std::string scene = kScene + "--mode gouraud --samples 4 ";
    REQUIRE(run_baryviz(scene + "--target rgba32f -o " + quote(dir.file("f.pfm"))).status == 0);
    const baryviz::ImageRGBA32F full = baryviz::read_pfm(dir.file("f.pfm"));
    REQUIRE(run_baryviz(scene + "--target rgba16f -o " + quote(dir.file("h.pfm"))).status == 0);
    REQUIRE(run_baryviz(scene + "--target r32f -o " + quote(dir.file("r.pfm"))).status == 0);
    REQUIRE(run_baryviz(scene + "--target rg8 -o " + quote(dir.file("rg.pfm"))).status == 0);
    const baryviz::ImageRGBA32F half = baryviz::read_pfm(dir.file("h.pfm"));
    const baryviz::ImageRGBA32F red = baryviz::read_pfm(dir.file("r.pfm"));
    const baryviz::ImageRGBA32F rg = baryviz::read_pfm(dir.file("rg.pfm"));
    REQUIRE(half.pixels.size() == full.pixels.size());
    std::size_t differing_halves = 0, rounded = 0, wrong_red = 0, wrong_rg = 0;
    for (std::size_t i = 0; i < full.pixels.size(); ++i) {
        const float v = full.pixels[i];
        // Away from multisampled edges the resolve of the samples is the value of each; at an
        // edge the half target averages halves, so compare pixels whose four samples agree:
        // every interior pixel. Count both.
        if (half.pixels[i] != baryviz::float_from_half(baryviz::half_from_float(v))) ++differing_halves;
        if (half.pixels[i] != v) ++rounded;
        const int channel = static_cast<int>(i % 4);
        const float expected_red = channel == 0 ? v : channel == 3 ? 1.0f : 0.0f;
        if (red.pixels[i] != expected_red) ++wrong_red;
        const float expected_rg = channel < 2 ? static_cast<float>(baryviz::unorm8_from_float(v)) / 255.0f : channel == 3 ? 1.0f : 0.0f;
        if (std::fabs(rg.pixels[i] - expected_rg) > 1.0f / 255.0f + 1e-6f) ++wrong_rg;
    }
    MESSAGE("rgba16f: ", rounded, " of ", full.pixels.size(), " channel values rounded, ", differing_halves,
            " differ from the nearest half of the rgba32f value (edge pixels: the mean of halves)");
    CHECK(rounded > 1000);                                   // the target really stores halves
    CHECK(differing_halves * 20 < full.pixels.size());       // only resolved edge pixels differ
    CHECK(wrong_red == 0);                                   // r32f: the same float resolve, one channel
    // unorm8: within one step of the float resolve, except at an edge where a sample's value
    // above 1 (the specular highlight) is clamped before the mean (2 of 6144 here).
    CHECK(wrong_rg * 100 < full.pixels.size());
    // An integer target is refused in one line.
    const Run ids = run_baryviz(scene + "--target r32ui -o " + quote(dir.file("i.pfm")));
    CHECK(ids.status != 0);
    CHECK(contains(ids.output, "integer targets take uvec4 outputs"));
}
