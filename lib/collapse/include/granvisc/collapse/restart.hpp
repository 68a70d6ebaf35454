// granvisc collapse: the restart state of a collapse study with an output folder, on disk, and
// the folder a resume goes on in.
//
// A study with --out DIR keeps DIR/restart/ while it is not finished:
//   state.json      {"format": "granvisc-collapse-state", "version": 1, "granvisc": {version,
//                   commit}, "scene": the resolved scene, "binary": {"file", "bytes",
//                   "fnv1a64"}, "study": the runs finished, the run in progress (RunState: every
//                   scalar; each array as {"at", "n"}, n doubles from double number `at` of the
//                   binary), the field files' time series, the folder's files};
//   state-P-K.bin   the arrays, raw doubles in the machine's byte order (little-endian on x86-64
//                   and aarch64), FNV-1a 64 over its bytes in state.json.
// Doubles in state.json are written so that they read back bit for bit (nlohmann's shortest
// round-trip form; "nan", "inf", "-inf" as strings). A state is written binary first (its own
// new name), then state.json by temp + rename, then the older binary removed: a kill at any
// instant leaves a state.json whose binary is there and whole.
// The folder: a study stopped by a signal, --max-steps or --max-wall is committed to DIR with
// its state; a study killed (SIGKILL, a power cut) leaves its staging folder .DIR.tmp-PID-N
// beside DIR, with the last state. resumable_folder(DIR) finds either; a finished study (every
// model run to t_end, or a blow-up) has no state. An aspect sweep (aspect_sweep.hpp) keeps its
// scene in DIR/restart/state.json and each of its runs' states in DIR/restart/run-K/.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "granvisc/axisym/vti.hpp"
#include "granvisc/collapse/run.hpp"

namespace granvisc::collapse {

/// The version of the state format; a state of another version is refused.
constexpr int state_format_version = 1;

/// Everything a study run carries on: its scene, its finished model runs, the run in progress,
/// and its output folder's bookkeeping.
struct StudyState {
    nlohmann::json scene;             ///< the resolved scene (the case, settings and models)
    std::vector<RunResult> finished;  ///< the model runs completed, in the order run
    std::optional<RunState> current;  ///< the run of the next model, when it has started
    /// the field files' bookkeeping: each model's .pvd entries, the non-finite fields' records
    std::map<std::string, std::vector<axisym::PvdEntry>> series;
    nlohmann::json nonfinite = nlohmann::json::array();
    std::vector<std::string> files;  ///< the folder's files when written (relative; restart/ left out)
    nlohmann::json written_by;       ///< read_state: the granvisc (version, commit) that wrote it
};

/// Where an output folder keeps its state: folder/restart.
std::filesystem::path state_folder(const std::filesystem::path& folder);

/// Write `s` into `dir` (state_folder(DIR), or an aspect sweep's run's folder in it: see above;
/// created when missing). Throws std::runtime_error on a failed write.
void write_state(const std::filesystem::path& dir, const StudyState& s);

/// The state in `dir`. Throws std::invalid_argument naming `shown` (the folder as the
/// user typed it) and what was expected: no state, another format or version, a binary missing,
/// short or with another checksum.
StudyState read_state(const std::filesystem::path& folder, const std::string& shown);

/// Remove state_folder(folder) (a finished study).
void remove_state(const std::filesystem::path& folder);

/// The files of `folder`, relative, sorted, restart/ left out.
std::vector<std::string> folder_files(const std::filesystem::path& folder);

/// Remove the files of `folder` (restart/ left alone) that `keep` does not list: what a run wrote
/// after its state (a stopped state's fields, its summary and tables).
void keep_only(const std::filesystem::path& folder, const std::vector<std::string>& keep);

/// The folder `granvisc collapse --resume DIR` goes on in: DIR when it holds a state, else the
/// staging folder of DIR left by a killed run with the newest state. Throws std::invalid_argument
/// naming DIR: a finished study, a folder that is no study's, nothing there.
std::filesystem::path resumable_folder(const std::string& dir);

}  // namespace granvisc::collapse
