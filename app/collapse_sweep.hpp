// granvisc collapse --sweep-aspect: the aspect-ratio sweep's flags and command (the sweep, its
// report and figure are granvisc::collapse_sweep, lib/collapse/aspect_sweep*.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "granvisc/collapse/run.hpp"
#include "granvisc/collapse/case.hpp"
#include "scene_binder.hpp"

namespace granvisc::app {

struct CollapseSweepOptions {
    std::vector<double> aspects;  ///< set (not null): run the sweep
    std::string held = "volume", along = "shorter";
    double cells = 20, tol = 0.01, t_factor = 5;
    int workers = 0;  ///< 0: the idle cores
};

/// The sweep's scene keys (geometry.sweep_aspect, ...), bound into `o`.
void bind_sweep_keys(SceneBinder& b, CollapseSweepOptions& o);

/// Did the scene or a flag ask for the sweep?
bool sweep_requested(const nlohmann::json& scene);

/// What the sweep takes from the collapse command besides the base case and the run settings.
struct CollapseSweepContext {
    const SceneBinder& binder;
    const nlohmann::json& scene;
    std::vector<std::string> models;
    std::vector<double> contour_levels;
    std::string out;
    bool force = false, json = false, dry_run = false;
    int threads = 0;
};

/// Checks everything, runs the sweep, prints text or JSON, writes --out DIR (sweep.json, sweep.svg).
void run_collapse_sweep(const collapse::CollapseCase& base, const collapse::RunSettings& settings,
                        const CollapseSweepOptions& o, const CollapseSweepContext& ctx);

}  // namespace granvisc::app
