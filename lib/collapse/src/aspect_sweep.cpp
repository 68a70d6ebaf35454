// granvisc collapse: the aspect-ratio sweep (see aspect_sweep.hpp).
#include "granvisc/rheology/constants.hpp"
#include "granvisc/collapse/aspect_sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <thread>

#include "granvisc/axisym/diagnostics.hpp"
#include "granvisc/axisym/threads.hpp"
#include "granvisc/collapse/pilot.hpp"

namespace granvisc::collapse {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
/// Lube et al.'s change of regime.
constexpr double lube_break = 1.7;
}  // namespace

const rheology::NameTable<HeldFixed>& name_table(HeldFixed) {
    static const rheology::NameTable<HeldFixed> t{"sweep held fixed",
                                                  {{HeldFixed::volume, "volume"}, {HeldFixed::r0, "r0"}}};
    return t;
}
const rheology::NameTable<CellsAlong>& name_table(CellsAlong) {
    static const rheology::NameTable<CellsAlong> t{
        "sweep cells along", {{CellsAlong::h0, "h0"}, {CellsAlong::r0, "r0"}, {CellsAlong::shorter, "shorter"}}};
    return t;
}

void validate(const AspectSweepParams& p) {
    using rheology::detail::require;
    if (p.aspects.empty()) throw std::invalid_argument("aspect ratios: expected at least one a = h0/r0 > 0");
    for (std::size_t k = 0; k < p.aspects.size(); ++k) {
        const double a = p.aspects[k];
        require(std::isfinite(a) && a > 0, "aspect ratio a", a, "> 0 (a = h0/r0)");
        if (k > 0)
            require(a > p.aspects[k - 1], "aspect ratio a", a,
                    "> the one before it, " + rheology::detail::num(p.aspects[k - 1]) + " (an increasing list)");
    }
    if (p.models.empty() || p.models.front() != rheology::Surface::drucker_prager)
        throw std::invalid_argument("models: expected Drucker-Prager first (the reference of the differences)");
    require(std::isfinite(p.cells) && p.cells >= 2, "cells", p.cells, ">= 2 per reference length");
    require(p.tol > 0 && p.tol < 1, "tol", p.tol, "in (0, 1)");
    require(std::isfinite(p.t_factor) && p.t_factor > 0, "t_factor", p.t_factor, "> 0");
    require(p.settle_fraction > 0 && p.settle_fraction < 1, "settle_fraction", p.settle_fraction, "in (0, 1)");
    require(std::isfinite(p.domain_r_factor) && p.domain_r_factor > 1, "domain_r_factor", p.domain_r_factor, "> 1");
    require(std::isfinite(p.domain_z_factor) && p.domain_z_factor > 1, "domain_z_factor", p.domain_z_factor, "> 1");
    for (double f : p.contour_levels)
        require(f > 0 && f < 1, "contour level", f, "in (0, 1) (a fraction of Lube et al.'s h_inf)");
    require(p.runout_threshold_fraction > 0 && p.runout_threshold_fraction < 1, "runout_threshold_fraction",
            p.runout_threshold_fraction, "in (0, 1) (a fraction of Lube et al.'s h_inf)");
    require(p.workers >= 1, "workers", p.workers, ">= 1");
    require(p.threads_per_run >= 1, "threads_per_run", p.threads_per_run, ">= 1");
}

double lube_final_height(double h0, double r0) {
    const double a = h0 / r0;
    return r0 * std::fmin(a, 0.88 * std::pow(a, 1.0 / 6.0));
}

CollapseCase aspect_case(const CollapseCase& base, double a, const AspectSweepParams& p) {
    using rheology::detail::require;
    if (base.geometry.shape != Shape::cylinder)
        throw std::invalid_argument("aspect sweep: the base case '" + base.name +
                                    "' is a ring: Lube et al.'s laws are for cylinders (expected --shape cylinder)");
    require(std::isfinite(a) && a > 0, "aspect ratio a", a, "> 0 (a = h0/r0)");
    CollapseCase c = base;
    const double r0 =
        p.held == HeldFixed::volume ? std::cbrt(base.geometry.sand_volume() / (rheology::pi * a)) : base.geometry.r0;
    const double h0 = a * r0;
    const double ref = p.along == CellsAlong::h0 ? h0 : p.along == CellsAlong::r0 ? r0 : std::fmin(h0, r0);
    const double cell = ref / p.cells;
    Geometry& g = c.geometry;
    g.shape = Shape::cylinder;
    g.h0 = h0;
    g.r0 = r0;
    g.r_inner = 0;
    const double nr = std::max(4.0, std::ceil(p.domain_r_factor * lube_runout(h0, r0) / cell - 1e-9));
    const double nz = std::max(4.0, std::ceil(p.domain_z_factor * h0 / cell - 1e-9));
    g.domain_r = nr * cell;
    g.domain_z = nz * cell;
    c.numerics.cell = cell;
    c.numerics.t_end = p.t_factor * std::sqrt(h0 / c.gravity);
    c.numerics.write_times = {p.settle_fraction * c.numerics.t_end};
    c.runout_threshold = p.runout_threshold_fraction * lube_final_height(h0, r0);
    char name[64];
    std::snprintf(name, sizeof name, "cylinder a=%.4g", a);
    c.name = name;
    validate(c);
    return c;
}

double aspect_threshold(const std::vector<double>& a, const std::vector<double>& d, double tol) {
    for (std::size_t k = 0; k < a.size() && k < d.size(); ++k) {
        if (!(d[k] > tol)) continue;
        if (k == 0 || !(d[k - 1] > 0) || !std::isfinite(d[k - 1])) return a[k];
        const double t = (std::log(tol) - std::log(d[k - 1])) / (std::log(d[k]) - std::log(d[k - 1]));
        return std::exp(std::log(a[k - 1]) + t * (std::log(a[k]) - std::log(a[k - 1])));
    }
    return nan;
}

double log_log_slope(const std::vector<double>& x, const std::vector<double>& y) {
    std::vector<double> lx, ly;
    for (std::size_t k = 0; k < x.size() && k < y.size(); ++k)
        if (x[k] > 0 && y[k] > 0 && std::isfinite(x[k]) && std::isfinite(y[k])) {
            lx.push_back(std::log(x[k]));
            ly.push_back(std::log(y[k]));
        }
    const std::size_t n = lx.size();
    if (n < 2) return nan;
    const double mx = std::accumulate(lx.begin(), lx.end(), 0.0) / static_cast<double>(n);
    const double my = std::accumulate(ly.begin(), ly.end(), 0.0) / static_cast<double>(n);
    double sxx = 0, sxy = 0;
    for (std::size_t k = 0; k < n; ++k) {
        sxx += (lx[k] - mx) * (lx[k] - mx);
        sxy += (lx[k] - mx) * (ly[k] - my);
    }
    return sxx > 0 ? sxy / sxx : nan;
}

bool AspectSweepResult::completed() const {
    return std::all_of(runs.begin(), runs.end(), [](const AspectRun& r) { return r.run.completed(); });
}

AspectSweepResult run_aspect_sweep(const CollapseCase& base, const AspectSweepParams& p, const RunSettings& settings,
                                   const std::function<bool()>& stop) {
    validate(p);
    validate(base);
    RunSettings rs = settings;
    rs.diagnostics = axisym::DiagnosticSet::from_names({"dissipation"});  // the sweep needs only this
    validate(rs);
    const auto start = std::chrono::steady_clock::now();
    AspectSweepResult out;
    const std::size_t na = p.aspects.size(), nm = p.models.size();
    for (double a : p.aspects) {
        AspectPoint pt;
        pt.a = a;
        pt.case_ = aspect_case(base, a, p);  // every case checked before any run
        pt.lube_runout = lube_runout(pt.case_.geometry.h0, pt.case_.geometry.r0);
        pt.lube_final_height = lube_final_height(pt.case_.geometry.h0, pt.case_.geometry.r0);
        out.points.push_back(pt);
    }
    out.runs.resize(na * nm);
    // the runs, longest first (cells x steps ~ cells x t_end sqrt(g h0) / cell) so the pool ends together
    std::vector<std::size_t> order(na * nm);
    std::iota(order.begin(), order.end(), 0);
    auto cost = [&](std::size_t k) {
        const CollapseCase& c = out.points[k / nm].case_;
        return static_cast<double>(c.numerics.cells_r(c.geometry)) * c.numerics.cells_z(c.geometry) * c.numerics.t_end *
               std::sqrt(c.gravity * c.geometry.h0) / c.numerics.cell;
    };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) { return cost(x) > cost(y); });
    std::atomic<std::size_t> next{0};
    RunCallbacks cb;
    cb.stop = stop;
    auto worker = [&] {
        axisym::set_threads(p.threads_per_run);  // this thread's OpenMP team
        for (std::size_t i = next++; i < order.size(); i = next++) {
            const std::size_t k = order[i];
            AspectRun& r = out.runs[k];
            r.a = p.aspects[k / nm];
            try {
                r.run = run_collapse(out.points[k / nm].case_, p.models[k % nm], rs, cb);
            } catch (const std::exception& e) {
                r.run.model = rheology::short_name(p.models[k % nm]);
                r.run.status = RunStatus::error;
                r.run.status_message = std::string("error: ") + e.what();
            }
        }
    };
    const int workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(p.workers), order.size()));
    if (workers <= 1) {
        const int before = axisym::threads();
        worker();
        axisym::set_threads(before);
    } else {
        std::vector<std::thread> pool;
        for (int w = 0; w < workers; ++w) pool.emplace_back(worker);
        for (auto& t : pool) t.join();
    }
    out.workers = workers;
    out.threads_per_run = p.threads_per_run;

    // per a: contours, the front's settling, the differences against DP
    std::vector<double> shape(na, nan), runout(na, nan), body(na, nan);
    for (std::size_t ia = 0; ia < na; ++ia) {
        AspectPoint& pt = out.points[ia];
        const axisym::Grid g = case_grid(pt.case_);
        std::vector<double> levels;
        for (double f : p.contour_levels) levels.push_back(f * pt.lube_final_height);
        bool all_ok = true;
        double worst = 0, worst_runout = 0, worst_body = 0;
        for (std::size_t im = 0; im < nm; ++im) {
            AspectRun& r = out.runs[ia * nm + im];
            const bool ok = r.run.completed();
            all_ok = all_ok && ok;
            if (!ok) continue;
            for (double l : levels) r.contours.push_back(axisym::runout_radius(g, r.run.h_final, l, r.run.r_start));
            r.runout_at_settle = nan;
            for (const auto& s : r.run.snapshots)
                if (s.label != "end") r.runout_at_settle = s.runout;
            const AspectRun& ref = out.runs[ia * nm];
            if (im == 0 || !ref.run.completed()) continue;
            r.has_difference = true;
            r.difference = axisym::deposit_difference(g, ref.run.h_final, r.run.h_final, pt.case_.runout_threshold,
                                                      ref.run.r_start, levels);
            double db = 0;
            for (double x : r.difference.contours)
                if (std::isfinite(x)) db = std::fmax(db, std::fabs(x));
            const double dr = std::fabs(r.difference.runout);
            worst_runout = std::fmax(worst_runout, dr);
            worst_body = std::fmax(worst_body, db);
            const double d = std::fmax(dr, db);
            if (pt.shape_difference_model.empty() || d > worst) {
                worst = d;
                pt.shape_difference_model = r.run.model;
            }
        }
        pt.shape_difference = all_ok && nm > 1 ? worst : nan;
        pt.runout_difference = all_ok && nm > 1 ? worst_runout : nan;
        pt.body_difference = all_ok && nm > 1 ? worst_body : nan;
        shape[ia] = pt.shape_difference;
        runout[ia] = pt.runout_difference;
        body[ia] = pt.body_difference;
        // yield_surface auto's rule on the DP run as its pilot, against what the other surfaces did
        const RunResult& dp = out.runs[ia * nm].run;
        if (dp.completed() && !dp.dissipation.energy.empty()) {
            const rheology::SurfaceChoice ch =
                choose_from_run(dp, pt.case_, p.tol, "95% of the energy dissipated in the DP run");
            pt.auto_choice = rheology::short_name(ch.surface);
            pt.auto_lode_bound_deg = ch.theta_max * 180.0 / rheology::pi;
            if (std::isfinite(pt.shape_difference))
                pt.auto_agrees = (ch.surface == rheology::Surface::drucker_prager) == !(pt.shape_difference > p.tol);
        }
    }
    out.a_threshold = aspect_threshold(p.aspects, shape, p.tol);
    out.a_threshold_runout = aspect_threshold(p.aspects, runout, p.tol);
    out.a_threshold_body = aspect_threshold(p.aspects, body, p.tol);
    for (std::size_t im = 0; im < nm; ++im) {
        std::vector<double> xb, yb, xa, ya;
        for (std::size_t ia = 0; ia < na; ++ia) {
            const AspectRun& r = out.runs[ia * nm + im];
            if (!r.run.completed()) continue;
            const double r0 = out.points[ia].case_.geometry.r0;
            const double y = (r.run.runout - r0) / r0;
            if (r.a < lube_break) {
                xb.push_back(r.a);
                yb.push_back(y);
            } else if (r.a > lube_break) {
                xa.push_back(r.a);
                ya.push_back(y);
            }
        }
        out.slope_below.push_back(log_log_slope(xb, yb));
        out.slope_above.push_back(log_log_slope(xa, ya));
    }
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace granvisc::collapse
