// granvisc collapse: the analysis of the aspect sweep's deposits - the differences against DP,
// auto's rule on each DP run, the thresholds in a and Lube et al.'s slopes (see aspect_sweep.hpp).
#include <cmath>
#include <limits>
#include <numeric>

#include "aspect_sweep_parts.hpp"
#include "granvisc/axisym/diagnostics.hpp"
#include "granvisc/collapse/pilot.hpp"
#include "granvisc/rheology/constants.hpp"

namespace granvisc::collapse {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
/// Lube et al.'s change of regime.
constexpr double lube_break = 1.7;
}  // namespace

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

void analyse(AspectSweepResult& out, const AspectSweepParams& p) {
    const std::size_t na = p.aspects.size(), nm = p.models.size();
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
}

}  // namespace granvisc::collapse
