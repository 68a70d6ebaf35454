// granvisc rheology kernel: the Lode angle of a strain-rate (or stress) tensor.
//
// Paper eq. 12, for a deviatoric tensor D with I2(D) = -||D||^2 (eq. 9):
//     sin(3 theta) = I3(D)/2 * (3 / -I2(D))^(3/2) = (3 sqrt(3) / 2) * I3(D) / ||D||^3,
// theta in [-30 deg, 30 deg]. Convention (the paper's): one negative and two positive principal
// strain rates (triaxial compression) give theta = -30 deg; one positive and two negative
// (triaxial extension) +30 deg; plane strain (isochoric shear) 0.
//
// Conditioning. theta = asin(s)/3 loses half the digits near s = +-1 (theta -> +-30 deg):
// an error eps in s becomes sqrt(eps) in theta. granvisc therefore computes cos(3 theta) too,
// from the discriminant of the characteristic polynomial,
//     cos(3 theta) = sqrt(Delta) / (2 ||D||^3),  Delta = prod_{i<j} (d_i - d_j)^2,
// where Delta is evaluated as a sum of squares (Cauchy-Binet on the Gram matrix of I, D, D^2,
// whose determinant is the squared Vandermonde determinant of the eigenvalues). Each square is
// a 3x3 minor with absolute error ~eps ||D||^3, so sqrt(Delta) keeps full absolute accuracy even
// where Delta -> 0, and theta = atan2(sin 3theta, cos 3theta)/3 is accurate to ~1e-16 rad
// everywhere, +-30 deg included. Where |sin 3theta| < 0.99 the cheap cos = sqrt(1 - sin^2) is
// already accurate to a few ulp and is used instead.
//
// Magnitudes: a tensor outside ~1e+-100 is divided by its largest component first, so the
// invariants neither overflow nor underflow for any finite tensor (1e-300 ... 1e300). ||D|| = 0 gives theta = 0
// (a definition: a tensor at rest has no deformation type), reported through `at_rest`.
#ifndef GRANVISC_RHEOLOGY_LODE_HPP
#define GRANVISC_RHEOLOGY_LODE_HPP

#include <cmath>

#include "constants.hpp"
#include "tensor.hpp"

namespace granvisc {
namespace rheology {

/// The deviatoric invariants of a tensor, the only information an isotropic rheology needs.
struct DeviatoricInvariants {
    double norm = 0;      ///< ||dev(A)|| (eq. 8), same unit as A
    double j = 0;         ///< I3(dev A) / ||dev A||^3, in [-j_max, j_max]; 0 at rest
    double sin3 = 0;      ///< sin(3 theta) = j / j_max
    double cos3 = 1;      ///< cos(3 theta) >= 0, accurate near theta = +-30 deg
    double theta = 0;     ///< Lode angle [rad], in [-pi/6, pi/6]
    bool at_rest = true;  ///< ||dev A|| == 0: theta defined as 0
};

/// |sin(3 theta)| from which cos(3 theta) is taken from the discriminant instead of
/// sqrt(1 - sin^2(3 theta)), which loses half the digits as |sin(3 theta)| -> 1.
constexpr double discriminant_from = 0.99;

/// The sum of the squares of m[0] .. m[N-1], by halves (a tree of depth log2 N) or in order.
template <int N>
struct SumOfSquares {
    static double by_halves(const double* m) {
        return SumOfSquares<N / 2>::by_halves(m) + SumOfSquares<N - N / 2>::by_halves(m + N / 2);
    }
    static double in_order(const double* m) { return SumOfSquares<N - 1>::in_order(m) + m[N - 1] * m[N - 1]; }
};
template <>
struct SumOfSquares<1> {
    static double by_halves(const double* m) { return m[0] * m[0]; }
    static double in_order(const double* m) { return m[0] * m[0]; }
};

/// The discriminant Delta = prod_{i<j} (s_i - s_j)^2 of a deviatoric S (for a unit-norm S,
/// Delta = 4 cos^2(3 theta)), summed as the squares of the 3x3 minors of the 6x3 matrix whose
/// columns are I, S, S^2 in the orthonormal component basis (xx, yy, zz, sqrt2 xy, sqrt2 xz,
/// sqrt2 yz) (Cauchy-Binet on the Gram matrix of I, S, S^2). The minors with two or three of
/// the off-diagonal rows have a zero first column or are p_bc alone; each square keeps the
/// absolute accuracy eps ||S||^6. S should be O(1) (scaled) so that nothing over- or underflows.
/// The squares are summed in the lexicographic order of the minors' rows, or with ByHalves by
/// halves within each first row a = 0, 1, 2 (10, 6 and 3 minors), then the three sums: the same
/// 19 nonnegative terms, so the two agree to 18 eps relative. The second is the batch loop's
/// form: a dependency chain of 6 additions instead of 18, and the three rows' sub-sums of
/// p34^2 + p35^2 + p45^2 have the same form, so the compiler computes them once.
template <bool ByHalves = false>
inline double discriminant(const Sym3& s) {
    const Sym3 q = square(s);
    const double u0 = s.xx, u1 = s.yy, u2 = s.zz, u3 = sqrt2 * s.xy, u4 = sqrt2 * s.xz, u5 = sqrt2 * s.yz;
    const double q0 = q.xx, q1 = q.yy, q2 = q.zz, q3 = sqrt2 * q.xy, q4 = sqrt2 * q.xz, q5 = sqrt2 * q.yz;
    // p_ab = c1_a c2_b - c1_b c2_a: the 2x2 minors of the columns S and S^2
    const double p01 = u0 * q1 - u1 * q0, p02 = u0 * q2 - u2 * q0, p12 = u1 * q2 - u2 * q1;
    const double p03 = u0 * q3 - u3 * q0, p04 = u0 * q4 - u4 * q0, p05 = u0 * q5 - u5 * q0;
    const double p13 = u1 * q3 - u3 * q1, p14 = u1 * q4 - u4 * q1, p15 = u1 * q5 - u5 * q1;
    const double p23 = u2 * q3 - u3 * q2, p24 = u2 * q4 - u4 * q2, p25 = u2 * q5 - u5 * q2;
    const double p34 = u3 * q4 - u4 * q3, p35 = u3 * q5 - u5 * q3, p45 = u4 * q5 - u5 * q4;
    // the 3x3 minors (rows a < b < c) with the identity column: p_bc - p_ac + p_ab, the terms of
    // the off-diagonal rows (first column 0) left out, in lexicographic order of (a, b, c)
    const double m[19] = {
        p12 - p02 + p01, p13 - p03, p14 - p04, p15 - p05, p23 - p03, p24 - p04, p25 - p05, p34, p35, p45,
        p23 - p13,       p24 - p14, p25 - p15, p34,       p35,       p45,       p34,       p35, p45};
    if (!ByHalves) return SumOfSquares<19>::in_order(m);
    return SumOfSquares<10>::by_halves(m) + SumOfSquares<6>::by_halves(m + 10) + SumOfSquares<3>::by_halves(m + 16);
}

/// cos(3 theta) = sqrt(Delta) / (2 ||S||^3) (at most 1) from the discriminant of S and ||S||^3.
inline double lode_cos3_from_discriminant(double delta, double norm3) {
    const double c3 = 0.5 * (std::sqrt(delta) / norm3);
    return c3 < 1.0 ? c3 : 1.0;
}

/// cos(3 theta) >= 0 from sin(3 theta) where |sin(3 theta)| < discriminant_from (a few ulp there).
/// The absolute value changes nothing for |s3| <= 1; it keeps the root real where s3 = j / j_max
/// rounds above 1 (at +-30 deg), in a batch lane that takes the discriminant's value instead.
inline double lode_cos3_from_sin3(double s3) { return std::sqrt(std::fabs((1.0 - s3) * (1.0 + s3))); }

/// j = I3(S) / ||S||^3 for n2 = ||S||^2, ns = ||S||, limited to [-j_max, j_max] (eq. 12).
inline double lode_j(const Sym3& s, double n2, double ns) {
    const double j = invariant3(s) / (n2 * ns);
    return j < -j_max ? -j_max : (j > j_max ? j_max : j);
}

/// Deviatoric invariants and the Lode angle (eq. 12) of A. Uses dev(A): a trace in A (a
/// rounded or compressible input) is removed, never silently folded into the angle.
/// with_angle = false skips theta itself (left 0), for hot loops whose yield surface needs only
/// sin(3 theta) and cos(3 theta).
/// with_cos3 = false also skips cos(3 theta) (left 1), for surfaces that need only j (MN).
inline DeviatoricInvariants deviatoric_invariants(const Sym3& a, bool with_angle = true, bool with_cos3 = true) {
    DeviatoricInvariants out;
    Sym3 s = deviator(a);
    double n2 = norm_squared(s), m = 1.0;
    // Rescale only where the cubic invariant could over- or underflow (|A| outside ~1e+-100).
    if (!(n2 > cubic_safe_norm2_lo && n2 < cubic_safe_norm2_hi)) {
        m = max_abs(s);
        if (!(m > 0.0)) return out;  // at rest (or NaN input: callers validate finiteness)
        s = (1.0 / m) * s;           // largest component exactly 1 in magnitude
        n2 = norm_squared(s);
    }
    const double ns = std::sqrt(n2);
    out.norm = m * ns;
    out.at_rest = false;
    const double j = lode_j(s, n2, ns);
    out.j = j;
    out.sin3 = j / j_max;
    if (!with_cos3 && !with_angle) return out;
    if (std::fabs(out.sin3) < discriminant_from) {
        out.cos3 = lode_cos3_from_sin3(out.sin3);
    } else {
        // sqrt(Delta)/||S||^3 = 2 cos(3 theta) (Delta = 4 J2^3 - 27 J3^2 for deviatoric S).
        // Delta is homogeneous: evaluate it on S scaled to unit largest component.
        const double ms = max_abs(s);
        const double nm = ns / ms;
        out.cos3 = lode_cos3_from_discriminant(discriminant((1.0 / ms) * s), nm * nm * nm);
    }
    if (with_angle) out.theta = std::atan2(out.sin3, out.cos3) / 3.0;
    return out;
}

/// (cos theta, sin theta) from (cos 3theta, sin 3theta) without trigonometric functions:
/// c = cos(theta) in [sqrt3/2, 1] is the root of 4 c^3 - 3 c = cos(3 theta), where the cubic's
/// slope 12 c^2 - 3 >= 6 (well conditioned, unlike arcsin near +-30 deg). The start is a
/// degree-8 polynomial in u = 1 - cos(3 theta) interpolating cos(acos(1 - u)/3) at Chebyshev
/// nodes of [0, 1] (max error 1.8e-9), so one Newton step reaches round-off (the loop checks).
/// Then sin(3 theta) = sin(theta) (4 c^2 - 1) with 4 c^2 - 1 >= 2 gives sin(theta).
/// The start of that Newton iteration: cos(acos(1 - u)/3), u = 1 - cos(3 theta) in [0, 1], to 1.8e-9.
inline double lode_cos_start(double u) {
    return 0.99999999899218406 +
           u * (-0.11111094828991275 +
                u * (-0.016465187227794865 +
                     u * (-0.0042248336837972045 +
                          u * (-0.0015657934365856214 +
                               u * (9.2657409621790769e-05 +
                                    u * (-0.0010556107010254549 +
                                         u * (0.00065797673821528545 + u * -0.00030285420134007826)))))));
}

/// The cubic whose root is cos(theta): f(c) = 4 c^3 - 3 c - cos(3 theta), and its slope
/// f'(c) = 12 c^2 - 3 (>= 6 for c in [sqrt3/2, 1]). A Newton step is c - f / f'.
inline double lode_cos_cubic(double c, double c3) { return (4.0 * (c * c) - 3.0) * c - c3; }
inline double lode_cos_cubic_slope(double c) { return 12.0 * (c * c) - 3.0; }

/// sin(theta) = sin(3 theta) / (4 c^2 - 1) as a fraction num / den, for c = c_num / c_den:
/// num = sin(3 theta) c_den^2, den = 4 c_num^2 - c_den^2 (>= 2 c_den^2: no cancellation).
inline double lode_sin_den(double c_num, double c_den) { return 4.0 * c_num * c_num - c_den * c_den; }

inline void lode_cos_sin(const DeviatoricInvariants& inv, double& c, double& s) {
    const double c3 = inv.cos3;
    c = lode_cos_start(1.0 - c3);
    for (int it = 0; it < 8; ++it) {  // quadratic convergence: a step below 1e-8 leaves ~1e-16
        const double dc = lode_cos_cubic(c, c3) / lode_cos_cubic_slope(c);
        c -= dc;
        if (std::fabs(dc) <= 1e-8) break;
    }
    s = inv.sin3 / lode_sin_den(c, 1.0);
}

/// The Lode angle [rad] of A (eq. 12, accurate everywhere); 0 for a tensor at rest.
inline double lode_angle(const Sym3& a) { return deviatoric_invariants(a).theta; }

/// The strain rate of unit norm (eq. 8) with Lode angle theta [rad] (eq. 12), principal axes x,
/// y, z: the principal values of a unit-norm deviator, d_y = -(2/sqrt3) sin(theta) and
/// d_x - d_z = 2 cos(theta).
inline Sym3 unit_strain_rate(double theta) {
    const double d2 = -2.0 / sqrt3 * std::sin(theta), c = std::cos(theta);
    return Sym3::diagonal(0.5 * (-d2 + 2 * c), d2, 0.5 * (-d2 - 2 * c));
}

/// The deformation types of the paper's Fig. 1, by Lode angle.
enum class DeformationType {
    at_rest,
    triaxial_compression,       ///< theta = -30 deg: one negative, two equal positive rates
    true_triaxial_compression,  ///< -30 < theta < 0
    isochoric_shear,            ///< theta = 0: plane strain
    true_triaxial_extension,    ///< 0 < theta < 30
    triaxial_extension          ///< theta = 30 deg: one positive, two equal negative rates
};

/// The tolerance [rad] within which theta counts as exactly -30, 0 or 30 deg when classified:
/// 1e-4 deg, far below any physical significance and far above round-off.
constexpr double deformation_type_tolerance = 1e-4 * pi / 180.0;

inline DeformationType deformation_type(const DeviatoricInvariants& inv) {
    if (inv.at_rest) return DeformationType::at_rest;
    const double t = inv.theta, tol = deformation_type_tolerance, b = pi / 6.0;
    if (t <= -b + tol) return DeformationType::triaxial_compression;
    if (t >= b - tol) return DeformationType::triaxial_extension;
    if (std::fabs(t) <= tol) return DeformationType::isochoric_shear;
    return t < 0 ? DeformationType::true_triaxial_compression : DeformationType::true_triaxial_extension;
}

inline const char* to_string(DeformationType t) {
    switch (t) {
        case DeformationType::at_rest: return "at rest";
        case DeformationType::triaxial_compression: return "triaxial compression";
        case DeformationType::true_triaxial_compression: return "true triaxial compression";
        case DeformationType::isochoric_shear: return "isochoric shear";
        case DeformationType::true_triaxial_extension: return "true triaxial extension";
        case DeformationType::triaxial_extension: return "triaxial extension";
    }
    return "unknown";
}

}  // namespace rheology
}  // namespace granvisc

#endif
