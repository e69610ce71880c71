#pragma once
// The one place a requested thread count becomes an OpenMP team size.
//
// Out of line on purpose: the answer depends on whether baryviz itself was built with OpenMP, not
// on whether the caller's translation unit is. (An inline body testing a macro gave two different
// definitions of one function: the caller's returned 1 where the library's used every core.)

namespace baryviz {

// With OpenMP: `requested` > 0 is taken as is; 0 means as many as OpenMP offers
// (omp_get_max_threads(): OMP_NUM_THREADS, or the core count). Without OpenMP: always 1.
int resolve_thread_count(int requested);

}  // namespace baryviz
