// granvisc collapse: one granular collapse (a CollapseCase) run to its end time with one
// yield surface, with the diagnostics it asks for.
//
// Set-up: the sand fills the cylinder r < r0 or the ring r_inner < r < r_inner + r0 below h0;
// cells cut by the body get their exact (r-weighted) volume fraction, so the discrete sand
// volume is the body's pi (r_o^2 - r_i^2) h0. The pressure starts hydrostatic
// (axisym/projection.hpp).
//
// The loop (run.cpp, as Basilisk's run.h reads), until the last output time:
//   stops     a stop request (Ctrl-C: stop() returns true) ends the run with status interrupted,
//             the current state handed to on_state(..., "interrupted"); the step budget
//             (max_steps) or the wall-time budget (max_wall_s) with status step_limit or
//             wall_limit, the state handed to on_state(..., "last_good");
//   step      the solver's stable dt, shortened to land exactly on the next output time (the
//             write times before t_end, then t_end), taken with its retry
//             (axisym/step_control.hpp); a step that still fails is a blow-up: the state before
//             it is restored, handed to on_state(..., "last_good") and the run ends with status
//             blow_up and the reason;
//   outputs   at an output time: the profile h(r), VTK fields, shear bands and stress ratios (each
//             only when asked for); the Lode-angle map at the output time closest to
//             lode_field_time;
//   progress  the progress callback.
// Checkpoints: the run hands its whole state (RunState: the solver's, its accumulators, where it
// is in its schedule) to RunCallbacks::checkpoint after each output time, every
// checkpoint_every_s of wall time, and before it hands over a stopped state; run_collapse from
// such a state goes on as the run would have, bit for bit (restart.hpp writes it to disk).
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "granvisc/axisym/diagnostics.hpp"
#include "granvisc/axisym/solver.hpp"
#include "granvisc/axisym/step_control.hpp"
#include "granvisc/collapse/case.hpp"
#include "granvisc/rheology/names.hpp"
#include "granvisc/rheology/parameter.hpp"

namespace granvisc::collapse {

/// Numerics and effects beyond the CollapseCase (the collapse command's scene keys bind into it).
struct RunSettings {
    axisym::SolverOptions solver;       ///< linear solvers etc.; max_courant, max_dt, gravity come from the case
    bool air_viscous_stress = true;     ///< false: inviscid air (properties.hpp)
    axisym::DiagnosticSet diagnostics;  ///< which diagnostics to compute
    axisym::DiagnosticParams diagnostic_params;
    double lode_field_time = 0.2;      ///< time of the Lode-angle map [s]; > 0
    axisym::StepControl step_control;  ///< the acceptance rule of a step and its retries
    /// a run stops (status step_limit / wall_limit, the last good state kept)
    /// after this many time steps, or this wall time [s] (0: none); >= 1, >= 0
    long max_steps = 1000000;
    double max_wall_s = 0;
    /// wall time between two checkpoints [s] (0: only at the output times and where the run
    /// stops); >= 0
    double checkpoint_every_s = 300;
};
void validate(const RunSettings& s);
/// The settings a user sets (rheology/parameter.hpp), bound to s: the step and wall-time budgets,
/// the checkpoint interval and the Lode map's time.
std::vector<rheology::Parameter> run_parameters(RunSettings& s);

struct Progress {
    long step = 0;
    double t = 0, dt = 0, t_end = 0, wall_s = 0;
    double eta_s = 0;  ///< estimated remaining wall time [s]
};

struct ProfileSnapshot {
    double t = 0;
    std::string label;      ///< "t=0.1" or "end"
    std::vector<double> h;  ///< h(r_i) [m]
    double runout = 0, final_height = 0;
    axisym::ShearBands bands;     ///< when the shear_bands diagnostic is on
    axisym::StressRatios ratios;  ///< when the stress_ratios diagnostic is on
    /// when the well_posedness diagnostic is on and the friction law is a mu(I) law
    std::optional<axisym::WellPosedShares> well_posed;
};

struct LodeField {
    double t = -1;                  ///< < 0: not taken
    std::vector<double> theta_deg;  ///< NaN outside the sand or where ||D|| <= shear-band rate / 100
    std::vector<char> sand;         ///< 1 where the cell holds sand (alpha >= the diagnostics' sand_fraction)
    std::vector<double> h;          ///< the profile at that time (overlay)
};

/// How a run ended.
enum class RunStatus {
    completed,    ///< at t_end
    interrupted,  ///< a stop request
    step_limit,   ///< max_steps reached
    wall_limit,   ///< max_wall_s reached
    blow_up,      ///< a step failed after its retries
    error,        ///< an exception (the aspect sweep records it instead of throwing)
};
/// Its names (rheology/names.hpp): completed, interrupted, step limit, wall-time limit, blow-up, error.
const rheology::NameTable<RunStatus>& name_table(RunStatus);

struct RunResult {
    std::string model;  ///< "dp", "mc", "mn"
    RunStatus status = RunStatus::completed;
    /// what happened, for every status but completed and interrupted: "step limit (5 steps)
    /// reached at t = 0.01 s of t_end = 0.5 s", "blow-up at t = ... s (step N): <reason>",
    /// "error: <what>"
    std::string status_message;
    bool completed() const { return status == RunStatus::completed; }
    double runout = 0, final_height = 0;
    double volume_error = 0;         ///< |V_end / V_0 - 1| of the sand
    double sand_beyond_deposit = 0;  ///< share of the final sand volume beyond the runout (sand_beyond)
    double max_alpha_excess = 0;     ///< largest clip of alpha outside [0, 1] in any step
    long steps = 0;
    long rejected_steps = 0;     ///< steps redone with a smaller dt
    long transport_limited = 0;  ///< conservative momentum transport: CV velocities limited (all steps)
    double dt_mean = 0, dt_min = 0, dt_max = 0;
    std::string dt_limit_mostly;  ///< the limit that set most steps: courant, max_dt, growth
    double max_courant = 0;
    double wall_s = 0;
    long momentum_iterations = 0, pressure_iterations = 0;
    axisym::StageTimes stage_times;
    double t_end_reached = 0;
    std::vector<ProfileSnapshot> snapshots;
    axisym::DissipationHistogram dissipation;
    double dissipation_fraction_lode_5deg = 0;
    LodeField lode;
    std::vector<double> r;        ///< cell-centre radii of the profiles [m]
    std::vector<double> h_final;  ///< h(r) at the end [m] (always, whatever the diagnostics)
    double r_start = 0;           ///< where the runout is measured from: 0, or a ring's inner radius [m]
};

/// Everything a run carries from one step to the next besides its case and settings: what a
/// checkpoint holds, and what run_collapse resumes from.
struct RunState {
    axisym::SolverState solver;          ///< the fields, the clock, the time scheme's history, the momentum guess
    RunResult result;                    ///< the run's numbers so far (counters, snapshots, histogram, Lode map)
    long next_output = 0;                ///< the output times already written
    double dt = 0;                       ///< the last step's size [s]
    double dt_prev = 0;                  ///< the step-size controller's memory [s] (a short landing step left out)
    double dt_sum = 0;                   ///< the sum of the steps' sizes [s]
    double v0 = 0;                       ///< the initial sand volume [m^3]
    bool lands = false;                  ///< the last step landed on an output time
    std::map<std::string, long> limits;  ///< steps per limit that set them
    double wall_s = 0;                   ///< wall time spent so far [s] (timing only)
};

struct RunCallbacks {
    std::function<bool()> stop;                     ///< true: stop after this step
    std::function<void(const Progress&)> progress;  ///< after every step
    /// A state to keep: at the write times ("t=0.1", ..., "end"), "interrupted" or "last_good".
    std::function<void(const axisym::Simulation&, const std::string& label, const std::vector<double>* mc_dp,
                       const std::vector<double>* mn_dp)>
        on_state;
    /// The run's state at a checkpoint (see above); before on_state for a stopped run.
    std::function<void(const RunState&)> checkpoint;
};

/// The status as the reports write it: its name, or its message where it has one.
std::string status_text(const RunResult& r);

/// The grid of the case (validate(case) first).
axisym::Grid case_grid(const CollapseCase& c);
/// Initial alpha of the case.
std::vector<double> initial_alpha(const CollapseCase& c, const axisym::Grid& g);

/// The run of `c` with `surface`; from `resume` (a checkpoint of the same case, surface and
/// settings) when given.
RunResult run_collapse(const CollapseCase& c, rheology::Surface surface, const RunSettings& settings,
                       const RunCallbacks& callbacks = {}, const RunState* resume = nullptr);

}  // namespace granvisc::collapse
