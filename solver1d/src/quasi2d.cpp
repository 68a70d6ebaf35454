// granvisc solver1d: one quasi-2D run in either formulation (see quasi2d.hpp).
#include "granvisc/solver1d/quasi2d.hpp"

namespace granvisc::solver1d {

MarchResult solve_quasi2d(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt,
                          const StepHook& stop) {
    return opt.formulation == Formulation::transient ? solve_transient(prm, spread, opt, stop)
                                                     : solve_march(prm, spread, opt, stop);
}

}  // namespace granvisc::solver1d
