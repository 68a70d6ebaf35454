// granvisc axisym tests: small set-ups shared by the test files.
#pragma once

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

}  // namespace granvisc::axisym::test
