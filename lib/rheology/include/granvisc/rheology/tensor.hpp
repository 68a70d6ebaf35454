// granvisc rheology kernel: the symmetric 3x3 tensor and its invariants.
//
// Paper: Rauter, Barker & Fellin (2020), Computers and Geotechnics 122:103492, section 2.1.
//   I1(A) = tr(A)                                  (eq. 5)
//   I2(A) = (tr(A)^2 - tr(A^2)) / 2                (eq. 7)
//   ||A|| = sqrt(tr(A^2) / 2)                      (eq. 8)  <- the one norm used in granvisc
//   I3(A) = det(A)                                 (eq. 11)
// For a deviatoric tensor I2 = -||A||^2 (eqs. 9-10).
//
// Conventions: SI units, strain rate positive in extension, stress positive in tension.
// The kernel is plain C++14 (no Eigen, no exceptions in hot paths) so that the CLI, both
// solvers and the OpenFOAM plug-in (compiled by wmake) include exactly this code.
#ifndef GRANVISC_RHEOLOGY_TENSOR_HPP
#define GRANVISC_RHEOLOGY_TENSOR_HPP

#include <cmath>

#include "constants.hpp"

namespace granvisc {
namespace rheology {

/// A symmetric 3x3 tensor stored by its six independent components.
struct Sym3 {
    double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;

    static constexpr Sym3 diagonal(double a, double b, double c) { return {a, b, c, 0, 0, 0}; }
    static constexpr Sym3 identity() { return {1, 1, 1, 0, 0, 0}; }
};

constexpr Sym3 operator+(const Sym3& a, const Sym3& b) {
    return {a.xx + b.xx, a.yy + b.yy, a.zz + b.zz, a.xy + b.xy, a.xz + b.xz, a.yz + b.yz};
}
constexpr Sym3 operator-(const Sym3& a, const Sym3& b) {
    return {a.xx - b.xx, a.yy - b.yy, a.zz - b.zz, a.xy - b.xy, a.xz - b.xz, a.yz - b.yz};
}
constexpr Sym3 operator*(double s, const Sym3& a) {
    return {s * a.xx, s * a.yy, s * a.zz, s * a.xy, s * a.xz, s * a.yz};
}

/// I1(A) = tr(A), eq. 5.
constexpr double trace(const Sym3& a) { return a.xx + a.yy + a.zz; }

/// A - m I for the mean normal component m = tr(A)/3.
constexpr Sym3 deviator(const Sym3& a, double m) { return {a.xx - m, a.yy - m, a.zz - m, a.xy, a.xz, a.yz}; }

/// A - tr(A)/3 I.
constexpr Sym3 deviator(const Sym3& a) { return deviator(a, trace(a) / 3.0); }

/// A : B = sum_ij A_ij B_ij.
constexpr double double_dot(const Sym3& a, const Sym3& b) {
    return a.xx * b.xx + a.yy * b.yy + a.zz * b.zz + 2.0 * (a.xy * b.xy + a.xz * b.xz + a.yz * b.yz);
}

/// tr(A^2) / 2, the square of the eq. 8 norm.
constexpr double norm_squared(const Sym3& a) { return 0.5 * double_dot(a, a); }

/// ||A|| = sqrt(tr(A^2)/2), eq. 8. Not the Frobenius norm (which is sqrt(2) times larger).
/// Computed directly; see scaled_norm() for magnitudes near the limits of double.
inline double norm(const Sym3& a) { return std::sqrt(norm_squared(a)); }

/// I2(A) = (tr(A)^2 - tr(A^2))/2, eq. 7: the sum of the principal 2x2 minors.
constexpr double invariant2(const Sym3& a) {
    return a.xx * a.yy + a.yy * a.zz + a.zz * a.xx - a.xy * a.xy - a.xz * a.xz - a.yz * a.yz;
}

/// I3(A) = det(A), eq. 11.
constexpr double invariant3(const Sym3& a) {
    return a.xx * (a.yy * a.zz - a.yz * a.yz) - a.xy * (a.xy * a.zz - a.yz * a.xz) + a.xz * (a.xy * a.yz - a.yy * a.xz);
}

/// The largest absolute component: a scale that makes A / max_abs(A) safe from over- and
/// underflow in the quadratic and cubic invariants.
inline double max_abs(const Sym3& a) {
    double m = std::fabs(a.xx);
    m = std::fmax(m, std::fabs(a.yy));
    m = std::fmax(m, std::fabs(a.zz));
    m = std::fmax(m, std::fabs(a.xy));
    m = std::fmax(m, std::fabs(a.xz));
    m = std::fmax(m, std::fabs(a.yz));
    return m;
}

/// ||A|| (eq. 8) without overflow or underflow for any finite A (|A_ij| up to DBL_MAX/4).
inline double scaled_norm(const Sym3& a) {
    const double m = max_abs(a);
    if (m == 0.0) return 0.0;
    return m * norm((1.0 / m) * a);
}

/// A^2 (a symmetric tensor, since A is).
constexpr Sym3 square(const Sym3& a) {
    return {a.xx * a.xx + a.xy * a.xy + a.xz * a.xz, a.xy * a.xy + a.yy * a.yy + a.yz * a.yz,
            a.xz * a.xz + a.yz * a.yz + a.zz * a.zz, a.xx * a.xy + a.xy * a.yy + a.xz * a.yz,
            a.xx * a.xz + a.xy * a.yz + a.xz * a.zz, a.xy * a.xz + a.yy * a.yz + a.yz * a.zz};
}

/// Component access by row and column (0..2), for printing and general loops.
constexpr double component(const Sym3& a, int i, int j) {
    if (i > j) {
        const int t = i;
        i = j;
        j = t;
    }
    if (i == j) return i == 0 ? a.xx : (i == 1 ? a.yy : a.zz);
    if (i == 0) return j == 1 ? a.xy : a.xz;
    return a.yz;
}

inline bool all_finite(const Sym3& a) {
    return std::isfinite(a.xx) && std::isfinite(a.yy) && std::isfinite(a.zz) && std::isfinite(a.xy) &&
           std::isfinite(a.xz) && std::isfinite(a.yz);
}

}  // namespace rheology
}  // namespace granvisc

#endif
