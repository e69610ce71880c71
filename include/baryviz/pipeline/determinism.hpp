#pragma once
// The floating-point rules of the reference path, checked where they matter: in the translation
// unit that instantiates draw<>.
//
// draw<> and the shader functors are templates, so their arithmetic is compiled with the flags
// of the user's file, not the library's. Two settings would change pixels there:
//   * -ffast-math (or any of its parts) lets the compiler reorder and approximate: refused at
//     compile time below;
//   * contraction of a*b + c into one fused multiply-add (GCC's default in C++ with FMA
//     hardware, e.g. -march=native; Clang's within one expression). No macro says whether it
//     is on, so draw() asks the compiler at run time: check_fp_contraction() evaluates one
//     product-plus-sum whose fused and unfused results differ, in the caller's translation unit,
//     and throws std::logic_error when it was fused.
// Linking baryviz::pipeline (CMake) or using `pkg-config --cflags baryviz` adds the right flags
// (-ffp-contract=off -fno-fast-math, and SSE2 arithmetic on x86); see README, "Determinism".
//
// Not checked: -ffp-contract=fast on a CPU without FMA (nothing can be fused there, so the
// pixels are right), and flags that change rounding at run time (fesetround; the pipeline
// assumes round-to-nearest, the C++ default).
#include <stdexcept>

#if defined(__FAST_MATH__)
#error "baryviz: this file is compiled with -ffast-math, which changes the reference's pixels; compile it with -fno-fast-math (linking baryviz::pipeline adds it)"
#endif

namespace baryviz {

namespace detail {
// a * b + c rounded twice (product, then sum): compiled in the library with -ffp-contract=off.
float unfused_multiply_add(float a, float b, float c);
}  // namespace detail

namespace {  // each translation unit checks its own compilation

// Throws std::logic_error when this translation unit fuses multiply-adds.
inline void check_fp_contraction() {
    // (1 + 2^-12)^2 - 1: fused it is 2^-11 + 2^-24; rounded twice the 2^-24 is lost.
    volatile float va = 1.0f + 0x1p-12f, vb = 1.0f + 0x1p-12f, vc = -1.0f;
    const float a = va, b = vb, c = vc;
    const float here = a * b + c;
    if (here != detail::unfused_multiply_add(a, b, c)) {
        throw std::logic_error(
            "baryviz: this translation unit is compiled with floating-point contraction (fused "
            "multiply-add) on, which changes the reference's pixels; compile it with -ffp-contract=off "
            "(linking baryviz::pipeline in CMake adds it)");
    }
}

}  // namespace

}  // namespace baryviz
