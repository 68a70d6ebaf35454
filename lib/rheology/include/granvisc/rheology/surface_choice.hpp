// granvisc rheology kernel: auto's rule, the simplest yield surface accurate enough.
//
// Drucker-Prager, Mohr-Coulomb and Matsuoka-Nakai coincide at theta = 0 (isochoric shear) and
// differ most at theta = +-30 deg (Table 1: up to 44 % for MC in triaxial compression). Given a
// bound theta_max on the Lode angle that matters for a study (from the element's own tensor, a
// shallow flow's pilot run, or a collapse's pilot run), the largest relative difference of the
// deviatoric stress ||T_dev|| of MC and MN against DP over |theta| <= theta_max is
//     e_s = max_{|theta| <= theta_max} |y_s(theta) / y_DP - 1|,   s in {MC, MN},
// (both are monotone in theta, so the maximum sits at an end of the interval). auto chooses
// DP when both e_MC and e_MN are below the tolerance (DP does not need the Lode angle at all,
// so it is also the cheapest), and Matsuoka-Nakai otherwise (smooth, calibrated to DP at
// theta = 0, and the closest of the three to Barodesy's critical states, paper Fig. 2).
//
// Where the bound comes from a flow (a pilot run), it is the Lode angle below which 95% of the
// dissipated power lies (choose_surface_by_dissipation): the Lode angle that matters for a flow
// is where its work is done. Every command's `auto` (element, shallow, collapse and the collapse's
// aspect sweep) calls one of the two functions at the end of this file.
#ifndef GRANVISC_RHEOLOGY_SURFACE_CHOICE_HPP
#define GRANVISC_RHEOLOGY_SURFACE_CHOICE_HPP

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "constants.hpp"
#include "lode.hpp"
#include "registry.hpp"
#include "yield_surface.hpp"

namespace granvisc {
namespace rheology {

struct SurfaceChoice {
    Surface surface = Surface::drucker_prager;
    double theta_max = 0;        ///< the Lode-angle bound used [rad]
    double stress_error_mc = 0;  ///< e_MC: what DP would miss against MC, relative
    double stress_error_mn = 0;  ///< e_MN
    double tolerance = 0.01;
    std::string reason;  ///< one sentence for the summary
};

/// e_s for surface s and friction coefficient mu over |theta| <= theta_max [rad].
inline double stress_difference_vs_dp(Surface s, double mu, double theta_max,
                                      MnCalibration c = MnCalibration::isochoric) {
    double worst = 0;
    for (double t : {-theta_max, theta_max}) {
        const DeviatoricInvariants inv = deviatoric_invariants(unit_strain_rate(t));
        worst = std::fmax(worst, std::fabs(deviatoric_radius(s, mu, inv, c) / mu - 1.0));
    }
    return worst;
}

/// The |theta| [rad] below which the fraction q of the dissipated power lies, from a histogram
/// over theta (bin edges [rad], power per bin; signed bins are folded onto |theta|, uniform
/// within a bin). The Lode angle that matters for a flow is where its work is done: a large
/// theta in a thin, barely shearing layer (a free surface, a static zone) changes nothing.
inline double dissipation_quantile(const std::vector<double>& edges, const std::vector<double>& power, double q) {
    double total = 0;
    for (double w : power) total += w;
    if (!(total > 0) || edges.size() != power.size() + 1) return 0.0;
    // fold onto |theta|: accumulate by increasing distance from 0
    std::vector<std::pair<double, double>> segs;  // (|theta| low, high), power
    std::vector<double> w;
    for (std::size_t b = 0; b < power.size(); ++b) {
        const double a = edges[b], c = edges[b + 1];
        const double lo = (a < 0 && c > 0) ? 0.0 : std::fmin(std::fabs(a), std::fabs(c));
        const double hi = std::fmax(std::fabs(a), std::fabs(c));
        segs.push_back({lo, hi});
        w.push_back(power[b]);
    }
    // bisection on the |theta| level: power below level L is monotone in L
    auto below = [&](double level) {
        double acc = 0;
        for (std::size_t b = 0; b < segs.size(); ++b) {
            const double lo = segs[b].first, hi = segs[b].second;
            if (level >= hi) acc += w[b];
            else if (level > lo) acc += w[b] * (level - lo) / (hi - lo);
        }
        return acc / total;
    };
    double lo = 0, hi = pi / 6;
    for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (below(mid) < q ? lo : hi) = mid;
    }
    return hi;
}

/// The choice for a Lode-angle bound theta_max [rad]; `source` says where the bound came from.
inline SurfaceChoice choose_surface(double theta_max, double mu, double tolerance, const std::string& source,
                                    MnCalibration c = MnCalibration::isochoric) {
    SurfaceChoice ch;
    ch.theta_max = std::fmin(std::fabs(theta_max), pi / 6);
    ch.tolerance = tolerance;
    ch.stress_error_mc = stress_difference_vs_dp(Surface::mohr_coulomb, mu, ch.theta_max, c);
    ch.stress_error_mn = stress_difference_vs_dp(Surface::matsuoka_nakai, mu, ch.theta_max, c);
    const double deg = ch.theta_max * 180 / pi;
    char buf[400];
    if (ch.stress_error_mc < tolerance && ch.stress_error_mn < tolerance) {
        ch.surface = Surface::drucker_prager;
        std::snprintf(buf, sizeof buf,
                      "|theta| <= %.3g deg (%s): MC and MN differ from DP by at most %.2g%% and %.2g%% in ||T_dev||, "
                      "below the tolerance %.3g%%, so DP (no Lode angle needed) is accurate enough",
                      deg, source.c_str(), 100 * ch.stress_error_mc, 100 * ch.stress_error_mn, 100 * tolerance);
    } else {
        ch.surface = Surface::matsuoka_nakai;
        std::snprintf(
            buf, sizeof buf,
            "|theta| reaches %.3g deg (%s): DP would miss MC by up to %.2g%% and MN by up to %.2g%% in ||T_dev||, "
            "above the tolerance %.3g%%, so the deformation type matters: Matsuoka-Nakai (smooth, equal to DP in "
            "shear)",
            deg, source.c_str(), 100 * ch.stress_error_mc, 100 * ch.stress_error_mn, 100 * tolerance);
    }
    ch.reason = buf;
    return ch;
}

/// The fraction of the dissipated power whose Lode angle bounds auto's choice in a flow.
constexpr double dissipation_share = 0.95;

/// The choice for a flow whose dissipated power over the Lode angle is the histogram (edges
/// [rad], power per bin): choose_surface at its dissipation_share quantile.
inline SurfaceChoice choose_surface_by_dissipation(const std::vector<double>& edges, const std::vector<double>& power,
                                                   double mu, double tolerance, const std::string& source,
                                                   MnCalibration c = MnCalibration::isochoric) {
    return choose_surface(dissipation_quantile(edges, power, dissipation_share), mu, tolerance, source, c);
}

}  // namespace rheology
}  // namespace granvisc

#endif
