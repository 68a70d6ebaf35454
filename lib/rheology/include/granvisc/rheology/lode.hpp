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

#include "tensor.hpp"

namespace granvisc {
namespace rheology {

constexpr double pi = 3.14159265358979323846;
constexpr double sqrt3 = 1.73205080756887729353;
/// Largest |I3(D)| / ||D||^3 of a deviatoric tensor: 2 / (3 sqrt(3)), reached at theta = +-30 deg.
constexpr double j_max = 0.38490017945975050967;

/// The deviatoric invariants of a tensor, the only information an isotropic rheology needs.
struct DeviatoricInvariants {
    double norm = 0;       ///< ||dev(A)|| (eq. 8), same unit as A
    double j = 0;          ///< I3(dev A) / ||dev A||^3, in [-j_max, j_max]; 0 at rest
    double sin3 = 0;       ///< sin(3 theta) = j / j_max
    double cos3 = 1;       ///< cos(3 theta) >= 0, accurate near theta = +-30 deg
    double theta = 0;      ///< Lode angle [rad], in [-pi/6, pi/6]
    bool at_rest = true;   ///< ||dev A|| == 0: theta defined as 0
};

namespace detail {

/// sqrt(Delta) / ||S||^3 for a deviatoric S whose largest component is O(1), Delta the
/// discriminant prod_{i<j}(s_i - s_j)^2, summed as squares of the 3x3 minors of the 6x3 matrix
/// whose columns are I, S, S^2 in the orthonormal component basis (xx, yy, zz, sqrt2 xy, ...).
inline double discriminant_root(const Sym3& s, double norm_s) {
    const Sym3 q = square(s);
    const double r2 = 1.4142135623730950488;
    const double c0[6] = {1, 1, 1, 0, 0, 0};
    const double c1[6] = {s.xx, s.yy, s.zz, r2 * s.xy, r2 * s.xz, r2 * s.yz};
    const double c2[6] = {q.xx, q.yy, q.zz, r2 * q.xy, r2 * q.xz, r2 * q.yz};
    double sum = 0;
    for (int a = 0; a < 6; ++a)
        for (int b = a + 1; b < 6; ++b)
            for (int c = b + 1; c < 6; ++c) {
                if (a >= 3) continue;  // three off-diagonal rows: first column is zero
                const double m = c0[a] * (c1[b] * c2[c] - c1[c] * c2[b]) -
                                 c0[b] * (c1[a] * c2[c] - c1[c] * c2[a]) +
                                 c0[c] * (c1[a] * c2[b] - c1[b] * c2[a]);
                sum += m * m;
            }
    return std::sqrt(sum) / (norm_s * norm_s * norm_s);
}

}  // namespace detail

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
    if (!(n2 > 1e-200 && n2 < 1e200)) {
        m = max_abs(s);
        if (!(m > 0.0)) return out;  // at rest (or NaN input: callers validate finiteness)
        s = (1.0 / m) * s;           // largest component exactly 1 in magnitude
        n2 = norm_squared(s);
    }
    const double ns = std::sqrt(n2);
    out.norm = m * ns;
    out.at_rest = false;
    double j = invariant3(s) / (n2 * ns);
    j = j < -j_max ? -j_max : (j > j_max ? j_max : j);
    out.j = j;
    out.sin3 = j / j_max;
    if (!with_cos3 && !with_angle) return out;
    if (std::fabs(out.sin3) < 0.99) {
        out.cos3 = std::sqrt((1.0 - out.sin3) * (1.0 + out.sin3));
    } else {
        // sqrt(Delta)/||S||^3 = 2 cos(3 theta) (Delta = 4 J2^3 - 27 J3^2 for deviatoric S).
        // Delta is homogeneous: evaluate it on S scaled to unit largest component.
        const double ms = max_abs(s);
        out.cos3 = std::fmin(1.0, 0.5 * detail::discriminant_root((1.0 / ms) * s, ns / ms));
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
           u * (0.00065797673821528545 +
           u * -0.00030285420134007826)))))));
}

inline void lode_cos_sin(const DeviatoricInvariants& inv, double& c, double& s) {
    const double c3 = inv.cos3;
    c = lode_cos_start(1.0 - c3);
    for (int it = 0; it < 8; ++it) {  // quadratic convergence: a step below 1e-8 leaves ~1e-16
        const double c2 = c * c;
        const double dc = ((4.0 * c2 - 3.0) * c - c3) / (12.0 * c2 - 3.0);
        c -= dc;
        if (std::fabs(dc) <= 1e-8) break;
    }
    s = inv.sin3 / (4.0 * c * c - 1.0);
}

/// The Lode angle [rad] of A (eq. 12, accurate everywhere); 0 for a tensor at rest.
inline double lode_angle(const Sym3& a) { return deviatoric_invariants(a).theta; }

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
    return t < 0 ? DeformationType::true_triaxial_compression
                 : DeformationType::true_triaxial_extension;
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
