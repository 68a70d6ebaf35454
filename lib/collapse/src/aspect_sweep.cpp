// granvisc collapse: the aspect-ratio sweep - its cases and its runs (see aspect_sweep.hpp; the
// runs on worker threads: aspect_pool.cpp; the analysis of the deposits: aspect_analysis.cpp).
#include "granvisc/rheology/constants.hpp"
#include "granvisc/collapse/aspect_sweep.hpp"

#include "aspect_sweep_parts.hpp"
#include "granvisc/collapse/restart.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>
#include <stdexcept>

namespace granvisc::collapse {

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
    for (double f : p.contour_levels)  // named by its flag: the caller's own prefix (--sweep-aspect) is another flag's
        if (!(f > 0 && f < 1))
            throw std::invalid_argument("--contour-levels " + rheology::detail::num(f) +
                                        ": expected each in (0, 1) with --sweep-aspect (a fraction of Lube et al.'s "
                                        "h_inf)");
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

bool AspectSweepResult::completed() const {
    return std::all_of(runs.begin(), runs.end(), [](const AspectRun& r) { return r.run.completed(); });
}

AspectSweepResult run_aspect_sweep(const CollapseCase& base, const AspectSweepParams& p, const RunSettings& settings,
                                   const std::function<bool()>& stop, const std::filesystem::path& restart) {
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
    // the runs' restart states, read before any run (a damaged one is refused)
    auto run_dir = [&](std::size_t k) { return restart.empty() ? restart : restart / ("run-" + std::to_string(k)); };
    std::vector<std::optional<StudyState>> states(na * nm);
    for (std::size_t k = 0; k < states.size() && !restart.empty(); ++k)
        if (std::filesystem::exists(run_dir(k) / "state.json")) states[k] = read_state(run_dir(k), run_dir(k).string());
    RunCallbacks cb;
    cb.stop = stop;
    const int workers = run_on_workers(order.size(), p.workers, p.threads_per_run, [&](std::size_t i) {
        const std::size_t k = order[i];
        AspectRun& r = out.runs[k];
        r.a = p.aspects[k / nm];
        const std::filesystem::path dir = run_dir(k);
        const std::optional<StudyState>& before = states[k];
        if (before && !before->finished.empty()) {  // finished before: not run again
            r.run = before->finished.front();
            return;
        }
        RunCallbacks run_cb = cb;
        if (!dir.empty())
            run_cb.checkpoint = [&dir](const RunState& st) {
                StudyState s;
                s.current = st;
                write_state(dir, s);
            };
        try {
            r.run = run_collapse(out.points[k / nm].case_, p.models[k % nm], rs, run_cb,
                                 before && before->current ? &*before->current : nullptr);
            if (!dir.empty() && (r.run.completed() || r.run.status == RunStatus::blow_up)) {
                StudyState s;  // finished: a resumed sweep takes it as it is
                s.finished = {r.run};
                write_state(dir, s);
            }
        } catch (const std::exception& e) {
            r.run.model = rheology::short_name(p.models[k % nm]);
            r.run.status = RunStatus::error;
            r.run.status_message = std::string("error: ") + e.what();
        }
    });
    out.workers = workers;
    out.threads_per_run = p.threads_per_run;

    analyse(out, p);
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace granvisc::collapse
