// granvisc axisym: the time step as named stages (see solver.hpp).
#include "granvisc/axisym/solver.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "granvisc/axisym/advection.hpp"
#include "granvisc/axisym/parallel.hpp"
#include "granvisc/rheology/constants.hpp"

namespace granvisc::axisym {

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

/// Run one stage of the step, adding its wall time to `total`.
template <class Stage>
void timed(double& total, Stage&& stage) {
    const double t0 = now();
    stage();
    total += now() - t0;
}
}  // namespace

const rheology::NameTable<TimeScheme>& name_table(TimeScheme) {
    static const rheology::NameTable<TimeScheme> t{"time scheme",
                                                   {{TimeScheme::bdf2, "bdf2"}, {TimeScheme::euler, "euler"}}};
    return t;
}

void validate(const SolverOptions& o) {
    using rheology::detail::require;
    require(o.max_courant > 0 && o.max_courant <= 5, "max_courant", o.max_courant, "in (0, 5]");
    require(o.max_dt > 0 && std::isfinite(o.max_dt), "max_dt", o.max_dt, "> 0 s");
    require(o.dt_growth >= 1 && o.dt_growth <= 2, "dt_growth", o.dt_growth, "in [1, 2]");
    require(o.viscosity_corrections >= 0 && o.viscosity_corrections <= 5, "viscosity_corrections",
            o.viscosity_corrections, "in [0, 5]");
    require(o.max_sweep_courant > 0 && o.max_sweep_courant <= 0.5, "max_sweep_courant", o.max_sweep_courant,
            "in (0, 0.5]");
    require(o.blowup_courant > o.max_courant, "blowup_courant", o.blowup_courant, "> max_courant");
    require(o.gravity >= 0 && std::isfinite(o.gravity), "gravity", o.gravity, ">= 0 m/s^2");
    validate(o.momentum_solver);
    validate(o.pressure_solver);
}

Simulation::Simulation(const Grid& g, const Materials& m, const SolverOptions& o, std::vector<double> alpha0)
    : g_(g), m_(m), o_(o), alpha_(std::move(alpha0)), mom_(g, o.momentum_solver), proj_(g, o.pressure_solver) {
    validate(m_);
    validate(o_);
    if (alpha_.size() != g.cells()) throw std::invalid_argument("alpha: one value per cell expected");
    u_.assign(g.u_size(), 0.0);
    w_.assign(g.w_size(), 0.0);
    p_.assign(g.cells(), 0.0);
    pr_.resize(g);
}

void Simulation::initialise() {
    compute_density(g_, alpha_, m_, pr_, conservative());
    proj_.hydrostatic(pr_, o_.gravity, p_);
    refresh_properties();
}

void Simulation::refresh_properties() {
    compute_strain_rate(g_, u_, w_, pr_);
    compute_viscosity(g_, alpha_, p_, m_, pr_, o_.wall_viscosity);
}

bool Simulation::conservative() const {
    return o_.momentum_advection && o_.momentum_transport == MomentumTransportForm::conservative;
}

TimeWeights Simulation::weights(double dt) const {
    return time_weights(conservative() ? TimeScheme::euler : o_.time_scheme, dt, dt_prev_);
}

void Simulation::extrapolate(const TimeWeights& tw, double dt) {
    if (o_.time_scheme != TimeScheme::bdf2 || conservative()) return;
    // N(u^n), the spatial operator (no Lax-Wendroff time correction: dt = 0), kept as the next
    // step's N^{n-1}
    adv_u_.assign(g_.u_size(), 0.0);
    adv_w_.assign(g_.w_size(), 0.0);
    if (o_.momentum_advection) momentum_advection(g_, u_, w_, 0.0, o_.advection, adv_u_, adv_w_);
    if (!tw.second_order()) return;
    auto combine = [&](const std::vector<double>& v, const std::vector<double>& v_prev, const std::vector<double>& n,
                       const std::vector<double>& n_prev, std::vector<double>& half, std::vector<double>& tilde) {
        half.resize(v.size());
        tilde.resize(v.size());
        parallel_for(static_cast<std::ptrdiff_t>(v.size()), [&](std::ptrdiff_t k) {
            half[k] = tw.m0 * v[k] + tw.m1 * v_prev[k];
            tilde[k] = (tw.a1 * v[k] - tw.a2 * v_prev[k] - dt * (tw.e0 * n[k] + tw.e1 * n_prev[k])) / tw.a0;
        });
    };
    combine(u_, u_prev_, adv_u_, adv_u_prev_, u_half_, u_tilde_);
    combine(w_, w_prev_, adv_w_, adv_w_prev_, w_half_, w_tilde_);
}

void Simulation::advect_interface(double dt, StepReport& rep) {
    if (!conservative()) {
        const bool half = tw_.second_order();
        advect_volume_fraction(g_, alpha_, half ? u_half_ : u_, half ? w_half_ : w_, dt, steps_ % 2 == 0,
                               o_.max_sweep_courant, rep.vof);
        return;
    }
    transport_.begin(g_, alpha_, u_, w_, m_.sand.rho, m_.rho_air, o_.advection);
    advect_volume_fraction(g_, alpha_, u_, w_, dt, steps_ % 2 == 0, o_.max_sweep_courant, rep.vof,
                           [&](const SweepFluxes& s) { transport_.sweep(s); });
    rep.transport_limited = transport_.limited();
}

void Simulation::update_properties() {
    compute_density(g_, alpha_, m_, pr_, conservative());
    compute_strain_rate(g_, u_, w_, pr_);
    compute_viscosity(g_, alpha_, p_, m_, pr_, o_.wall_viscosity);
}

SolveStats Simulation::momentum(double dt) {
    SolveStats st;
    if (tw_.second_order())
        st = mom_.solve(pr_, p_, o_.gravity, dt / tw_.a0, false, o_.advection, u_, w_, &u_tilde_, &w_tilde_);
    else {
        const bool tr = conservative();
        st = mom_.solve(pr_, p_, o_.gravity, dt, o_.momentum_advection, o_.advection, u_, w_,
                        tr ? &transport_.u() : nullptr, tr ? &transport_.w() : nullptr);
    }
    for (int c = 0; c < o_.viscosity_corrections; ++c) {
        // eta(D(u*), p^n, alpha^{n+1}) in place of the lagged eta(D(u^n)), and the same system again
        compute_strain_rate(g_, u_, w_, pr_);
        compute_viscosity(g_, alpha_, p_, m_, pr_, o_.wall_viscosity);
        const SolveStats again = mom_.resolve(pr_, u_, w_);
        st.iterations += again.iterations;
        st.residual = again.residual;
        st.converged = again.converged;
    }
    return st;
}

SolveStats Simulation::projection(double dt) { return proj_.project(pr_, dt / tw_.a0, u_, w_, p_); }

double Simulation::courant_rate() const {
    const Grid& g = g_;
    return parallel_max(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % g.nr), j = static_cast<int>(k / g.nr);
        return (std::fmax(std::fabs(u_[g.u(i, j)]), std::fabs(u_[g.u(i + 1, j)])) +
                std::fmax(std::fabs(w_[g.w(i, j)]), std::fabs(w_[g.w(i, j + 1)]))) /
               g.h;
    });
}

void Simulation::diagnostics(StepReport& rep) const {
    rep.courant = rep.dt * courant_rate();
    rep.max_divergence = proj_.max_divergence(u_, w_);
    auto finite = [](const std::vector<double>& v) {
        return parallel_max(static_cast<std::ptrdiff_t>(v.size()),
                            [&](std::ptrdiff_t k) { return std::isfinite(v[k]) ? 0.0 : 1.0; }) == 0.0;
    };
    rep.finite = finite(u_) && finite(w_) && finite(p_) && finite(alpha_) && std::isfinite(rep.courant);
}

StepReport Simulation::step(double dt) {
    StepReport rep;
    rep.dt = dt;
    tw_ = weights(dt);
    std::vector<double> u_n = u_, w_n = w_;  // the history's next u^{n-1}
    timed(times_.interface, [&] {
        extrapolate(tw_, dt);
        advect_interface(dt, rep);
    });
    timed(times_.properties, [&] { update_properties(); });
    timed(times_.momentum, [&] { rep.momentum = momentum(dt); });
    timed(times_.projection, [&] { rep.pressure = projection(dt); });
    u_prev_ = std::move(u_n);
    w_prev_ = std::move(w_n);
    adv_u_prev_ = std::move(adv_u_);
    adv_w_prev_ = std::move(adv_w_);
    dt_prev_ = projected_ ? dt : 0.0;  // a prescribed initial velocity is no history
    projected_ = true;
    t_ += dt;
    ++steps_;
    rep.t = t_;
    timed(times_.diagnostics, [&] { diagnostics(rep); });
    return rep;
}

double Simulation::stable_dt(double dt_prev) const {
    const double rate = courant_rate();
    double dt = o_.max_dt;
    if (rate > 0) dt = std::fmin(dt, o_.max_courant / rate);
    if (dt_prev > 0) dt = std::fmin(dt, o_.dt_growth * dt_prev);
    return dt;
}

std::string Simulation::dt_limit(double dt_prev) const {
    const double rate = courant_rate();
    const double dc = rate > 0 ? o_.max_courant / rate : INFINITY;
    const double dg = dt_prev > 0 ? o_.dt_growth * dt_prev : INFINITY;
    if (o_.max_dt <= dc && o_.max_dt <= dg) return "max_dt";
    return dc <= dg ? "courant" : "growth";
}

double Simulation::sand_volume() const {
    const Grid& g = g_;
    return 2.0 * rheology::pi * parallel_sum(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) {
               return alpha_[k] * g.cell_volume(static_cast<int>(k % g.nr));
           });
}

void Simulation::set_state(std::vector<double> alpha, std::vector<double> u, std::vector<double> w,
                           std::vector<double> p, double t, long steps) {
    if (alpha.size() != g_.cells() || u.size() != g_.u_size() || w.size() != g_.w_size() || p.size() != g_.cells())
        throw std::invalid_argument("set_state: field sizes do not match the grid");
    alpha_ = std::move(alpha);
    u_ = std::move(u);
    w_ = std::move(w);
    p_ = std::move(p);
    t_ = t;
    if (steps >= 0) steps_ = steps;
    dt_prev_ = 0;  // a new initial state: the scheme starts again
    projected_ = false;
    compute_density(g_, alpha_, m_, pr_, conservative());
    refresh_properties();
}

SolverState Simulation::state() const {
    SolverState s;
    s.alpha = alpha_;
    s.u = u_;
    s.w = w_;
    s.p = p_;
    s.t = t_;
    s.steps = steps_;
    s.u_prev = u_prev_;
    s.w_prev = w_prev_;
    s.adv_u_prev = adv_u_prev_;
    s.adv_w_prev = adv_w_prev_;
    s.dt_prev = dt_prev_;
    s.projected = projected_;
    s.momentum_guess = mom_.guess();
    return s;
}

void Simulation::restore(const SolverState& s) {
    if (s.alpha.size() != g_.cells() || s.u.size() != g_.u_size() || s.w.size() != g_.w_size() ||
        s.p.size() != g_.cells())
        throw std::invalid_argument("restore: field sizes do not match the grid");
    alpha_ = s.alpha;
    u_ = s.u;
    w_ = s.w;
    p_ = s.p;
    t_ = s.t;
    steps_ = s.steps;
    u_prev_ = s.u_prev;
    w_prev_ = s.w_prev;
    adv_u_prev_ = s.adv_u_prev;
    adv_w_prev_ = s.adv_w_prev;
    dt_prev_ = s.dt_prev;
    projected_ = s.projected;
    mom_.set_guess(s.momentum_guess);
    compute_density(g_, alpha_, m_, pr_, conservative());
    refresh_properties();
}

}  // namespace granvisc::axisym
