// granvisc rheology kernel: the capped kinematic viscosity of many cells at once (SIMD).
//
// ViscosityBatch evaluates exactly what ViscosityModel::kinematic_viscosity evaluates,
//     nu = clamp(p y(theta, mu) / (2 rho ||D||), nu_min, nu_max),   ||D|| = sqrt(tr(dev D^2)/2) (eq. 8),
// for arrays of cells. It is built from the per-cell kernel's own inline primitives (deviator and
// norm, I3 and the discriminant, the Lode-cosine cubic, eq. 28, the Matsuoka-Nakai Halley step,
// the cap: tensor.hpp, lode.hpp, yield_surface.hpp, viscosity.hpp), composed so that every cell
// takes the same path: no branch, no loop of data-dependent length, so that the compiler
// vectorises the loop (2, 4 or 8 cells per instruction). Cells that need another path - a
// magnitude outside the range where the cubic invariants are safe, ||D|| = 0, NaN, a trace above
// 16 ||dev D|| - are detected in the same pass and re-evaluated by the scalar kernel, so the two
// entry points agree for every input (to 1e-13, which the tests check; both satisfy the yield
// condition to round-off).
//
// Per cell, with S = dev(D) (its mean tr(D) RN(1/3), no division) and r = ||S||:
//   Drucker-Prager   nu = p mu / (2 rho r)                         one sqrt, one division
//   von Mises        nu = tau_y / (2 rho r)
//   Mohr-Coulomb     S^ = S / r (unit norm); sin(3 theta) = I3(S^) / j_max (eq. 12);
//                    cos(3 theta) = sqrt(1 - sin^2(3 theta)), or sqrt(Delta(S^)) / 2 from the
//                    discriminant (lode.hpp, its squares summed by halves) for the groups of
//                    cells that hold one with |sin 3 theta| >= 0.99 (accurate at +-30 deg);
//                    cos(theta) = c from 4 c^3 - 3 c = cos(3 theta): the degree-8 start of
//                    lode_cos_sin and one Newton step (fixed: the start's error, 1.8e-9, leaves
//                    ~1e-17 after one step); sin(theta) = sin(3 theta) / (4 c^2 - 1), and
//                    eq. 28 on the two fractions, so the step and y share one division.
//                    Two sqrt and three divisions.
//   Matsuoka-Nakai   j = I3(S^) (eq. 29 with 30-34, yield_surface.hpp), zeta = mu / y the root of
//                    a zeta^3 - b zeta - q = 0 (q = k j): a start zeta0 = P2(mu^2) W(q P1(mu^2))
//                    (W of degree 5 through the root of w^3 - w = x at the Chebyshev nodes of the
//                    model's range of x, P1 and P2 of degree 2 over its range of mu^2, built once
//                    per model; with constant friction P1 and P2 are numbers) and a fixed number
//                    of Halley steps, chosen once per model by checking the result against the
//                    scalar root at 257 values of j (under mu(I): 33 of j and 5 of mu):
//                    phi = 36.5 deg: 2 steps. A friction coefficient for which 4 steps do not
//                    reach 1e-14 (mu -> 1) leaves Matsuoka-Nakai to the scalar kernel.
//                    One sqrt and 2 + steps divisions.
// Friction laws (friction.hpp), each as its fraction mu = num / den of x = ||D||^2 and y = p
// (I = k sqrt(x / y), no division for I), evaluated in the norm stage's loop:
//   mu(I)            one sqrt, w = sqrt(x y); DP joins the fraction and 1/||D|| in one division
//                    (nu = p num / (||D|| den), 1 / (2 rho) in num), MC puts num / den into
//                    eq. 28's one division, MN divides once (its cubic needs mu itself).
//   regularised      the branch from x >= (I_1^N / k)^2 y; beta + L, L = ln(I_1^N / I) =
//                    ln((I_1^N / k)^2 y / x) / 2, from batch_half_log_ratio (one division, no
//                    library call); then one sqrt for either branch, w = sqrt(x y) on the upper
//                    one, den = sqrt(alpha (beta + L)) on the low one; otherwise as mu(I).
// Cells with p or k ||D|| outside [1e-50, 1e50] (p = 0 excepted: nu = nu_min), and under MN a mu
// above the range its start was checked on (batch_mn_mu_max = 0.8 at most), take the scalar
// kernel; so do laws whose coefficients lie outside [1e-20, 1e20] (no vector loop then). Every
// lane computes with p limited to that range and k ||D|| in it, so that no lane divides by zero,
// takes the root of a negative number or overflows (OpenFOAM traps them).
// A surface without a vector loop here (has_vector_loop) goes through the scalar kernel cell by
// cell, so a new surface needs no change in this file.
//
// Instruction sets: on x86-64 with GCC, the loop is compiled three times (baseline SSE2, AVX2 +
// FMA, AVX-512) and the widest one the running CPU supports is chosen at run time, so a binary
// built for any x86-64 uses the machine it runs on. Vectorising sqrt needs -fno-math-errno (the
// granvisc::rheology target sets it; without it the results are the same, only slower).
// The array layout is granvisc's Sym3: 6 doubles per cell, xx yy zz xy xz yz.
#ifndef GRANVISC_RHEOLOGY_BATCH_HPP
#define GRANVISC_RHEOLOGY_BATCH_HPP

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "constants.hpp"
#include "friction.hpp"
#include "lode.hpp"
#include "viscosity.hpp"
#include "yield_surface.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define GRANVISC_BATCH_DISPATCH 1
#include <immintrin.h>
#define GRANVISC_BATCH_INLINE inline __attribute__((always_inline))
#else
#define GRANVISC_BATCH_DISPATCH 0
#define GRANVISC_BATCH_INLINE inline
#endif

namespace granvisc {
namespace rheology {

/// Which instruction set the batch loop uses on this CPU (for reports and benchmarks).
enum class BatchIsa { baseline, avx2, avx512 };

inline const char* to_string(BatchIsa i) {
    return i == BatchIsa::avx512 ? "avx512" : (i == BatchIsa::avx2 ? "avx2+fma" : "baseline");
}

namespace detail {

/// The range of p [Pa] and of g = k ||D|| (friction.hpp) in which the vector loop evaluates a
/// mu(I) law's fractions: with coefficients in [batch_law_coefficient_lo, _hi] no product in them
/// over- or underflows there. A cell outside it (p = 0 excepted) takes the scalar kernel.
constexpr double batch_law_lo = 1e-50, batch_law_hi = 1e50;
/// The range of a mu(I) law's coefficients (mu_s, mu_2, mu_d, mu_inf unless 0, I_0, I_1^N, alpha,
/// beta, k, rho) for which the vector loop takes the law; outside it the scalar kernel does.
constexpr double batch_law_coefficient_lo = 1e-20, batch_law_coefficient_hi = 1e20;
/// Matsuoka-Nakai under a mu(I) law: the largest friction coefficient the vector loop takes (its
/// start and steps are checked up to it; towards mu = 1 the cubic's root nears a double root and
/// needs more steps). Cells with a larger mu take the scalar kernel.
constexpr double batch_mn_mu_max = 0.8;

/// The start of the MN iteration, zeta0 = P2(mu^2) W(q P1(mu^2)) (batch.hpp's header).
struct MnStart {
    double w[6] = {0, 0, 0, 0, 0, 0};  ///< W(u) = sum w_i u^i, u = q P1
    double p1[3] = {0, 0, 0};          ///< P1(m2) = sum p1_i m2^i ~ 1 / (a x_max beta^(3/2))
    double p2[3] = {0, 0, 0};          ///< P2(m2) ~ sqrt(beta), beta = b / a
};

/// zeta0 for the cubic's q = k j and mu^2.
GRANVISC_BATCH_INLINE double mn_start_value(const MnStart& s, double q, double m2) {
    const double p1 = s.p1[0] + m2 * (s.p1[1] + m2 * s.p1[2]), p2 = s.p2[0] + m2 * (s.p2[1] + m2 * s.p2[2]);
    const double u = q * p1, *w = s.w;
    return p2 * (w[0] + u * (w[1] + u * (w[2] + u * (w[3] + u * (w[4] + u * w[5])))));
}

/// Per-model constants of the vectorised loop.
struct BatchConstants {
    Surface surface = Surface::drucker_prager;
    FrictionLaw law = FrictionLaw::constant;  ///< constant for von Mises (no friction)
    double mu = 0;     ///< MC, MN with constant friction: mu limited to mu_limit (DP's is in c_eta)
    double c_eta = 0;  ///< DP (constant friction): mu / (2 rho); von Mises: tau_y / (2 rho); else 1 / (2 rho)
    double nu_min = 0, nu_max = 0, p_min = 0, floor = 0;
    double n2_lo = cubic_safe_norm2_lo, n2_hi = cubic_safe_norm2_hi;  ///< ||D||^2 range of the vector path
    MnCalibration calibration = MnCalibration::isochoric;
    MatsuokaNakaiCubic mn;    ///< MN cubic for constant friction
    MnStart mn_start;         ///< MN: the start of the Halley steps
    int mn_steps = 0;         ///< MN: Halley steps after the start
    FrictionParams friction;  ///< mu(I) laws: the coefficients
    double i_scale = 0;       ///< mu(I) laws: k of I = k ||D|| / sqrt(p)
    MuRational rational{};    ///< mu(I) laws: R(I) at x = ||D||^2, y = p (DP: num times 1 / (2 rho))
    double mu_scale = 0;      ///< mu(I) laws: the factor c on num (DP 1 / (2 rho), else 1)
    double switch_scale = 0;  ///< regularised: (I_1^N / k)^2 (regularised_switch_scale)
    double low_offset = 0;    ///< regularised: beta = alpha / mu(I_1^N)^2
    double mu_max = 0;        ///< MN under mu(I): the largest mu of the vector path
    double law_lo = batch_law_lo, law_hi = batch_law_hi;  ///< the law's range of p, as members (batch_clamp)
    /// n2_lo 2^-60, added to every ||D||^2 before its root is taken (stage_norm): it leaves a
    /// ||D||^2 above n2_lo unchanged (less than half an ulp) and makes 0 (at rest) positive
    double n2_eps = cubic_safe_norm2_lo / 1152921504606846976.0;
};

/// |tr D| / ||dev D|| above which a cell takes the scalar path. The batch computes the mean normal
/// component tr(D) / 3 without a division, as tr(D) RN(1/3), within one ulp of the per-cell
/// kernel's tr(D) / 3.0; for |tr D| <= 16 ||dev D|| that ulp moves dev(D) by at most
/// 2^-52 (16 / 3) ||dev D|| (5 ulp of ||dev D||, the size of the per-cell kernel's own rounding of
/// dev D), so both entry points agree to round-off (1e-13, the tests check, traces included).
constexpr double batch_trace_ratio_max = 16.0;

/// dev(D) of a cell, its trace and ||dev D||^2 (eq. 8): the per-cell kernel's deviator() and
/// norm_squared() on the cell's components, with the mean tr(D) RN(1/3) (batch_trace_ratio_max).
GRANVISC_BATCH_INLINE Sym3 batch_deviator(double xx, double yy, double zz, double xy, double xz, double yz, double& tr,
                                          double& n2) {
    const Sym3 d{xx, yy, zz, xy, xz, yz};
    tr = trace(d);
    const Sym3 s = deviator(d, tr * (1.0 / 3.0));
    n2 = norm_squared(s);
    return s;
}

/// The lower bound of ||dev D||^2 on the vector path: the larger of n2_lo and
/// (tr D / batch_trace_ratio_max)^2, so that one comparison checks both (a NaN trace gives n2_lo,
/// and ||dev D||^2 is NaN then).
GRANVISC_BATCH_INLINE double batch_norm2_lo(const BatchConstants& c, double tr) {
    const double t = tr * (1.0 / batch_trace_ratio_max), t2 = t * t;
    return t2 > c.n2_lo ? t2 : c.n2_lo;
}

/// c + ln(a / b) / 2 for a and b in [2^-1000, 2^1000], branch-free and without a library call,
/// so that it vectorises. a / b = 2^k z, with k the integer nearest to log2(a / b) as the bit
/// patterns approximate it, ((bits(a) - bits(b)) + 2^51) >> 52 (a pattern's mantissa m stands for
/// log2(1 + m), within 0.0861), so that z lies in [0.666, 1.502]; ln z = 2 atanh(s) with
/// s = (a 2^-k - b) / (a 2^-k + b) (its numerator exact), |s| <= 0.2004, and atanh(s) = s + s^3 Q(s^2),
/// Q of degree 6 from the Chebyshev fit on [0, 0.0402] (relative error below 6e-17); k ln2 / 2 in
/// two parts (fdlibm's ln 2, halved: k times the upper part is exact). For c = 0 within 2 ulp of
/// ln(a / b) / 2 (tested, measured 1.7); otherwise within 2 ulp of the larger of |c| and the logarithm.
GRANVISC_BATCH_INLINE double batch_half_log_ratio(double a, double b, double c) {
    std::uint64_t ia, ib;
    std::memcpy(&ia, &a, sizeof a);
    std::memcpy(&ib, &b, sizeof b);
    // the top 12 bits of kb: k + 2048 (the offset 2^63 makes them non-negative); ia - kb is then
    // the pattern of -(a 2^-k), and (kb >> 52) in the mantissa of 2^52 gives 2^52 + 2048 + k
    const std::uint64_t kb = ((ia + 0x8008000000000000ULL) - ib) & 0xfff0000000000000ULL;
    const std::uint64_t zn_bits = ia - kb, e_bits = (kb >> 52) | 0x4330000000000000ULL;
    double zn, e;
    std::memcpy(&zn, &zn_bits, sizeof zn);
    std::memcpy(&e, &e_bits, sizeof e);
    e -= 4503599627372544.0;
    const double s = (zn + b) / (zn - b), z = s * s;
    const double q =
        3.333333333333347e-01 +
        z * (1.9999999999662668e-01 +
             z * (1.4285714419723206e-01 +
                  z * (1.1111091184738706e-01 +
                       z * (9.092316002711916e-02 + z * (7.641586660148864e-02 + z * 7.561647604307051e-02)))));
    const double h_hi = 3.46573590184561908245e-01, h_lo = 9.54107464635293850011e-11;
    return (e * h_hi + s) + ((s * z) * q + (e * h_lo + c));
}

/// Does the cell need the scalar path (||D|| too small or too large, 0, NaN, a large trace; under
/// a mu(I) law p or k ||D|| outside batch_law_lo ... _hi, or under MN a mu above mu_max)?
/// Evaluated after the vector loop for the cells of a block in which the loop found any; with a
/// margin of 1e-12 at the bounds of computed values, so that a cell the loop left out is never
/// kept because a few ulp differ here (FMA contraction in the loop).
inline bool needs_scalar(const BatchConstants& c, const double* d, double p) {
    double tr, n2;
    batch_deviator(d[0], d[1], d[2], d[3], d[4], d[5], tr, n2);
    if (!(n2 > (1.0 + 1e-12) * batch_norm2_lo(c, tr) && n2 < (1.0 - 1e-12) * c.n2_hi)) return true;
    if (c.law == FrictionLaw::constant) return false;
    const double pp = p > c.p_min ? p : c.p_min;
    if (!(pp > 0.0)) return false;                                 // no pressure: nu = nu_min on the vector path too
    if (!(pp >= batch_law_lo && pp <= batch_law_hi)) return true;  // k ||D|| is in range by n2_lo, n2_hi
    if (c.surface != Surface::matsuoka_nakai) return false;
    const double i = c.i_scale * std::sqrt(n2) / std::sqrt(pp);
    return !(friction_coefficient(c.friction, i) < (1.0 - 1e-12) * c.mu_max);
}

/// Cells per call of the vector loops (their buffers live on the stack, in L1).
constexpr std::size_t batch_block = 128;

/// The per-block buffers between the stages.
struct BatchBuffers {
    double c[6][batch_block];   ///< the cells' components (structure of arrays)
    double scale[batch_block];  ///< nu / y: p / (2 rho ||D||) (DP, vM: nu itself); +inf at rest
    double ir[batch_block];     ///< 1 / ||D||
    double j[batch_block];      ///< I3(D^) of the unit-norm deviator, in [-j_max, j_max]
    double c3[batch_block];     ///< cos(3 theta) (MC)
    double ct[batch_block];     ///< MC: the start of cos(theta); MN: zeta before its last Halley step
    double mn[batch_block];     ///< mu(I) laws: mu's numerator (MN: mu itself)
    double md[batch_block];     ///< mu(I) laws: mu's denominator
};

/// x limited to [lo, hi] (NaN gives lo): one max and one min for bounds the compiler does not
/// know (constant bounds GCC folds into compares and blends).
GRANVISC_BATCH_INLINE double batch_clamp(double x, double lo, double hi) {
    const double y = x > lo ? x : lo;
    return y < hi ? y : hi;
}

/// A mu(I) law's fraction mu = num / den (friction.hpp) at x = ||D||^2 and y = p, both within the
/// law's range: w = sqrt(x y); for the regularised law the branch from x >= (I_1^N / k)^2 y, beta + L
/// from batch_half_log_ratio, and one square root for either branch (w above I_1^N, the low
/// branch's den below). Every lane computes both branches, and GCC may take the square root of
/// each before it selects (it did so for AVX-512): so the logarithm's argument is max(a, x), which
/// keeps L >= 0 and den2 > 0 on the upper branch too, where its value is not taken.
template <FrictionLaw L>
GRANVISC_BATCH_INLINE MuFraction batch_mu(const BatchConstants& c, double x, double y) {
    if (L == FrictionLaw::mu_i) return fraction_at<false>(c.rational, x, y, std::sqrt(x * y));
    const double a = c.switch_scale * y;  // (I_1^N / k)^2 y: I < I_1^N where a > x
    const bool upper = regularised_upper(x, a);
    const double a_low = a > x ? a : x;  // a on the low branch; on the upper one L = 0
    const MuLowBranch lo =
        regularised_low(c.friction, batch_half_log_ratio(a_low, x, c.low_offset), c.i_scale, c.mu_scale);
    const double w = std::sqrt(upper ? x * y : lo.den2);
    const MuFraction hi = fraction_at<true>(c.rational, x, y, w);
    return {upper ? hi.num : lo.num, upper ? hi.den : w};
}

/// Stage 1, every surface: ||D|| (eq. 8), the pressure floor, the strain-rate floor, the cells
/// that must take the scalar path (returns whether there are any), and under a mu(I) law the
/// friction coefficient (batch_mu): DP its viscosity, nu = p num / (||D|| den); MC mu's fraction,
/// mu limited to mu_limit; MN mu itself (one division), limited to mu_max. Under a law p is limited
/// to the law's range (||D|| lies in it by the model's range of ||D||^2, to which a cell outside
/// it is limited here, k in range), so that every fraction stays finite; a cell whose p was outside
/// it, or (MN) whose mu exceeds mu_max, is flagged - p = 0 excepted, whose nu is nu_min whatever mu.
/// Every lane computes from safe values, whichever side of a select it stands on: OpenFOAM traps
/// invalid operations, division by zero and overflow, and GCC (-fno-trapping-math) may evaluate an
/// operation on each candidate of a select and choose afterwards. So r = sqrt(||D||^2 + n2_eps) > 0
/// (the same value above n2_lo), and the unit deviator S / r of stage 2 has a norm of at most 1 in
/// every lane (no cube of a huge one); the law takes ||D||^2 limited to [n2_lo, n2_hi] and p to
/// [law_lo, law_hi], and nu's product p limited to [0, law_hi]. For finite D and p up to 1e150 Pa
/// no lane raises an exception (tests/rheology/test_batch_fpe.cpp).
template <Surface S, FrictionLaw L>
GRANVISC_BATCH_INLINE bool stage_norm(const BatchConstants& c, BatchBuffers& b, const double* __restrict p,
                                      std::size_t n) {
    const bool lode = S == Surface::mohr_coulomb || S == Surface::matsuoka_nakai;
    const bool law = L != FrictionLaw::constant;
    double any = 0.0;  // 1 once a cell is flagged (a double: SSE2 vectorises the loop with it)
    const double inf = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        double tr, n2;
        const Sym3 sd = batch_deviator(b.c[0][i], b.c[1][i], b.c[2][i], b.c[3][i], b.c[4][i], b.c[5][i], tr, n2);
        // ||D||^2 + n2_eps: the same value above n2_lo (the bounds say the same of it), and > 0
        const double x0 = n2 + c.n2_eps;
        const bool ok = x0 > batch_norm2_lo(c, tr) && x0 < c.n2_hi;  // false for NaN too
        bool keep = ok;
        const double kept = ok ? 1.0 : 0.0;  // constant friction: `any` from a double (GCC 12 vectorises MN so)
        // r = ||D|| where ok; in every lane r > 0 and S / r has a norm of at most 1, with no select
        // (GCC may evaluate an operation on each candidate of a select); the law takes ||D||^2
        // limited to [n2_lo, n2_hi]
        const double r = std::sqrt(x0), xl = batch_clamp(x0, c.n2_lo, c.n2_hi);
        const double pp = p[i] > c.p_min ? p[i] : c.p_min;
        // the pressure in nu's product: pp itself on the vector path; under a law limited to
        // [0, law_hi], so that a flagged cell (p above the range, ||D|| below it) cannot overflow
        const double pv = law ? batch_clamp(pp, 0.0, c.law_hi) : pp;
        double scale = 0.0;
        if (law) {
            const double y = pv > c.law_lo ? pv : c.law_lo;  // p limited to the law's range
            bool in_range = y == pp;
            const MuFraction m = batch_mu<L>(c, xl, y);
            if (S == Surface::drucker_prager) {
                scale = pv * m.num / (r * m.den);  // 1 / (2 rho) is in num
            } else if (S == Surface::matsuoka_nakai) {
                const double mu = m.num / m.den;
                in_range = in_range & !(mu > c.mu_max);
                b.mn[i] = mu < c.mu_max ? mu : c.mu_max;
            } else {
                const double lim = mu_limit * m.den;  // lode_surface_mu (MC)
                b.mn[i] = m.num > lim ? lim : m.num;
                b.md[i] = m.den;
            }
            keep = keep & (in_range | (pp == 0.0));  // p = 0: nu = nu_min whatever mu
        }
        if (!law || S != Surface::drucker_prager) {
            const double ir = 1.0 / r;
            scale = (S == Surface::von_mises ? 1.0 : pv) * c.c_eta * ir;
            if (lode) b.ir[i] = ir;
        }
        scale = r <= c.floor ? inf : scale;  // at rest by the strain-rate floor: nu_max
        b.scale[i] = scale;
        any = law ? (keep ? any : 1.0) : (kept != 0.0 ? any : 1.0);
        if (lode) {
            b.c[0][i] = sd.xx;  // the deviator, for stage 2
            b.c[1][i] = sd.yy;
            b.c[2][i] = sd.zz;
        }
    }
    return any != 0.0;
}

/// The unit-norm deviator S^ = S / ||S|| of cell i of the block.
GRANVISC_BATCH_INLINE Sym3 batch_unit_deviator(const BatchBuffers& bf, std::size_t i) {
    return bf.ir[i] * Sym3{bf.c[0][i], bf.c[1][i], bf.c[2][i], bf.c[3][i], bf.c[4][i], bf.c[5][i]};
}

/// Cells per group of the discriminant loop: a group is recomputed when any of its cells needs it.
constexpr std::size_t batch_group = 8;

/// Stage 2, MC and MN: j = I3(S^) of the unit-norm deviator S^ = S / ||S|| (eq. 12); for MC
/// also cos(3 theta): sqrt(1 - sin^2) (a few ulp) where |sin(3 theta)| < 0.99, and from the
/// discriminant for the others, computed group by group (8 cells) for the groups that hold
/// such a cell, so that the cells near +-30 deg pay for it, in vector loops.
template <Surface S>
GRANVISC_BATCH_INLINE void stage_invariants(BatchBuffers& bf, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
        const double j = lode_j(batch_unit_deviator(bf, i), 1.0, 1.0);
        bf.j[i] = j;
        if (S == Surface::mohr_coulomb) bf.c3[i] = lode_cos3_from_sin3(j * (1.0 / j_max));
    }
    if (S != Surface::mohr_coulomb) return;
    const double from = discriminant_from * j_max;
    for (std::size_t i0 = 0; i0 < n; i0 += batch_group) {
        const std::size_t m = n - i0 < batch_group ? n - i0 : batch_group;
        unsigned any = 0;
        for (std::size_t l = 0; l < m; ++l) any |= std::fabs(bf.j[i0 + l]) >= from ? 1u : 0u;
        if (!any) continue;
        for (std::size_t l = 0; l < m; ++l) {
            const std::size_t i = i0 + l;
            const double c3 = lode_cos3_from_discriminant(discriminant<true>(batch_unit_deviator(bf, i)), 1.0);
            bf.c3[i] = std::fabs(bf.j[i]) >= from ? c3 : bf.c3[i];
        }
    }
}

/// The MN cubic of cell i: that of the cell's mu under a mu(I) law, the model's (a reference:
/// no copy in the loop) with constant friction.
template <FrictionLaw L>
struct BatchMnCubic {
    GRANVISC_BATCH_INLINE static MatsuokaNakaiCubic at(const BatchConstants& c, const BatchBuffers& b, std::size_t i) {
        return MatsuokaNakaiCubic(b.mn[i], c.calibration);
    }
};
template <>
struct BatchMnCubic<FrictionLaw::constant> {
    GRANVISC_BATCH_INLINE static const MatsuokaNakaiCubic& at(const BatchConstants& c, const BatchBuffers&,
                                                              std::size_t) {
        return c.mn;
    }
};

/// Stage 3: y(theta, mu) and the cap, nu = clamp(scale y, nu_min, nu_max). For MC and MN the
/// start of the iteration is a loop of its own (shorter loops overlap more cells); the last step
/// and y share one division.
template <Surface S, FrictionLaw L, int MnSteps>
GRANVISC_BATCH_INLINE void stage_radius(const BatchConstants& c, BatchBuffers& b, double* __restrict nu,
                                        std::size_t n) {
    if (S == Surface::mohr_coulomb)
        for (std::size_t i = 0; i < n; ++i) b.ct[i] = lode_cos_start(1.0 - b.c3[i]);
    if (S == Surface::matsuoka_nakai)
        for (std::size_t i = 0; i < n; ++i) {
            const MatsuokaNakaiCubic& m = BatchMnCubic<L>::at(c, b, i);
            const double q = m.k * b.j[i];
            b.ct[i] = mn_halley(m, q, mn_start_value(c.mn_start, q, m.mu * m.mu), MnSteps - 1);  // the last: below
        }
    for (std::size_t i = 0; i < n; ++i) {
        double v;
        if (S == Surface::von_mises || S == Surface::drucker_prager) {
            v = b.scale[i];
        } else if (S == Surface::matsuoka_nakai) {
            // the last Halley step and y = mu / zeta share one division: y = mu den / (zeta den - num)
            const MatsuokaNakaiCubic& m = BatchMnCubic<L>::at(c, b, i);
            const double z = b.ct[i];
            const HalleyStep h = mn_halley_step(m, m.k * b.j[i], z);
            v = b.scale[i] * (m.mu * h.den / (z * h.den - h.num));
        } else {  // Mohr-Coulomb
            // lode_cos_sin's start and one Newton step, c = N / F with F = 12 c0^2 - 3 in [6, 9],
            // N = c0 F - f(c0); then sin(theta) = s3 F^2 / W, W = 4 N^2 - F^2 >= 2 F^2, and eq. 28
            // on the three fractions: the step, mu and y share one division.
            const double s3 = b.j[i] * (1.0 / j_max), c0 = b.ct[i];
            const double F = lode_cos_cubic_slope(c0), N = c0 * F - lode_cos_cubic(c0, b.c3[i]);
            const double mu_num = L == FrictionLaw::constant ? c.mu : b.mn[i];
            const double mu_den = L == FrictionLaw::constant ? 1.0 : b.md[i];
            v = b.scale[i] * mohr_coulomb_radius(mu_num, mu_den, s3 * (F * F), lode_sin_den(N, F), N, F);
        }
        nu[i] = viscosity_cap(v, c.nu_min, c.nu_max);
    }
}

/// Cells (6 doubles each) to components (structure of arrays): the loads of the vector loops.
/// GCC 12 does not vectorise a stride-6 access; with AVX2 four cells are transposed in
/// registers (two 128-bit lane exchanges and two unpacks per pair of components).
inline void batch_transpose(const double* __restrict d, BatchBuffers& b, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
        for (int m = 0; m < 6; ++m) b.c[m][i] = d[6 * i + m];
}
#if GRANVISC_BATCH_DISPATCH
__attribute__((target("avx2"))) inline void batch_transpose_avx2(const double* __restrict d, BatchBuffers& b,
                                                                 std::size_t n) {
    std::size_t i = 0;
    for (; i + 4 <= n; i += 4) {
        const double* q = d + 6 * i;  // cells i .. i+3: 24 doubles
        const __m256d v0 = _mm256_loadu_pd(q), v1 = _mm256_loadu_pd(q + 4), v2 = _mm256_loadu_pd(q + 8);
        const __m256d v3 = _mm256_loadu_pd(q + 12), v4 = _mm256_loadu_pd(q + 16), v5 = _mm256_loadu_pd(q + 20);
        const __m256d a = _mm256_permute2f128_pd(v0, v3, 0x20), bb = _mm256_permute2f128_pd(v0, v3, 0x31);
        const __m256d c = _mm256_permute2f128_pd(v1, v4, 0x20), e = _mm256_permute2f128_pd(v1, v4, 0x31);
        const __m256d f = _mm256_permute2f128_pd(v2, v5, 0x20), g = _mm256_permute2f128_pd(v2, v5, 0x31);
        _mm256_storeu_pd(&b.c[0][i], _mm256_unpacklo_pd(a, e));   // xx of cells i, i+1, i+2, i+3
        _mm256_storeu_pd(&b.c[1][i], _mm256_unpackhi_pd(a, e));   // yy
        _mm256_storeu_pd(&b.c[2][i], _mm256_unpacklo_pd(bb, f));  // zz
        _mm256_storeu_pd(&b.c[3][i], _mm256_unpackhi_pd(bb, f));  // xy
        _mm256_storeu_pd(&b.c[4][i], _mm256_unpacklo_pd(c, g));   // xz
        _mm256_storeu_pd(&b.c[5][i], _mm256_unpackhi_pd(c, g));   // yz
    }
    for (; i < n; ++i)
        for (int m = 0; m < 6; ++m) b.c[m][i] = d[6 * i + m];
}
#endif

/// One block of at most batch_block cells through the stages; returns whether any cell needs
/// the scalar path. Separate loops, each short, let the processor overlap many cells' long
/// chains of square roots and divisions (one fused loop is latency-bound).
template <Surface S, FrictionLaw L, int MnSteps, bool Avx2>
GRANVISC_BATCH_INLINE bool batch_loop(const BatchConstants& c_in, const double* __restrict d,
                                      const double* __restrict p, double* __restrict nu, std::size_t n) {
    const BatchConstants c = c_in;  // a local copy: the stores cannot alias the constants
    BatchBuffers b;
#if GRANVISC_BATCH_DISPATCH
    if (Avx2) batch_transpose_avx2(d, b, n);
    else batch_transpose(d, b, n);
#else
    batch_transpose(d, b, n);
#endif
    const bool any = stage_norm<S, L>(c, b, p, n);
    if (S == Surface::mohr_coulomb || S == Surface::matsuoka_nakai) stage_invariants<S>(b, n);
    stage_radius<S, L, MnSteps>(c, b, nu, n);
    return any;
}

/// What a block's vector loop leaves to the scalar kernel: no cell, the cells needs_scalar
/// flags, or every cell (a surface without a vector loop).
enum class BatchRest { none, flagged, all };

/// The surfaces batch_any_surface has a vector loop for; any other goes through the scalar kernel.
constexpr bool has_vector_loop(Surface s) {
    return s == Surface::drucker_prager || s == Surface::von_mises || s == Surface::mohr_coulomb ||
           s == Surface::matsuoka_nakai;
}

/// The law a surface's loop is instantiated for: von Mises has none (its constants say constant).
constexpr FrictionLaw batch_law(Surface s, FrictionLaw l) {
    return s == Surface::von_mises ? FrictionLaw::constant : l;
}

/// Each loop (surface, law, Halley steps) once per instruction set, out of line: one function per
/// loop keeps each within the compiler's inlining limits, so that every primitive is inlined and
/// the loops vectorise.
struct BatchBaseline {
    template <Surface S, FrictionLaw L, int MnSteps>
    __attribute__((noinline)) static bool loop(const BatchConstants& c, const double* d, const double* p, double* nu,
                                               std::size_t n) {
        return batch_loop<S, L, MnSteps, false>(c, d, p, nu, n);
    }
};
#if GRANVISC_BATCH_DISPATCH
struct BatchAvx2 {
    template <Surface S, FrictionLaw L, int MnSteps>
    __attribute__((noinline, target("avx2,fma"))) static bool loop(const BatchConstants& c, const double* d,
                                                                   const double* p, double* nu, std::size_t n) {
        return batch_loop<S, L, MnSteps, true>(c, d, p, nu, n);
    }
};
struct BatchAvx512 {
    template <Surface S, FrictionLaw L, int MnSteps>
    __attribute__((noinline, target("avx512f,avx512dq,avx512vl,fma"))) static bool loop(const BatchConstants& c,
                                                                                        const double* d,
                                                                                        const double* p, double* nu,
                                                                                        std::size_t n) {
        return batch_loop<S, L, MnSteps, true>(c, d, p, nu, n);
    }
};
#endif

template <class Isa, Surface S, int MnSteps>
inline BatchRest batch_block_rest(const BatchConstants& c, const double* d, const double* p, double* nu,
                                  std::size_t n) {
    bool any = false;
    switch (c.law) {
        case FrictionLaw::constant: any = Isa::template loop<S, FrictionLaw::constant, MnSteps>(c, d, p, nu, n); break;
        case FrictionLaw::mu_i:
            any = Isa::template loop<S, batch_law(S, FrictionLaw::mu_i), MnSteps>(c, d, p, nu, n);
            break;
        case FrictionLaw::mu_i_regularised:
            any = Isa::template loop<S, batch_law(S, FrictionLaw::mu_i_regularised), MnSteps>(c, d, p, nu, n);
            break;
    }
    return any ? BatchRest::flagged : BatchRest::none;
}

/// One block through the vector loop of c.surface and c.law on instruction set Isa. A surface
/// without one (has_vector_loop) gets NaN and BatchRest::all: the caller evaluates every cell
/// with the scalar kernel.
template <class Isa>
inline BatchRest batch_any_surface(const BatchConstants& c, const double* d, const double* p, double* nu,
                                   std::size_t n) {
    switch (c.surface) {
        case Surface::drucker_prager: return batch_block_rest<Isa, Surface::drucker_prager, 0>(c, d, p, nu, n);
        case Surface::mohr_coulomb: return batch_block_rest<Isa, Surface::mohr_coulomb, 0>(c, d, p, nu, n);
        case Surface::matsuoka_nakai:  // the Halley steps as a constant: no inner loop
            switch (c.mn_steps) {
                case 1: return batch_block_rest<Isa, Surface::matsuoka_nakai, 1>(c, d, p, nu, n);
                case 2: return batch_block_rest<Isa, Surface::matsuoka_nakai, 2>(c, d, p, nu, n);
                case 3: return batch_block_rest<Isa, Surface::matsuoka_nakai, 3>(c, d, p, nu, n);
                default: return batch_block_rest<Isa, Surface::matsuoka_nakai, 4>(c, d, p, nu, n);
            }
        case Surface::von_mises: return batch_block_rest<Isa, Surface::von_mises, 0>(c, d, p, nu, n);
        default: break;  // a surface without a vector loop
    }
    for (std::size_t i = 0; i < n; ++i) nu[i] = std::numeric_limits<double>::quiet_NaN();
    return BatchRest::all;
}

inline BatchRest batch_baseline(const BatchConstants& c, const double* d, const double* p, double* nu, std::size_t n) {
    return batch_any_surface<BatchBaseline>(c, d, p, nu, n);
}
#if GRANVISC_BATCH_DISPATCH
inline BatchRest batch_avx2(const BatchConstants& c, const double* d, const double* p, double* nu, std::size_t n) {
    return batch_any_surface<BatchAvx2>(c, d, p, nu, n);
}
inline BatchRest batch_avx512(const BatchConstants& c, const double* d, const double* p, double* nu, std::size_t n) {
    return batch_any_surface<BatchAvx512>(c, d, p, nu, n);
}
#endif

/// Whether the vector loop takes this friction law: every coefficient within
/// [batch_law_coefficient_lo, _hi] (mu_inf may be 0), so that its fractions stay in range.
inline bool batch_law_coefficients_ok(const ViscosityParams& prm) {
    const FrictionParams& f = prm.friction;
    auto in = [](double v) { return v >= batch_law_coefficient_lo && v <= batch_law_coefficient_hi; };
    bool ok = in(f.mu_s) && in(f.i_0) && in(inertial_number_scale(f)) && in(prm.rho);
    if (f.law == FrictionLaw::mu_i) ok = ok && in(f.mu_2);
    if (f.law == FrictionLaw::mu_i_regularised)
        ok = ok && in(f.mu_d) && (f.mu_inf == 0.0 || in(f.mu_inf)) && in(f.alpha_reg) && in(f.i_1n) &&
             in(regularised_low_offset(f));
    return ok;
}

inline BatchIsa best_batch_isa() {
#if GRANVISC_BATCH_DISPATCH
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl"))
        return BatchIsa::avx512;
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return BatchIsa::avx2;
#endif
    return BatchIsa::baseline;
}

}  // namespace detail

/// Evaluates a ViscosityModel over arrays of cells. Construct once per field update (it builds
/// the MN start polynomial and picks the instruction set), then call it on blocks of cells.
class ViscosityBatch {
public:
    explicit ViscosityBatch(const ViscosityModel& model) : ViscosityBatch(model, detail::best_batch_isa()) {}

    /// The same with a chosen instruction set (benchmarks, tests); an unsupported one is lowered.
    ViscosityBatch(const ViscosityModel& model, BatchIsa isa) : model_(model) {
        const BatchIsa best = detail::best_batch_isa();
        isa_ = static_cast<int>(isa) <= static_cast<int>(best) ? isa : best;
        const ViscosityParams& prm = model.params();
        const FrictionParams& f = prm.friction;
        detail::BatchConstants& c = consts_;
        c.surface = prm.surface;
        c.law = prm.surface == Surface::von_mises ? FrictionLaw::constant : f.law;
        c.nu_min = prm.nu_min;
        c.nu_max = prm.nu_max;
        c.p_min = prm.p_min;
        c.floor = prm.strain_rate_floor;
        c.calibration = prm.mn_calibration;
        c.friction = f;
        if (c.law != FrictionLaw::constant) {
            c.i_scale = inertial_number_scale(f);
            c.mu_scale = prm.surface == Surface::drucker_prager ? 1.0 / (2.0 * prm.rho) : 1.0;
            c.rational = mu_rational(f, c.i_scale, c.mu_scale);
        }
        if (c.law == FrictionLaw::mu_i_regularised) {
            c.switch_scale = regularised_switch_scale(f, c.i_scale);
            c.low_offset = regularised_low_offset(f);
        }
        const double mu = model.constant_mu();
        if (prm.surface == Surface::drucker_prager || prm.surface == Surface::von_mises) {
            const double y =
                prm.surface == Surface::von_mises ? prm.tau_y : (c.law == FrictionLaw::constant ? mu : 1.0);
            c.c_eta = y / (2.0 * prm.rho);
            c.n2_lo = quadratic_safe_norm2_lo;  // no cubic invariant: the scalar kernel's own range
            c.n2_hi = quadratic_safe_norm2_hi;
        } else {
            c.mu = lode_surface_mu(mu);
            c.c_eta = 1.0 / (2.0 * prm.rho);
        }
        if (c.law != FrictionLaw::constant) {  // g = k ||D|| within [batch_law_lo, batch_law_hi]
            const double lo = detail::batch_law_lo / c.i_scale, hi = detail::batch_law_hi / c.i_scale;
            c.n2_lo = lo * lo > c.n2_lo ? lo * lo : c.n2_lo;
            c.n2_hi = hi * hi < c.n2_hi ? hi * hi : c.n2_hi;
        }
        c.n2_eps = c.n2_lo / 1152921504606846976.0;  // 2^-60
        // a surface without a vector loop, and a law with extreme coefficients, take the scalar kernel
        vector_ = detail::has_vector_loop(prm.surface) &&
                  (c.law == FrictionLaw::constant || detail::batch_law_coefficients_ok(prm));
        if (prm.surface == Surface::matsuoka_nakai && vector_) vector_ = build_mn_start();
    }

    /// nu[i] = model.kinematic_viscosity(d[i], p[i]) for i < n [m^2/s]; d[i] in 1/s, p[i] in Pa.
    void operator()(const Sym3* d, const double* p, double* nu, std::size_t n) const {
        const double* dd = reinterpret_cast<const double*>(d);  // no d[0] for n = 0
        static_assert(sizeof(Sym3) == 6 * sizeof(double), "Sym3 is 6 contiguous doubles");
        if (!vector_) {
            for (std::size_t i = 0; i < n; ++i) nu[i] = model_.kinematic_viscosity(d[i], p[i]);
            return;
        }
        const std::size_t block = detail::batch_block;
        for (std::size_t i0 = 0; i0 < n; i0 += block) {
            const std::size_t m = n - i0 < block ? n - i0 : block;
            const detail::BatchRest rest = run(dd + 6 * i0, p + i0, nu + i0, m);
            if (rest == detail::BatchRest::none) continue;
            for (std::size_t i = i0; i < i0 + m; ++i)
                if (rest == detail::BatchRest::all || detail::needs_scalar(consts_, dd + 6 * i, p[i]))
                    nu[i] = model_.kinematic_viscosity(d[i], p[i]);
        }
    }

    /// The instruction set the loop runs on.
    BatchIsa isa() const { return isa_; }
    /// Whether the cells go through the vectorised loop (false: MN with mu -> 1, a mu(I) law with
    /// coefficients outside [1e-20, 1e20], or a surface without a vector loop: has_vector_loop).
    bool vectorised() const { return vector_; }
    /// MN: the Halley steps after the start (0 for the other surfaces).
    int mn_steps() const { return consts_.mn_steps; }
    /// MN under a mu(I) law: the largest friction coefficient of the vector path (0 otherwise).
    double mn_mu_max() const { return consts_.mu_max; }
    /// The constants of the vector loop (for tests that run detail::batch_baseline and its kin).
    const detail::BatchConstants& constants() const { return consts_; }

private:
    detail::BatchRest run(const double* d, const double* p, double* nu, std::size_t n) const {
#if GRANVISC_BATCH_DISPATCH
        if (isa_ == BatchIsa::avx512) return detail::batch_avx512(consts_, d, p, nu, n);
        if (isa_ == BatchIsa::avx2) return detail::batch_avx2(consts_, d, p, nu, n);
#endif
        return detail::batch_baseline(consts_, d, p, nu, n);
    }

    /// The coefficients c of the polynomial sum c_i x^i of degree n - 1 through (x_i, y_i):
    /// Newton's divided differences, then expanded to monomials.
    static void interpolate(const double* x, const double* y, int n, double* c) {
        double dd[6] = {0, 0, 0, 0, 0, 0};
        for (int i = 0; i < n; ++i) dd[i] = y[i];
        for (int l = 1; l < n; ++l)
            for (int i = n - 1; i >= l; --i) dd[i] = (dd[i] - dd[i - 1]) / (x[i] - x[i - l]);
        for (int i = 0; i < n; ++i) c[i] = 0.0;
        c[0] = dd[n - 1];
        for (int i = n - 2; i >= 0; --i) {  // c(x) <- c(x) (x - x_i) + dd_i
            for (int l = n - 1; l >= 1; --l) c[l] = c[l - 1] - x[i] * c[l];
            c[0] = -x[i] * c[0] + dd[i];
        }
    }

    /// The MN start over the model's range of mu (one value with constant friction; mu(I):
    /// [mu_s, mu_2] or, regularised, [0, ...], at most batch_mn_mu_max): W through the root of
    /// w^3 - w = x (the one near 1) at the 6 Chebyshev nodes of [-x_max, x_max], x = q / (a
    /// beta^(3/2)), beta = b / a; P1 = 1 / (a beta^(3/2) x_max) and P2 = sqrt(beta) through 3
    /// Chebyshev nodes of the range of mu^2; then the fewest Halley steps (1-4) that reach 1e-14
    /// of the scalar root at 257 values of t = j / j_max in [-1, 1] (mu(I): 33, and 5 of mu). Returns false
    /// when 4 steps are not enough.
    bool build_mn_start() {
        detail::BatchConstants& c = consts_;
        const FrictionParams& f = model_.params().friction;
        double mu_lo, mu_hi;
        if (c.law == FrictionLaw::constant) {
            c.mn = model_.mn_cubic();
            mu_lo = mu_hi = c.mn.mu;
        } else {
            mu_lo = c.law == FrictionLaw::mu_i ? f.mu_s : 0.0;
            mu_hi = c.law == FrictionLaw::mu_i && f.mu_2 < detail::batch_mn_mu_max ? f.mu_2 : detail::batch_mn_mu_max;
            if (!(mu_lo < mu_hi)) return false;
            c.mu_max = mu_hi;
        }
        // the largest start error lies at the ends of the range (mu_hi, j = +-j_max): 5 values of mu
        // and 33 of j find the maximum of a 129 x 1025 grid
        const int n_mu = mu_lo < mu_hi ? 5 : 1;
        auto mu_at = [&](int k) { return n_mu == 1 ? mu_lo : mu_lo + (mu_hi - mu_lo) * k / (n_mu - 1); };
        auto cubic = [&](double m) { return MatsuokaNakaiCubic(m, c.calibration); };
        auto beta_of = [&](const MatsuokaNakaiCubic& m) { return m.b / m.a; };
        double x_max = 0;  // the largest |x| of the range
        for (int k = 0; k < n_mu; ++k) {
            const MatsuokaNakaiCubic m = cubic(mu_at(k));
            const double beta = beta_of(m), x = m.k * j_max / (m.a * beta * std::sqrt(beta));
            x_max = x > x_max ? x : x_max;
        }
        double un[6], wn[6];
        for (int i = 0; i < 6; ++i) {
            un[i] = std::cos(pi * (i + 0.5) / 6);
            const double x = un[i] * x_max;
            double w = 1.0;  // Newton on w^3 - w - x from w = 1 (convex there, x > -j_max)
            for (int it = 0; it < 100; ++it) {
                const double dw = (w * w * w - w - x) / (3.0 * w * w - 1.0);
                w -= dw;
                if (std::fabs(dw) <= 1e-17) break;
            }
            wn[i] = w;
        }
        interpolate(un, wn, 6, c.mn_start.w);
        double m2n[3], p1n[3], p2n[3];
        const int n_m = n_mu == 1 ? 1 : 3;
        for (int i = 0; i < n_m; ++i) {
            const double t = n_m == 1 ? 0.0 : std::cos(pi * (i + 0.5) / 3);
            m2n[i] = 0.5 * (mu_lo * mu_lo + mu_hi * mu_hi) + 0.5 * (mu_hi * mu_hi - mu_lo * mu_lo) * t;
            const MatsuokaNakaiCubic m = cubic(std::sqrt(m2n[i]));
            const double beta = beta_of(m);
            p1n[i] = 1.0 / (m.a * beta * std::sqrt(beta) * x_max);
            p2n[i] = std::sqrt(beta);
        }
        interpolate(m2n, p1n, n_m, c.mn_start.p1);
        interpolate(m2n, p2n, n_m, c.mn_start.p2);
        // the error after 1 ... 4 steps at each point, against the scalar root computed once there
        const int n_t = n_mu == 1 ? 257 : 33;
        double worst[5] = {0, 0, 0, 0, 0};
        for (int k = 0; k < n_mu; ++k) {
            const MatsuokaNakaiCubic m = cubic(mu_at(k));
            for (int i = 0; i < n_t; ++i) {
                const double j = (-1.0 + 2.0 * i / (n_t - 1)) * j_max, q = m.k * j;
                const double ref = matsuoka_nakai_zeta(m, j);
                double z = detail::mn_start_value(c.mn_start, q, m.mu * m.mu);
                for (int steps = 1; steps <= 4; ++steps) {
                    z = mn_halley(m, q, z, 1);
                    const double e = std::fabs(z - ref) / ref;
                    worst[steps] = e > worst[steps] || !(e == e) ? e : worst[steps];
                    if (e <= 1e-16) break;  // converged: further steps keep it there
                }
            }
        }
        for (int steps = 1; steps <= 4; ++steps)
            if (worst[steps] <= 1e-14) {
                c.mn_steps = steps;
                return true;
            }
        return false;
    }

    ViscosityModel model_;
    detail::BatchConstants consts_;
    BatchIsa isa_ = BatchIsa::baseline;
    bool vector_ = false;
};

}  // namespace rheology
}  // namespace granvisc

#endif
