// determinism.hpp: a draw compiled with fused multiply-adds is refused, one compiled with the
// library's flags is not.
#include "contracted_draw.hpp"
#include "baryviz/pipeline/determinism.hpp"

#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

using namespace baryviz;

TEST_CASE("check_fp_contraction passes in a translation unit built with baryviz's flags") {
    CHECK_NOTHROW(check_fp_contraction());
    CHECK(detail::unfused_multiply_add(1.0f + 0x1p-12f, 1.0f + 0x1p-12f, -1.0f) == 0x1p-11f);
}

TEST_CASE("draw() refuses to run in a translation unit that fuses multiply-adds") {
#if defined(BARYVIZ_TEST_CONTRACTED_DRAW)
    if (!__builtin_cpu_supports("fma")) {
        MESSAGE("skipped: this CPU has no FMA, so nothing can be fused");
        return;
    }
    try {
        test::draw_in_contracted_translation_unit();
        FAIL("draw() ran with contraction on");
    } catch (const std::logic_error& e) {
        CHECK(std::string(e.what()).find("-ffp-contract=off") != std::string::npos);
    }
#else
    MESSAGE("skipped: the contracted translation unit is built only for x86-64 with GCC or Clang");
#endif
}
