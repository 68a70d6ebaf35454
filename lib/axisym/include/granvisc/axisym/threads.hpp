// granvisc axisym: the number of threads of the module's parallel loops (OpenMP, parallel.hpp).
#pragma once

namespace granvisc::axisym {

/// Set the number of threads used by the axisym module (<= 0: the cores that other processes
/// leave idle: the number of cores less the lesser of the 1-minute load average and the busy
/// cores sampled from /proc/stat over 0.42 s, a sample skipped when the load average is below 0.5;
/// at least 1). Returns it. Results do not depend on it.
int set_threads(int n);
/// The number of threads a parallel loop uses now.
int threads();
/// Busy cores of the whole machine over the least busy of six 70 ms windows (/proc/stat; the
/// calling thread sleeps meanwhile, other threads of this process count); NaN without /proc/stat.
/// What set_threads(0) compares with the load average.
double busy_cores_sampled();

}  // namespace granvisc::axisym
