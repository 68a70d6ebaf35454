// granvisc axisym tests: small set-ups shared by the test files.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "granvisc/axisym/diagnostics.hpp"
#include "granvisc/axisym/solver.hpp"

namespace granvisc::axisym::test {

/// Sand (DP, rho 1430, nu in [1e-5, 1]) and air of the paper.
inline Materials paper_materials() {
    Materials m;
    m.sand.surface = rheology::Surface::drucker_prager;
    m.sand.rho = 1430.0;
    m.sand.nu_min = 1e-5;
    m.sand.nu_max = 1.0;
    return m;
}

/// Largest |u| and |w| over all faces.
inline double max_speed(const Simulation& s) {
    double m = 0;
    for (double v : s.u()) m = std::max(m, std::fabs(v));
    for (double v : s.w()) m = std::max(m, std::fabs(v));
    return m;
}

/// The sand-weighted radial velocity of the cells with centres in (r_lo, r_hi) (weights alpha r,
/// u at the cell centre from its two faces); 0 where there is no sand there, with `sand` = 0.
inline double sand_radial_velocity(const Grid& g, const Simulation& s, double r_lo, double r_hi, double& sand) {
    double su = 0, sa = 0;
    for (int j = 0; j < g.nz; ++j)
        for (int i = 0; i < g.nr; ++i)
            if (g.r_centre(i) > r_lo && g.r_centre(i) < r_hi) {
                const double a = s.alpha()[g.c(i, j)] * g.r_centre(i);
                su += a * 0.5 * (s.u()[g.u(i, j)] + s.u()[g.u(i + 1, j)]);
                sa += a;
            }
    sand = sa;
    return sa > 0 ? su / sa : 0.0;
}

/// Coulomb's sliding block as the model sees it, with the sheet's own plastic work: a sand sheet
/// of thickness h (density rho_s) under a column `air_above` of air (density rho_a) up to the
/// open top, where p = 0, presses the base with rho_s g h + rho_a g air_above (q = rho_a air_above /
/// (rho_s h) of the sheet's weight), and the base's friction mu p takes mu g (1 + q) of its speed
/// per second. Sliding outward at radius r, the sheet also stretches in the hoop direction at u/r
/// and thins at the same rate, D = diag(0, u/r, -u/r), ||D|| = u/r (eq. 8): it yields, and its
/// plastic work per area, int 2 mu p ||D|| dz = 2 mu (u/r) (rho_s g h^2 / 2 + rho_a g air_above h),
/// takes a further mu g (h/r) (1 + 2 q). So u = U0 - a t with
///   a = mu g ((1 + q) + (h / r) (1 + 2 q)) [m/s^2]
/// (1.1% more than the block alone for a 10 mm sheet at r = 0.875 m).
inline double sliding_deceleration(double mu, double gravity, double rho_s, double h, double rho_a, double air_above,
                                   double r) {
    const double q = rho_a * air_above / (rho_s * h);
    return mu * gravity * ((1 + q) + h / r * (1 + 2 * q));
}

/// A Newtonian fluid of kinematic viscosity nu in the sand phase: the kernel's von Mises surface
/// with a negligible yield stress (1e-9 Pa), so the lower cap nu_min = nu decides everywhere.
inline Materials viscous_fluid(double nu, double rho) {
    Materials m;
    m.sand.surface = rheology::Surface::von_mises;
    m.sand.tau_y = 1e-9;
    m.sand.rho = rho;
    m.sand.nu_min = nu;
    m.sand.nu_max = nu * (1 + 1e-9);
    return m;
}

/// r_N from the moment of h(r): int h r^3 dr / int h r dr = 3/7 r_N^2 for Huppert's similarity
/// profile h ~ (1 - (r/r_N)^2)^(1/3).
inline double moment_radius(const Grid& g, const std::vector<double>& h) {
    double m0 = 0, m2 = 0;
    for (int i = 0; i < g.nr; ++i) {
        const double r = g.r_centre(i);
        m0 += h[i] * r;
        m2 += h[i] * r * r * r;
    }
    return std::sqrt(7.0 / 3.0 * m2 / m0);
}

/// Huppert's viscous gravity current (1982): r_N at the `times`, against r_N = xi_N (g V^3 t /
/// (3 nu))^(1/8), and the spreading rate d(r_N^8)/dt between the last two times over Huppert's.
struct HuppertSpread {
    std::vector<double> times, r_n, r_huppert;
    double rate = 0;          ///< (r_N^8(t_last) - r_N^8(t_prev)) / (k (t_last - t_prev)), k = r_N^8 / t
    double volume_error = 0;  ///< |V(t_last) / V(0) - 1|
    long steps = 0;
    bool finite = true;
};

/// A cylinder of fluid (radius and height 20 mm, nu = 0.01 m^2/s, rho 1000 kg/m^3) released on
/// the no-slip base of a 60 x 24 mm domain of square cells of side `cell`, to t = 2, 4, 8 s.
inline HuppertSpread huppert_spread(double cell, std::vector<double> times = {2.0, 4.0, 8.0}) {
    const double nu = 0.01, r0 = 0.02, h0 = 0.02;
    const double xi_n8 = 1024.0 / (81.0 * M_PI * M_PI * M_PI);  // xi_N^8 of Huppert's solution
    Grid g{static_cast<int>(std::lround(0.06 / cell)), static_cast<int>(std::lround(0.024 / cell)), cell,
           BaseBoundary::wall};
    std::vector<double> alpha(g.cells(), 0.0);
    for (int j = 0; j < g.nz; ++j)
        for (int i = 0; i < g.nr; ++i) alpha[g.c(i, j)] = g.r_centre(i) < r0 && g.z_centre(j) < h0 ? 1.0 : 0.0;
    SolverOptions o;
    o.max_courant = 0.5;
    o.max_dt = 0.05;
    Simulation s(g, viscous_fluid(nu, 1000.0), o, alpha);
    s.initialise();
    const double volume = s.sand_volume();
    const double k = xi_n8 * 9.81 * volume * volume * volume / (3 * nu);  // r_N^8 = k t
    HuppertSpread out;
    out.times = times;
    double dt = 1e-4;
    for (double t_out : times) {
        while (s.time() < t_out - 1e-12) {
            dt = std::min(s.stable_dt(dt), t_out - s.time());
            if (!s.step(dt).finite) {
                out.finite = false;
                return out;
            }
        }
        out.r_n.push_back(moment_radius(g, deposit_profile(g, s.alpha())));
        out.r_huppert.push_back(std::pow(k * s.time(), 0.125));
    }
    const std::size_t n = times.size();
    if (n >= 2)
        out.rate = (std::pow(out.r_n[n - 1], 8) - std::pow(out.r_n[n - 2], 8)) / (k * (times[n - 1] - times[n - 2]));
    out.volume_error = std::fabs(s.sand_volume() / volume - 1);
    out.steps = s.steps();
    return out;
}

}  // namespace granvisc::axisym::test
