// granvisc solver1d: the 1D mode - a uniform layer on an incline, from rest to steady state,
// as a DAE for SUNDIALS IDA.
//
// Momentum (x down the slope, z normal, uniform in x), per unit mass:
//     du/dt = g sin(zeta) + (1/rho) d tau_xz/dz,   tau_xz = 2 rho nu D_xz = rho nu du/dz,
//     nu = kinematic_viscosity(prm, D, p),  D = [[0,0,D_xz],[0,0,0],[D_xz,0,0]], D_xz = du/dz / 2,
//     p = rho g cos(zeta) (H - z)  (lithostatic).
// Simple shear is plane strain: I3(D) = 0, so theta = 0 exactly and DP, MC and MN give the same
// viscosity (they are calibrated to agree at theta = 0, paper eqs. 24, 28, 34).
// Discretisation: N_z cells of size dz = H / N_z (centres z_i = (i - 1/2) dz); fluxes tau at the
// N_z + 1 faces from two-point gradients; the boundary values u_b (bed, z = 0) and u_s (free
// surface, z = H) are extra unknowns with algebraic rows
//     u_b = 0               (no slip)
//     u_s - u_N = 0         (stress free: du/dz = 0 at z = H; there p = 0, so tau = 0 anyway)
// Unknowns are scaled: u / sqrt(g H), t / sqrt(H / g). IDASetId marks the two algebraic rows,
// IDACalcIC makes the start from rest consistent, u >= 0 is an IDA constraint.
// The viscosity cap: at rest (D = 0) the kernel gives nu_max (the layer starts as a very
// viscous fluid); at the free surface p -> 0 gives nu -> nu_min. For the defaults the cap is
// reached only within ~1e-6 m of the surface, so it does not disturb the Bagnold comparison;
// the result reports how many faces were capped. Below the static friction angle the steady
// state is the Newtonian film with nu = nu_max everywhere (the yield viscosity exceeds the
// cap at every depth): u = g sin(zeta) (H z - z^2/2) / nu_max, i.e. the flow arrests up to
// the regularisation (u -> 0 as nu_max -> inf).
// Steady state: the run stops at the first output time t_k = 2^k sqrt(H/g) at which
// max |du/dt| sqrt(H/g) / sqrt(g H) < steady_tol.
// Spatial accuracy: at steady state the discrete face fluxes are exact (they telescope from the
// stress-free top), so the face gradients are the exact du/dz(z_f) and u_i is their midpoint
// quadrature; du/dz ~ (H - z)^(1/2) at the surface limits the order to 3/2 in the max norm.
#pragma once

#include <vector>

#include "granvisc/solver1d/ida.hpp"
#include "granvisc/solver1d/layer.hpp"

namespace granvisc::solver1d {

struct Layer1dOptions {
    int nz = 64;               ///< N_z, cells across the depth; in [4, 100000]
    IdaOptions ida;            ///< tolerances on the scaled unknowns
    double steady_tol = 1e-9;  ///< steady when max|du/dt| sqrt(H/g)/sqrt(gH) < steady_tol; > 0
    double t_max = 1e4;        ///< give up after t_max sqrt(H/g) (scaled time) without steady state; > 0
};
void validate(const Layer1dOptions& o);

struct Layer1dResult {
    std::vector<double> z;          ///< cell centres [m]
    std::vector<double> u;          ///< steady velocity at the centres [m/s]
    std::vector<double> u_exact;    ///< Bagnold velocity at the centres [m/s] (NaN if none)
    double surface_velocity = 0;    ///< u_s [m/s] (the algebraic unknown at z = H)
    double error_max = 0;           ///< max_i |u_i - u_exact(z_i)| / u_exact(H) [-] (NaN if no Bagnold solution)
    double t_steady = 0;            ///< time at which the steady criterion held [s]
    bool steady = false;            ///< the steady criterion was met before t_max
    double lode_max = 0;            ///< max |theta| over the faces [rad] (0 in plane shear)
    int capped_faces = 0;           ///< faces where eta/rho is outside [nu_min, nu_max] (top face included)
    double nu_max_used = 0;         ///< largest nu over the faces [m^2/s]
    double basal_shear_stress = 0;  ///< tau_xz(0) [Pa]
    Station profile;                ///< the layer as one station (x = 0): u and the tensor fields at the faces
    bool stopped = false;           ///< the step hook asked to stop: only t_steady (the time reached) and stats set
    IdaStats stats;
    double wall_s = 0;  ///< wall time of the solve [s]
};

/// Runs the 1D mode; `stop` is asked before every IDA step (ida.hpp). Throws
/// std::invalid_argument for bad parameters (before any work) and IdaError when IDA fails.
Layer1dResult solve_layer1d(const LayerParams& prm, const Layer1dOptions& opt, const StepHook& stop = {});

}  // namespace granvisc::solver1d
