// granvisc rheology kernel: yield surfaces as Lode-angle factors of a friction law.
//
// With alignment T_dev = 2 eta D (eq. 16) and T = T_dev - p I, every pressure-dependent
// surface of the paper fixes the deviatoric radius
//     y = ||T_dev|| / p = mu * g(theta, mu),        eta = p y / (2 ||D||),
// where mu is the friction coefficient (sin(phi), or mu(I)) and g the Lode-angle factor:
//   Drucker-Prager (eqs. 23-24):  g = 1
//   Mohr-Coulomb   (eqs. 26-28):  g = sqrt(3) / (sqrt(3) cos(theta) + mu sin(theta))
//   Matsuoka-Nakai (eqs. 29-34):  y solves  k j y^3 + (k - 3) y^2 - (k - 9) = 0,
//       j = I3(D) / ||D||^3 = (2 / (3 sqrt 3)) sin(3 theta), obtained by inserting
//       T_i = -p + 2 eta d_i into I1(T) I2(T) / I3(T) = k (eq. 29); with z = 1/y this is the
//       depressed cubic (k - 9) z^3 - (k - 3) z - k j = 0. With k = (9 - c mu^2) / (1 - mu^2)
//       (c = 3 or 1, below) and zeta = mu z = mu / y, times (1 - mu^2) / mu^2:
//           a zeta^3 - b zeta - q = 0,   a = 9 - c,  b = 6 + (3 - c) mu^2,  q = (9 - c mu^2) mu j,
//       coefficients without a division (so that a friction coefficient that changes from cell
//       to cell costs none), convex for zeta > 0, with the theta = 0 root zeta0 = sqrt(b / a)
//       (1 for eq. 34: MN = DP there), solved by Halley's method from zeta0; y = mu / zeta.
//       (The paper's closed form, eqs. 30-33, prints the theta = 0 branch as
//       (9 - k)/sqrt(3 - k), which is imaginary; sqrt((9 - k)/(3 - k)) = sin(phi) is meant.
//       Table 1 and the yield condition are what granvisc is tested against.)
//       k from eq. 34 (isochoric calibration: MN = DP = MC at theta = 0):
//           k = (9 - 3 mu^2) / (1 - mu^2),
//       or the meridian calibration (MN = MC at theta = +-30 deg):
//           k = (9 - mu^2) / (1 - mu^2).
//   von Mises (eq. 22): ||T_dev|| = tau_y, pressure independent: eta = tau_y / (2 ||D||).
// Sign convention: theta < 0 in compression (paper's), where MC and MN exceed DP.
// MC and MN require mu < 1 (mu = sin(phi)); mu is limited to mu_limit (constants.hpp) for them.
#ifndef GRANVISC_RHEOLOGY_YIELD_SURFACE_HPP
#define GRANVISC_RHEOLOGY_YIELD_SURFACE_HPP

#include <cmath>

#include "constants.hpp"
#include "lode.hpp"

namespace granvisc {
namespace rheology {

enum class Surface { von_mises, drucker_prager, mohr_coulomb, matsuoka_nakai };

// The names of the surfaces (short_name, long_name) and whether each needs the Lode angle are
// registered in registry.hpp.

/// Does the surface depend on the Lode angle (so a caller must compute it)?
constexpr bool depends_on_lode_angle(Surface s) { return s == Surface::mohr_coulomb || s == Surface::matsuoka_nakai; }

enum class MnCalibration {
    isochoric,  ///< eq. 34: MN = DP = MC at theta = 0 (the paper's choice, the default)
    meridian    ///< MN = MC at theta = +-30 deg (common in soil mechanics)
};

/// c in k_MN = (9 - c mu^2) / (1 - mu^2): 3 for eq. 34, 1 for the meridian calibration.
inline double matsuoka_nakai_c(MnCalibration c) { return c == MnCalibration::isochoric ? 3.0 : 1.0; }

/// k_MN of eq. 29 for friction coefficient mu (= sin(phi)) and the chosen calibration.
inline double matsuoka_nakai_k(double mu, MnCalibration c) {
    const double m2 = mu * mu;
    return (9.0 - matsuoka_nakai_c(c) * m2) / (1.0 - m2);
}

/// The Matsuoka-Nakai cubic in zeta = mu / y for one friction coefficient (see the file header),
/// so that a hot loop with constant friction computes it once.
struct MatsuokaNakaiCubic {
    double a = 0, b = 0, k = 0, mu = 0, z0 = 0;  ///< a = 9 - c, b = 6 + (3 - c) mu^2, q = k j, z0 = sqrt(b/a)
    MatsuokaNakaiCubic() = default;
    MatsuokaNakaiCubic(double mu_in, MnCalibration cal)
        : a(9.0 - matsuoka_nakai_c(cal)),
          b(6.0 + (3.0 - matsuoka_nakai_c(cal)) * (mu_in * mu_in)),
          k((9.0 - matsuoka_nakai_c(cal) * (mu_in * mu_in)) * mu_in),
          mu(mu_in),
          z0(std::sqrt(b / a)) {}
};

/// One Halley step on the MN cubic g(z) = a z^3 - b z - q (q = k j) at z = zeta: the step is
/// dz = num / den, num = 2 g g', den = 2 g'^2 - g g''. Returned as the fraction so that a caller
/// that wants 1 / (z - dz) = den / (z den - num) spends one division.
struct HalleyStep {
    double num, den;
};
inline HalleyStep mn_halley_step(const MatsuokaNakaiCubic& m, double q, double z) {
    const double z2 = z * z;
    const double g = m.a * z2 * z - m.b * z - q, g1 = 3.0 * m.a * z2 - m.b, g2 = 6.0 * m.a * z;
    return {2.0 * g * g1, 2.0 * g1 * g1 - g * g2};
}

/// z after a fixed number of Halley steps from z (the batch loop's form: no data-dependent exit).
inline double mn_halley(const MatsuokaNakaiCubic& m, double q, double z, int steps) {
    for (int it = 0; it < steps; ++it) {
        const HalleyStep h = mn_halley_step(m, q, z);
        z -= h.num / h.den;
    }
    return z;
}

/// zeta = mu / y of Matsuoka-Nakai for j = I3(D)/||D||^3: the root of the convex cubic (see the
/// file header) by Halley's method from the theta = 0 root.
inline double matsuoka_nakai_zeta(const MatsuokaNakaiCubic& m, double j) {
    const double q = m.k * j;
    double z = m.z0;
    // Cubic convergence: 2-4 steps. Stop once a step is below 1e-6 z: the error left after it
    // is of order (1e-6)^3, far below round-off.
    for (int it = 0; it < 60; ++it) {
        const HalleyStep h = mn_halley_step(m, q, z);
        const double dz = h.num / h.den;
        z -= dz;
        if (std::fabs(dz) <= 1e-6 * z) break;
    }
    return z;
}

/// y = ||T_dev||/p of Matsuoka-Nakai for j = I3(D)/||D||^3: mu / zeta.
inline double matsuoka_nakai_radius(const MatsuokaNakaiCubic& m, double j) { return m.mu / matsuoka_nakai_zeta(m, j); }

/// The same for a given mu (0 < mu <= mu_limit) and calibration.
inline double matsuoka_nakai_radius(double mu, double j, MnCalibration c) {
    return matsuoka_nakai_radius(MatsuokaNakaiCubic(mu, c), j);
}

/// y = ||T_dev||/p of Mohr-Coulomb (eq. 28 times 2||D||/p) for mu = mu_num / mu_den,
/// cos(theta) = c_num / c_den and sin(theta) = s_num / s_den, multiplied out so that the whole
/// needs one division:
///     y = sqrt3 mu / (sqrt3 cos + mu sin) = sqrt3 mu_num c_den s_den / (sqrt3 c_num s_den mu_den + mu_num s_num
///     c_den).
inline double mohr_coulomb_radius(double mu_num, double mu_den, double s_num, double s_den, double c_num,
                                  double c_den) {
    return sqrt3 * mu_num * c_den * s_den / (sqrt3 * c_num * s_den * mu_den + mu_num * s_num * c_den);
}

/// The same for mu itself (mu_den = 1).
inline double mohr_coulomb_radius(double mu, double s_num, double s_den, double c_num, double c_den) {
    return mohr_coulomb_radius(mu, 1.0, s_num, s_den, c_num, c_den);
}

/// y = ||T_dev||/p of Mohr-Coulomb at Lode angle theta (eq. 28 times 2||D||/p).
inline double mohr_coulomb_radius(double mu, double sin_theta, double cos_theta) {
    return mohr_coulomb_radius(mu, sin_theta, 1.0, cos_theta, 1.0);
}

/// y = ||T_dev|| / p for a pressure-dependent surface, given mu and the deviatoric invariants
/// (theta itself is not needed: MC uses cos/sin(theta) from cos/sin(3 theta), MN only j).
/// `mn` may carry the precomputed cubic for this mu; pass nullptr to compute it here.
/// For von Mises the radius is tau_y / p (see viscosity.hpp).
inline double deviatoric_radius(Surface s, double mu, const DeviatoricInvariants& inv,
                                MnCalibration c = MnCalibration::isochoric, const MatsuokaNakaiCubic* mn = nullptr) {
    switch (s) {
        case Surface::drucker_prager: return mu;
        case Surface::mohr_coulomb: {
            if (!(mu > 0.0)) return 0.0;
            double ct, st;
            lode_cos_sin(inv, ct, st);
            return mohr_coulomb_radius(lode_surface_mu(mu), st, ct);
        }
        case Surface::matsuoka_nakai: {
            if (!(mu > 0.0)) return 0.0;
            if (mn) return matsuoka_nakai_radius(*mn, inv.j);
            return matsuoka_nakai_radius(lode_surface_mu(mu), inv.j, c);
        }
        case Surface::von_mises: return mu;
    }
    return mu;
}

}  // namespace rheology
}  // namespace granvisc

#endif
