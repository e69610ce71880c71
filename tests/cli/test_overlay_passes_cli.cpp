// `render --wireframe-style lines`, `--points`, `--point-size`, `--blend`: the CLI reaches the
// scene's passes (vis/overlay_passes.hpp), and a bad value is a one-line error with exit 2.
#include "cli/cli_run.hpp"

#include "baryviz/image/png.hpp"

#include <doctest/doctest.h>

#include <string>

using namespace baryviz::test;

namespace {

std::size_t lines_of(const std::string& s) {
    std::size_t n = 0;
    for (char c : s) n += c == '\n';
    return n;
}

}  // namespace

TEST_CASE("render: lines points and blend reach the image -- blend 1 is the opaque image -- shader is plain --wireframe") {
    ScratchDir dir("overlay-cli");
    const std::string scene = "render --shape torus:1,0.4,24,12 --view tilted --size 96x96";
    auto png = [&](const std::string& name, const std::string& options) {
        const Run r = run_baryviz(scene + " " + options + " -o " + quote(dir.file(name)));
        CAPTURE(r.output);
        REQUIRE(r.status == 0);
        return baryviz::read_png(dir.file(name));
    };
    const auto plain = png("plain.png", "--mode curvature-gouraud");
    const auto lines = png("lines.png", "--mode curvature-gouraud --wireframe-style lines --wireframe-width 2");
    const auto points = png("points.png", "--mode curvature-gouraud --points --point-size 4");
    const auto half = png("half.png", "--mode curvature-gouraud --blend 0.5");
    const auto one = png("one.png", "--mode curvature-gouraud --blend 1");
    const auto wire = png("wire.png", "--mode curvature-gouraud --wireframe");
    const auto shader = png("shader.png", "--mode curvature-gouraud --wireframe-style shader");
    CHECK(lines.pixels != plain.pixels);
    CHECK(points.pixels != plain.pixels);
    CHECK(points.pixels != lines.pixels);
    CHECK(half.pixels != plain.pixels);
    CHECK(one.pixels == plain.pixels);
    CHECK(shader.pixels == wire.pixels);
    CHECK(wire.pixels != lines.pixels);
    // The same for 1 and 2 threads, all together.
    const auto a = png("a.png", "--mode edge-linear --wireframe-style lines --points --blend 0.6 --threads 1");
    const auto b = png("b.png", "--mode edge-linear --wireframe-style lines --points --blend 0.6 --threads 2 --tile-size 8");
    CHECK(a.pixels == b.pixels);
}

TEST_CASE("render: a bad --blend or --point-size or --wireframe-style is a one-line error with exit 2") {
    ScratchDir dir("overlay-cli");
    const std::string scene = "render --shape icosphere:1 --size 32x32 -o " + quote(dir.file("x.png")) + " ";
    const char* bad[][2] = {
        {"--mode barycentric --blend 0", "--blend"},
        {"--mode barycentric --blend -0.5", "--blend"},
        {"--mode barycentric --blend 1.5", "--blend"},
        {"--mode barycentric --blend nan", "--blend"},
        {"--mode barycentric --blend inf", "--blend"},
        {"--mode barycentric --blend half", "--blend"},
        {"--mode phong --blend 0.5", "--blend"},
        {"--mode phong --points --point-size 0.5", "--point-size"},
        {"--mode phong --points --point-size 65", "--point-size"},
        {"--mode phong --points --point-size nan", "--point-size"},
        {"--mode phong --wireframe-style dotted", "--wireframe-style"},
    };
    for (const auto& row : bad) {
        // Not a structured binding: CAPTURE's lambda cannot capture one before C++20's P1091
        // (Clang 14 refuses it).
        const std::string options = row[0], flag = row[1];
        const Run r = run_baryviz(scene + options);
        CAPTURE(options);
        CAPTURE(r.output);
        CHECK(r.status == 2);
        CHECK(lines_of(r.output) == 1);
        CHECK(r.output.rfind("baryviz: error: ", 0) == 0);
        CHECK(r.output.find(flag) != std::string::npos);
    }
}
