// granvisc rheology kernel: the numerical constants every part of the kernel shares.
//
// Mathematical constants, the range of the Lode-angle invariant, the friction limit of the
// Lode-angle-dependent surfaces, and the magnitude ranges within which the invariants are
// computed without rescaling. Each is defined here only; the per-cell kernel, the batch loop and
// the validation read them from this header.
#ifndef GRANVISC_RHEOLOGY_CONSTANTS_HPP
#define GRANVISC_RHEOLOGY_CONSTANTS_HPP

#include <cmath>

namespace granvisc {
namespace rheology {

constexpr double pi = 3.14159265358979323846;
constexpr double sqrt2 = 1.4142135623730950488;
constexpr double sqrt3 = 1.73205080756887729353;

/// Largest |I3(D)| / ||D||^3 of a deviatoric tensor: 2 / (3 sqrt(3)), reached at theta = +-30 deg.
constexpr double j_max = 0.38490017945975050967;

/// Largest friction coefficient MC and MN accept: mu = sin(phi) < 1. Larger mu (only reachable
/// by a mu(I) law at extreme I) is limited to this value for these two surfaces.
constexpr double mu_limit = 0.999;

/// The friction coefficient Mohr-Coulomb and Matsuoka-Nakai use: mu limited to mu_limit.
inline double lode_surface_mu(double mu) { return std::fmin(mu, mu_limit); }

/// ||dev A||^2 range in which the cubic invariant I3 and the discriminant (degree 6) are computed
/// on A as it is: |A| within ~1e+-100. Outside it A is first divided by its largest component.
constexpr double cubic_safe_norm2_lo = 1e-200;
constexpr double cubic_safe_norm2_hi = 1e200;

/// ||dev A||^2 range in which ||A|| = sqrt(tr(A^2)/2) (eq. 8) is computed directly (surfaces
/// without the Lode angle); outside it through scaled_norm().
constexpr double quadratic_safe_norm2_lo = 1e-290;
constexpr double quadratic_safe_norm2_hi = 1e290;

}  // namespace rheology
}  // namespace granvisc

#endif
