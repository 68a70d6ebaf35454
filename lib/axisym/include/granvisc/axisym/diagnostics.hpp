// granvisc axisym: the paper's diagnostics of a collapse (section 4, Figs. 6-17).
//
//   deposit profile   h(r_i) = sum_j alpha_ij h (the sand column above each radius) [m];
//   runout            the radius where h(r), going outward from the axis (a ring: from its inner
//                     radius, i.e. the outer front), first falls below the threshold (1 mm by
//                     default), linear between cell centres [m];
//   final height      max_r h(r) [m];
//   dissipation       power density T:D = 2 eta_s D:D = 4 eta_s ||D||^2 of the sand (the stress
//                     the sand's capped viscosity gives; ||D|| = sqrt(tr(D^2)/2), eq. 8), weighted
//                     by alpha and integrated over the full 3D body and time [J], binned by the
//                     Lode angle theta of D (Fig. 17);
//   shear bands       r-z section area [m^2] of sand cells (alpha >= 1/2) with ||D|| > 1 1/s and
//                     |theta| < 5 deg, and of all sand cells with ||D|| > 1 1/s (Fig. 16);
//   stress ratios     ||T_dev|| of MC and of MN over that of DP for the same D and p, i.e. the
//                     ratio of the (uncapped) yield-surface radii at the flow's Lode angle, in
//                     sand cells that deform (||D|| > 0) and carry pressure (Figs. 8, 11, 15);
//   well-posedness    for the mu(I) laws, the shares of the sand cells (alpha >= sand_fraction)
//                     at rest (the viscosity at the cap nu_max: ||D|| below the strain rate where
//                     the yield viscosity reaches the cap, or at most strain_rate_floor) and, of
//                     the others, those whose inertial number I = 2 ||D|| d / sqrt(p / rho_s)
//                     (||D|| of eq. 8, p floored at p_min) lies where the law is ill-posed, C(I) > 0
//                     (Barker et al. 2015; Barker & Gray 2017, eq. 3.9), split into I < I_1^N and
//                     I > I_2^N (rheology/well_posedness.hpp).
// Only the diagnostics a run asks for are computed (DiagnosticSet).
#pragma once

#include <string>
#include <vector>

#include "granvisc/axisym/solver.hpp"
#include "granvisc/rheology/constants.hpp"

namespace granvisc::axisym {

struct DiagnosticSet {
    bool profiles = true;        ///< h(r), runout and final height at the write times
    bool vtk = true;             ///< field files at the write times
    bool lode_field = true;      ///< the Lode-angle map at t = 0.2 s
    bool dissipation = true;     ///< energy histogram over theta
    bool shear_bands = true;     ///< shear-band areas at the write times
    bool stress_ratios = true;   ///< MC/DP and MN/DP stress ratios at the write times
    bool well_posedness = true;  ///< mu(I) laws: the shares of the sand at rest and ill-posed, at the write times
    /// Names: profiles, vtk, lode_field, dissipation, shear_bands, stress_ratios, well_posedness;
    /// "all", "none".
    static DiagnosticSet from_names(const std::vector<std::string>& names);
    std::vector<std::string> names() const;
};

struct DiagnosticParams {
    double shear_band_rate = 1.0;  ///< ||D|| above which a cell is in a shear band [1/s]; > 0
    double shear_band_lode =
        5.0 * rheology::pi / 180.0;  ///< |theta| below which shear counts as isochoric [rad]; (0, pi/6)
    int lode_bins = 12;              ///< bins of the dissipation histogram over [-30, 30] deg; >= 2, even
    double sand_fraction = 0.5;      ///< alpha at and above which a cell counts as sand; (0, 1)
};
void validate(const DiagnosticParams& d);

/// h(r) at the cell centres [m].
std::vector<double> deposit_profile(const Grid& g, const std::vector<double>& alpha);
/// First radius where h falls below `threshold` going outward from r_start (linear
/// interpolation) [m]: r_start = 0 for a cylinder; the inner radius for a ring, whose runout is
/// its outer front (material that spread inward, possibly to the axis, is not counted).
double runout_radius(const Grid& g, const std::vector<double>& h, double threshold, double r_start = 0.0);

/// The share of the sand beyond the deposit: the volume in the columns whose centre lies beyond
/// the front r_front (the runout, runout_radius) over the whole volume, sum_{r_i > r_front} h_i r_i
/// / sum_i h_i r_i (the columns' common 2 pi h cancels) [-]. It is the sand thrown or spread past
/// the first radius where the deposit falls below the runout threshold: droplets and a film thinner
/// than the threshold. 0 when no column lies beyond r_front or the profile holds no sand.
double sand_beyond(const Grid& g, const std::vector<double>& h, double r_front);

/// How a deposit h(r) differs from a reference deposit h_ref(r) (the paper's "the yield
/// surfaces change the deposit by less than 1%"), each relative to the reference:
///   runout    r_inf / r_inf,ref - 1 (runout_radius with `threshold`, from r_start);
///   volume    int |h - h_ref| 2 pi r dr / int h_ref 2 pi r dr (the sand moved elsewhere);
///   height    max |h - h_ref| / max h_ref (where the shape changes most, often the shoulder);
///   contours  for each level, where h falls below it, over the reference's radius there, - 1
///             (the front for small levels, the body for large ones).
/// A ratio whose reference is 0 (no column reaches the level, an empty reference) is NaN.
struct DepositDifference {
    double runout = 0, volume = 0, height = 0;
    std::vector<double> levels;    ///< contour levels [m]
    std::vector<double> contours;  ///< relative change of each contour's radius
};
DepositDifference deposit_difference(const Grid& g, const std::vector<double>& h_ref, const std::vector<double>& h,
                                     double threshold, double r_start, const std::vector<double>& levels);

/// Dissipated energy binned by the Lode angle, accumulated step by step.
struct DissipationHistogram {
    std::vector<double> edges_deg;  ///< bin edges [deg]
    std::vector<double> energy;     ///< [J] per bin
    void reset(int bins);
    /// Add dt times the current dissipation of the sand (uses the strain rate in pr).
    void accumulate(const Simulation& s, double dt, const DiagnosticParams& d);
    double total() const;
    /// Fraction of the energy dissipated at |theta| < limit_deg (bins entirely inside).
    double fraction_within(double limit_deg) const;
};

struct ShearBands {
    double isochoric_area = 0;  ///< ||D|| > rate and |theta| < lode limit [m^2]
    double fast_area = 0;       ///< ||D|| > rate [m^2]
};
ShearBands shear_bands(const Simulation& s, const DiagnosticParams& d);

struct RatioStats {
    double max = 0, p99 = 0, min = 0;
    long cells = 0;
};
struct StressRatios {
    RatioStats mc_dp, mn_dp;
};
/// Per-cell ratios (NaN where undefined: in the air, at rest) and their statistics.
StressRatios stress_ratios(const Simulation& s, const DiagnosticParams& d, std::vector<double>* mc_dp = nullptr,
                           std::vector<double>* mn_dp = nullptr);

/// Where the sand's inertial number lies against the well-posed range of its mu(I) law (the
/// well-posedness diagnostic). Shares are of `sand_cells` and add up: at_rest + well_posed +
/// ill_posed = 1.
struct WellPosedShares {
    long sand_cells = 0;        ///< cells with alpha >= sand_fraction
    double at_rest = 0;         ///< viscosity at the cap nu_max (or ||D|| <= strain_rate_floor) [-]
    double well_posed = 0;      ///< flowing with C(I) <= 0 [-]
    double ill_posed = 0;       ///< flowing with C(I) > 0 [-]
    double ill_posed_low = 0;   ///< of those, I < I_1^N [-] (NaN when the law has no I_1^N)
    double ill_posed_high = 0;  ///< of those, I > I_2^N [-] (NaN when the law has no I_1^N)
    double below_i1n = 0;       ///< flowing with I < I_1^N (the regularised law: its low-I branch) [-]
    double i_1n = 0, i_2n = 0;  ///< the upper branch's well-posed range [I_1^N, I_2^N] (NaN: none; I_2^N may be +inf)
    double i_median = 0, i_p99 = 0;  ///< median and 99th percentile of I over the flowing cells (NaN: none)
};
/// From cell fields: alpha, ||D|| [1/s] (eq. 8), p [Pa] and the sand's capped dynamic viscosity
/// eta_sand [Pa s] (at rest where it reaches sand.rho nu_max), for the law sand.friction (mu_i or
/// mu_i_regularised; the constant law is refused: it is ill-posed at every I).
WellPosedShares well_posed_shares(const rheology::ViscosityParams& sand, const std::vector<double>& alpha,
                                  const std::vector<double>& norm_d, const std::vector<double>& p,
                                  const std::vector<double>& eta_sand, double sand_fraction);
/// The same for the simulation's current state (its D, p and sand viscosity).
WellPosedShares well_posed_shares(const Simulation& s, const DiagnosticParams& d);

/// ||D|| in every cell, and theta [rad] (0 at rest) in every cell with sand: NaN where alpha is
/// below `sand_fraction` (DiagnosticParams::sand_fraction; 0: every cell has its theta), as the
/// stress ratios are.
void strain_invariants(const Simulation& s, std::vector<double>& norm_d, std::vector<double>& theta,
                       double sand_fraction = 0);

}  // namespace granvisc::axisym
