// granvisc collapse: the aspect-ratio sweep - Lube et al.'s laws across a = h0/r0, and where the
// yield surface begins to matter (the collapse's counterpart of solver1d's eps_threshold).
//
// For each aspect ratio a of the sweep a cylinder is made from the base case (aspect_case): the
// volume V = pi r0^2 h0 or the radius r0 of the base case held fixed (HeldFixed), h0 = a r0; the
// cell is the reference length (h0, r0, or the shorter of the two) over `cells`, so every a is
// resolved alike; the domain is domain_r_factor times Lube et al.'s runout wide and
// domain_z_factor h0 high, rounded up to whole cells; t_end = t_factor sqrt(h0/g) (Lube et al.
// found that the flow stops at about 3 sqrt(h0/g)), with a write time at settle_fraction t_end
// to check that the front has stopped. The deposit is measured on the height scale of Lube et
// al.'s final height h_inf(a) (lube_final_height; h0 for a <= 0.86), so that every a is measured
// alike: the runout is where h falls below runout_threshold_fraction x h_inf, the body's contours
// where it falls below contour_levels x h_inf (for the paper's low cylinder, 1 mm and 5, 10, 20 mm,
// as in the collapse command). Every (a, model) run is
// run_collapse; the runs are independent and are spread over `workers` threads, each run on threads_per_run
// OpenMP threads; results are stored by index, so they do not depend on either number.
//
// Per a: against the first model (DP), each other model's deposit (axisym::deposit_difference:
// runout, volume, height, the contours). The shape difference of a is
// the largest |relative change| of the runout and of every contour over the models; the
// threshold a_threshold is the smallest a at which it exceeds tol, interpolated log-linearly in
// (ln a, ln difference) from the a before it (as solver1d's eps_threshold); NaN when no a of
// the sweep exceeds tol, the smallest a when it already does.
//
// Lube et al. (2004, J. Fluid Mech. 508:175): (r_inf - r0)/r0 = 1.24 a for a < 1.7 and 1.6 a^(1/2)
// above (case.hpp lube_runout); the final height h_inf/r0 = a where the top of the column is
// left undisturbed and 0.88 a^(1/6) above; lube_final_height takes the lesser of the two (they
// cross at a = 0.86; h_inf <= h0 holds either way).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "granvisc/collapse/run.hpp"
#include "granvisc/collapse/case.hpp"
#include "granvisc/rheology/rheology.hpp"
#include "granvisc/rheology/names.hpp"

namespace granvisc::collapse {

enum class HeldFixed { volume, r0 };
enum class CellsAlong { h0, r0, shorter };
/// Its names (rheology/names.hpp): volume, r0.
const rheology::NameTable<HeldFixed>& name_table(HeldFixed);
/// Its names (rheology/names.hpp): h0, r0, shorter.
const rheology::NameTable<CellsAlong>& name_table(CellsAlong);

struct AspectSweepParams {
    std::vector<double> aspects{0.25, 0.5, 1, 1.5, 2, 3, 4};  ///< a = h0/r0; each > 0 and finite, increasing
    HeldFixed held = HeldFixed::volume;                       ///< what the base case fixes
    /// the yield surfaces; the first is the reference of the differences and must be DP
    std::vector<rheology::Surface> models{rheology::Surface::drucker_prager, rheology::Surface::mohr_coulomb,
                                          rheology::Surface::matsuoka_nakai};
    double cells = 20;                                   ///< cells per reference length; >= 2
    CellsAlong along = CellsAlong::shorter;              ///< the reference length
    double tol = 0.01;                                   ///< shape difference against DP that matters; in (0, 1)
    double t_factor = 5;                                 ///< t_end = t_factor sqrt(h0/g); > 0
    double settle_fraction = 0.8;                        ///< the front is compared at this fraction of t_end; in (0, 1)
    double domain_r_factor = 1.4;                        ///< domain radius over Lube et al.'s runout; > 1
    double domain_z_factor = 1.5;                        ///< domain height over h0; > 1
    std::vector<double> contour_levels{0.05, 0.1, 0.2};  ///< fractions of Lube's h_inf; each in (0, 1)
    /// the runout is where h falls below this fraction of Lube's h_inf (the low cylinder's 1 mm)
    double runout_threshold_fraction = 0.01;
    int workers = 2;          ///< collapses run at the same time; >= 1
    int threads_per_run = 1;  ///< OpenMP threads of each run; >= 1
};
void validate(const AspectSweepParams& p);

/// The cylinder of aspect ratio a made from `base` (its material and numerics kept, its
/// geometry, cell, t_end and write times replaced as described above). Throws
/// std::invalid_argument for a ring base or a bad a.
CollapseCase aspect_case(const CollapseCase& base, double a, const AspectSweepParams& p);

/// Lube et al.'s final height h_inf [m] for h0, r0 (see above).
double lube_final_height(double h0, double r0);

struct AspectRun {
    double a = 0;
    RunResult run;
    std::vector<double> contours;  ///< where the final h falls below contour_levels x h0 [m]
    double runout_at_settle = 0;   ///< the runout at settle_fraction t_end [m]
    /// against the reference model of the same a (the reference itself: none)
    bool has_difference = false;
    axisym::DepositDifference difference;
};

struct AspectPoint {
    double a = 0;
    CollapseCase case_;            ///< the case of this a
    double lube_runout = 0;        ///< [m]
    double lube_final_height = 0;  ///< [m]
    /// largest |runout or contour change| of any model against DP; NaN if a run failed
    double shape_difference = 0;
    std::string shape_difference_model;  ///< which model ("mc", "mn")
    double runout_difference = 0;        ///< the same over the runout alone
    double body_difference = 0;          ///< the same over the contours alone
    /// yield_surface auto's rule (pilot.hpp: choose_from_run) with this a's DP run as its pilot: the
    /// surface it picks, the Lode-angle bound it used, and whether it agrees with the sweep
    /// (DP picked exactly when shape_difference <= tol; false when a run failed)
    std::string auto_choice;
    double auto_lode_bound_deg = 0;
    bool auto_agrees = false;
};

struct AspectSweepResult {
    std::vector<AspectPoint> points;  ///< one per a, in the sweep's order
    std::vector<AspectRun> runs;      ///< a-major, models in the given order
    double a_threshold = 0;           ///< see above; NaN when no a exceeds tol
    double a_threshold_runout = 0;    ///< the same for runout_difference alone
    double a_threshold_body = 0;      ///< the same for body_difference alone (the contours)
    /// least-squares slope of ln((r_inf - r0)/r0) against ln a for each model, over the a
    /// below and above Lube et al.'s a = 1.7 (NaN with fewer than two points); Lube: 1 and 1/2
    std::vector<double> slope_below, slope_above;
    double wall_s = 0;
    int workers = 0, threads_per_run = 0;
    bool completed() const;  ///< every run completed
};

/// The first a at which `difference` exceeds tol (log-linear between the a before it and it);
/// NaN when none does. a increasing; NaN differences are skipped.
double aspect_threshold(const std::vector<double>& a, const std::vector<double>& difference, double tol);

/// Least-squares slope of ln y against ln x (NaN with fewer than two positive points).
double log_log_slope(const std::vector<double>& x, const std::vector<double>& y);

/// Runs the sweep. Throws std::invalid_argument for bad parameters (before any run); a run
/// that does not complete is reported in its status. `stop` (optional) ends the runs early
/// (status "interrupted"). With `restart` (a folder, restart.hpp) each run keeps its restart
/// state in restart/run-K (K its index, a-major, models in their order) at its checkpoints and
/// once it has finished (completed or blown up); a run whose state is there already goes
/// on from it: a finished one is not run again, one in progress resumes, bitwise as if it had not
/// stopped.
AspectSweepResult run_aspect_sweep(const CollapseCase& base, const AspectSweepParams& p, const RunSettings& settings,
                                   const std::function<bool()>& stop = {}, const std::filesystem::path& restart = {});

}  // namespace granvisc::collapse
