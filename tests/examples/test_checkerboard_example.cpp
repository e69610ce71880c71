// The checkerboard example (examples/checkerboard), built inside the library's own tree: its
// pixels are the ones committed in checkerboard.sha256, which the consumer builds of CI
// (scripts/check-consumers: installed package at -O0, -O3, -O3 -march=native, pkg-config,
// FetchContent) must reproduce byte for byte.
#include "checkerboard/scene.hpp"

#include "baryviz/image/hash.hpp"

#include <doctest/doctest.h>

#include <fstream>
#include <string>

using namespace baryviz;

TEST_CASE("the checkerboard example renders the committed pixels") {
    std::ifstream in(BARYVIZ_SOURCE_DIR "/examples/checkerboard/checkerboard.sha256");
    std::string expected;
    in >> expected;
    REQUIRE(expected.size() == 64);
    const std::string actual = sha256_hex(checkerboard::render_reference(checkerboard::make_scene()));
    INFO("an intended change of the pipeline's pixels rewrites examples/checkerboard/checkerboard.sha256 "
         "with render_cpu's printed sha256, and says why in its commit message");
    CHECK(actual == expected);
}

TEST_CASE("the checkerboard example: the same pixels for 1 and 2 threads, tiles 8 and 64") {
    checkerboard::Scene scene = checkerboard::make_scene(160, 120);
    scene.state.threads = 1;
    scene.state.tile_size = 64;
    const std::string one = sha256_hex(checkerboard::render_reference(scene));
    scene.state.threads = 2;
    scene.state.tile_size = 8;
    CHECK(sha256_hex(checkerboard::render_reference(scene)) == one);
}
