// granvisc element: `effects.yield_surface: auto` for one tensor - the simplest surface accurate
// enough for its Lode angle (granvisc::rheology::choose_surface, with mu = sin(phi) and the
// request's tolerance and MN calibration).
#pragma once

#include <functional>
#include <optional>

#include "granvisc/element/element.hpp"
#include "granvisc/element/element_scene.hpp"
#include "granvisc/io/record.hpp"
#include "granvisc/rheology/surface_choice.hpp"

namespace granvisc::element {

/// auto's choice for the tensor of `r`.
rheology::SurfaceChoice choose_for(const Report& r, const Request& rq);

/// A tensor evaluated with auto's choice.
struct AutoEvaluation {
    Report report;
    /// without auto none; else the choice's record (scene::choice_record: chosen, reason,
    /// lode_bound_deg, the stress errors of MC and MN against DP, the tolerance)
    std::optional<io::Record> choice;
};

/// Evaluate one tensor with eval(setup) (DP alone when the request names no model but auto);
/// with auto, again with the chosen surface added to rq.setup.models (once), and its record.
AutoEvaluation evaluate_with_auto(const Request& rq, const std::function<Report(const Setup&)>& eval);

}  // namespace granvisc::element
