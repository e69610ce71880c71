#pragma once
// The one place a requested thread count becomes an OpenMP team size.
#ifdef BARYVIZ_HAVE_OPENMP
#include <omp.h>
#endif

namespace baryviz {

// `requested` > 0 is taken as is; 0 means as many as OpenMP offers; without OpenMP, 1.
inline int resolve_thread_count(int requested) {
#ifdef BARYVIZ_HAVE_OPENMP
    return requested > 0 ? requested : omp_get_max_threads();
#else
    (void)requested;
    return 1;
#endif
}

}  // namespace baryviz
