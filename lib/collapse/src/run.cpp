// granvisc collapse: the collapse run driver (see run.hpp).
#include "granvisc/collapse/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "granvisc/axisym/step_control.hpp"
#include "granvisc/rheology/constants.hpp"

namespace granvisc::collapse {

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
/// r-weighted overlap of [a, b] with [lo, hi], as a fraction of int_a^b r dr.
double radial_fraction(double a, double b, double lo, double hi) {
    const double x = std::max(a, lo), y = std::min(b, hi);
    return y > x ? (y * y - x * x) / (b * b - a * a) : 0.0;
}
}  // namespace

void validate(const RunSettings& s) {
    using rheology::detail::require;
    validate(s.solver);
    validate(s.diagnostic_params);
    require(s.lode_field_time > 0 && std::isfinite(s.lode_field_time), "lode_field_time", s.lode_field_time, "> 0 s");
    validate(s.step_control);
    require(s.max_steps >= 1, "max_steps", static_cast<double>(s.max_steps), ">= 1");
    require(s.max_wall_s >= 0 && std::isfinite(s.max_wall_s), "max_wall_s", s.max_wall_s, ">= 0 s (0: no limit)");
    require(s.checkpoint_every_s >= 0 && std::isfinite(s.checkpoint_every_s), "checkpoint_every_s",
            s.checkpoint_every_s, ">= 0 s (0: only at the output times and stops)");
}

std::vector<rheology::Parameter> run_parameters(RunSettings& s) {
    namespace rh = rheology;
    using rh::ParamGroup;
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {
        rh::integer("max_steps", s.max_steps,
                    "time steps per model run at most; a run that reaches it stops (exit 1) with its last good state")
            .range(1, 1e9)
            .in(ParamGroup::numerics),
        rh::number("max_wall_s", s.max_wall_s, "s",
                   "wall time per model run at most (0: no limit); a run that reaches it stops (exit 1) with its "
                   "last good state")
            .range(0, inf)
            .named_by("--max-wall")
            .in(ParamGroup::numerics),
        rh::number("checkpoint_every_s", s.checkpoint_every_s, "s",
                   "wall time between two restart states of a run with --out (0: only at the output times and "
                   "where it stops); a SIGKILL loses at most this much (granvisc collapse --resume DIR)")
            .range(0, inf)
            .named_by("--checkpoint-every")
            .in(ParamGroup::numerics),
        rh::number("lode_field_time", s.lode_field_time, "s", "time of the Lode-angle map (nearest output time)")
            .range(0, inf)
            .in(ParamGroup::output),
    };
}

axisym::Grid case_grid(const CollapseCase& c) {
    axisym::Grid g;
    g.nr = c.numerics.cells_r(c.geometry);
    g.nz = c.numerics.cells_z(c.geometry);
    g.h = c.geometry.domain_r / g.nr;  // square cells (validate() checked both directions)
    g.base = axisym::BaseBoundary::wall;
    return g;
}

std::vector<double> initial_alpha(const CollapseCase& c, const axisym::Grid& g) {
    const auto& geo = c.geometry;
    const double ri = geo.shape == Shape::ring ? geo.r_inner : 0.0, ro = geo.outer_radius();
    std::vector<double> a(g.cells(), 0.0);
    for (int j = 0; j < g.nz; ++j) {
        const double fz = std::clamp((geo.h0 - g.z_face(j)) / g.h, 0.0, 1.0);
        for (int i = 0; i < g.nr; ++i)
            a[g.c(i, j)] = std::min(1.0, fz * radial_fraction(g.r_face(i), g.r_face(i + 1), ri, ro));
    }
    return a;
}

namespace {

/// The output times the steps land on: the write times before t_end (sorted, each once), then
/// t_end, labelled "t=0.1", ..., "end".
class OutputSchedule {
public:
    OutputSchedule(const std::vector<double>& write_times, double t_end) {
        for (double t : write_times)
            if (t < t_end * (1 - 1e-12)) times_.push_back(t);
        std::sort(times_.begin(), times_.end());
        times_.erase(std::unique(times_.begin(), times_.end()), times_.end());
        times_.push_back(t_end);
    }
    bool done() const { return next_ == times_.size(); }
    double target() const { return times_[next_]; }
    std::string label() const {
        if (next_ + 1 == times_.size()) return "end";
        std::ostringstream s;
        s << "t=" << target();
        return s.str();
    }
    void advance() { ++next_; }
    std::size_t next() const { return next_; }
    void set_next(std::size_t n) { next_ = std::min(n, times_.size()); }
    /// The output time nearest to t (the first of two as near).
    double nearest(double t) const {
        double best = times_.front();
        for (double x : times_)
            if (std::fabs(x - t) < std::fabs(best - t)) best = x;
        return best;
    }

private:
    std::vector<double> times_;
    std::size_t next_ = 0;
};

/// A step on the way to an output time `left` seconds ahead: the stable dt, or exactly `left`
/// when dt reaches it (the step lands), or half of it when dt would leave a sliver.
struct PlannedStep {
    double dt = 0;
    bool lands = false;
};
PlannedStep plan_step(double dt, double left) {
    if (dt >= left * (1 - 1e-9)) return {left, true};
    if (dt > 0.8 * left) return {0.5 * left, false};  // two even steps rather than a sliver
    return {dt, false};
}

/// One run of a case with one surface: its stages between the solver's steps.
class CollapseRun {
public:
    CollapseRun(const CollapseCase& c, rheology::Surface surface, const RunSettings& settings, const RunCallbacks& cb)
        : c_(c),
          settings_(settings),
          cb_(cb),
          wall0_(now()),
          g_(case_grid(c)),
          so_(solver_options(c, settings)),
          want_(settings.diagnostics),
          dpar_(settings.diagnostic_params),
          r_start_(c.geometry.shape == Shape::ring ? c.geometry.r_inner : 0.0),  // a ring's runout: its outer front
          sim_(g_, materials(c, surface, settings), so_, initial_alpha(c, g_)),
          schedule_(c.numerics.write_times, c.numerics.t_end) {
        res_.model = rheology::short_name(surface);
        sim_.initialise();
        v0_ = sim_.sand_volume();
        res_.r.resize(g_.nr);
        for (int i = 0; i < g_.nr; ++i) res_.r[i] = g_.r_centre(i);
        if (want_.dissipation) res_.dissipation.reset(dpar_.lode_bins);
        lode_t_ = schedule_.nearest(settings.lode_field_time);  // the Lode map at the output time nearest to it
        res_.dt_min = INFINITY;
        last_checkpoint_ = wall0_;
    }

    /// Go on from a checkpoint of the same case, surface and settings.
    void resume(const RunState& s) {
        sim_.restore(s.solver);
        res_ = s.result;
        res_.status = RunStatus::completed;  // a stopped run's state says why it stopped: it goes on
        res_.status_message.clear();
        schedule_.set_next(static_cast<std::size_t>(s.next_output));
        dt_ = s.dt;
        dt_prev_ = s.dt_prev;
        dt_sum_ = s.dt_sum;
        v0_ = s.v0;
        lands_ = s.lands;
        limits_ = s.limits;
        wall_before_ = s.wall_s;
    }

    /// The whole state, to the checkpoint callback.
    void checkpoint() {
        last_checkpoint_ = now();
        if (!cb_.checkpoint) return;
        RunState s;
        s.solver = sim_.state();
        s.result = res_;
        s.next_output = static_cast<long>(schedule_.next());
        s.dt = dt_;
        s.dt_prev = dt_prev_;
        s.dt_sum = dt_sum_;
        s.v0 = v0_;
        s.lands = lands_;
        s.limits = limits_;
        s.wall_s = wall_before_ + now() - wall0_;
        cb_.checkpoint(s);
    }

    /// A checkpoint when checkpoint_every_s of wall time have passed since the last.
    void checkpoint_when_due() {
        if (settings_.checkpoint_every_s > 0 && now() - last_checkpoint_ >= settings_.checkpoint_every_s) checkpoint();
    }

    bool done() const { return schedule_.done(); }

    /// A stop request, or the step or wall-time budget spent: the run ends with the current
    /// (last good) state handed over. False when the run goes on.
    bool stops() {
        if (cb_.stop && cb_.stop()) {
            res_.status = RunStatus::interrupted;
            checkpoint();
            sim_.refresh_properties();
            if (cb_.on_state) cb_.on_state(sim_, "interrupted", nullptr, nullptr);
            return true;
        }
        // a run that cannot reach t_end in its budget stops with its last good state
        const bool step_limit = sim_.steps() >= settings_.max_steps;
        if (!step_limit && !(settings_.max_wall_s > 0 && now() - wall0_ >= settings_.max_wall_s)) return false;
        using rheology::detail::num;
        res_.status = step_limit ? RunStatus::step_limit : RunStatus::wall_limit;
        res_.status_message = (step_limit ? "step limit (" + std::to_string(settings_.max_steps) + " steps)"
                                          : "wall-time limit (" + num(settings_.max_wall_s) + " s)") +
                              " reached at t = " + num(sim_.time()) + " s of t_end = " + num(c_.numerics.t_end) + " s";
        checkpoint();
        sim_.refresh_properties();
        if (cb_.on_state) cb_.on_state(sim_, "last_good", nullptr, nullptr);
        return true;
    }

    /// The next step, towards the next output time, with its retry. False on a blow-up: the
    /// state before the step is restored and handed over.
    bool step() {
        const double dt_stable = sim_.stable_dt(dt_prev_);
        const std::string limit = sim_.dt_limit(dt_prev_);
        PlannedStep plan = plan_step(dt_stable, schedule_.target() - sim_.time());
        ++limits_[plan.lands ? "write_time" : limit];
        const axisym::StepStart start(sim_);
        const axisym::StepAttempt a = axisym::step_with_retry(sim_, plan.dt, start, so_, settings_.step_control);
        res_.rejected_steps += a.redone;
        if (!a.failure.empty()) {
            res_.status = RunStatus::blow_up;
            res_.status_message = "blow-up at t = " + rheology::detail::num(sim_.time()) + " s (step " +
                                  std::to_string(sim_.steps()) + "): " + a.failure;
            start.restore(sim_);
            if (cb_.on_state) cb_.on_state(sim_, "last_good", nullptr, nullptr);
            return false;
        }
        lands_ = plan.lands && a.redone == 0;           // a redone step is shorter: it does not land
        if (lands_) sim_.set_time(schedule_.target());  // exact time
        record(a.report, a.dt);
        return true;
    }

    /// At an output time: the snapshot, then on to the next.
    void outputs() {
        if (!lands_) return;
        snapshot(schedule_.label());
        schedule_.advance();
        if (!schedule_.done()) checkpoint();
    }

    /// Before the first step: the initial state, when t = 0 is an output time.
    void initial_output() {
        if (schedule_.done() || schedule_.target() > sim_.time()) return;
        snapshot(schedule_.label());
        schedule_.advance();
    }

    void progress() const {
        if (!cb_.progress) return;
        Progress p;
        p.step = sim_.steps();
        p.t = sim_.time();
        p.dt = dt_;
        p.t_end = c_.numerics.t_end;
        p.wall_s = now() - wall0_;
        p.eta_s = p.t > 0 ? p.wall_s * (p.t_end - p.t) / p.t : 0.0;
        cb_.progress(p);
    }

    /// The run's numbers at its end (or where it stopped).
    RunResult finish() {
        res_.steps = sim_.steps();
        res_.t_end_reached = sim_.time();
        res_.dt_mean = res_.steps > 0 ? dt_sum_ / static_cast<double>(res_.steps) : 0.0;
        if (res_.steps == 0) res_.dt_min = 0;
        long best = -1;
        for (const auto& [k, v] : limits_)
            if (v > best) {
                best = v;
                res_.dt_limit_mostly = k;
            }
        res_.volume_error = std::fabs(sim_.sand_volume() / v0_ - 1.0);
        const auto h = deposit_profile(g_, sim_.alpha());
        res_.runout = runout_radius(g_, h, c_.runout_threshold, r_start_);
        res_.final_height = *std::max_element(h.begin(), h.end());
        res_.sand_beyond_deposit = sand_beyond(g_, h, res_.runout);
        res_.h_final = h;
        res_.r_start = r_start_;
        if (want_.dissipation) res_.dissipation_fraction_lode_5deg = res_.dissipation.fraction_within(5.0);
        res_.stage_times = sim_.stage_times();
        res_.wall_s = wall_before_ + now() - wall0_;
        return std::move(res_);
    }

private:
    static axisym::Materials materials(const CollapseCase& c, rheology::Surface surface, const RunSettings& s) {
        axisym::Materials m;
        m.sand = c.sand;
        m.sand.surface = surface;
        m.rho_air = c.air.rho;
        m.nu_air = c.air.nu;
        m.air_viscous_stress = s.air_viscous_stress;
        return m;
    }
    static axisym::SolverOptions solver_options(const CollapseCase& c, const RunSettings& s) {
        axisym::SolverOptions so = s.solver;
        so.max_courant = c.numerics.max_courant;
        so.max_dt = c.numerics.max_dt;
        so.gravity = c.gravity;
        if (so.blowup_courant <= so.max_courant) so.blowup_courant = 10 * so.max_courant;
        return so;
    }

    /// An accepted step of size dt: the statistics of the run.
    void record(const axisym::StepReport& rep, double dt) {
        dt_ = dt;
        dt_prev_ = lands_ && dt < 0.5 * dt_prev_ ? dt_prev_ : dt;  // a short landing step does not shrink the next
        dt_sum_ += dt;
        res_.dt_min = std::min(res_.dt_min, dt);
        res_.dt_max = std::max(res_.dt_max, dt);
        res_.max_courant = std::max(res_.max_courant, rep.courant);
        res_.max_alpha_excess = std::max(res_.max_alpha_excess, rep.vof.clipped);
        res_.momentum_iterations += rep.momentum.iterations;
        res_.pressure_iterations += rep.pressure.iterations;
        res_.transport_limited += rep.transport_limited;
        if (want_.dissipation) res_.dissipation.accumulate(sim_, dt, dpar_);
    }

    /// The profile, the diagnostics asked for and the state handed over; the Lode map at its time.
    void snapshot(const std::string& label) {
        sim_.refresh_properties();
        ProfileSnapshot s;
        s.t = sim_.time();
        s.label = label;
        s.h = deposit_profile(g_, sim_.alpha());
        s.runout = runout_radius(g_, s.h, c_.runout_threshold, r_start_);
        s.final_height = *std::max_element(s.h.begin(), s.h.end());
        if (want_.shear_bands) s.bands = axisym::shear_bands(sim_, dpar_);
        if (want_.well_posedness && rheology::needs_inertial_number(sim_.materials().sand.friction))
            s.well_posed = axisym::well_posed_shares(sim_, dpar_);
        std::vector<double> rmc, rmn;
        if (want_.stress_ratios) s.ratios = axisym::stress_ratios(sim_, dpar_, &rmc, &rmn);
        if (cb_.on_state)
            cb_.on_state(sim_, label, want_.stress_ratios ? &rmc : nullptr, want_.stress_ratios ? &rmn : nullptr);
        if (want_.lode_field && res_.lode.t < 0 && std::fabs(sim_.time() - lode_t_) < 1e-9) {
            std::vector<double> nd, th;
            axisym::strain_invariants(sim_, nd, th);
            res_.lode.t = sim_.time();
            res_.lode.theta_deg.assign(g_.cells(), std::nan(""));
            res_.lode.sand.assign(g_.cells(), 0);
            for (std::size_t k = 0; k < g_.cells(); ++k) {
                res_.lode.sand[k] = sim_.alpha()[k] >= dpar_.sand_fraction;
                if (res_.lode.sand[k] && nd[k] > 0.01 * dpar_.shear_band_rate)
                    res_.lode.theta_deg[k] = th[k] * 180.0 / rheology::pi;
            }
            res_.lode.h = s.h;
        }
        res_.snapshots.push_back(std::move(s));
    }

    const CollapseCase& c_;
    const RunSettings& settings_;
    const RunCallbacks& cb_;
    const double wall0_;
    const axisym::Grid g_;
    const axisym::SolverOptions so_;
    const axisym::DiagnosticSet& want_;
    const axisym::DiagnosticParams& dpar_;
    const double r_start_;
    axisym::Simulation sim_;
    OutputSchedule schedule_;
    RunResult res_;
    double v0_ = 0, lode_t_ = 0;
    double dt_ = 0, dt_prev_ = 0, dt_sum_ = 0;
    double wall_before_ = 0, last_checkpoint_ = 0;  ///< wall time before a resume; of the last checkpoint
    bool lands_ = false;
    std::map<std::string, long> limits_;  ///< steps per limit that set them
};

}  // namespace

const rheology::NameTable<RunStatus>& name_table(RunStatus) {
    static const rheology::NameTable<RunStatus> t{"run status",
                                                  {{RunStatus::completed, "completed"},
                                                   {RunStatus::interrupted, "interrupted"},
                                                   {RunStatus::step_limit, "step limit"},
                                                   {RunStatus::wall_limit, "wall-time limit"},
                                                   {RunStatus::blow_up, "blow-up"},
                                                   {RunStatus::error, "error"}}};
    return t;
}

std::string status_text(const RunResult& r) {
    return r.status_message.empty() ? rheology::name_of(r.status) : r.status_message;
}

// The loop, as Basilisk's run.h reads: the initial state when t = 0 is an output time; then until
// the last output time, stop when asked or out of budget, take a step with its retry (a blow-up
// ends the run), write what an output time asks.
RunResult run_collapse(const CollapseCase& c, rheology::Surface surface, const RunSettings& settings,
                       const RunCallbacks& cb, const RunState* resume) {
    validate(c);
    validate(settings);
    CollapseRun run(c, surface, settings, cb);
    if (resume) run.resume(*resume);
    else run.initial_output();
    while (!run.done()) {
        if (run.stops()) break;
        if (!run.step()) break;
        run.outputs();
        run.checkpoint_when_due();
        run.progress();
    }
    return run.finish();
}

}  // namespace granvisc::collapse
