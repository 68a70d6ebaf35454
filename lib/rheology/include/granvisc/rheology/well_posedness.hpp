// granvisc rheology kernel: Hadamard well-posedness of a friction law mu(I).
//
// Barker, Schaeffer, Bohorquez & Gray (2015, J. Fluid Mech. 779:794-818) showed that the
// incompressible mu(I)-rheology is linearly well-posed (in two-dimensional flow) where
//     C(I) = 4 nu^2 - 4 nu + mu^2 (1 - nu/2)^2 < 0,     nu = I mu'(I) / mu(I),
// (Barker & Gray 2017, J. Fluid Mech. 828:5-32, eq. 3.9) and ill-posed where C > 0: short waves
// then grow without bound, at a rate that grows with the wavenumber, and a discretisation sets
// the answer by its own smallest scale. A constant friction coefficient (nu = 0) gives
// C = mu^2 > 0: ill-posed everywhere (Schaeffer 1987). Jop et al.'s mu(I) is ill-posed at low
// and at high I. Barker & Gray's partially regularised law replaces the branch below I_1^N, the
// lower root of C, by mu = sqrt(alpha / ln(A_minus / I)), for which nu = mu^2 / (2 alpha); with
// alpha = 1.9 (their value) C < 0 there too.
//
// well_posed_i1n(f) finds I_1^N of the law's branch above it: the mu(I) of Jop et al. for mu_i,
// and (mu_s I_0 + mu_d I + mu_inf I^2) / (I_0 + I) for mu_i_regularised (the branch the
// regularised law keeps above I_1^N, with mu_inf; it moves I_1^N by ~0.2% for their values).
#ifndef GRANVISC_RHEOLOGY_WELL_POSEDNESS_HPP
#define GRANVISC_RHEOLOGY_WELL_POSEDNESS_HPP

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "granvisc/rheology/friction.hpp"
#include "granvisc/rheology/registry.hpp"

namespace granvisc {
namespace rheology {

/// nu = I mu'(I) / mu(I) of the law at I >= 0, from its closed-form derivative; at I = inf its
/// limit (0 for mu(I) and for the regularised law without mu_inf, 1 with mu_inf > 0).
inline double friction_log_slope(const FrictionParams& f, double i) {
    if (std::isinf(i)) return f.law == FrictionLaw::mu_i_regularised && f.mu_inf > 0 ? 1.0 : 0.0;
    switch (f.law) {
        case FrictionLaw::constant: return 0.0;
        case FrictionLaw::mu_i: {
            const double mu = friction_coefficient(f, i);
            const double dmu = (f.mu_2 - f.mu_s) * f.i_0 / ((f.i_0 + i) * (f.i_0 + i));
            return i * dmu / mu;
        }
        case FrictionLaw::mu_i_regularised: {
            if (!(i > 0.0)) return 0.0;
            const double mu = friction_coefficient(f, i);
            if (i < f.i_1n) return mu * mu / (2.0 * f.alpha_reg);  // d ln mu / d ln I of sqrt(alpha / ln(A/I))
            const double num = f.mu_s * f.i_0 + f.mu_d * i + f.mu_inf * i * i;
            const double dnum = f.mu_d + 2.0 * f.mu_inf * i;
            const double dmu = (dnum * (f.i_0 + i) - num) / ((f.i_0 + i) * (f.i_0 + i));
            return i * dmu / mu;
        }
    }
    return 0.0;
}

/// C(I) of Barker & Gray (2017, eq. 3.9): < 0 where the law is well-posed, > 0 where it is not.
/// I >= 0; at I = inf the limit (mu_2^2 or mu_d^2 > 0, or +inf with mu_inf > 0: ill-posed).
inline double well_posedness_coefficient(const FrictionParams& f, double i) {
    if (std::isinf(i) && f.law == FrictionLaw::mu_i_regularised && f.mu_inf > 0)
        return std::numeric_limits<double>::infinity();
    const double mu = friction_coefficient(f, i);
    const double nu = friction_log_slope(f, i);
    const double h = 1.0 - 0.5 * nu;
    return 4.0 * nu * nu - 4.0 * nu + mu * mu * h * h;
}

/// I_1^N: the smallest I at which the law's upper branch becomes well-posed (C changes sign from
/// + to -), to a relative 1e-12. The regularised law is evaluated with its upper branch throughout
/// (f.i_1n is ignored). Throws std::invalid_argument when the branch is ill-posed for every I in
/// [1e-12, 1e3] (then no regularisation of the low-I branch can join it).
inline double well_posed_i1n(FrictionParams f) {
    if (f.law == FrictionLaw::constant)
        throw std::invalid_argument("friction law constant: ill-posed for every I (C = mu^2 > 0), no I_1^N");
    if (f.law == FrictionLaw::mu_i_regularised) f.i_1n = 0.0;  // the upper branch everywhere
    auto c = [&](double i) { return well_posedness_coefficient(f, i); };
    const int n = 600;  // 40 points per decade over 1e-12 ... 1e3
    double lo = 1e-12, c_lo = c(lo);
    for (int k = 1; k <= n; ++k) {
        const double hi = std::pow(10.0, -12.0 + 15.0 * k / n), c_hi = c(hi);
        if (c_lo > 0 && c_hi <= 0) {
            double a = lo, b = hi;  // c(a) > 0 > c(b): bisection in log I
            while (b / a - 1.0 > 1e-12) {
                const double m = std::sqrt(a * b);
                (c(m) > 0 ? a : b) = m;
            }
            return std::sqrt(a * b);
        }
        lo = hi;
        c_lo = c_hi;
    }
    std::ostringstream msg;
    msg << "friction law " << to_string(f.law) << " (mu_s " << f.mu_s << ", "
        << (f.law == FrictionLaw::mu_i ? "mu_2 " : "mu_d ") << (f.law == FrictionLaw::mu_i ? f.mu_2 : f.mu_d);
    if (f.law == FrictionLaw::mu_i_regularised) msg << ", mu_inf " << f.mu_inf;
    msg << ", I_0 " << f.i_0 << ") is ill-posed (C(I) > 0) for every I in [1e-12, 1e3], so it has no I_1^N: "
        << "expected coefficients with a well-posed range, or I_1^N given";
    throw std::invalid_argument(msg.str());
}

/// I_2^N: the smallest I above I_1^N at which the law's upper branch becomes ill-posed again (C
/// changes sign from - to +), to a relative 1e-12, over the scan of well_posed_i1n up to 1e3; +inf
/// when C stays < 0 up to there. Jop et al.'s mu(I) has one (at I -> inf, C -> mu_2^2 > 0), and so
/// does the regularised law with mu_inf > 0. Throws as well_posed_i1n when there is no I_1^N.
inline double well_posed_i2n(FrictionParams f) {
    const double i1n = well_posed_i1n(f);
    if (f.law == FrictionLaw::mu_i_regularised) f.i_1n = 0.0;  // the upper branch everywhere
    auto c = [&](double i) { return well_posedness_coefficient(f, i); };
    const double step = std::pow(10.0, 1.0 / 40.0);  // the scan's 40 points per decade
    for (double lo = i1n * (1 + 1e-9); lo < 1e3; lo *= step) {
        const double hi = lo * step;
        if (c(lo) <= 0 && c(hi) > 0) {
            double a = lo, b = hi;  // c(a) <= 0 < c(b): bisection in log I
            while (b / a - 1.0 > 1e-12) {
                const double m = std::sqrt(a * b);
                (c(m) > 0 ? b : a) = m;
            }
            return std::sqrt(a * b);
        }
    }
    return std::numeric_limits<double>::infinity();
}

/// Whether the regularised law's low-I branch is well-posed: C < 0 at 40 points per decade from
/// 1e-12 up to I_1^N. Barker & Gray's alpha (1.9) makes it so; on that branch
/// C = nu (4 nu - 4 + 2 alpha (1 - nu/2)^2) with nu = mu^2 / (2 alpha), so alpha >= 2 does not.
/// True for the other laws, and without I_1^N (they have no such branch).
inline bool low_branch_well_posed(const FrictionParams& f) {
    if (f.law != FrictionLaw::mu_i_regularised || !(f.i_1n > 0))
        return true;  // no low-I branch (validate refuses i_1n <= 0)
    for (double i = 1e-12; i < f.i_1n; i *= std::pow(10.0, 1.0 / 40.0))
        if (!(well_posedness_coefficient(f, i) < 0)) return false;
    return well_posedness_coefficient(f, f.i_1n * (1 - 1e-9)) < 0;
}

/// The warning every consumer gives for a regularised law whose low-I branch is ill-posed
/// (low_branch_well_posed false; the run goes on); "" when it is well-posed.
inline std::string low_branch_warning(const FrictionParams& f) {
    if (low_branch_well_posed(f)) return std::string();
    std::ostringstream o;  // 6 significant digits (%g)
    o << "alpha_reg = " << f.alpha_reg << ": the regularised mu(I) is ill-posed (C(I) > 0) below I_1^N = " << f.i_1n
      << "; a well-posed low-I branch needs alpha_reg < 2 (Barker & Gray: 1.9)";
    return o.str();
}

}  // namespace rheology
}  // namespace granvisc

#endif
