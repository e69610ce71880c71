// snap_to_subpixel (fixed_point.hpp) against an independent rounding: std::nearbyint of the
// exact product v · 2^bits under the default rounding mode (to nearest, ties to even), for
// random floats of every magnitude the guard band allows and beyond it, exact ties of both
// signs, and values next to the 2^52 boundary where snap_to_subpixel changes method.
#include "baryviz/pipeline/fixed_point.hpp"

#include <doctest/doctest.h>

#include <cfenv>
#include <cmath>
#include <cstdint>
#include <random>

using namespace baryviz;

namespace {

std::int64_t reference_snap(float v, int bits) {
    return static_cast<std::int64_t>(std::nearbyint(std::ldexp(static_cast<double>(v), bits)));
}

}  // namespace

TEST_CASE("snap_to_subpixel rounds v * 2^bits to nearest, ties to even, as nearbyint does, at 1 to 12 bits") {
    REQUIRE(std::fegetround() == FE_TONEAREST);
    std::mt19937 rng(2026);
    std::uniform_int_distribution<int> exponent(-30, 50);
    std::uniform_real_distribution<float> mantissa(1.0f, 2.0f);
    long long ties = 0, negative = 0;
    for (int bits = kMinSubpixelBits; bits <= kMaxSubpixelBits; ++bits) {
        CAPTURE(bits);
        for (int i = 0; i < 20000; ++i) {
            float v = std::ldexp(mantissa(rng), exponent(rng));
            if (i % 2 == 1) v = -v;
            REQUIRE(snap_to_subpixel(v, bits) == reference_snap(v, bits));
        }
        // Exact ties k + 1/2 (and integers) of both signs, around zero and far from it.
        for (std::int64_t k = -3000; k <= 3000; ++k) {
            for (const std::int64_t base : {std::int64_t{0}, std::int64_t{1} << 20, -(std::int64_t{1} << 22)}) {
                const float v = std::ldexp(static_cast<float>(2 * (base + k) + 1), -bits - 1);  // (base + k + 1/2) / 2^bits
                if (static_cast<double>(v) != std::ldexp(static_cast<double>(2 * (base + k) + 1), -bits - 1)) continue;
                REQUIRE(snap_to_subpixel(v, bits) == reference_snap(v, bits));
                ++ties;
                negative += v < 0.0f ? 1 : 0;
            }
        }
        // Next to |v · 2^bits| = 2^52, where the integer truncation gives way to floor.
        for (const float v : {std::ldexp(1.0f, 52 - bits), std::nextafter(std::ldexp(1.0f, 52 - bits), 0.0f),
                              std::nextafter(std::ldexp(1.0f, 52 - bits), 1e30f), -std::ldexp(1.0f, 52 - bits),
                              -std::nextafter(std::ldexp(1.0f, 52 - bits), 0.0f), std::ldexp(1.5f, 60 - bits)}) {
            REQUIRE(snap_to_subpixel(v, bits) == reference_snap(v, bits));
        }
    }
    CHECK(ties > 100000);
    CHECK(negative > 30000);
}
