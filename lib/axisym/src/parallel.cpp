// granvisc axisym: thread count of the OpenMP loops (see parallel.hpp).
#include "granvisc/axisym/parallel.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace granvisc::axisym {

int set_threads(int n) {
#ifdef _OPENMP
    if (n <= 0) n = omp_get_num_procs();
    omp_set_num_threads(n);
    return n;
#else
    (void)n;
    return 1;
#endif
}

int threads() {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

}  // namespace granvisc::axisym
