// granvisc axisym: the number of threads of the module's parallel loops (OpenMP, parallel.hpp).
#pragma once

namespace granvisc::axisym {

/// Set the number of threads used by the axisym module (<= 0: the cores that the 1-minute load
/// average leaves idle, at least 1). Returns it. Results do not depend on it.
int set_threads(int n);
/// The number of threads a parallel loop uses now.
int threads();

}  // namespace granvisc::axisym
