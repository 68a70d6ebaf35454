// granvisc solver1d: one quasi-2D run of the inclined layer, in the formulation the options
// select: the transient one on N_x stations (transient.hpp, the default) or the reduced
// downslope march (march.hpp).
#pragma once

#include "granvisc/solver1d/march.hpp"
#include "granvisc/solver1d/transient.hpp"

namespace granvisc::solver1d {

/// One quasi-2D run in the formulation opt.formulation selects; `stop` asked before every step.
MarchResult solve_quasi2d(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt,
                          const StepHook& stop = {});

}  // namespace granvisc::solver1d
