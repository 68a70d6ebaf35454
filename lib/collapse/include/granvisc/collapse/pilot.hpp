// granvisc collapse: `effects.yield_surface: auto` for a collapse - the simplest surface accurate
// enough, chosen from a coarse Drucker-Prager pilot run of the same case.
//
// The pilot runs the case with cells of max(cell, 10 mm) (the case's own cell where 10 mm does
// not divide the domain) and only the dissipation diagnostic. The Lode angle below which 95% of
// its energy is dissipated bounds the stress error DP makes where the work is done, and
// rheology::choose_surface_by_dissipation turns that bound into DP or MN against the tolerance
// (choose_from_run, which the aspect sweep applies to each of its DP runs too).
#pragma once

#include <functional>
#include <optional>
#include <string>

#include "granvisc/collapse/run.hpp"
#include "granvisc/io/record.hpp"
#include "granvisc/rheology/surface_choice.hpp"

namespace granvisc::collapse {

struct PilotChoice {
    rheology::SurfaceChoice choice;
    /// the choice's record (scene::choice_record) and the pilot run under "pilot"
    /// (cell, steps, wall time, dissipation share at |theta| < 5 deg): the summary's "auto"
    io::Record record;
};

/// The pilot's cell [m]: 10 mm, or the case's cell if that is coarser or 10 mm does not divide
/// the domain.
double pilot_cell(const CollapseCase& c);

/// The friction coefficient auto's rule evaluates the surfaces at: sin(phi) for constant friction,
/// the quasi-static mu_s of a mu(I) law (where the deposit comes to rest).
double rule_friction(const rheology::FrictionParams& f);

/// auto's rule on the dissipation histogram of a completed DP run `dp` of `c` (mu =
/// rule_friction of its law and the MN calibration of its sand; under a mu(I) law the reason
/// says so); `source` says where the run came from in the reason.
rheology::SurfaceChoice choose_from_run(const RunResult& dp, const CollapseCase& c, double tolerance,
                                        const std::string& source);

/// Run the pilot and choose (`tolerance`: relative ||T_dev|| error accepted from DP). nullopt
/// when `stop` asked the pilot to stop; std::runtime_error when it did not complete.
std::optional<PilotChoice> choose_by_pilot(const CollapseCase& c, const RunSettings& settings, double tolerance,
                                           const std::function<bool()>& stop = {});

}  // namespace granvisc::collapse
