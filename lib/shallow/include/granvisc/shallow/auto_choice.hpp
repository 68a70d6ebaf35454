// granvisc shallow: `effects.yield_surface: auto` for the inclined layer - the simplest surface
// accurate enough.
//
// 1D: plane shear has theta = 0 exactly, so every surface gives the same flow and DP, the
// simplest, is the choice without a run. Quasi-2D: the sweep always runs DP (the reference of
// its differences, and auto's pilot). Per epsilon, the Lode angle below which 95% of the DP
// run's power is dissipated bounds the stress error DP makes where the work is done, and
// rheology::choose_surface_by_dissipation turns that bound into DP or MN against the tolerance, with the
// friction coefficient of the Bagnold inlet, mu = tan(zeta) throughout the depth. When an
// epsilon needs MN and the sweep did not run it, the sweep runs again with MN.
#pragma once

#include <vector>

#include "granvisc/rheology/surface_choice.hpp"
#include "granvisc/shallow/sweep.hpp"

namespace granvisc::shallow {

/// auto's choice at one epsilon of a sweep.
struct EpsChoice {
    double eps = 0;
    rheology::SurfaceChoice choice;
};

/// The surfaces a 1D run computes: `named`, and DP for auto when it is not named.
std::vector<rheology::Surface> layer1d_models(std::vector<rheology::Surface> named, bool want_auto);

/// The surfaces of a sweep: `named`, with DP first when it is not named.
std::vector<rheology::Surface> sweep_models(std::vector<rheology::Surface> named);

/// auto's choice at the epsilon of each completed DP run of `res`, in the sweep's order
/// (`tolerance`: the relative ||T_dev|| error accepted from DP).
std::vector<EpsChoice> choose_per_eps(const SweepResult& res, const solver1d::LayerParams& layer, double tolerance);

/// A sweep with auto's choices.
struct AutoSweep {
    SweepResult result;
    std::vector<rheology::Surface> models;  ///< the surfaces run: sweep.models, and MN when auto needed it
    std::vector<EpsChoice> choices;         ///< empty without auto
};

/// run_sweep; with `want_auto`, auto's choices (sweep.tol its tolerance), and the sweep again
/// with MN when an epsilon needs it and sweep.models lacks it (not after a stopped sweep).
AutoSweep run_sweep_with_auto(const solver1d::LayerParams& layer, const solver1d::SpreadingParams& spread,
                              const solver1d::MarchOptions& march, const SweepParams& sweep, bool want_auto,
                              const SweepStop& stop = {});

}  // namespace granvisc::shallow
