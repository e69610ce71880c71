// End-to-end: `baryviz render --mode texture` with its texture sources (--texture FILE, --texture
// checker, an OBJ material's map_Kd, the checker on a --shape), `--colormap-texture`, and the bad
// inputs: a mesh without UVs, a material map that cannot be read, a file that is not a PNG --
// exit 2 with one line naming what is missing, never a crash.
#include "cli/cli_run.hpp"

#include "baryviz/image/compare.hpp"
#include "baryviz/image/png.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <string>

using namespace baryviz;
using namespace baryviz::test;

namespace {

void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
}

// A unit quad facing +z with UVs on every corner, and optionally a material library.
std::string quad_obj(const std::string& mtllib) {
    std::string s;
    if (!mtllib.empty()) s += "mtllib " + mtllib + "\n";
    s += "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
    if (!mtllib.empty()) s += "usemtl painted\n";
    s += "f 1/1 2/2 3/3 4/4\n";
    return s;
}

void write_2x2_png(const std::string& path) {
    ImageRGBA8 image(2, 2);
    const unsigned char colours[4][4] = {{0, 0, 255, 255}, {255, 255, 255, 255}, {255, 0, 0, 255}, {0, 255, 0, 255}};
    for (int i = 0; i < 4; ++i) {
        for (int k = 0; k < 4; ++k) image.at(i % 2, i / 2)[k] = colours[i][k];
    }
    write_png(path, image);
}

void check_refused(const Run& run, const std::string& names) {
    CHECK_MESSAGE(run.status == 2, run.output);
    CHECK(line_count(run.output) == 1);
    CHECK_MESSAGE(contains(run.output, names), run.output);
    CHECK_FALSE(contains(run.output, "internal error"));
}

}  // namespace

TEST_CASE("render --mode texture: a shape gets the built-in checker, the same as --texture checker") {
    ScratchDir dir("texture-cli");
    const std::string a = dir.file("a.png"), b = dir.file("b.png");
    const Run one = run_baryviz("render --mode texture --shape torus --size 64x64 -o " + quote(a));
    REQUIRE_MESSAGE(one.status == 0, one.output);
    const Run two = run_baryviz("render --mode texture --shape torus --size 64x64 --texture checker -o " + quote(b));
    REQUIRE_MESSAGE(two.status == 0, two.output);
    CHECK(compare_images(read_png(a), read_png(b)).bitwise_equal);
    // Every built-in shape has UVs (a natural grid or the box projection): the mode draws on each.
    for (const char* shape : {"icosphere:1", "uvsphere", "cylinder", "saddle", "cube", "genus2:1", "fan", "bumpy-sphere:1"}) {
        const Run r = run_baryviz(std::string("render --mode texture --shape ") + shape + " --size 32x32 -o " + quote(a));
        CHECK_MESSAGE(r.status == 0, shape << ": " << r.output);
    }
}

TEST_CASE("render --mode texture: an OBJ's map_Kd, resolved next to its .mtl, is the texture") {
    ScratchDir dir("texture-cli");
    std::filesystem::create_directories(dir.path() / "materials" / "maps");
    write_2x2_png(dir.file("materials/maps/paint.png"));
    write_text(dir.file("materials/quad.mtl"), "newmtl painted\nKd 1 1 1\nmap_Kd -s 1 1 1 maps/paint.png\n");
    write_text(dir.file("quad.obj"), quad_obj("materials/quad.mtl"));
    const std::string from_mtl = dir.file("mtl.png"), from_flag = dir.file("flag.png"), checker = dir.file("c.png");
    const Run r = run_baryviz("render " + quote(dir.file("quad.obj")) + " --mode texture --unlit --size 64x64 -o " + quote(from_mtl));
    REQUIRE_MESSAGE(r.status == 0, r.output);
    const Run f = run_baryviz("render " + quote(dir.file("quad.obj")) + " --mode texture --unlit --size 64x64 --texture " +
                              quote(dir.file("materials/maps/paint.png")) + " -o " + quote(from_flag));
    REQUIRE_MESSAGE(f.status == 0, f.output);
    const Run c = run_baryviz("render " + quote(dir.file("quad.obj")) + " --mode texture --unlit --size 64x64 --texture checker -o " +
                              quote(checker));
    REQUIRE_MESSAGE(c.status == 0, c.output);
    const ImageRGBA8 image = read_png(from_mtl);
    CHECK(compare_images(image, read_png(from_flag)).bitwise_equal);
    CHECK(compare_images(image, read_png(checker)).differing_pixels > 100u);
    // The PNG's four colours all appear, each near its texel's centre (LINEAR magnification
    // blends them elsewhere): within 40 levels of the colour in every channel.
    bool red = false, green = false, blue = false, white = false;
    auto near = [](const std::uint8_t* p, int r, int g, int b) {
        return std::abs(p[0] - r) <= 40 && std::abs(p[1] - g) <= 40 && std::abs(p[2] - b) <= 40;
    };
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        const std::uint8_t* p = &image.pixels[i];
        red = red || near(p, 255, 0, 0);
        green = green || near(p, 0, 255, 0);
        blue = blue || near(p, 0, 0, 255);
        white = white || near(p, 255, 255, 255);
    }
    CHECK((red && green && blue && white));
}

TEST_CASE("render --mode texture: bad inputs exit 2 with one line naming what is missing") {
    ScratchDir dir("texture-cli");
    const std::string out = dir.file("out.png");
    // No texture coordinates.
    write_text(dir.file("plain.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    check_refused(run_baryviz("render " + quote(dir.file("plain.obj")) + " --mode texture --texture checker -o " + quote(out)),
                  "texture coordinates");
    // UVs, but no material and no --texture.
    write_text(dir.file("bare.obj"), quad_obj(""));
    check_refused(run_baryviz("render " + quote(dir.file("bare.obj")) + " --mode texture -o " + quote(out)), "map_Kd");
    // A map_Kd that does not exist: named.
    write_text(dir.file("gone.mtl"), "newmtl painted\nmap_Kd missing-map.png\n");
    write_text(dir.file("gone.obj"), quad_obj("gone.mtl"));
    check_refused(run_baryviz("render " + quote(dir.file("gone.obj")) + " --mode texture -o " + quote(out)), "missing-map.png");
    // A material library that does not exist: named.
    write_text(dir.file("nolib.obj"), quad_obj("nowhere.mtl"));
    check_refused(run_baryviz("render " + quote(dir.file("nolib.obj")) + " --mode texture -o " + quote(out)), "nowhere.mtl");
    // --texture naming a file that is not a PNG, and one that does not exist.
    write_text(dir.file("fake.png"), "GIF89a not really");
    check_refused(run_baryviz("render --shape torus --mode texture --texture " + quote(dir.file("fake.png")) + " -o " + quote(out)),
                  "fake.png");
    check_refused(run_baryviz("render --shape torus --mode texture --texture " + quote(dir.file("none.png")) + " -o " + quote(out)),
                  "none.png");
    CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("render --colormap-texture: the data modes draw through the map's 1D texture") {
    ScratchDir dir("texture-cli");
    const std::string a = dir.file("a.png"), b = dir.file("b.png");
    const Run table = run_baryviz("render --shape torus --mode curvature-gouraud --size 96x96 -o " + quote(a));
    REQUIRE_MESSAGE(table.status == 0, table.output);
    const Run texture = run_baryviz("render --shape torus --mode curvature-gouraud --size 96x96 --colormap-texture -o " + quote(b));
    REQUIRE_MESSAGE(texture.status == 0, texture.output);
    const CompareResult c = compare_images(read_png(a), read_png(b));
    for (int k = 0; k < 3; ++k) CHECK(c.max_abs_difference[k] <= 1.0);
}
