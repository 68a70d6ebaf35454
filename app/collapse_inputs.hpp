// granvisc collapse: what the subcommand reads from its scene (flags over --scene over the
// defaults). Each key fills a library struct's own field where there is one (the case, the run
// settings, the OpenFOAM options); the fields here are the keys that are names or degrees (turned
// into the library's enums and radians by the subcommand) or that choose what to do.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "collapse_sweep.hpp"
#include "granvisc/axisym/collapse_run.hpp"
#include "granvisc/collapse/case.hpp"
#include "granvisc/foam/options.hpp"
#include "scene_binder.hpp"

namespace granvisc::app {

struct CollapseInputs {
    /// sand (its material keys bound to its fields), air, numerics, gravity and runout threshold;
    /// its geometry is the preset's
    collapse::CollapseCase c = collapse::preset("cylinder-low");
    collapse::Geometry geometry;  ///< the geometry keys, each over the preset only where given
    axisym::RunSettings settings;
    foam::OpenfoamOptions foam;  ///< procs and the slope domain's lengths (0: their defaults)
    std::string case_name = "cylinder-low", shape;
    std::string friction = "constant", mn_calibration = "isochoric";
    std::vector<std::string> models = {"dp", "mc", "mn"};  // "auto": chosen from a coarse DP pilot run
    double auto_tolerance = 0.01;
    std::vector<std::string> diagnostics = {"all"};
    bool inviscid_air = false;
    std::string linear_solver = "multigrid", advection = "tvd", momentum_transport = "advective",
                wall_viscosity = "wall", time_scheme = "bdf2";
    int threads = 0;
    std::vector<double> contour_levels = {0.05, 0.1, 0.2};  // fractions of h0
    std::string vtk_format = "xml";                         // xml: .vti + .pvd per model; legacy: ASCII .vtk
    bool run = false, force = false, json = false, clean_staging = false;
    bool dry_run = false;  // --dry-run: stop after every check
    std::string out;
    // --openfoam DIR: the OpenFOAM case of the same description (granvisc::foam)
    std::string openfoam, model = "dp", solver = "interFoam", openfoam_time_step = "viscous-limit";
    double wedge_deg = 5.0;
    std::string domain = "wedge", decomposition = "simple", column = "cylinder";
    double slope_deg = 15.0;
    nlohmann::json scene;        // the resolved scene, recorded in every output
    CollapseSweepOptions sweep;  // --sweep-aspect (collapse_sweep.hpp)
};

/// Bind every key of `granvisc collapse` to its field in `in`.
void bind_collapse_keys(SceneBinder& b, CollapseInputs& in);

/// The case: the bound sand, air and numerics on the preset's geometry, then every geometry key
/// the scene (or a flag) set, validated. Throws UsageError / std::invalid_argument.
collapse::CollapseCase make_case(const CollapseInputs& in);

/// The yield surfaces named (auto, resolved by the pilot run, left out). Throws UsageError.
std::vector<rheology::Surface> parse_models(const std::vector<std::string>& names);

/// The run settings, validated; without an output folder the fields are not computed.
axisym::RunSettings make_settings(const CollapseInputs& in, bool have_out);

/// Keys that only one way of running uses (--run, --openfoam), refused where they would be
/// ignored. Throws UsageError.
void refuse_ignored_keys(const CollapseInputs& in, const SceneBinder& b);

/// --openfoam DIR: write one model's OpenFOAM case of `c` (every check before anything is
/// written) and print what was written.
void write_openfoam_case(collapse::CollapseCase c, const CollapseInputs& in);

}  // namespace granvisc::app
