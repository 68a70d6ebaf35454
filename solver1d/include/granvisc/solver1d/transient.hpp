// granvisc solver1d: the quasi-2D mode, time-dependent formulation (the default) - the laterally
// spreading layer of march.hpp on N_x stations x N_z cells, integrated in time by IDA (method of
// lines) from a local plane equilibrium to its steady state, with the FULL strain-rate tensor
// in the viscosity and the hydrostatic pressure gradient.
//
// Geometry, width b(x), axis kinematics and lithostatic pressure as in march.hpp: x down the
// slope, z normal to the bed, the channel axis y = 0 of a self-similar spreading v = u y b'/b.
// Terrain-following coordinate sigma = z / h(x, t) in [0, 1]; U(x, sigma, t) = u(x, z, t).
// Strain rate at the axis (face_strain_rates below; every component from the solution):
//     D_xx = du/dx|_z = U_x - sigma (h_x / h) U_sigma,        D_yy = u b'/b,
//     D_zz = dw/dz = -(D_xx + D_yy),                       D_xz = (du/dz)/2 = U_sigma / (2 h),
// D_xy = D_yz = 0 (axis), the w_x part of D_xz (O(eps^2) relative) neglected; the viscosity is
// the kernel's nu = kinematic_viscosity(prm, D, p) with this full D, ||D|| = sqrt(tr(D^2)/2)
// (eq. 8), p = rho g cos(zeta) (h - z).
// Mass (sigma-coordinate continuity, integrated over the depth):
//     h_t + (1/b) d(b h U)/dx + d omega/d sigma = 0,    omega(0) = omega(1) = 0,
//     =>  h_t + (1/b) d(b q)/dx = 0,  q = h int_0^1 U d sigma,
// omega = h D sigma/Dt, so omega(sigma) = int_0^sigma [(1/b) d(b h Ubar)/dx - (1/b) d(b h U)/dx] dsigma'.
// Momentum along x (boundary-layer form; d tau_xx/dx, O(eps^2), neglected), per unit mass:
//     U_t + U U_x + (omega/h) U_sigma = g sin(zeta) - g cos(zeta) h_x + (1/(rho h)) d tau_xz/d sigma,
//     tau_xz = rho nu du/dz.
// Discretisation: stations 0 = x_0 < x_1 < ... < x_N = x_end (x_end = length_factor L), the
// spacing growing geometrically, dx_last / dx_first = x_stretch (default 10: the flow adjusts
// from the imposed plane inlet profile in a thin layer at x = 0, where theta(x) varies fastest);
// i = 0 the inlet (fixed: the plane layer's discrete equilibrium, depth H, as in march.hpp),
// i = 1..N_x unknown. Every x derivative is the backward (upwind) difference at fixed sigma,
// second order on the non-uniform grid (upwind_weights), first order at i = 1 (its truncation
// error enters the solution at O(dx^2)); the same operator in D_xx, U_x, h_x and d(b q)/dx, and
// omega is built from the cell fluxes whose sum is the mass row, so omega(1) = 0 exactly. Depth
// as in the 1D mode: N_z cells, face fluxes, u_b = 0 (no slip) and u_s = u_N (du/dz = 0 at the
// surface) as algebraic rows, central U_sigma in the advection. Per station the unknowns are
// (u_b, u_1..u_N, u_s, h), scaled by U0 (inlet mean velocity) and H; time by L / U0.
// Outlet: none imposed. The flow is supercritical (Froude number U / sqrt(g h cos zeta) = 4.0 at
// the inlet for the defaults and growing downslope as h falls; reported as froude_inlet and
// froude_outlet): both long-wave characteristics leave through the outlet, and the upwind
// stencil is the outflow condition (the last station is an ordinary one).
// Initial state: at each station the local plane equilibrium of depth
// h_i = H (b(0)/b(x_i))^(2/5) (Bagnold flux ~ h^(5/2): the inlet's flux in the wider channel),
// the inlet profile scaled by (h_i/H)^(3/2); IDACalcIC (IDA_YA_YDP_INIT) makes it consistent
// (u_b, u_s algebraic; U, h differential); u >= 0 and h > 0 are IDA constraints.
// Steady state: output times t_k = 2^k / 4 (units L/U0); the run stops at the first with
// max |dU/dt|, |dh/dt| < steady_tol (scaled by U0, H per L/U0), i.e. the state changes by less
// than steady_tol of itself per flow-through time L/U0; it reports the time and the rate.
// Linear solver: the residual of station i depends on stations i-2..i only (upwind) and,
// through omega, densely on its own cells, so the Newton matrix is block lower triangular.
// Default: SPGMR, left-preconditioned by that matrix itself (blocks from 12 coloured difference
// quotients plus the analytic mass and omega parts, solved by block forward substitution,
// transient.cpp), about 1.2 Krylov iterations per Newton iteration. Alternative: IDA's banded
// direct solver (upper bandwidth m - 1, lower 3m - 1, m = N_z + 3, difference-quotient Jacobian:
// 4m residuals per Jacobian and a wide band LU): the same state to 1e-7, at a higher cost
// (solver1d/README.md).
// A subcritical inlet (Froude number <= 1, e.g. slope 22 deg: 0.78) is refused before any
// work; a flow that turns subcritical downstream (a converging channel, width_ratio < 1) is
// reported with a warning (froude_outlet <= 1), its steady state is not valid.
// Limits: shallow (eps <~ 0.2, a warning above shallow_eps_max: the neglected d tau_xx/dx, w_x
// and normal stresses are not small), supercritical, u >= 0 (no recirculation), steady state
// reached (reported); the inlet is the plane equilibrium in a channel that already spreads at
// x = 0, so the flow adjusts over the first stations: the inlet station is left out of the
// statistics (as in the march).
#pragma once

#include <array>
#include <vector>

#include "granvisc/solver1d/march.hpp"

namespace granvisc::solver1d {

/// The state of stations i, i-1 (and i-2) that the tensor at station i needs.
struct StationKinematics {
    int nz = 0;                    ///< N_z
    double weight[3] = {0, 0, 0};  ///< upwind weights [1/m]: df/dx = w0 f_i + w1 f_{i-1} + w2 f_{i-2} (upwind_weights)
    double spread = 0;             ///< b'/b at station i [1/m]
    const double* u[3] = {nullptr, nullptr, nullptr};  ///< u at stations i, i-1, i-2: N_z + 2 values (u_b, cells, u_s)
                                                       ///< times u_scale; u[2] null: first-order difference
    double h[3] = {0, 0, 0};                           ///< depths of stations i, i-1, i-2, times h_scale
    double u_scale = 1;                                ///< [m/s] per unit of u[.]
    double h_scale = 1;                                ///< [m] per unit of h[.]
};

/// The station positions x_0 = 0 < ... < x_N = x_end, spacing growing geometrically with
/// dx_last / dx_first = stretch (1: uniform).
std::vector<double> station_positions(double x_end, int nx, double stretch);

/// Backward-difference weights at x0 from x0 > x1 (> x2): first order (1/h1, -1/h1, 0), or the
/// second-order three-point weights on the non-uniform grid (h1 = x0 - x1, h2 = x1 - x2):
///     ((2 h1 + h2) / (h1 (h1 + h2)), -(h1 + h2) / (h1 h2), h1 / (h2 (h1 + h2))).
std::array<double, 3> upwind_weights(double x0, double x1, double x2, bool second);

/// The full strain-rate tensors [1/s] at the N_z + 1 faces (eta_f = f / N_z) of station i, as
/// written above; du/dx|_z from the backward difference at fixed sigma with kin.weight (u[2] null:
/// first order, weight[2] unused). This is the tensor the transient residual hands to the
/// viscosity kernel.
void face_strain_rates(const StationKinematics& kin, rheology::Sym3* out);

/// The inlet Froude number U0 / sqrt(g H cos(zeta)) of the plane Bagnold inlet (U0 its mean
/// velocity); NaN when there is no Bagnold solution.
double inlet_froude(const LayerParams& prm);

/// Throws std::invalid_argument unless the inlet is supercritical (inlet_froude > 1): with an
/// upstream-running long wave the upwind stencil is no outflow condition (the message says so
/// and names the alternatives).
void require_supercritical_inlet(const LayerParams& prm);

/// Runs the transient quasi-2D formulation (opt.nx, opt.steady_tol, opt.t_max; opt.stations
/// is not used: the output stations are the N_x + 1 grid stations). `stop` is asked before every
/// IDA step (ida.hpp); when it asks, the run ends there with `stopped` set and no stations.
/// Throws std::invalid_argument for bad parameters and a subcritical inlet (before any work) and
/// IdaError when IDA fails (naming the time t [s] reached).
MarchResult solve_transient(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt,
                            const StepHook& stop = {});

/// The final state of a transient run, for checks: u (scaled by U0, station-major, N_z + 2
/// values per station, inlet first) and h [m] per station, and the scales.
struct TransientState {
    int nz = 0;
    std::vector<double> x;       ///< station positions [m]
    double u_scale = 0;          ///< U0 [m/s]
    std::vector<double> u;       ///< (N_x + 1) (N_z + 2) values
    std::vector<double> h;       ///< N_x + 1 depths [m]
    std::vector<double> spread;  ///< b'/b per station [1/m]
};
/// As solve_transient, also returning the final state.
MarchResult solve_transient(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt,
                            TransientState* state, const StepHook& stop = {});

}  // namespace granvisc::solver1d
