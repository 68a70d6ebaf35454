// granvisc scenes: the record of auto's choice (rheology/surface_choice.hpp) in every report.
#pragma once

#include "granvisc/io/record.hpp"
#include "granvisc/rheology/surface_choice.hpp"

namespace granvisc::scene {

/// The record of a choice in every JSON report (element, shallow, collapse): chosen (the short
/// name), reason, lode_bound_deg (theta_max [deg]), stress_error_mc_vs_dp, stress_error_mn_vs_dp
/// and tolerance, each number with its unit.
io::Record choice_record(const rheology::SurfaceChoice& ch);

}  // namespace granvisc::scene
