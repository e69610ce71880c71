#include "baryviz/util/threads.hpp"

// _OPENMP is the compiler's own (set by -fopenmp, which baryviz_util gets with the OpenMP target),
// so this file answers for the library as built, whatever the caller's flags.
#ifdef _OPENMP
#include <omp.h>
#endif

namespace baryviz {

int resolve_thread_count(int requested) {
#ifdef _OPENMP
    return requested > 0 ? requested : omp_get_max_threads();
#else
    (void)requested;
    return 1;
#endif
}

}  // namespace baryviz
