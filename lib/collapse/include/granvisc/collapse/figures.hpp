// granvisc collapse: the figures of a collapse run (SVG), as `collapse --run --out DIR` writes
// them; each yield surface keeps its colour in every figure. Formatting only: every number comes
// from the runs. RunResult (the tables: tables.hpp).
#pragma once

#include <string>
#include <vector>

#include "granvisc/collapse/run.hpp"

namespace granvisc::collapse {

/// Profiles h(r) of all runs at all output times, Lube et al.'s runout marked (Fig. 6, 9, 13).
std::string profiles_svg(const std::vector<RunResult>& runs, const std::string& case_name, double lube_runout,
                         double r0);
/// The Lode angle of D in the sand at the map's time (Fig. 7, 10, 14).
std::string lode_svg(const RunResult& run, const axisym::Grid& g, const std::string& case_name);
/// Dissipated energy over the Lode angle, all runs (Fig. 17).
std::string dissipation_svg(const std::vector<RunResult>& runs, const std::string& case_name);

}  // namespace granvisc::collapse
