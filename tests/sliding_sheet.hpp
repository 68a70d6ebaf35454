// The sliding sheet (Coulomb's sliding block) as a collapse case, for the checks that run it
// through a CollapseCase: tests/foam/test_openfoam.cpp (in OpenFOAM) and
// tests/bench/bench_sliding_sheet.cpp (granvisc's module, for examples/accuracy_cost.py).
// A DP sand sheet 10 mm thick, r in [0.8, 0.95] m, in a 1 x 0.05 m domain (the ring preset with
// these lengths), 5 mm cells, Courant 0.5, dt <= 2e-4 s, to t = 0.06 s with outputs every 0.01 s.
// Set sliding radially at U0 on the no-slip base, it follows u = U0 - a t until it stops at
// 0.085 s, a = mu g (1 + 0.0028 + 0.0115): the base's friction of the sheet's weight and of the
// 40 mm of air above it, and the sheet's own plastic work as it stretches at u/r
// (tests/axisym/helpers.hpp, sliding_deceleration); u is measured sand-weighted in the middle, r in
// (0.85, 0.90) m.
#pragma once

#include "granvisc/collapse/case.hpp"

namespace granvisc::test {

constexpr double sheet_u0 = 0.5;                                  ///< U0 [m/s]
constexpr double sheet_middle_lo = 0.85, sheet_middle_hi = 0.90;  ///< where u is measured [m]

inline collapse::CollapseCase sliding_sheet_case() {
    collapse::CollapseCase c = collapse::preset("ring");
    c.sand.surface = rheology::Surface::drucker_prager;
    c.geometry.h0 = 0.01;
    c.geometry.r0 = 0.15;
    c.geometry.r_inner = 0.8;
    c.geometry.domain_r = 1.0;
    c.geometry.domain_z = 0.05;
    c.numerics.cell = 0.005;
    c.numerics.t_end = 0.06;
    c.numerics.max_courant = 0.5;
    c.numerics.max_dt = 2e-4;
    c.numerics.write_times = {0.01, 0.02, 0.03, 0.04, 0.05};
    return c;
}

}  // namespace granvisc::test
