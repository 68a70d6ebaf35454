// granvisc collapse: a collapse study run, as `granvisc collapse --run` and the C interface's
// granvisc_run do it, from the checked case and settings to the summary document:
//   auto      when asked for, a coarse DP pilot run chooses a surface (pilot.hpp), run as well;
//   runs      each model's run (run.hpp), stopping at the first that does not complete;
//   summary   the document "collapse" (report.hpp, io::described with the resolved scene):
//             what `--json` prints and summary.json holds;
//   folder    with an output folder: summary.json, profiles.csv/json/svg, dissipation.csv/svg,
//             lode_<model>.svg and vtk/ (field_files.hpp), staged and committed at the end; a
//             pilot stopped before any run leaves nothing behind;
//   restart   with an output folder, the restart state (restart.hpp) at each checkpoint of a run
//             and after each model run but the last; removed when the study is finished (every
//             run completed, or one blew up); a study resumed from it keeps its finished runs,
//             resumes the one in progress and runs the rest, and ends as it would have.
// Stop requests, progress, the states of the runs, warnings and notes go through StudyHooks.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "granvisc/axisym/diagnostics.hpp"
#include "granvisc/collapse/inputs.hpp"
#include "granvisc/collapse/restart.hpp"
#include "granvisc/collapse/run.hpp"
#include "granvisc/scene/scene.hpp"

namespace granvisc::collapse {

struct StudyHooks {
    std::function<bool()> stop;  ///< true: stop after the current step (the pilot's too)
    /// after every step of run k (from 0) of n, of `model`
    std::function<void(const std::string& model, std::size_t k, std::size_t n, const Progress&)> progress;
    std::function<void(const RunResult&)> run_done;  ///< after each run
    /// a state of `model`'s run (RunCallbacks::on_state: the write times, "interrupted", "last_good")
    std::function<void(const std::string& model, const axisym::Simulation&, const std::string& label)> on_state;
    std::function<void(const std::string&)> warn;  ///< a warning (a field with non-finite values)
    std::function<void(const std::string&)> note;  ///< auto's choice: "auto: mn: <reason>"
};

struct StudyOutput {
    bool pilot_stopped = false;  ///< auto's pilot was asked to stop: nothing run, nothing written
    std::vector<RunResult> runs;
    std::vector<std::optional<axisym::DepositDifference>> diffs;  ///< each run's deposit against the first's
    nlohmann::json summary;                                       ///< the document "collapse"
    /// the first run that did not complete, "model: status", and with a folder "; the last good
    /// state is in 'DIR/vtk'" ("" when all did)
    std::string failure;
    /// Whether the last run was stopped by a stop request.
    bool interrupted() const { return !runs.empty() && runs.back().status == RunStatus::interrupted; }
};

/// A study to go on with: the folder it goes on in (resumable_folder) and its state there.
struct StudyResume {
    std::filesystem::path folder;
    StudyState state;
};

/// The study of the output folder `dir` opened to go on with (`granvisc collapse --resume DIR`,
/// the C interface's granvisc_resume): resumable_folder(dir) and the state in it (read_state).
/// `warning` is set when another build wrote the state: the resumed run is bitwise the same as
/// one never interrupted only within one build. Throws std::invalid_argument naming `dir`.
StudyResume open_resume(const std::string& dir, std::string& warning);

/// The scene keys a resumed study may set: run control (max_steps, max_wall_s,
/// checkpoint_every_s, threads), which does not change its result, and output.run, output.json.
const std::vector<std::string>& resume_keys();

/// The study of the checked case `c` (make_case) with `settings` (make_settings) and the models,
/// contour levels and VTK format of `in`; `out`: the output folder, checked by the caller
/// (io::check_output_target; "": none), replaced when in.force; `resume`: go on from its state
/// (the case, settings and models those of its scene), in its folder, committed to `out`.
StudyOutput run_study(const CollapseCase& c, const Inputs& in, const scene::Resolution& res,
                      const RunSettings& settings, const std::string& out, const StudyHooks& hooks,
                      const StudyResume* resume = nullptr);

}  // namespace granvisc::collapse
