// granvisc axisym: `effects.yield_surface: auto` for a collapse - the simplest surface accurate
// enough, chosen from a coarse Drucker-Prager pilot run of the same case.
//
// The pilot runs the case with cells of max(cell, 10 mm) (the case's own cell where 10 mm does
// not divide the domain) and only the dissipation diagnostic. The Lode angle below which 95% of
// its energy is dissipated bounds the stress error DP makes where the work is done, and
// granvisc::scene::choose_surface turns that bound into DP or MN against the tolerance.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>

#include "granvisc/axisym/collapse_run.hpp"
#include "granvisc/scene/auto_surface.hpp"

namespace granvisc::axisym {

struct PilotChoice {
    scene::SurfaceChoice choice;
    /// the choice's record (scene::to_json of SurfaceChoice) and the pilot run under "pilot"
    /// (cell, steps, wall time, dissipation share at |theta| < 5 deg): the summary's "auto"
    nlohmann::json record;
};

/// The pilot's cell [m]: 10 mm, or the case's cell if that is coarser or 10 mm does not divide
/// the domain.
double pilot_cell(const collapse::CollapseCase& c);

/// Run the pilot and choose (`tolerance`: relative ||T_dev|| error accepted from DP). nullopt
/// when `stop` asked the pilot to stop; std::runtime_error when it did not complete.
std::optional<PilotChoice> choose_by_pilot(const collapse::CollapseCase& c, const RunSettings& settings,
                                           double tolerance, const std::function<bool()>& stop = {});

}  // namespace granvisc::axisym
