// resolve_thread_count seen from a translation unit of the library's user: it must give the
// library's answer, whatever the user's own macros (it is defined once, in baryviz_util).
#undef BARYVIZ_HAVE_OPENMP  // a user's file does not have baryviz's private build macros
#include <doctest/doctest.h>

#include "baryviz/util/threads.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace baryviz;

TEST_CASE("resolve_thread_count: 0 is what OpenMP offers, a positive count is kept") {
#ifdef _OPENMP
    CHECK(resolve_thread_count(0) == omp_get_max_threads());
    CHECK(resolve_thread_count(1) == 1);
    CHECK(resolve_thread_count(3) == 3);
    const int before = omp_get_max_threads();
    omp_set_num_threads(2);  // OMP_NUM_THREADS as set by a program: 0 follows it
    CHECK(resolve_thread_count(0) == 2);
    omp_set_num_threads(before);
#else
    MESSAGE("this file is built without OpenMP: only the library's own answer is known to be >= 1");
    CHECK(resolve_thread_count(0) >= 1);
#endif
}

