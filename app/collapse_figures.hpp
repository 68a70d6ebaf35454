// granvisc collapse: the figures and tables of a collapse run (SVG, CSV, JSON text). Formatting
// only: every number comes from granvisc::axisym's RunResult.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granvisc/axisym/collapse_run.hpp"

namespace granvisc::app {

/// Profiles h(r) of all runs at all output times, Lube et al.'s runout marked (Fig. 6, 9, 13).
std::string profiles_svg(const std::vector<axisym::RunResult>& runs, const std::string& case_name, double lube_runout,
                         double r0);
/// The Lode angle of D in the sand at the map's time (Fig. 7, 10, 14).
std::string lode_svg(const axisym::RunResult& run, const axisym::Grid& g, const std::string& case_name);
/// Dissipated energy over the Lode angle, all runs (Fig. 17).
std::string dissipation_svg(const std::vector<axisym::RunResult>& runs, const std::string& case_name);
/// r, then h of each run at each output time.
std::string profiles_csv(const std::vector<axisym::RunResult>& runs);
nlohmann::json profiles_json(const std::vector<axisym::RunResult>& runs);
std::string dissipation_csv(const std::vector<axisym::RunResult>& runs);

}  // namespace granvisc::app
