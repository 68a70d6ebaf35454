// granvisc axisym: the number of threads of the module's parallel loops (OpenMP, parallel.hpp).
#pragma once

namespace granvisc::axisym {

/// Set the number of threads used by the axisym module (<= 0: all cores). Returns it.
int set_threads(int n);
/// The number of threads a parallel loop uses now.
int threads();

}  // namespace granvisc::axisym
