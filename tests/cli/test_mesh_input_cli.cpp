// End-to-end: hostile mesh paths and files given to the `baryviz` executable (issue 15) exit 2
// with one printable line naming the file -- never exit 3 (an internal error), never a crash.
#include "cli/cli_run.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <string>

using namespace baryviz::test;

namespace {

void write_bytes(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary);
    out << bytes;
}

bool printable(const std::string& text) {
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n' && i + 1 == text.size()) continue;  // the line's own end
        if (c < 0x20 || c == 0x7F) return false;
    }
    return true;
}

void check_refused(const Run& run, const std::string& names) {
    CHECK_MESSAGE(run.status == 2, run.output);
    CHECK(line_count(run.output) == 1);
    CHECK_MESSAGE(printable(run.output), run.output);
    CHECK_MESSAGE(contains(run.output, names), run.output);
    CHECK_FALSE(contains(run.output, "internal error"));
}

}  // namespace

TEST_CASE("a directory given as the mesh is bad input: exit 2, one line naming it") {
    ScratchDir dir("mesh-input-cli");
    for (const char* name : {"meshes.obj", "meshes.off", "meshes.ply"}) {
        std::filesystem::create_directories(dir.file(name));
        check_refused(run_baryviz("info " + quote(dir.file(name))), name);
    }
}

TEST_CASE("control bytes of a binary file never reach the terminal raw") {
    ScratchDir dir("mesh-input-cli");
    std::string garbage = "\x1b[2J\x1b]0;title\x07";
    for (int i = 0; i < 300; ++i) garbage += static_cast<char>(i * 37 % 256);
    for (const char* name : {"bin.obj", "bin.off", "bin.ply"}) {
        write_bytes(dir.file(name), std::string(name) == "bin.ply" ? "ply\n" + garbage : "v 0 0 " + garbage);
        check_refused(run_baryviz("info " + quote(dir.file(name))), name);
    }
}

TEST_CASE("the red-team inputs: a \\v-separated normal line, a 4e9-item PLY element") {
    ScratchDir dir("mesh-input-cli");
    write_bytes(dir.file("vt.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nvn\v0 0 1\nf 1//2 2//2 3//2\n");
    check_refused(run_baryviz("info " + quote(dir.file("vt.obj"))), "vt.obj:5: control byte \\x0b");
    write_bytes(dir.file("big.ply"),
                "ply\nformat binary_little_endian 1.0\nelement junk 4000000000\nelement vertex 0\nproperty float x\n"
                "property float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n");
    check_refused(run_baryviz("info " + quote(dir.file("big.ply"))), "big.ply: element junk declares 4000000000 items");
}
