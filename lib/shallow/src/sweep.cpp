// granvisc shallow: the epsilon sweep on worker threads and its analysis (see sweep.hpp).
#include "granvisc/shallow/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace granvisc::shallow {

void validate(const SweepParams& s) {
    // the lists by their flags and scene keys
    if (s.eps.empty())
        throw std::invalid_argument("--eps (geometry.eps): expected at least one aspect ratio eps = H/L");
    for (double e : s.eps) {
        solver1d::SpreadingParams sp;
        sp.eps = e;
        validate(sp);
    }
    if (std::find(s.models.begin(), s.models.end(), rheology::Surface::drucker_prager) == s.models.end())
        throw std::invalid_argument(
            "--models (effects.yield_surface): expected a list that includes dp (the reference)");
    for (auto m : s.models)
        if (m == rheology::Surface::von_mises)
            throw std::invalid_argument(
                "--models (effects.yield_surface) vm: not pressure dependent; expected dp, mc, mn");
    auto bad = [](const std::string& field, double v, const std::string& range) {
        std::ostringstream o;
        o << field << " = " << v << ": expected " << range;
        throw std::invalid_argument(o.str());
    };
    if (!(s.tol > 0 && s.tol < 1)) bad("tol", s.tol, "a relative difference in (0, 1)");
    if (!(s.fit_eps_max > 0 && std::isfinite(s.fit_eps_max))) bad("fit_eps_max", s.fit_eps_max, "> 0");
    if (!(s.threads >= 1 && s.threads <= 256)) bad("threads", s.threads, "an integer in [1, 256]");
}

namespace {

double fit_exponent(const std::vector<double>& e, const std::vector<double>& v) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0;
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (!(v[i] > 0) || !(e[i] > 0)) continue;
        const double x = std::log(e[i]), y = std::log(v[i]);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        ++n;
    }
    if (n < 2) return std::numeric_limits<double>::quiet_NaN();
    const double d = n * sxx - sx * sx;
    return d > 0 ? (n * sxy - sx * sy) / d : std::numeric_limits<double>::quiet_NaN();
}

/// The entry of largest magnitude of a / b - 1 over matching stations.
double extreme_rel_diff(const std::vector<solver1d::Station>& a, const std::vector<solver1d::Station>& b, bool basal) {
    double out = 0;
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t i = 0; i < n; ++i) {
        const double va = basal ? a[i].basal_shear_stress : a[i].mean_velocity;
        const double vb = basal ? b[i].basal_shear_stress : b[i].mean_velocity;
        if (!(std::fabs(vb) > 0)) continue;
        const double d = va / vb - 1.0;
        if (std::fabs(d) > std::fabs(out)) out = d;
    }
    return out;
}

/// The runs of `out` on `threads` workers; with `stop`, all of them on pool threads while the
/// calling thread asks `stop` after every step (see sweep.hpp).
void run_all(std::vector<SweepRun>& runs, const solver1d::LayerParams& prm, const solver1d::SpreadingParams& spread,
             const solver1d::MarchOptions& opt, int threads, const SweepStop& stop, SweepResult& out) {
    std::atomic<std::size_t> next{0}, done{0};
    std::atomic<long> steps{0};
    std::atomic<bool> stopping{false};
    std::atomic<int> working{0};
    std::mutex mu;
    std::condition_variable woke;
    const solver1d::StepHook step = [&] {
        if (stopping.load()) return true;
        steps.fetch_add(1);
        woke.notify_one();
        return false;
    };
    auto worker = [&]() {
        for (std::size_t i = next++; i < runs.size(); i = next++) {
            SweepRun& r = runs[i];
            if (stopping.load()) {
                r.stopped = true;
                continue;
            }
            solver1d::LayerParams p = prm;
            p.viscosity.surface = r.model;
            solver1d::SpreadingParams sp = spread;
            sp.eps = r.eps;
            try {
                r.result = solver1d::solve_quasi2d(p, sp, opt, stop ? step : solver1d::StepHook{});
                r.stopped = r.result.stopped;
            } catch (const std::exception& e) {
                r.error = e.what();
            }
            if (!r.stopped) done.fetch_add(1);
        }
        working.fetch_sub(1);
        woke.notify_one();
    };
    const int nt = std::min<int>(threads, static_cast<int>(runs.size()));
    working.store(nt);
    std::vector<std::thread> pool;
    for (int t = stop ? 0 : 1; t < nt; ++t) pool.emplace_back(worker);
    if (!stop) {
        worker();
    } else {
        long seen = -1;
        while (working.load() > 0) {
            {
                std::unique_lock<std::mutex> lock(mu);
                woke.wait_for(lock, std::chrono::milliseconds(50),
                              [&] { return steps.load() != seen || working.load() == 0; });
            }
            seen = steps.load();
            if (!stopping.load() && stop(SweepProgress{done.load(), runs.size(), seen})) {
                stopping.store(true);
                out.stopped = true;
                out.steps_at_stop = steps.load();
            }
        }
    }
    for (auto& t : pool) t.join();
    out.runs_done = done.load();
}

}  // namespace

SweepResult run_sweep(const solver1d::LayerParams& prm, const solver1d::SpreadingParams& spread,
                      const solver1d::MarchOptions& opt, const SweepParams& sweep, const SweepStop& stop) {
    validate(prm);
    validate(spread);
    validate(opt);
    validate(sweep);
    {
        solver1d::LayerParams probe = prm;
        if (!std::isfinite(bagnold_inertial_number(probe)))
            throw std::invalid_argument(
                "slope: the quasi-2D inlet is the Bagnold profile, which needs the mu_i friction "
                "law and mu_s < tan(slope) < mu_2");
        if (opt.formulation == solver1d::Formulation::transient) require_supercritical_inlet(probe);
    }
    const auto start = std::chrono::steady_clock::now();
    SweepResult out;
    std::vector<double> eps = sweep.eps;
    std::sort(eps.begin(), eps.end());
    eps.erase(std::unique(eps.begin(), eps.end()), eps.end());
    for (double e : eps)
        for (auto m : sweep.models) {
            SweepRun r;
            r.eps = e;
            r.model = m;
            out.runs.push_back(r);
        }
    run_all(out.runs, prm, spread, opt, sweep.threads, stop, out);
    if (out.stopped) {
        out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return out;
    }

    const std::size_t nm = sweep.models.size();
    const std::size_t idp = static_cast<std::size_t>(
        std::find(sweep.models.begin(), sweep.models.end(), rheology::Surface::drucker_prager) - sweep.models.begin());
    std::vector<double> fe, fv, ae, av;
    std::vector<double> diff(eps.size(), 0.0);
    std::vector<bool> diff_ok(eps.size(), true);
    for (std::size_t k = 0; k < eps.size(); ++k) {
        const SweepRun& dp = out.runs[k * nm + idp];
        for (std::size_t j = 0; j < nm; ++j) {
            SweepRun& r = out.runs[k * nm + j];
            if (!r.error.empty() || !dp.error.empty()) {
                r.flux_rel_diff_vs_dp = r.basal_shear_rel_diff_vs_dp = std::numeric_limits<double>::quiet_NaN();
                if (j != idp) diff_ok[k] = false;
                continue;
            }
            r.flux_rel_diff_vs_dp = extreme_rel_diff(r.result.stations, dp.result.stations, false);
            r.basal_shear_rel_diff_vs_dp = extreme_rel_diff(r.result.stations, dp.result.stations, true);
            diff[k] = std::fmax(diff[k],
                                std::fmax(std::fabs(r.flux_rel_diff_vs_dp), std::fabs(r.basal_shear_rel_diff_vs_dp)));
        }
        if (dp.error.empty()) {
            ae.push_back(eps[k]);
            av.push_back(dp.result.lode_max);
            if (eps[k] <= sweep.fit_eps_max) {
                fe.push_back(eps[k]);
                fv.push_back(dp.result.lode_max);
            }
        }
    }
    out.lode_exponent = fit_exponent(fe, fv);
    out.lode_exponent_all = fit_exponent(ae, av);
    out.eps_threshold = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = 0; k < eps.size(); ++k) {
        if (!diff_ok[k] || !(diff[k] > sweep.tol)) continue;
        if (k == 0 || !diff_ok[k - 1] || !(diff[k - 1] > 0)) {
            out.eps_threshold = eps[k];
        } else {  // log-linear interpolation of the difference between eps[k-1] and eps[k]
            const double t =
                (std::log(sweep.tol) - std::log(diff[k - 1])) / (std::log(diff[k]) - std::log(diff[k - 1]));
            out.eps_threshold = std::exp(std::log(eps[k - 1]) + t * (std::log(eps[k]) - std::log(eps[k - 1])));
        }
        break;
    }
    out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
}

}  // namespace granvisc::shallow
