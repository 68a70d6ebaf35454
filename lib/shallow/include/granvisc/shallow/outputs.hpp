// granvisc shallow: the output folder of `granvisc shallow --out DIR` - assembled under a staging
// name and renamed when complete (io::StagedFolder; an existing folder only replaced with
// --force), so a refused, failed or interrupted run leaves no partial output:
//   summary.json        the --json document (its "output": the folder and these files)
//   profiles.json       every run's depth profiles (profiles.hpp), units, version, the scene
//   profiles_*.csv      one per run (profiles.hpp)
//   velocity.svg        1D: u(z) against Bagnold's exact profile (profile_figures.hpp)
//   theta_*_eps*.svg    quasi-2D: theta(x, z) of each run (profile_figures.hpp)
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "granvisc/scene/scene.hpp"
#include "granvisc/shallow/profiles.hpp"

namespace granvisc::shallow {

/// The files of the folder, in the order above.
std::vector<std::string> output_files(const std::vector<ProfileRun>& runs);

/// The document's "output": {"folder": folder, "files": output_files(runs)}.
void add_output(nlohmann::json& doc, const std::string& folder, const std::vector<ProfileRun>& runs);

/// What the folder shows besides the profiles.
struct OutputContext {
    const solver1d::LayerParams* layer = nullptr;
    double flow_floor = 0.2;        ///< quasi-2D: MarchOptions::flow_floor (the maps' flowing region)
    std::vector<double> error_max;  ///< 1D: each run's max |u - u_exact| / u_s (the figure's legend)
};

/// Writes the folder (`summary`: the document, with add_output). Throws std::runtime_error
/// naming the path when a write fails.
void write_output_folder(const std::string& folder, bool force, const nlohmann::json& summary,
                         const std::vector<ProfileRun>& runs, const OutputContext& ctx, const scene::Resolution& r);

}  // namespace granvisc::shallow
