// granvisc shallow: the inclined-layer study run, as `granvisc shallow` and the C interface's
// granvisc_run do it: the scene's inputs checked before any computation, then
//   1d        one steady 1D run per surface (solver1d/layer1d.hpp) against Bagnold: the
//             document "shallow-1d";
//   quasi2d   the epsilon sweep with auto's choices (auto_choice.hpp): the document
//             "shallow-quasi2d".
// The documents are what `--json` prints (report.hpp, io::described with the resolved scene).
// Bad input is std::invalid_argument, a failed run std::runtime_error, each one line naming the
// value (the command line's exit codes 2 and 1).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "granvisc/scene/scene.hpp"
#include "granvisc/shallow/auto_choice.hpp"
#include "granvisc/shallow/inputs.hpp"
#include "granvisc/shallow/profiles.hpp"
#include "granvisc/solver1d/layer1d.hpp"

namespace granvisc::shallow {

/// The surfaces named by effects.yield_surface (--models); "auto" sets want_auto. An unknown
/// name is refused as "--models: unknown yield surface 'xx' (known: ...)".
std::vector<rheology::Surface> named_surfaces(const std::vector<std::string>& names, bool& want_auto);

/// 1D: the surfaces to run (auto: DP, layer1d_models), every parameter checked.
std::vector<rheology::Surface> check_1d(const Inputs& in, const scene::Resolution& r);

/// One 1D run.
struct Layer1dRun {
    rheology::Surface model = rheology::Surface::drucker_prager;
    solver1d::Layer1dResult result;
};

/// 1D: one run per surface, `each` called after each (the text row); `stop`, asked before
/// every IDA step, ends the study there (the stopped run is not kept: fewer runs than models).
/// A failed run throws std::runtime_error "dp: <IDA's message>".
std::vector<Layer1dRun> run_1d(const Inputs& in, const std::vector<rheology::Surface>& models,
                               const std::function<void(const Layer1dRun&)>& each = {},
                               const std::function<bool()>& stop = {});

/// 1D: the document "shallow-1d".
nlohmann::json layer1d_document(const std::vector<Layer1dRun>& runs, const Inputs& in, const scene::Resolution& r);

/// Quasi-2D: every parameter checked, in.sweep given the epsilons and the surfaces (DP first);
/// returns whether auto is asked for.
bool check_quasi2d(Inputs& in, const scene::Resolution& r);

/// Quasi-2D: the sweep with auto's choices (in.sweep.models becomes the surfaces run); `stop`
/// as for run_sweep (a stopped sweep returns with result.stopped, nothing thrown). A failed
/// run throws std::runtime_error "eps 0.01, mc: <message>".
AutoSweep run_quasi2d(Inputs& in, bool want_auto, const SweepStop& stop = {});

/// Quasi-2D: what a stopped sweep did: "after 3 of 21 runs of the sweep (1234 IDA steps)".
std::string stopped_sweep_text(const AutoSweep& s);

/// The runs' stations for the output folder (profiles.hpp): 1D, each run's one station (eps NaN).
std::vector<ProfileRun> profile_runs(const std::vector<Layer1dRun>& runs);
/// Quasi-2D: each run of the sweep, in the document's order.
std::vector<ProfileRun> profile_runs(const SweepResult& res);

/// --out (output.folder): checked before any work (io::check_output_target, in.out made the path
/// to write); false when not given.
bool check_out(Inputs& in, const scene::Resolution& r);

/// The --out folder of the 1D runs (outputs.hpp), `doc` (their document) given its "output".
void write_out(const Inputs& in, const std::vector<Layer1dRun>& runs, nlohmann::json& doc, const scene::Resolution& r);
/// The --out folder of the sweep, `doc` given its "output".
void write_out(const Inputs& in, const AutoSweep& s, nlohmann::json& doc, const scene::Resolution& r);

/// Quasi-2D: the document "shallow-quasi2d".
nlohmann::json quasi2d_document(const AutoSweep& s, const Inputs& in, const scene::Resolution& r);

}  // namespace granvisc::shallow
