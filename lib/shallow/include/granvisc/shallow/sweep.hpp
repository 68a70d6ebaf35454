// granvisc shallow: the epsilon sweep - does the yield surface matter for this flow?
//
// For each epsilon and each yield surface (DP, MC, MN, calibrated to agree at theta = 0) the
// quasi-2D mode is run in the formulation opt.formulation selects (transient.hpp, the default,
// or the reduced march.hpp); the runs are independent and are spread over worker
// threads, each with its own SUNDIALS context; results are stored by index, so they do not
// depend on the thread count. Then:
//   * relative differences against DP at the same epsilon, at every output station:
//       mean velocity  Q/(b h)  (the flux is fixed, so this is the flux per unit depth),
//       basal shear stress tau_xz(0);
//     the entry with the largest magnitude (signed) is reported;
//   * the exponent s of max|theta| ~ eps^s: a least-squares line through (ln eps, ln max|theta|)
//     of the DP runs with eps <= fit_eps_max (at least two);
//   * the threshold: the smallest epsilon at which MC or MN differs from DP by more than tol in
//     either quantity, interpolated log-linearly between the sweep's epsilons; NaN (JSON null)
//     when no epsilon of the sweep exceeds it, the smallest epsilon when all do.
// Stopping: with a stop hook the runs go to worker threads and the calling thread watches them,
// asking the hook after every IDA step any worker takes (and at least every 50 ms); once it asks,
// every worker stops before its next step (each takes at most the step it is in), no further run
// starts, and the result is `stopped`, without analysis.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "granvisc/solver1d/quasi2d.hpp"

namespace granvisc::shallow {

struct SweepParams {
    std::vector<double> eps{0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5};  ///< epsilons; each in [1e-6, 10]
    std::vector<rheology::Surface> models{rheology::Surface::drucker_prager, rheology::Surface::mohr_coulomb,
                                          rheology::Surface::matsuoka_nakai};  ///< must include dp
    double tol = 0.01;          ///< relative difference vs DP that "matters" [-]; in (0, 1)
    double fit_eps_max = 0.02;  ///< largest epsilon in the exponent fit [-]; > 0 (max|theta| saturates at 30 deg near
                                ///< the surface for eps >~ 0.05)
    int threads = 2;            ///< worker threads; >= 1 (results do not depend on it)
};
void validate(const SweepParams& s);

struct SweepRun {
    double eps = 0;
    rheology::Surface model = rheology::Surface::drucker_prager;
    solver1d::MarchResult result;
    double flux_rel_diff_vs_dp = 0;         ///< mean velocity relative difference vs DP (extreme, signed) [-]
    double basal_shear_rel_diff_vs_dp = 0;  ///< basal shear stress relative difference vs DP [-]
    std::string error;                      ///< non-empty when the run failed (an solver1d::IdaError message)
    bool stopped = false;                   ///< stopped by the stop hook, or never started because of it
};

struct SweepResult {
    std::vector<SweepRun> runs;    ///< eps-major, models in the given order
    double lode_exponent = 0;      ///< s of max|theta| ~ eps^s (DP, eps <= fit_eps_max); NaN if < 2 points
    double lode_exponent_all = 0;  ///< the same fit over every epsilon of the sweep
    double eps_threshold = 0;      ///< see above; NaN when no epsilon exceeds tol
    double wall_s = 0;
    bool stopped = false;       ///< the stop hook asked: the runs are incomplete, the fields above unset
    long steps_at_stop = 0;     ///< IDA steps begun by all workers when the stop took effect
    std::size_t runs_done = 0;  ///< runs completed (not stopped)
};

/// Where a sweep is, for its stop hook.
struct SweepProgress {
    std::size_t runs_done = 0, runs = 0;  ///< completed runs, of all
    long steps = 0;                       ///< IDA steps begun by all workers
};
/// Asked from the calling thread only (the hook may call into an interpreter); true stops the sweep.
using SweepStop = std::function<bool(const SweepProgress&)>;

/// Runs the sweep. prm.viscosity.surface is overridden per run. Throws std::invalid_argument
/// for bad parameters (before any run); a failed run is reported in its `error`, not thrown.
SweepResult run_sweep(const solver1d::LayerParams& prm, const solver1d::SpreadingParams& spread,
                      const solver1d::MarchOptions& opt, const SweepParams& sweep, const SweepStop& stop = {});

}  // namespace granvisc::shallow
