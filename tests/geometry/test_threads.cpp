// resolve_thread_count seen from a translation unit of the library's user: it must give the
// library's answer, whatever the user's own macros (it is defined once, in baryviz_util). And
// parallel_for: every index once, on the caller's number of threads.
#include <doctest/doctest.h>

#include "baryviz/util/parallel_for.hpp"
#include "baryviz/util/threads.hpp"

#include <algorithm>
#include <vector>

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

TEST_CASE("parallel_for: every index once, for both schedules and any thread count") {
    for (const int threads : {0, 1, 2, 7}) {
        CAPTURE(threads);
        for (const long long count : {0LL, 1LL, 5LL, 10000LL}) {
            CAPTURE(count);
            std::vector<int> seen(static_cast<std::size_t>(count), 0);
            parallel_for(threads, count, [&](long long i) { ++seen[i]; });
            CHECK(std::count(seen.begin(), seen.end(), 1) == count);
            std::fill(seen.begin(), seen.end(), 0);
            parallel_for_dynamic(threads, count, 16, [&](long long i) { ++seen[i]; });
            CHECK(std::count(seen.begin(), seen.end(), 1) == count);
        }
    }
}

#ifdef _OPENMP
TEST_CASE("parallel_for: the thread count is the caller's") {
    constexpr long long n = 1000;
    std::vector<int> thread_of(n, -1), team_of(n, -1);
    auto record = [&](long long i) {
        thread_of[i] = omp_get_thread_num();
        team_of[i] = omp_get_num_threads();
    };
    // threads = 1: a team of one, whatever OpenMP would offer.
    parallel_for(1, n, record);
    CHECK(std::count(thread_of.begin(), thread_of.end(), 0) == n);
    CHECK(std::count(team_of.begin(), team_of.end(), 1) == n);
    parallel_for_dynamic(1, n, 8, record);
    CHECK(std::count(thread_of.begin(), thread_of.end(), 0) == n);
    // threads = 2: never more than two (OpenMP may give fewer, e.g. under OMP_THREAD_LIMIT).
    parallel_for(2, n, record);
    CHECK(*std::max_element(team_of.begin(), team_of.end()) <= 2);
    CHECK(*std::max_element(thread_of.begin(), thread_of.end()) < 2);
}
#endif
