// granvisc rheology kernel: the associated flow rule (eq. 20) of the yield surfaces.
//
//   D = lambda df/dT                                                       (eq. 20)
// The normals, with p = -I1(T)/3 and the invariants of eqs. 5, 7, 11:
//   Drucker-Prager f = mu p - ||T_dev||:  df/dT = -mu/3 I - T_dev / (2 ||T_dev||)
//   Matsuoka-Nakai f = I1 I2 / I3 - k:    df/dT = (I2/I3) I + (I1/I3)(I1 I - T)
//                                                - (I1 I2 / I3^2) (T^2 - I1 T + I2 I)
//   (dI1/dT = I, dI2/dT = I1 I - T, dI3/dT = I3 T^-1 = T^2 - I1 T + I2 I by Cayley-Hamilton.)
// Associated flow is volumetric (tr D != 0), which contradicts incompressibility (eq. 2): the
// paper's reason to use a von Mises potential (alignment) instead. granvisc reports the angle
// between dev(df/dT) and T_dev (Fig. 2: how far alignment is from associated flow); the sign
// of lambda is chosen so that the flow dissipates (T : D >= 0 is not required for the angle).
#ifndef GRANVISC_RHEOLOGY_FLOW_RULE_HPP
#define GRANVISC_RHEOLOGY_FLOW_RULE_HPP

#include <cmath>

#include "tensor.hpp"
#include "yield_surface.hpp"

namespace granvisc {
namespace rheology {

/// df/dT of Matsuoka-Nakai (f = I1 I2 / I3 - k), at stress T.
inline Sym3 matsuoka_nakai_normal(const Sym3& t_in) {
    const double sc = 1.0 / std::fmax(max_abs(t_in), 1e-300);
    const Sym3 t = sc * t_in;  // the normal's direction is scale invariant
    const double i1 = trace(t), i2 = invariant2(t), i3 = invariant3(t);
    const Sym3 id = Sym3::identity();
    const Sym3 d_i2 = i1 * id - t;
    const Sym3 d_i3 = square(t) - i1 * t + i2 * id;
    return (i2 / i3) * id + (i1 / i3) * d_i2 - (i1 * i2 / (i3 * i3)) * d_i3;
}

/// df/dT of Drucker-Prager (f = mu p - ||T_dev||), at stress T with T_dev != 0.
inline Sym3 drucker_prager_normal(const Sym3& t, double mu) {
    const Sym3 dev = deviator(t);
    return (-mu / 3.0) * Sym3::identity() - (0.5 / scaled_norm(dev)) * dev;
}

}  // namespace rheology
}  // namespace granvisc

#endif
