// granvisc axisym: thread count of the OpenMP loops (see parallel.hpp).
#include "granvisc/axisym/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace granvisc::axisym {

int set_threads(int n) {
#ifdef _OPENMP
    if (n <= 0) {
        // all cores, unless other processes keep them busy: a fork-join team whose threads
        // are time-sliced against other work waits at every barrier (measured on this 2-core
        // machine at a load of 7: 2 threads 13x slower than 1). The result does not depend on it.
        n = omp_get_num_procs();
        double load[1] = {0.0};
        if (getloadavg(load, 1) == 1 && load[0] > 0.5) n = std::max(1, n - static_cast<int>(std::lround(load[0])));
    }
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
