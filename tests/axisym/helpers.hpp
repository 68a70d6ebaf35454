// granvisc axisym tests: small set-ups shared by the test files.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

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

}  // namespace granvisc::axisym::test
