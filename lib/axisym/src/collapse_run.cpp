// granvisc axisym: the collapse run driver (see collapse_run.hpp).
#include "granvisc/rheology/constants.hpp"
#include "granvisc/axisym/collapse_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

namespace granvisc::axisym {

namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
std::string time_label(double t) {
    std::ostringstream s;
    s << "t=" << t;
    return s.str();
}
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
    require(s.failed_residual > 0 && s.failed_residual < 1, "failed_residual", s.failed_residual, "in (0, 1)");
    require(s.reject_courant > 1 && std::isfinite(s.reject_courant), "reject_courant", s.reject_courant, "> 1");
    require(s.max_retries >= 0, "max_retries", s.max_retries, ">= 0");
    require(s.max_steps >= 1, "max_steps", static_cast<double>(s.max_steps), ">= 1");
    require(s.max_wall_s >= 0 && std::isfinite(s.max_wall_s), "max_wall_s", s.max_wall_s, ">= 0 s (0: no limit)");
}

Grid case_grid(const collapse::CollapseCase& c) {
    Grid g;
    g.nr = c.numerics.cells_r(c.geometry);
    g.nz = c.numerics.cells_z(c.geometry);
    g.h = c.geometry.domain_r / g.nr;  // square cells (validate() checked both directions)
    g.base = BaseBoundary::wall;
    return g;
}

std::vector<double> initial_alpha(const collapse::CollapseCase& c, const Grid& g) {
    const auto& geo = c.geometry;
    const double ri = geo.shape == collapse::Shape::ring ? geo.r_inner : 0.0, ro = geo.outer_radius();
    std::vector<double> a(g.cells(), 0.0);
    for (int j = 0; j < g.nz; ++j) {
        const double fz = std::clamp((geo.h0 - g.z_face(j)) / g.h, 0.0, 1.0);
        for (int i = 0; i < g.nr; ++i)
            a[g.c(i, j)] = std::min(1.0, fz * radial_fraction(g.r_face(i), g.r_face(i + 1), ri, ro));
    }
    return a;
}

RunResult run_collapse(const collapse::CollapseCase& c, rheology::Surface surface, const RunSettings& settings,
                       const RunCallbacks& cb) {
    collapse::validate(c);
    validate(settings);
    const double wall0 = now();
    RunResult res;
    res.model = rheology::short_name(surface);
    const Grid g = case_grid(c);
    Materials m;
    m.sand = c.sand;
    m.sand.surface = surface;
    m.rho_air = c.air.rho;
    m.nu_air = c.air.nu;
    m.air_viscous_stress = settings.air_viscous_stress;
    SolverOptions so = settings.solver;
    so.max_courant = c.numerics.max_courant;
    so.max_dt = c.numerics.max_dt;
    so.gravity = c.gravity;
    if (so.blowup_courant <= so.max_courant) so.blowup_courant = 10 * so.max_courant;
    const DiagnosticSet& want = settings.diagnostics;
    // a ring's runout is its outer front: measured outward from the inner radius
    const double r_start = c.geometry.shape == collapse::Shape::ring ? c.geometry.r_inner : 0.0;
    const DiagnosticParams& dpar = settings.diagnostic_params;

    Simulation sim(g, m, so, initial_alpha(c, g));
    sim.initialise();
    const double v0 = sim.sand_volume();
    res.r.resize(g.nr);
    for (int i = 0; i < g.nr; ++i) res.r[i] = g.r_centre(i);
    if (want.dissipation) res.dissipation.reset(dpar.lode_bins);

    // output times: the write times before t_end, then t_end ("end")
    const double t_end = c.numerics.t_end;
    std::vector<double> times;
    for (double t : c.numerics.write_times)
        if (t < t_end * (1 - 1e-12)) times.push_back(t);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    times.push_back(t_end);
    // the Lode map at the output time nearest to lode_field_time
    double lode_t = times.front();
    for (double t : times)
        if (std::fabs(t - settings.lode_field_time) < std::fabs(lode_t - settings.lode_field_time)) lode_t = t;

    auto snapshot = [&](const std::string& label) {
        sim.refresh_properties();
        ProfileSnapshot s;
        s.t = sim.time();
        s.label = label;
        s.h = deposit_profile(g, sim.alpha());
        s.runout = runout_radius(g, s.h, c.runout_threshold, r_start);
        s.final_height = *std::max_element(s.h.begin(), s.h.end());
        if (want.shear_bands) s.bands = shear_bands(sim, dpar);
        std::vector<double> rmc, rmn;
        if (want.stress_ratios) s.ratios = stress_ratios(sim, dpar, &rmc, &rmn);
        if (cb.on_state)
            cb.on_state(sim, label, want.stress_ratios ? &rmc : nullptr, want.stress_ratios ? &rmn : nullptr);
        if (want.lode_field && res.lode.t < 0 && std::fabs(sim.time() - lode_t) < 1e-9) {
            std::vector<double> nd, th;
            strain_invariants(sim, nd, th);
            res.lode.t = sim.time();
            res.lode.theta_deg.assign(g.cells(), std::nan(""));
            for (std::size_t k = 0; k < g.cells(); ++k)
                if (sim.alpha()[k] >= dpar.sand_fraction && nd[k] > 0.01 * dpar.shear_band_rate)
                    res.lode.theta_deg[k] = th[k] * 180.0 / rheology::pi;
            res.lode.h = s.h;
        }
        res.snapshots.push_back(std::move(s));
    };

    double dt_prev = 0, dt_sum = 0;
    res.dt_min = INFINITY;
    std::map<std::string, long> limits;
    std::size_t next = 0;
    while (next < times.size()) {
        if (cb.stop && cb.stop()) {
            res.status = "interrupted";
            sim.refresh_properties();
            if (cb.on_state) cb.on_state(sim, "interrupted", nullptr, nullptr);
            break;
        }
        // a run that cannot reach t_end in its budget stops with its last good state
        const bool step_limit = sim.steps() >= settings.max_steps;
        if (step_limit || (settings.max_wall_s > 0 && now() - wall0 >= settings.max_wall_s)) {
            res.status = (step_limit ? "step limit (" + std::to_string(settings.max_steps) + " steps)"
                                     : "wall-time limit (" + rheology::detail::num(settings.max_wall_s) + " s)") +
                         " reached at t = " + rheology::detail::num(sim.time()) +
                         " s of t_end = " + rheology::detail::num(t_end) + " s";
            sim.refresh_properties();
            if (cb.on_state) cb.on_state(sim, "last_good", nullptr, nullptr);
            break;
        }
        const double target = times[next];
        double dt = sim.stable_dt(dt_prev);
        const std::string limit = sim.dt_limit(dt_prev);
        const double left = target - sim.time();
        bool lands = false;
        if (dt >= left * (1 - 1e-9)) {
            dt = left;
            lands = true;
        } else if (dt > 0.8 * left) dt = 0.5 * left;  // two even steps rather than a sliver
        ++limits[lands ? "write_time" : limit];
        const SolverState good = sim.state();
        StepReport rep;
        std::string failure;
        for (int attempt = 0;; ++attempt) {
            rep = sim.step(dt);
            failure.clear();
            if (!rep.finite) failure = "non-finite velocity, pressure or volume fraction";
            else if (rep.courant > so.blowup_courant)
                failure = "Courant number " + rheology::detail::num(rep.courant) + " far above max_courant " +
                          rheology::detail::num(so.max_courant);
            else if (!rep.momentum.converged && !(rep.momentum.residual < settings.failed_residual))
                failure =
                    "momentum solve failed (relative residual " + rheology::detail::num(rep.momentum.residual) + ")";
            else if (!rep.pressure.converged && !(rep.pressure.residual < settings.failed_residual))
                failure =
                    "pressure solve failed (relative residual " + rheology::detail::num(rep.pressure.residual) + ")";
            const bool too_fast = rep.courant > settings.reject_courant * so.max_courant;
            if ((failure.empty() && !too_fast) || attempt >= settings.max_retries) break;
            // reject the step: back to the state before it, with a smaller step
            sim.restore(good);
            dt *= std::isfinite(rep.courant) && rep.courant > 0 ? std::min(0.5, 0.8 * so.max_courant / rep.courant)
                                                                : 0.25;
            lands = false;
            ++res.rejected_steps;
        }
        if (!failure.empty()) {
            res.status = "blow-up at t = " + rheology::detail::num(sim.time()) + " s (step " +
                         std::to_string(sim.steps()) + "): " + failure;
            sim.restore(good);
            if (cb.on_state) cb.on_state(sim, "last_good", nullptr, nullptr);
            break;
        }
        if (lands) sim.set_time(target);  // exact time
        dt_prev = lands && dt < 0.5 * dt_prev ? dt_prev : dt;  // a short landing step does not shrink the next
        dt_sum += dt;
        res.dt_min = std::min(res.dt_min, dt);
        res.dt_max = std::max(res.dt_max, dt);
        res.max_courant = std::max(res.max_courant, rep.courant);
        res.max_alpha_excess = std::max(res.max_alpha_excess, rep.vof.clipped);
        res.momentum_iterations += rep.momentum.iterations;
        res.pressure_iterations += rep.pressure.iterations;
        res.transport_limited += rep.transport_limited;
        if (want.dissipation) res.dissipation.accumulate(sim, dt, dpar);
        if (lands) {
            snapshot(next + 1 == times.size() ? "end" : time_label(target));
            ++next;
        }
        if (cb.progress) {
            Progress p;
            p.step = sim.steps();
            p.t = sim.time();
            p.dt = dt;
            p.t_end = t_end;
            p.wall_s = now() - wall0;
            p.eta_s = p.t > 0 ? p.wall_s * (t_end - p.t) / p.t : 0.0;
            cb.progress(p);
        }
    }
    res.steps = sim.steps();
    res.t_end_reached = sim.time();
    res.dt_mean = res.steps > 0 ? dt_sum / static_cast<double>(res.steps) : 0.0;
    if (res.steps == 0) res.dt_min = 0;
    long best = -1;
    for (const auto& [k, v] : limits)
        if (v > best) {
            best = v;
            res.dt_limit_mostly = k;
        }
    res.volume_error = std::fabs(sim.sand_volume() / v0 - 1.0);
    const auto h = deposit_profile(g, sim.alpha());
    res.runout = runout_radius(g, h, c.runout_threshold, r_start);
    res.final_height = *std::max_element(h.begin(), h.end());
    res.sand_beyond_deposit = sand_beyond(g, h, res.runout);
    res.h_final = h;
    res.r_start = r_start;
    if (want.dissipation) res.dissipation_fraction_lode_5deg = res.dissipation.fraction_within(5.0);
    res.stage_times = sim.stage_times();
    res.wall_s = now() - wall0;
    return res;
}

}  // namespace granvisc::axisym
