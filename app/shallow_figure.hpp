// granvisc shallow: the quasi-2D sweep's Lode angle against epsilon, as SVG.
#pragma once

#include <string>

#include "granvisc/shallow/sweep.hpp"

namespace granvisc::app {

/// max|theta| [deg] of each surface of sweep.models against epsilon (log-log), with the eq. 45
/// estimate of the DP runs, the fitted exponent, the threshold eps (sweep.tol), the epsilons
/// above shallow_eps_max shaded and the bound |theta| <= 30 deg.
std::string lode_svg(const shallow::SweepResult& res, const shallow::SweepParams& sweep, double shallow_eps_max);

}  // namespace granvisc::app
