#pragma once
// Which instructions the raster stage runs on: its baseline build, or, on an x86-64 CPU that has
// AVX2, a second build of the same source for AVX2 (the way llvmpipe compiles its shaders for
// the CPU it runs on, here chosen among two builds made ahead of time).
//
// Does:
//   * cpu_has_avx2(): whether this CPU (and the operating system, which must save the 256-bit
//     registers) runs AVX2 code; asked once per process;
//   * raster_uses_avx2(state): whether a draw compiled here takes the AVX2 build -- the build
//     has it (kHaveAvx2RasterBuild), RenderState::instruction_set_dispatch is on, and the CPU
//     runs it. The run-time half, raster_dispatch_picks_avx2(state), is the same in every
//     translation unit; only raster_uses_avx2 depends on how its caller was compiled, so it
//     has internal linkage (two files of one program may be built differently: a user's -O0
//     file beside the installed -O3 library, or baryviz's tests, built without the AVX2 build).
//   * kHaveAvx2RasterBuild: whether this compilation made the AVX2 build at all: GCC or Clang
//     on x86-64, optimizing (not -O0: a debug build is not for speed, and the second build
//     costs compile time: src/vis/mode_vertex_flat.cpp at -O3 took 21.1 s instead of 17.0 s,
//     measured on an idle 2-core machine), unless BARYVIZ_NO_AVX2_RASTER
//     is defined. The AVX2 build covers the default path (single-sample, no stencil, early or no
//     depth test); the general path and multisampling run their baseline code in it.
// Does NOT:
//   * change a pixel. The AVX2 build is the same C++ with the same operations in the same order;
//     only the instructions carrying them differ (one blendvps for a lane select instead of
//     and / andnot / or, one 256-bit instruction for four doubles instead of two 128-bit ones,
//     three-operand forms). It enables no FMA (target "avx2" does not include it, and
//     -ffp-contract=off forbids contraction anyway: determinism.hpp), no approximate reciprocal
//     or square root, no reassociation, so every IEEE-754 operation rounds as in the baseline
//     build. tests/vis/test_reference_images.cpp renders every golden image with the dispatch
//     off (`baryviz render --baseline-isa`) and compares the bytes.
//   * build the vertex or primitive stage twice: measured with the whole program built for
//     AVX2 (callgrind, S4, one thread), the raster stage went from 956M to 626M instructions,
//     the vertex stage from 369M to 318M, and the primitive stage grew (1,502M to 1,528M).
//
// Limits: aarch64 has one build (NEON is its baseline). On x86-64 the baseline is whatever the
// compiler targets by default (SSE2 for Debian's GCC and Clang).
#include "baryviz/pipeline/render_state.hpp"

namespace baryviz {

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define BARYVIZ_X86_CPU_FEATURES 1
#endif
#if defined(BARYVIZ_X86_CPU_FEATURES) && defined(__OPTIMIZE__) && !defined(BARYVIZ_NO_AVX2_RASTER)
constexpr bool kHaveAvx2RasterBuild = true;  // const: internal linkage, this file's own value
#define BARYVIZ_AVX2_RASTER_BUILD 1
#else
constexpr bool kHaveAvx2RasterBuild = false;
#endif

// Whether this CPU and operating system run AVX2 instructions (GCC / Clang's CPUID and XGETBV
// check, __builtin_cpu_supports); false off x86-64. The same answer in every translation unit,
// whatever its optimization level (an inline function must have one definition).
inline bool cpu_has_avx2() {
#if defined(BARYVIZ_X86_CPU_FEATURES)
    static const bool has = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") != 0;
    }();
    return has;
#else
    return false;
#endif
}

// Whether a draw with `state` rasterizes with the AVX2 build where its caller was compiled with one.
inline bool raster_dispatch_picks_avx2(const RenderState& state) {
    return state.instruction_set_dispatch && cpu_has_avx2();
}

// Static (see the top): its value depends on this translation unit's kHaveAvx2RasterBuild.
static inline bool raster_uses_avx2(const RenderState& state) {
    return kHaveAvx2RasterBuild && raster_dispatch_picks_avx2(state);
}

}  // namespace baryviz
