// granvisc rheology kernel: the stress of an aligned viscosity and the yield functions.
//
//   T = 2 eta dev(D) - p I                      (eqs. 3, 16; stress positive in tension)
// Yield functions f(T), written so that f = 0 on the surface, and their relative residuals:
//   von Mises      (eq. 22):  ||T_dev|| - tau_y                         / tau_y
//   Drucker-Prager (eq. 23):  ||T_dev|| - mu p                          / (mu p)
//   Mohr-Coulomb   (eq. 26):  (T1 - T3) + mu (T1 + T3)                  / (2 mu p)
//                  with T1 >= T2 >= T3 the principal stresses (T1 + T3 < 0 in compression),
//                  i.e. (sigma_1 - sigma_3)/(sigma_1 + sigma_3) = sin(phi) in compression-positive
//                  principal stresses sigma = -T.
//   Matsuoka-Nakai (eq. 29):  I1(T) I2(T) / I3(T) - k                   / k
// Principal stresses come from Jacobi (principal.hpp), independent of the Lode-angle path that
// produced eta, so the residual is a genuine check of the viscosity.
#ifndef GRANVISC_RHEOLOGY_STRESS_HPP
#define GRANVISC_RHEOLOGY_STRESS_HPP

#include <cmath>

#include "principal.hpp"
#include "tensor.hpp"
#include "viscosity.hpp"
#include "yield_surface.hpp"

namespace granvisc {
namespace rheology {

/// T = 2 eta dev(D) - p I. A material at rest (eta = +inf, D = 0) has the hydrostatic T = -p I.
inline Sym3 aligned_stress(double eta, const Sym3& d, double p) {
    const Sym3 dev = deviator(d);
    if (std::isinf(eta) || max_abs(dev) == 0.0) return (-p) * Sym3::identity();
    return (2.0 * eta) * dev - p * Sym3::identity();
}

/// The relative yield residual of T for the surface with friction coefficient mu (von Mises:
/// yield stress tau_y). Zero (to round-off) for every stress granvisc returns.
inline double yield_residual(Surface s, const Sym3& t, double mu, double tau_y,
                             MnCalibration c = MnCalibration::isochoric) {
    const double p = -trace(t) / 3.0;
    switch (s) {
        case Surface::von_mises: return (scaled_norm(deviator(t)) - tau_y) / tau_y;
        case Surface::drucker_prager: return (scaled_norm(deviator(t)) - mu * p) / (mu * p);
        case Surface::mohr_coulomb: {
            const double m = lode_surface_mu(mu);
            const double sc = std::fmax(std::fabs(p), max_abs(t));
            const Principal pr = principal((1.0 / sc) * t);
            const double t1 = pr.value[0] * sc, t3 = pr.value[2] * sc;
            return ((t1 - t3) + m * (t1 + t3)) / (2.0 * m * p);
        }
        case Surface::matsuoka_nakai: {
            const double m = lode_surface_mu(mu);
            const double k = matsuoka_nakai_k(m, c);
            const Sym3 ts = (1.0 / p) * t;  // scale: I1 I2 / I3 is homogeneous of degree 0
            return (trace(ts) * invariant2(ts) / invariant3(ts) - k) / k;
        }
    }
    return 0.0;
}

/// Convenience: the residual of the stress that yield_viscosity produced.
inline double yield_residual(const ViscosityParams& prm, const YieldViscosity& yv, const Sym3& d) {
    const Sym3 t = aligned_stress(yv.eta, d, yv.pressure);
    return yield_residual(prm.surface, t, yv.mu, prm.tau_y, prm.mn_calibration);
}

}  // namespace rheology
}  // namespace granvisc

#endif
