// granvisc rheology kernel: friction laws mu, the scalar that every yield surface scales.
//
// The paper's viscosities (eqs. 24, 28, 30) all contain mu = sin(phi); section 2.3 and the
// conclusion note that mu can be replaced by mu(I). granvisc offers three laws:
//   constant:          mu = sin(phi)                                      (paper, eq. 23)
//   mu_i:              mu(I) = mu_s + (mu_2 - mu_s) I / (I_0 + I)          (Jop et al. 2006)
//   mu_i_regularised:  Barker & Gray (2017, J. Fluid Mech. 828:5-32, eqs. 3.9, 6.3, 6.4):
//       I >= I_1^N:  mu = (mu_s I_0 + mu_d I + mu_inf I^2) / (I_0 + I)
//       I <  I_1^N:  mu = sqrt(alpha / ln(A_minus / I)),
//                    A_minus = I_1^N exp(alpha / mu(I_1^N)^2)   (continuity at I_1^N)
// with the inertial number
//   I = |gamma_dot| d / sqrt(p / rho_s),  |gamma_dot| = 2 ||D||  (||D|| of eq. 8),
// so that simple shear du/dz gives |gamma_dot| = |du/dz|.
// Limits: I = 0 (||D|| = 0) gives mu_s (mu(I)) or 0 (regularised: mu -> 0 as I -> 0, the
// regularisation's defining property); p = 0 with ||D|| > 0 gives I = inf and mu -> mu_2
// (mu(I)) or mu_inf-dominated growth (regularised), but the viscosity mu p / (2||D||) is 0 there.
//
// Each law is written once, as a fraction mu = num / den, so that the per-cell kernel and the
// batch's vector loop evaluate the same expressions and a caller can fold the division into its
// own. Both laws' rational part is
//   R(I) = (m_0 I_0 + m_1 I + m_2 I^2) / (I_0 + I):  Jop et al. (m_0, m_1, m_2) = (mu_s, mu_2, 0),
//                                                     Barker & Gray above I_1^N (mu_s, mu_d, mu_inf),
// written for I = k sqrt(x / y) (x, y > 0) with w = sqrt(x y), so that I = k w / y, times
// y / (k y) (MuRational):
//   num = c (m_0 (I_0 / k) y + m_2 k x + m_1 w),  den = (I_0 / k) y + w     (c scales mu)
// The per-cell kernel evaluates it at k = 1, x = I^2, y = 1, w = I; the batch at x = ||D||^2,
// y = p, w = sqrt(x y) and k from inertial_number_scale: no division for I, one square root.
// The low branch, mu = sqrt(alpha / (beta + L)) with L = ln(I_1^N / I) and beta = alpha /
// mu(I_1^N)^2 (regularised_low_offset, continuity at I_1^N), is num = c alpha / k over
// den = sqrt((alpha / k^2) (beta + L)) (MuLowBranch holds num and den^2), so that the batch
// takes w or den from one square root. The switch I >= I_1^N is k^2 x >= (I_1^N)^2 y.
#ifndef GRANVISC_RHEOLOGY_FRICTION_HPP
#define GRANVISC_RHEOLOGY_FRICTION_HPP

#include <cmath>
#include <limits>

#include "constants.hpp"

namespace granvisc {
namespace rheology {

enum class FrictionLaw { constant, mu_i, mu_i_regularised };

// The names of the laws (to_string) are registered in registry.hpp.

/// Parameters of the friction law. Validation lives in params.hpp (it needs exceptions).
struct FrictionParams {
    FrictionLaw law = FrictionLaw::constant;
    double phi = 36.5 * pi / 180.0;  ///< friction angle [rad], (0, pi/2); constant law: mu = sin(phi)
    // mu(I), Jop, Forterre & Pouliquen (2006), glass beads:
    double mu_s = 0.382;  ///< static friction coefficient [-], tan(20.9 deg); > 0
    double mu_2 = 0.643;  ///< limiting friction coefficient [-], tan(32.76 deg); > mu_s
    double i_0 = 0.279;   ///< inertial-number scale I_0 [-]; > 0
    // Partially regularised mu(I), Barker & Gray (2017):
    double mu_d = 0.557;     ///< mu_d [-] of the regularised law; > mu_s
    double mu_inf = 0.05;    ///< mu_inf [-], coefficient of the I^2 growth; >= 0
    double alpha_reg = 1.9;  ///< alpha [-] of the low-I branch; > 0
    double i_1n = 0.0;       ///< I_1^N [-]: where the low-I branch takes over; must be set (> 0) for mu_i_regularised
    double grain_diameter = 0.5e-3;  ///< d [m]; > 0 (used by the mu(I) laws only)
    double rho_s = 2500.0;           ///< intrinsic grain density rho_s [kg/m^3] in I; > 0
};

/// k in I = k ||D|| / sqrt(p): k = 2 d sqrt(rho_s) [kg^(1/2) m^(-1/2)], so that
/// I = 2 ||D|| d / sqrt(p / rho_s).
inline double inertial_number_scale(const FrictionParams& f) { return 2.0 * f.grain_diameter * std::sqrt(f.rho_s); }

/// I = k ||D|| / sqrt(p) for k = inertial_number_scale(f) (a hot loop computes k once). Returns
/// +inf for p <= 0 with ||D|| > 0, and 0 at rest.
inline double inertial_number_of_scale(double k, double norm_d, double p) {
    if (!(norm_d > 0.0)) return 0.0;
    if (!(p > 0.0)) return std::numeric_limits<double>::infinity();
    return k * norm_d / std::sqrt(p);
}

/// I = 2 ||D|| d / sqrt(p / rho_s) = k ||D|| / sqrt(p). Returns +inf for p <= 0 with ||D|| > 0, and 0 at rest.
inline double inertial_number(double norm_d, double p, const FrictionParams& f) {
    return inertial_number_of_scale(inertial_number_scale(f), norm_d, p);
}

/// A friction coefficient as the fraction num / den (den > 0).
struct MuFraction {
    double num, den;
};

/// The rational part R(I) of both laws as a fraction of x, y and w = sqrt(x y) for
/// I = k sqrt(x / y) (the header): num = a_y y + a_x x + b w, den = c_y y + w.
struct MuRational {
    double a_y, a_x, b, c_y;
};

/// R(I) of the law (Jop et al.'s mu(I), or Barker & Gray's branch above I_1^N) for
/// I = k sqrt(x / y), its numerator times c: a_y = c mu_s I_0 / k, a_x = c m_2 k, b = c m_1,
/// c_y = I_0 / k.
inline MuRational mu_rational(const FrictionParams& f, double k, double c) {
    const bool reg = f.law == FrictionLaw::mu_i_regularised;
    const double m1 = reg ? f.mu_d : f.mu_2, m2 = reg ? f.mu_inf : 0.0, i0k = f.i_0 / k;
    return {c * f.mu_s * i0k, c * m2 * k, c * m1, i0k};
}

/// R as num / den at x, y and w = sqrt(x y); Quadratic false drops the I^2 term (Jop et al.'s
/// law, whose m_2 is 0).
template <bool Quadratic>
inline MuFraction fraction_at(const MuRational& m, double x, double y, double w) {
    const double a = Quadratic ? m.a_y * y + m.a_x * x : m.a_y * y;
    return {a + m.b * w, m.c_y * y + w};
}

/// R(I) itself (k = 1, x = I^2, y = 1, w = I) for finite I >= 0. Above I = 1e150, where I^2
/// would overflow, at x = I, y = 1 / I, w = 1 (num and den are both linear in x, y and w).
template <bool Quadratic>
inline double mu_rational_at(const FrictionParams& f, double i) {
    const MuRational r = mu_rational(f, 1.0, 1.0);
    const MuFraction m =
        i > 1e150 ? fraction_at<Quadratic>(r, i, 1.0 / i, 1.0) : fraction_at<Quadratic>(r, i * i, 1.0, i);
    return m.num / m.den;
}

/// beta = alpha / mu(I_1^N)^2 of the low branch, mu = sqrt(alpha / (beta + ln(I_1^N / I))): it
/// makes mu continuous at I_1^N, since ln(A_minus / I) = beta + ln(I_1^N / I).
inline double regularised_low_offset(const FrictionParams& f) {
    const double m1 = mu_rational_at<true>(f, f.i_1n);
    return f.alpha_reg / (m1 * m1);
}

/// The low branch I < I_1^N, mu = sqrt(alpha / (beta + L)) = (c alpha / k) / sqrt((alpha / k^2)
/// (beta + L)), for bl = beta + L (L = ln(I_1^N / I) > 0, beta = regularised_low_offset(f)) and
/// the k of MuRational: num = c alpha / k and den2 = (alpha / k^2) bl, the square of den.
struct MuLowBranch {
    double num, den2;
};
inline MuLowBranch regularised_low(const FrictionParams& f, double bl, double k, double c) {
    return {c * f.alpha_reg / k, f.alpha_reg / (k * k) * bl};
}

/// (I_1^N / k)^2, for I = k sqrt(x / y): the upper branch is I >= I_1^N, x >= (I_1^N / k)^2 y
/// (regularised_upper), and ln(I_1^N / I) = ln((I_1^N / k)^2 y / x) / 2.
inline double regularised_switch_scale(const FrictionParams& f, double k) {
    const double q = f.i_1n / k;
    return q * q;
}

/// Whether I = k sqrt(x / y) takes the regularised law's upper branch (I >= I_1^N), from x and
/// a = regularised_switch_scale(f, k) y.
inline bool regularised_upper(double x, double a) { return x >= a; }

/// mu(I) of the law; I >= 0 (+inf allowed).
inline double friction_coefficient(const FrictionParams& f, double i) {
    switch (f.law) {
        case FrictionLaw::constant: return std::sin(f.phi);
        case FrictionLaw::mu_i: {
            if (std::isinf(i)) return f.mu_2;
            if (!(i > 0.0)) return f.mu_s;
            return mu_rational_at<false>(f, i);
        }
        case FrictionLaw::mu_i_regularised: {
            if (i >= f.i_1n) {  // regularised_upper(I^2, (I_1^N)^2), without the squares
                if (std::isinf(i)) return std::numeric_limits<double>::infinity();
                return mu_rational_at<true>(f, i);
            }
            if (!(i > 0.0)) return 0.0;
            const MuLowBranch m = regularised_low(f, regularised_low_offset(f) + std::log(f.i_1n / i), 1.0, 1.0);
            return m.num / std::sqrt(m.den2);
        }
    }
    return std::sin(f.phi);
}

/// True when the law needs the inertial number (so a caller can skip computing it).
constexpr bool needs_inertial_number(const FrictionParams& f) { return f.law != FrictionLaw::constant; }

}  // namespace rheology
}  // namespace granvisc

#endif
