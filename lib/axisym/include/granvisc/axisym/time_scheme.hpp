// granvisc axisym: the time discretisation of a step, as the weights of the last two states.
//
//   euler  backward Euler, first order: (u^{n+1} - u^n) / dt = f^{n+1}, the explicit terms
//          (advection, the velocity that moves the interface, the viscosity's strain rate) at t^n.
//   bdf2   the variable-step second-order backward difference formula (e.g. Hairer, Norsett &
//          Wanner, Solving ODEs I, section III.5), with omega = dt_n / dt_{n-1}:
//            (a0 u^{n+1} - a1 u^n + a2 u^{n-1}) / dt_n = f^{n+1},
//            a0 = (1 + 2 omega) / (1 + omega),  a1 = 1 + omega,  a2 = omega^2 / (1 + omega),
//          the explicit terms extrapolated linearly from t^{n-1} and t^n: to t^{n+1} (the momentum
//          advection), e0 f^n + e1 f^{n-1} with e0 = 1 + omega, e1 = -omega; and to t^{n+1/2}
//          (the velocity that moves the interface), m0 = 1 + omega / 2, m1 = -omega / 2. A linear
//          combination of discretely divergence-free velocities is divergence-free, so the VOF's
//          velocity keeps div u = 0. Zero-stable for omega < 1 + sqrt(2) (Grigorieff 1983).
// Both are L-stable, which the stiff viscous term needs (nu_max dt / h^2 ~ 10^3 in static sand:
// Crank-Nicolson would ring there). The first step (no t^{n-1} yet) is backward Euler; so is the
// second one when the initial velocity was prescribed (u^{n-1} must have come out of a projection:
// a velocity that is not divergence-free would put its divergence into the extrapolations).
#pragma once

#include <string>

#include "granvisc/rheology/names.hpp"

namespace granvisc::axisym {

enum class TimeScheme { euler, bdf2 };
/// Its names (rheology/names.hpp): bdf2, euler.
const rheology::NameTable<TimeScheme>& name_table(TimeScheme);

/// The weights of one step (see above).
struct TimeWeights {
    double a0 = 1, a1 = 1, a2 = 0;  ///< (a0 u^{n+1} - a1 u^n + a2 u^{n-1}) / dt
    double e0 = 1, e1 = 0;          ///< extrapolation to t^{n+1}: e0 f^n + e1 f^{n-1}
    double m0 = 1, m1 = 0;          ///< extrapolation to t^{n+1/2}: m0 f^n + m1 f^{n-1}
    bool second_order() const { return a2 != 0; }
};

/// The weights of a step of size dt after one of size dt_prev (dt_prev <= 0: none before it, so
/// backward Euler whatever the scheme).
inline TimeWeights time_weights(TimeScheme s, double dt, double dt_prev) {
    TimeWeights w;
    if (s == TimeScheme::euler || !(dt_prev > 0)) return w;
    const double om = dt / dt_prev;
    w.a0 = (1 + 2 * om) / (1 + om);
    w.a1 = 1 + om;
    w.a2 = om * om / (1 + om);
    w.e0 = 1 + om;
    w.e1 = -om;
    w.m0 = 1 + 0.5 * om;
    w.m1 = -0.5 * om;
    return w;
}

}  // namespace granvisc::axisym
