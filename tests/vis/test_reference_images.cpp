// The golden images of reference_images/: every manifest command is run again with the
// `baryviz` executable and must give exactly the golden pixels (and their recorded SHA-256).
// The manifest is read here with its own few lines, not the library's parser, so that the
// format itself is checked too.
// Regenerate them with `baryviz reference regenerate reference_images` when a change of the
// images is intended, and say in the commit which images changed and why.
#include "baryviz/image/hash.hpp"
#include "baryviz/image/png.hpp"
#include "baryviz/pipeline/instruction_set.hpp"

#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct Line {
    std::string name, file, tolerance, digest, command;
};

const fs::path kDir = fs::path(BARYVIZ_SOURCE_DIR) / "reference_images";

// manifest.tsv, a golden manifest (testing/manifest.hpp), read here on its own: '#' comments,
// a header row naming the tab-separated columns, one row per case.
std::vector<Line> manifest() {
    std::ifstream in(kDir / "manifest.tsv");
    REQUIRE(in.good());
    std::vector<Line> lines;
    std::vector<std::string> columns;
    std::string text;
    while (std::getline(in, text)) {
        if (text.empty() || text[0] == '#') continue;
        std::vector<std::string> f;
        std::istringstream fields(text);
        std::string field;
        while (std::getline(fields, field, '\t')) f.push_back(field);
        if (columns.empty()) {
            columns = f;
            REQUIRE(columns == std::vector<std::string>{"name", "file", "tolerance", "sha256", "command"});
            continue;
        }
        REQUIRE(f.size() == columns.size());
        lines.push_back({f[0], f[1], f[2], f[3], f[4]});
    }
    return lines;
}

// The manifest's command with the executable's path, the output redirected and `extra` options.
std::string shell_command(std::string command, const std::string& output, const std::string& extra = "") {
    const std::string prefix = "baryviz ";
    REQUIRE(command.compare(0, prefix.size(), prefix) == 0);
    const std::size_t o = command.rfind(" -o ");
    REQUIRE(o != std::string::npos);
    command = command.substr(prefix.size(), o - prefix.size());
    return std::string("'") + BARYVIZ_CLI_PATH + "' " + command + extra + " -o '" + output + "' > /dev/null";
}

}  // namespace

TEST_CASE("reference images: the manifest lists every golden PNG, and each is small") {
    const std::vector<Line> lines = manifest();
    CHECK(lines.size() >= 20);
    std::set<std::string> listed, present;
    for (const Line& l : lines) listed.insert(l.file);
    for (const auto& entry : fs::directory_iterator(kDir)) {
        if (entry.path().extension() == ".png") present.insert(entry.path().filename().string());
    }
    CHECK(listed == present);
    for (const Line& l : lines) {
        CAPTURE(l.file);
        CHECK(l.file == l.name + ".png");
        CHECK(l.tolerance == "exact");
        // 256×256, plus the colour bar's panel where there is one.
        const bool colorbar = l.command.find("--colorbar") != std::string::npos;
        const baryviz::ImageRGBA8 golden = baryviz::read_png((kDir / l.file).string());
        CHECK(golden.width == (colorbar ? 368 : 256));
        CHECK(golden.height == 256);
        CHECK(l.command.find(" --size 256x256 ") != std::string::npos);
        CHECK(l.command.find(" -o " + l.file) != std::string::npos);
    }
}

TEST_CASE("reference images: every command re-renders identical pixels") {
    const std::vector<Line> lines = manifest();
    const fs::path scratch = fs::temp_directory_path() / ("baryviz-vis-reference-" + std::to_string(::getpid()));
    fs::create_directories(scratch);
    std::set<std::string> modes;
    for (const Line& l : lines) {
        CAPTURE(l.file);
        CAPTURE(l.command);
        const baryviz::ImageRGBA8 golden = baryviz::read_png((kDir / l.file).string());
        CHECK(baryviz::sha256_hex(golden) == l.digest);
        const std::string output = (scratch / l.file).string();
        REQUIRE(std::system(shell_command(l.command, output).c_str()) == 0);
        const baryviz::ImageRGBA8 again = baryviz::read_png(output);
        CHECK(again.width == golden.width);
        CHECK(again.height == golden.height);
        CHECK(again.pixels == golden.pixels);
        const std::size_t m = l.command.find(" --mode ");
        if (m != std::string::npos) modes.insert(l.command.substr(m + 8, l.command.find(' ', m + 8) - m - 8));
    }
    fs::remove_all(scratch);
    // Every mode of `baryviz render --help` has at least one golden image.
    for (const char* mode : {"barycentric", "primitive-id", "depth", "interpolate", "flat", "gouraud", "phong",
                             "max-diagram", "vertex-flat", "curvature-constant", "curvature-gouraud", "edge-regions",
                             "edge-linear", "face-flat"}) {
        CAPTURE(mode);
        CHECK(modes.count(mode) == 1);
    }
}

namespace {
// Every golden image rendered again with the CLI option `option` (a path that must not change a
// pixel), compared byte for byte with the golden file.
void check_golden_pixels_with(const std::string& option, const std::string& scratch_name) {
    const std::vector<Line> lines = manifest();
    const fs::path scratch = fs::temp_directory_path() / (scratch_name + "-" + std::to_string(::getpid()));
    fs::create_directories(scratch);
    for (const Line& l : lines) {
        CAPTURE(l.command);
        const baryviz::ImageRGBA8 golden = baryviz::read_png((kDir / l.file).string());
        const std::string output = (scratch / l.file).string();
        REQUIRE(std::system(shell_command(l.command, output, " " + option).c_str()) == 0);
        CHECK(baryviz::read_png(output).pixels == golden.pixels);
    }
    fs::remove_all(scratch);
}
}  // namespace

// The raster stage's AVX2 build (pipeline/instruction_set.hpp) must not change a pixel: every
// golden image again with the baseline build. Where this CPU has no AVX2 both renders take the
// baseline build, and the case says so.
TEST_CASE("reference images: the baseline instruction set gives the same pixels (--baseline-isa)") {
    // The CLI's build, not this file's (tests are built without the AVX2 build: tests/CMakeLists.txt).
#if defined(__OPTIMIZE__)
    if (!baryviz::raster_dispatch_picks_avx2(baryviz::RenderState{})) {
        MESSAGE("this CPU has no AVX2: the default renders already ran the baseline build");
    }
#else
    MESSAGE("an unoptimized build makes no AVX2 raster build: the default renders already ran the baseline build");
#endif
    check_golden_pixels_with("--baseline-isa", "baryviz-vis-baseline");
}

// Lane-parallel shading (pipeline/fragment_lanes.hpp) must not change a pixel: every golden image
// again with each fragment shaded on its own (the scalar instantiation of the same shaders). The
// first case shows the default, lane-parallel, path gives the golden pixels.
TEST_CASE("reference images: the scalar shading path gives the same pixels (--scalar-shading)") {
    check_golden_pixels_with("--scalar-shading", "baryviz-vis-scalar");
}
