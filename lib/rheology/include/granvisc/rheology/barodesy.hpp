// granvisc rheology kernel: Barodesy's critical-state stress (not an aligned viscosity).
//
// Paper section 2.2, after Kolymbas (2012) and Medicus & Fellin (2017):
//   T = -3 p R / tr(R)                                             (eq. 17, sign corrected)
//   R = -exp( alpha / sqrt(2) * D / ||D|| )                        (eq. 18; ||D|| of eq. 8)
//   alpha = sqrt(2/3) ln( (k - 1 - sqrt((k - 1)(k - 9))) / (k - 1 + sqrt((k - 1)(k - 9))) )
//                                                                  (eq. 19, k = k_MN of eq. 34)
// The paper prints T = 3 p R / tr(R); with R negative definite that T has tr(T) = +3 p, i.e.
// tension, contradicting p = -tr(T)/3 (eq. 6). Kolymbas' barodesy uses compression-negative T
// with T proportional to R at critical state, so T = -3 p R / tr(R) is meant (tr T = -3 p).
// R is coaxial with D but not aligned (its deviator is not proportional to D), so Barodesy
// cannot be written as a scalar viscosity; granvisc uses it to measure how far alignment is
// from a realistic soil model (Fig. 2): the angle between T_dev and D in the deviatoric plane.
#ifndef GRANVISC_RHEOLOGY_BARODESY_HPP
#define GRANVISC_RHEOLOGY_BARODESY_HPP

#include <cmath>

#include "principal.hpp"
#include "tensor.hpp"

namespace granvisc {
namespace rheology {

/// alpha of eq. 19 for Matsuoka-Nakai's k (> 9). Negative.
inline double barodesy_alpha(double k_mn) {
    const double s = std::sqrt((k_mn - 1.0) * (k_mn - 9.0));
    return std::sqrt(2.0 / 3.0) * std::log((k_mn - 1.0 - s) / (k_mn - 1.0 + s));
}

/// Barodesy's critical-state stress for strain rate D (||D|| > 0) and pressure p (eqs. 17-18).
inline Sym3 barodesy_stress(const Sym3& d, double p, double k_mn) {
    const Sym3 dev = deviator(d);
    if (!(max_abs(dev) > 0.0)) return (-p) * Sym3::identity();
    const Sym3 unit = (1.0 / scaled_norm(dev)) * dev;  // D/||D||, ||.|| of eq. 8
    const double a = barodesy_alpha(k_mn) / std::sqrt(2.0);
    const Principal pr = principal(unit);
    const Sym3 r = spectral_map(pr, [a](double lam) { return -std::exp(a * lam); });
    return (-3.0 * p / trace(r)) * r;
}

/// The angle [rad] between the deviators of two tensors (0 when aligned), in [0, pi].
inline double deviatoric_angle(const Sym3& a, const Sym3& b) {
    const Sym3 da = deviator(a), db = deviator(b);
    const double na = scaled_norm(da), nb = scaled_norm(db);
    if (!(na > 0.0) || !(nb > 0.0)) return 0.0;
    const double c = double_dot((1.0 / na) * da, (1.0 / nb) * db) / 2.0;  // both of norm 1 (eq. 8)
    return std::acos(std::fmax(-1.0, std::fmin(1.0, c)));
}

}  // namespace rheology
}  // namespace granvisc

#endif
