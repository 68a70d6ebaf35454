// granvisc collapse: the aspect-ratio sweep's report - JSON with fixed keys, a text table, and
// the figure (SVG, two panels: the normalised runout (r_inf - r0)/r0 and final height h_inf/r0
// against a on log-log axes with each model's points and Lube et al.'s laws as lines; the
// MC/MN-vs-DP differences against a).
#pragma once

#include "granvisc/io/record.hpp"
#include <string>

#include "granvisc/collapse/aspect_sweep.hpp"

namespace granvisc::collapse {

/// The sweep as JSON: {"mode": "aspect_sweep", "held_fixed", "base_volume", "base_r0", "cells",
/// "cells_along", "tol", "t_factor", "contour_levels", "models", "points": [{"a", "h0", "r0",
/// "cell", "cells_r", "cells_z", "domain_r", "domain_z", "t_end", "lube_runout",
/// "lube_relative_runout", "lube_final_height", "shape_difference", "shape_difference_model",
/// "runout_difference", "body_difference", "exceeds_tol", "auto": {"chosen", "lode_bound_deg", "agrees"}, "runs":
/// [{"model", "status", "runout", "relative_runout", "runout_vs_lube", "final_height", "final_height_over_r0",
/// "final_height_vs_lube", "contours": [{"h", "r"}], "front_moved_after_settle",
/// "dissipation_fraction_lode_5deg", "volume_error", "steps", "wall_s", "deposit_difference":
/// null | {"reference", "runout", "volume", "height", "contours": [{"h", "change"}]}}]}],
/// "a_threshold", "a_threshold_runout", "a_threshold_body", "regime": {"lube_break", "lube_slope_below",
/// "lube_slope_above", "slopes":
/// [{"model", "below", "above"}]}, "auto_agrees", "wall_s", "workers", "threads_per_run"}.
/// Non-finite numbers are null.
io::Record aspect_sweep_json(const AspectSweepResult& r, const AspectSweepParams& p, const CollapseCase& base);

/// A text table: per a and model, the runout against Lube's, the final height, E(|theta| < 5 deg),
/// the differences against DP; then the threshold, the regime slopes and auto's check.
std::string aspect_sweep_text(const AspectSweepResult& r, const AspectSweepParams& p);

/// The two-panel figure.
std::string aspect_sweep_svg(const AspectSweepResult& r, const AspectSweepParams& p);

}  // namespace granvisc::collapse
