#pragma once
// parallel_for: body(i) for every i in [0, count), split among `threads` OpenMP threads
// (resolve_thread_count: 0 = as many as OpenMP offers). The one way baryviz writes a parallel loop,
// so that every loop honours the caller's thread count (`--threads`) and passes exceptions on.
//
// Determinism is the body's part: each i must write only its own elements, from inputs no other i
// writes; then the result cannot depend on the thread count. Nothing here reduces.
//
// Exceptions: one cannot leave an OpenMP parallel region (the program would end in
// std::terminate), and a body may throw -- a user's shader functor, or the pipeline's own
// InputError. Each body's exception is caught; after the loop the one of the LOWEST index that
// threw is rethrown, the same for any thread count and any timing: every index below it runs,
// and bodies above one that threw may be skipped (they cannot change which is rethrown). What
// the bodies that ran wrote stays written.
//
// Built without -fopenmp the pragma is ignored and the loop runs serially, in order: no macro is
// needed (and an OpenMP team of one thread runs it in the same order).
#include "baryviz/util/threads.hpp"

#include <atomic>
#include <climits>
#include <exception>

namespace baryviz {

namespace detail {

// The exception of the lowest index that threw in a parallel loop, kept for after the region.
class LowestException {
public:
    // Whether index i still needs to run: no lower index has thrown.
    bool wanted(long long i) const { return i < lowest_.load(std::memory_order_relaxed); }
    // From the catch block of index i.
    void capture(long long i) noexcept {
#pragma omp critical(baryviz_lowest_exception)
        if (i < lowest_.load(std::memory_order_relaxed)) {
            lowest_.store(i, std::memory_order_relaxed);
            exception_ = std::current_exception();
        }
    }
    void rethrow_if_any() const {
        if (exception_) std::rethrow_exception(exception_);
    }

private:
    std::atomic<long long> lowest_{LLONG_MAX};
    std::exception_ptr exception_;
};

template <class F>
inline void run_guarded(LowestException& failure, long long i, F& body) {
    if (!failure.wanted(i)) return;
    try {
        body(i);
    } catch (...) {
        failure.capture(i);
    }
}

}  // namespace detail

// Contiguous blocks of about count / threads indices (schedule(static)): for bodies that cost
// about the same for every i. One block per thread, each in index order, guarded as a whole: a
// try block per index cost S1's vertex stage 5% more instructions (callgrind: 381.2M against
// 361.9M). A block stops at its first body that throws.
template <class F>
void parallel_for(int threads, long long count, F&& body) {
    const int team = resolve_thread_count(threads);
    const long long blocks = count < team ? count : team;
    detail::LowestException failure;
#pragma omp parallel for schedule(static) num_threads(team)
    for (long long b = 0; b < blocks; ++b) {
        // Block b is [⌊count·b / blocks⌋, ⌊count·(b + 1) / blocks⌋), without the product.
        const long long end = count / blocks * (b + 1) + count % blocks * (b + 1) / blocks;
        long long i = count / blocks * b + count % blocks * b / blocks;
        try {
            for (; i < end; ++i) body(i);
        } catch (...) {
            failure.capture(i);
        }
    }
    failure.rethrow_if_any();
}

// Chunks of `chunk` indices handed to whichever thread is free (schedule(dynamic, chunk)): for
// bodies whose cost varies with i.
template <class F>
void parallel_for_dynamic(int threads, long long count, int chunk, F&& body) {
    detail::LowestException failure;
#pragma omp parallel for schedule(dynamic, chunk) num_threads(resolve_thread_count(threads))
    for (long long i = 0; i < count; ++i) detail::run_guarded(failure, i, body);
    failure.rethrow_if_any();
}

}  // namespace baryviz
