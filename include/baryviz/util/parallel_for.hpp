#pragma once
// parallel_for: body(i) for every i in [0, count), split among `threads` OpenMP threads
// (resolve_thread_count: 0 = as many as OpenMP offers). The one way baryviz writes a parallel loop,
// so that every loop honours the caller's thread count (`--threads`).
//
// Determinism is the body's part: each i must write only its own elements, from inputs no other i
// writes; then the result cannot depend on the thread count. Nothing here reduces.
//
// Built without -fopenmp the pragma is ignored and the loop runs serially, in order: no macro is
// needed (and an OpenMP team of one thread runs it in the same order).
#include "baryviz/util/threads.hpp"

namespace baryviz {

// Contiguous blocks of about count / threads indices (schedule(static)): for bodies that cost
// about the same for every i.
template <class F>
void parallel_for(int threads, long long count, F&& body) {
#pragma omp parallel for schedule(static) num_threads(resolve_thread_count(threads))
    for (long long i = 0; i < count; ++i) body(i);
}

// Chunks of `chunk` indices handed to whichever thread is free (schedule(dynamic, chunk)): for
// bodies whose cost varies with i.
template <class F>
void parallel_for_dynamic(int threads, long long count, int chunk, F&& body) {
#pragma omp parallel for schedule(dynamic, chunk) num_threads(resolve_thread_count(threads))
    for (long long i = 0; i < count; ++i) body(i);
}

}  // namespace baryviz
