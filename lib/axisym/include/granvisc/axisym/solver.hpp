// granvisc axisym: the two-phase incompressible Navier-Stokes solver in (r, z).
//
//   div u = 0,
//   d(alpha)/dt + div(alpha u) = 0,
//   rho (du/dt + u . grad u) = -grad p + div(2 eta D) - rho g e_z,
// rho and eta from eqs. 36, 37 (properties.hpp). A time step n -> n+1 is the sequence of named
// stages (each a member function):
//   1. advect_interface   alpha^n -> alpha^{n+1} with u^n            (vof.hpp); with the
//                         conservative momentum transport also rho v, in the same sweeps
//                         (momentum_transport.hpp)
//   2. update_properties  rho^{n+1}; D(u^n), eta(D(u^n), p^n, alpha^{n+1})  (properties.hpp)
//   3. momentum           u* with implicit viscous term               (momentum.hpp)
//   4. projection         u^{n+1}, p^{n+1}                             (projection.hpp)
//   5. diagnostics        Courant number, divergence, NaN check (the caller adds the paper's
//                         diagnostics, diagnostics.hpp, only when asked for)
// The viscosity is lagged by one step (as in interFoam); with it implicit the step is limited by
// advection only: dt = min(max_dt, max_courant h / max_cells(|u| + |w|), dt_growth dt_prev).
#pragma once

#include <string>
#include <vector>

#include "granvisc/axisym/grid.hpp"
#include "granvisc/axisym/linear_solver.hpp"
#include "granvisc/axisym/momentum.hpp"
#include "granvisc/axisym/momentum_transport.hpp"
#include "granvisc/axisym/projection.hpp"
#include "granvisc/axisym/properties.hpp"
#include "granvisc/axisym/vof.hpp"

namespace granvisc::axisym {

struct SolverOptions {
    double max_courant = 1.0;        ///< advective Courant number dt (|u| + |w|) / h limiting dt; (0, 5]
    double max_dt = 5e-3;            ///< largest time step [s]; > 0
    double dt_growth = 1.2;          ///< largest ratio dt_{n+1} / dt_n; >= 1
    double max_sweep_courant = 0.5;  ///< per-direction Courant number of a VOF sub-step; (0, 0.5]
    double blowup_courant = 10;      ///< a step whose Courant number exceeds this is a blow-up; > max_courant
    double gravity = 9.81;           ///< |g| [m/s^2] in -z; >= 0
    bool momentum_advection = true;  ///< include (u . grad) u (false: Stokes flow)
    AdvectionScheme advection = AdvectionScheme::tvd;  ///< its discretisation (advection.hpp): tvd | upwind
    /// its form: advective, rho^{n+1} (v . grad) v from u^n (advection.hpp), or conservative,
    /// rho v moved by the VOF's mass fluxes in its sweeps (momentum_transport.hpp)
    MomentumTransportForm momentum_transport = MomentumTransportForm::advective;
    /// the viscosity at the corners on the no-slip walls, i.e. the walls' friction (properties.hpp):
    /// by default the kernel at the wall's own strain rate and pressure (Coulomb-consistent)
    WallViscosity wall_viscosity = WallViscosity::wall;
    /// the coupled viscous system (1e-6 is not enough: the Bingham plug test then misses the plug
    /// velocity by 60%, the system being as ill-conditioned as the viscosity contrast); two
    /// smoothing sweeps and the coarse correction over-scaled by 1.3 take 40-50% fewer CG
    /// iterations than one sweep unscaled, for 15-25% less work (tests/bench/README.md)
    LinearSolverOptions momentum_solver{.rel_tol = 1e-8, .smoothing_sweeps = 2, .coarse_scale = 1.3};
    /// the pressure equation: 1e-8 keeps div u (and the sand volume) at round-off; two sweeps and
    /// the coarse correction over-scaled by 2 (the Galerkin operator of 2 x 2 piecewise-constant
    /// aggregates is twice too stiff on the Laplacian) take 8 iterations instead of 14-17
    LinearSolverOptions pressure_solver{.rel_tol = 1e-8, .smoothing_sweeps = 2, .coarse_scale = 2.0};
};
void validate(const SolverOptions& o);

/// Wall time spent in each stage [s], accumulated.
struct StageTimes {
    double interface = 0, properties = 0, momentum = 0, projection = 0, diagnostics = 0;
};

struct StepReport {
    double t = 0, dt = 0;
    double courant = 0;  ///< dt max(|u| + |w|) / h after the step
    SolveStats momentum, pressure;
    VofStats vof;
    long transport_limited = 0;  ///< conservative transport: CV velocities limited to their stencil
    double max_divergence = 0;   ///< |div u| after the projection [1/s]
    bool finite = true;          ///< no NaN or inf in u, p, alpha
};

class Simulation {
public:
    /// alpha0: initial sand volume fraction in cells.
    Simulation(const Grid& g, const Materials& m, const SolverOptions& o, std::vector<double> alpha0);

    /// Properties and the hydrostatic pressure of the initial state (before the first step).
    void initialise();
    /// One time step of size dt (stages 1-5).
    StepReport step(double dt);
    /// The time step the Courant limit allows now (not clipped to write times).
    double stable_dt(double dt_prev) const;
    /// Which limit decided stable_dt ("courant", "max_dt" or "growth").
    std::string dt_limit(double dt_prev) const;

    // the stages
    void advect_interface(double dt, StepReport& rep);
    void update_properties();
    SolveStats momentum(double dt);
    SolveStats projection(double dt);
    void diagnostics(StepReport& rep) const;

    const Grid& grid() const { return g_; }
    const Materials& materials() const { return m_; }
    const SolverOptions& options() const { return o_; }
    const std::vector<double>& alpha() const { return alpha_; }
    const std::vector<double>& u() const { return u_; }
    const std::vector<double>& w() const { return w_; }
    const std::vector<double>& p() const { return p_; }
    const Properties& properties() const { return pr_; }
    /// Refresh the strain rate and viscosity from the current state (for output).
    void refresh_properties();
    double time() const { return t_; }
    long steps() const { return steps_; }
    const StageTimes& stage_times() const { return times_; }
    /// Sand volume of the full body, 2 pi sum alpha V [m^3].
    double sand_volume() const;
    /// Largest advective Courant rate max(|u| + |w|) / h [1/s].
    double courant_rate() const;

    /// Overwrite the state (restart, tests).
    /// steps >= 0 also resets the step counter (a rejected step).
    void set_state(std::vector<double> alpha, std::vector<double> u, std::vector<double> w, std::vector<double> p,
                   double t, long steps = -1);

private:
    bool conservative() const;  ///< the conservative momentum transport is on
    Grid g_;
    Materials m_;
    SolverOptions o_;
    std::vector<double> alpha_, u_, w_, p_;
    Properties pr_;
    Momentum mom_;
    MomentumTransport transport_;
    Projection proj_;
    double t_ = 0;
    long steps_ = 0;
    StageTimes times_;
};

}  // namespace granvisc::axisym
