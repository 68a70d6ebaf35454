// granvisc collapse: the tables of a collapse run, as `collapse --run --out DIR` writes them.
// Formatting only: every number comes from the runs' RunResult.
//   profiles.csv     r_m, then h_m_<model>_<label> for each run and each of its snapshots, one
//                    row per cell-centre radius (8 significant digits);
//   profiles.json    {"r": [...], "runs": [{"model", "profiles": [{"label", "t", "runout",
//                    "final_height", "h": [...]}]}]};
//   dissipation.csv  theta_low_deg, theta_high_deg, then energy_J_<model> for each run, one row
//                    per Lode-angle bin (a run without the histogram: 0).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "granvisc/collapse/run.hpp"

namespace granvisc::collapse {

/// profiles.csv: r, then h of each run at each output time (the first run's radii).
std::string profiles_csv(const std::vector<RunResult>& runs);
/// profiles.json: the same with each snapshot's time, runout and final height.
nlohmann::json profiles_json(const std::vector<RunResult>& runs);
/// dissipation.csv: the energy dissipated per Lode-angle bin, one column per run.
std::string dissipation_csv(const std::vector<RunResult>& runs);

}  // namespace granvisc::collapse
