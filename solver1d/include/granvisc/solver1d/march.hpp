// granvisc solver1d: the quasi-2D mode, reduced formulation (`--formulation march`; the default
// is the time-dependent transient.hpp) - a steady layer that spreads laterally as it flows down
// the slope, marched downslope with x as IDA's independent variable. A fast reduced model:
// the viscosity without D_xx and no hydrostatic gradient (why: below).
//
// Geometry and assumptions. A layer of depth h(x) on a plane inclined at zeta, in a channel
// whose width b(x) is prescribed and varies over the length L = H / eps (H the inlet depth):
//     exponential:  b(x) / b(0) = r^(x / x_end),      linear:  b(x) / b(0) = 1 + (r - 1) x / x_end,
// r = width_ratio, x_end = length_factor * L. The flow is steady, symmetric about the channel
// axis y = 0 and evaluated there, with the lateral velocity of a self-similar spreading
// v = u y b'/b, so that on the axis D_xy = D_yz = 0 and
//     D_xx = du/dx|_z,   D_yy = u b'/b,   D_zz = dw/dz = -(D_xx + D_yy),   D_xz = (du/dz)/2,
// (the w_x part of D_xz, O(eps^2) relative, is neglected); D is traceless (incompressible) and
// genuinely three-dimensional: D_yy != 0 makes I3(D) != 0, hence theta != 0; a plane flow
// (b' = 0) has theta = 0 exactly. The full tensor goes to the kernel, so DP, MC and MN differ.
// Pressure lithostatic, p = rho g cos(zeta) (h - z) (normal acceleration and normal deviatoric
// stress neglected: O(eps) and O(eps^2)). Momentum along x (boundary-layer form), per unit mass:
//     u du/dx + w du/dz = g sin(zeta) + (1/rho) d tau_xz / dz,
//     tau_xz = rho nu du/dz,   nu = kinematic_viscosity(prm, D_nu, p),
// continuity  du/dx + dv/dy + dw/dz = 0  ->  w(z) = -int_0^z (du/dx + u b'/b) dz',
// flux        b(x) int_0^h u dz = Q (the inlet's flux): an algebraic row that fixes h(x).
// Boundary rows as in the 1D mode: u = 0 at the bed, du/dz = 0 at the surface.
// Two terms of the full shallow-flow balance are left out, deliberately, because each makes the
// downslope march ill-posed (measured, solver1d/README.md):
//   * the hydrostatic pressure gradient -g cos(zeta) dh/dx (O(eps cot zeta) relative to the
//     driving force): coupled implicitly, with the flux row, it lets the slow fluid near the bed
//     carry upstream influence, and even a plane uniform layer departs from its equilibrium;
//   * D_xx in the tensor D_nu the viscosity sees: D_nu = [[0, 0, D_xz], [0, D_yy, 0],
//     [D_xz, 0, -D_yy]]. D_xx = du/dx is O(eps) relative to D_xz and enters ||D|| and theta at
//     O(eps^2) except next to the free surface; there, its feedback (implicit through u', or
//     lagged one station) diverges.
//   The yield surface still sees a three-dimensional D (D_yy != 0, theta != 0), so DP, MC and MN
//   give different flows; every reported theta, eq. 45 estimate and dissipation uses the full
//   tensor of the solution, D_xx from u' (IDA's y') included.
// Discretisation: the depth is mapped to sigma = z / h in [0, 1] with N_z cells; unknowns
// (u_b, u_1 ... u_N, u_s, h) scaled by the inlet mean velocity and H, x by L. du/dx|_z =
// u'(x, sigma) - sigma (h'/h) du/dsigma uses the derivatives IDA provides, with h' from the
// differentiated flux row, h' = -h (b'/b + sum u' / sum u) (so h is purely algebraic). The
// residual is dense in u' (w sums du/dx over the cells below): dense linear solver.
// The inlet is the plane layer's discrete equilibrium (face gradients = the exact Bagnold
// du/dz, see layer1d.hpp), so the friction law must be mu(I) with mu_s < tan(zeta) < mu_2.
// IDACalcIC (IDA_YA_YDP_INIT) makes it consistent: u_b, u_s, h algebraic, du/dx differential.
// The inlet station is left out of the Lode-angle and dissipation statistics: its du/dx is the
// response to the imposed (plane) profile, not to the spreading, and does not scale with eps
// (it would hide the eps^1 scaling at small eps).
// Statistics: max|theta| over the flowing faces (||D|| >= flow_floor max ||D|| at the station)
// and at the edge of that region, interpolated linearly in sigma between the faces that bracket
// it (so that the value converges with N_z instead of jumping with the face positions).
// Limits: the flow must stay downslope (u > 0, an IDA constraint; the marching is parabolic in
// x only while u > 0), steady, and shallow: for eps >~ 0.2 the neglected terms are not small,
// and the result carries a warning that the shallowness assumption is violated.
#pragma once

#include <string>
#include <vector>

#include "granvisc/solver1d/ida.hpp"
#include "granvisc/solver1d/layer.hpp"
#include "granvisc/rheology/names.hpp"

namespace granvisc::solver1d {

enum class WidthShape { exponential, linear };
/// Its names (rheology/names.hpp): exponential, linear.
const rheology::NameTable<WidthShape>& name_table(WidthShape);

/// The downslope variation of the layer (the width; the depth follows from the flux).
struct SpreadingParams {
    double eps = 0.01;                                 ///< epsilon = H / L [-], the shallowness; in [1e-6, 10]
    WidthShape width_shape = WidthShape::exponential;  ///< b(x) / b(0): exponential or linear
    double width_ratio = 2.0;    ///< r = b(x_end) / b(0) [-]; in [0.2, 50], != 1 for a nonzero theta
    double length_factor = 1.0;  ///< x_end / L [-], the marched length in units of L; in (0, 100]
    double shallow_eps_max =
        0.2;  ///< eps above which the result warns that the shallowness assumption is violated; > 0
};
void validate(const SpreadingParams& s);

/// The width at x = xs L: w = b(x)/b(0) [-] and beta = L b'(x)/b(x) [-] (both formulations).
void width_profile(const SpreadingParams& s, double xs, double& w, double& beta);

/// The quasi-2D formulation: the time-dependent one on N_x stations (transient.hpp, the default:
/// full tensor in the viscosity, hydrostatic gradient) or this file's steady downslope march (a
/// fast reduced model: viscosity without D_xx, no hydrostatic gradient).
enum class Formulation { transient, march };
/// Its names (rheology/names.hpp): transient, march.
const rheology::NameTable<Formulation>& name_table(Formulation);

/// The transient formulation's linear solver: SPGMR with the block lower-triangular
/// preconditioner (exact up to difference quotients, transient.hpp) or IDA's banded direct solver.
enum class TransientSolver { spgmr, band };
/// Its names (rheology/names.hpp): spgmr, band.
const rheology::NameTable<TransientSolver>& name_table(TransientSolver);

/// Options of a quasi-2D run (both formulations; the fields marked transient/march apply to one).
struct MarchOptions {
    Formulation formulation = Formulation::transient;  ///< transient (default) or march
    int nz = 64;                                       ///< N_z, cells across the depth; in [4, 4096]
    int stations = 100;  ///< march: output stations along x (uniform in (0, x_end]); in [2, 100000]
    int nx = 16;  ///< transient: N_x grid stations downstream of the inlet (uniform in (0, x_end]); in [2, 4096] (16:
                  ///< measured, solver1d/README.md)
    double x_stretch = 10.0;  ///< transient: dx_last / dx_first of the geometrically growing station spacing (1:
                              ///< uniform; 10: resolves the inlet layer, measured, solver1d/README.md); in [1, 1000]
    double steady_tol =
        1e-6;  ///< transient: steady when max |dU/dt|, |dh/dt| < steady_tol (scaled: U0, H per L/U0); in (0, 1)
    double t_max = 1e4;  ///< transient: give up after t_max L/U0 without steady state; > 0
    TransientSolver linear_solver =
        TransientSolver::spgmr;  ///< transient: spgmr (block preconditioner, default) or band
    IdaOptions ida;              ///< tolerances on the scaled unknowns
    double flow_floor = 0.2;     ///< flowing where ||D|| >= flow_floor * max ||D|| at the station (0.2: all but the top
                                 ///< ~4% of the depth); in [0, 1)
    double lode_bin_deg = 1.0;   ///< width of the Lode-angle bins of the dissipation histogram [deg]; in (0, 30]
};
void validate(const MarchOptions& o);
/// The scales of both quasi-2D formulations' scaled unknowns (u by U0, depth by H, x by L).
struct Quasi2dScales {
    double H = 0;  ///< inlet depth [m]
    double L = 0;  ///< L = H / eps [m]
    double U0 =
        0;  ///< inlet mean velocity of the plane layer, the depth average 3/5 of Bagnold's surface velocity [m/s]
    double sin_z = 0;    ///< sin(zeta) [-]
    double g_cos = 0;    ///< g cos(zeta) [m/s^2]
    double forcing = 0;  ///< L / U0^2 [s^2/m]
    /// The inlet Froude number U0 / sqrt(g cos(zeta) H) [-].
    double froude_inlet() const;
};
Quasi2dScales quasi2d_scales(const LayerParams& prm, const SpreadingParams& spread);

/// Appends the warning that the shallowness assumption is violated when eps > shallow_eps_max.
void add_shallowness_warning(const SpreadingParams& spread, std::vector<std::string>& warnings);

/// Everything both quasi-2D formulations check before any work: the three parameter sets, and
/// an inlet that has a Bagnold profile (mu(I) with mu_s < tan(zeta) < mu_2). Throws
/// std::invalid_argument naming the field.
void validate_quasi2d(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt);

struct MarchResult {
    std::vector<Station> stations;       ///< the inlet (x = 0) first
    double lode_max = 0;                 ///< max |theta| over the flowing region [rad]
    double lode_max_x = 0;               ///< where: x [m] ...
    double lode_max_zh = 0;              ///< ... and z / h [-]
    double lode_at_max = 0;              ///< theta (signed) there [rad]
    double lode_eq45_max = 0;            ///< max |eq. 45 estimate| over the flowing region [rad]
    double lode_eq45_at_max = 0;         ///< the eq. 45 estimate (signed) where |theta| is largest [rad]
    std::vector<double> lode_bin_edges;  ///< [rad], ascending, from -pi/6 to pi/6
    std::vector<double> power;           ///< dissipated power per bin [W] (integral of 4 rho nu ||D||^2 dV, b(0) = 1 m)
    double power_fraction_5deg = 0;      ///< share of the power dissipated at |theta| < 5 deg [-]
    double froude_inlet = 0;             ///< mean velocity / sqrt(g H cos zeta) at the inlet [-]
    double froude_outlet = 0;            ///< the same at the last station, with its depth [-]
    Formulation formulation = Formulation::march;  ///< which solver produced it
    bool stopped = false;    ///< the step hook asked to stop: stations and statistics are empty, stats those reached
    bool steady = true;      ///< transient: the steady criterion held before t_max (march: steady by construction)
    double t_steady = 0;     ///< transient: time at which it held [s]
    double steady_rate = 0;  ///< transient: max |dU/dt|, |dh/dt| (scaled) at the end [-]
    int capped_faces = 0;    ///< face samples (all stations) where eta/rho was outside [nu_min, nu_max]
    std::vector<std::string> warnings;  ///< e.g. the shallowness assumption violated
    IdaStats stats;
    double wall_s = 0;
};

/// Runs the quasi-2D mode; `stop` is asked before every step (ida.hpp). Throws
/// std::invalid_argument for bad parameters (before any work) and IdaError when IDA fails
/// (naming the station x [m] reached).
MarchResult solve_march(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt,
                        const StepHook& stop = {});

}  // namespace granvisc::solver1d
