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
//   Matsuoka-Nakai   j = I3(S^) (eq. 29 with 30-34, yield_surface.hpp), z = 1/y the root of
//                    (k - 9) z^3 - (k - 3) z - k j = 0: a start that interpolates z(j) at the
//                    Chebyshev nodes of [-j_max, j_max] (degree 5, built once per model) and a
//                    fixed number of Halley steps, chosen once per model by checking the result
//                    against the scalar root at 257 values of j (phi = 36.5 deg: 2 steps). A
//                    friction coefficient for which 4 steps do not reach 1e-14 (mu -> 1) leaves
//                    Matsuoka-Nakai to the scalar kernel. One sqrt and 2 + steps divisions.
// A surface without a vector loop here (has_vector_loop) goes through the scalar kernel cell by
// cell, so a new surface needs no change in this file. Only a constant friction coefficient (mu = sin phi) is
// vectorised; mu(I) laws go through the scalar kernel cell by cell (their inertial number needs the pressure and ||D||
// per cell, and the solvers that use them evaluate one face at a time).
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
#include <limits>

#include "constants.hpp"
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

/// Per-model constants of the vectorised loop.
struct BatchConstants {
    Surface surface = Surface::drucker_prager;
    double mu = 0;     ///< MC, MN: mu limited to mu_limit (DP's is in c_eta)
    double c_eta = 0;  ///< DP: mu / (2 rho); von Mises: tau_y / (2 rho); MC, MN: 1 / (2 rho)
    double nu_min = 0, nu_max = 0, p_min = 0, floor = 0;
    double n2_lo = cubic_safe_norm2_lo, n2_hi = cubic_safe_norm2_hi;  ///< ||D||^2 range of the vector path
    MatsuokaNakaiCubic mn;                                            ///< MN cubic (a = k - 9, b = k - 3, k)
    double mn_start[6] = {0, 0, 0, 0, 0, 0};                          ///< MN: z(j) ~ sum c_i t^i, t = j / j_max
    int mn_steps = 0;                                                 ///< MN: Halley steps after the start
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

/// Does the cell need the scalar path (||D|| too small or too large, 0, NaN, a large trace)?
/// Evaluated after the vector loop for the cells of a block in which the loop found any; with a
/// margin of 1e-12 at the bounds, so that a cell the loop left out is never kept because a few
/// ulp of ||dev D||^2 differ here (FMA contraction in the loop).
inline bool needs_scalar(const BatchConstants& c, const double* d) {
    double tr, n2;
    batch_deviator(d[0], d[1], d[2], d[3], d[4], d[5], tr, n2);
    return !(n2 > (1.0 + 1e-12) * batch_norm2_lo(c, tr) && n2 < (1.0 - 1e-12) * c.n2_hi);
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
    double ct[batch_block];     ///< MC: the start of cos(theta); MN: z before its last Halley step
};

/// Stage 1, every surface: ||D|| (eq. 8), the pressure floor, the strain-rate floor, and the
/// cells that must take the scalar path (returns whether there are any).
template <Surface S>
GRANVISC_BATCH_INLINE bool stage_norm(const BatchConstants& c, BatchBuffers& b, const double* __restrict p,
                                      std::size_t n) {
    unsigned any = 0;
    const double inf = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        double tr, n2;
        const Sym3 sd = batch_deviator(b.c[0][i], b.c[1][i], b.c[2][i], b.c[3][i], b.c[4][i], b.c[5][i], tr, n2);
        const bool ok = n2 > batch_norm2_lo(c, tr) && n2 < c.n2_hi;  // false for NaN too
        any |= ok ? 0u : 1u;
        const double r = std::sqrt(ok ? n2 : 1.0);
        const double pp = p[i] > c.p_min ? p[i] : c.p_min;
        const double ir = 1.0 / r;
        double scale = (S == Surface::von_mises ? 1.0 : pp) * c.c_eta * ir;
        scale = r <= c.floor ? inf : scale;  // at rest by the strain-rate floor: nu_max
        b.scale[i] = scale;
        if (S == Surface::mohr_coulomb || S == Surface::matsuoka_nakai) {
            b.ir[i] = ir;
            b.c[0][i] = sd.xx;  // the deviator, for stage 2
            b.c[1][i] = sd.yy;
            b.c[2][i] = sd.zz;
        }
    }
    return any != 0;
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

/// Stage 3: y(theta, mu) and the cap, nu = clamp(scale y, nu_min, nu_max). For MC and MN the
/// start of the iteration is a loop of its own (shorter loops overlap more cells); the last step
/// and y share one division.
template <Surface S, int MnSteps>
GRANVISC_BATCH_INLINE void stage_radius(const BatchConstants& c, BatchBuffers& b, double* __restrict nu,
                                        std::size_t n) {
    if (S == Surface::mohr_coulomb)
        for (std::size_t i = 0; i < n; ++i) b.ct[i] = lode_cos_start(1.0 - b.c3[i]);
    if (S == Surface::matsuoka_nakai)
        for (std::size_t i = 0; i < n; ++i) {
            const double j = b.j[i], tt = j * (1.0 / j_max);
            const double* s = c.mn_start;
            const double zz = s[0] + tt * (s[1] + tt * (s[2] + tt * (s[3] + tt * (s[4] + tt * s[5]))));
            b.ct[i] = mn_halley(c.mn, c.mn.k * j, zz, MnSteps - 1);  // the last step is below
        }
    for (std::size_t i = 0; i < n; ++i) {
        double v;
        if (S == Surface::drucker_prager || S == Surface::von_mises) {
            v = b.scale[i];
        } else if (S == Surface::matsuoka_nakai) {
            // the last Halley step and y = 1 / z share one division: y = den / (z den - num)
            const double z = b.ct[i];
            const HalleyStep h = mn_halley_step(c.mn, c.mn.k * b.j[i], z);
            v = b.scale[i] * h.den / (z * h.den - h.num);
        } else {  // Mohr-Coulomb
            // lode_cos_sin's start and one Newton step, c = N / F with F = 12 c0^2 - 3 in [6, 9],
            // N = c0 F - f(c0); then sin(theta) = s3 F^2 / W, W = 4 N^2 - F^2 >= 2 F^2, and eq. 28
            // on the two fractions: the step and y share one division.
            const double s3 = b.j[i] * (1.0 / j_max), c0 = b.ct[i];
            const double F = lode_cos_cubic_slope(c0), N = c0 * F - lode_cos_cubic(c0, b.c3[i]);
            v = b.scale[i] * mohr_coulomb_radius(c.mu, s3 * (F * F), lode_sin_den(N, F), N, F);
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
template <Surface S, int MnSteps, bool Avx2>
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
    const bool any = stage_norm<S>(c, b, p, n);
    if (S == Surface::mohr_coulomb || S == Surface::matsuoka_nakai) stage_invariants<S>(b, n);
    stage_radius<S, MnSteps>(c, b, nu, n);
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

template <Surface S, int MnSteps, bool Avx2>
GRANVISC_BATCH_INLINE BatchRest batch_block_rest(const BatchConstants& c, const double* d, const double* p, double* nu,
                                                 std::size_t n) {
    return batch_loop<S, MnSteps, Avx2>(c, d, p, nu, n) ? BatchRest::flagged : BatchRest::none;
}

/// One block through the vector loop of c.surface. A surface without one (has_vector_loop) gets
/// NaN and BatchRest::all: the caller evaluates every cell with the scalar kernel.
template <bool Avx2>
GRANVISC_BATCH_INLINE BatchRest batch_any_surface(const BatchConstants& c, const double* d, const double* p, double* nu,
                                                  std::size_t n) {
    switch (c.surface) {
        case Surface::drucker_prager: return batch_block_rest<Surface::drucker_prager, 0, Avx2>(c, d, p, nu, n);
        case Surface::mohr_coulomb: return batch_block_rest<Surface::mohr_coulomb, 0, Avx2>(c, d, p, nu, n);
        case Surface::matsuoka_nakai:  // the Halley steps as a constant: no inner loop
            switch (c.mn_steps) {
                case 1: return batch_block_rest<Surface::matsuoka_nakai, 1, Avx2>(c, d, p, nu, n);
                case 2: return batch_block_rest<Surface::matsuoka_nakai, 2, Avx2>(c, d, p, nu, n);
                case 3: return batch_block_rest<Surface::matsuoka_nakai, 3, Avx2>(c, d, p, nu, n);
                default: return batch_block_rest<Surface::matsuoka_nakai, 4, Avx2>(c, d, p, nu, n);
            }
        case Surface::von_mises: return batch_block_rest<Surface::von_mises, 0, Avx2>(c, d, p, nu, n);
        default: break;  // a surface without a vector loop
    }
    for (std::size_t i = 0; i < n; ++i) nu[i] = std::numeric_limits<double>::quiet_NaN();
    return BatchRest::all;
}

inline BatchRest batch_baseline(const BatchConstants& c, const double* d, const double* p, double* nu, std::size_t n) {
    return batch_any_surface<false>(c, d, p, nu, n);
}
#if GRANVISC_BATCH_DISPATCH
__attribute__((target("avx2,fma"))) inline BatchRest batch_avx2(const BatchConstants& c, const double* d,
                                                                const double* p, double* nu, std::size_t n) {
    return batch_any_surface<true>(c, d, p, nu, n);
}
__attribute__((target("avx512f,avx512dq,avx512vl,fma"))) inline BatchRest batch_avx512(const BatchConstants& c,
                                                                                       const double* d, const double* p,
                                                                                       double* nu, std::size_t n) {
    return batch_any_surface<true>(c, d, p, nu, n);
}
#endif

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
        consts_.surface = prm.surface;
        consts_.nu_min = prm.nu_min;
        consts_.nu_max = prm.nu_max;
        consts_.p_min = prm.p_min;
        consts_.floor = prm.strain_rate_floor;
        const double mu = model.constant_mu();
        if (prm.surface == Surface::drucker_prager || prm.surface == Surface::von_mises) {
            consts_.c_eta = (prm.surface == Surface::von_mises ? prm.tau_y : mu) / (2.0 * prm.rho);
            consts_.n2_lo = quadratic_safe_norm2_lo;  // no cubic invariant: the scalar kernel's own range
            consts_.n2_hi = quadratic_safe_norm2_hi;
        } else {
            consts_.mu = lode_surface_mu(mu);
            consts_.c_eta = 1.0 / (2.0 * prm.rho);
        }
        // a surface without a vector loop, and mu(I) laws (vM has no friction law), take the scalar kernel
        vector_ =
            detail::has_vector_loop(prm.surface) && (prm.surface == Surface::von_mises || model.constant_friction());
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
                if (rest == detail::BatchRest::all || detail::needs_scalar(consts_, dd + 6 * i))
                    nu[i] = model_.kinematic_viscosity(d[i], p[i]);
        }
    }

    /// The instruction set the loop runs on.
    BatchIsa isa() const { return isa_; }
    /// Whether the cells go through the vectorised loop (false: mu(I) laws, MN with mu -> 1, or a
    /// surface without a vector loop: has_vector_loop).
    bool vectorised() const { return vector_; }
    /// MN: the Halley steps after the start (0 for the other surfaces).
    int mn_steps() const { return consts_.mn_steps; }

private:
    detail::BatchRest run(const double* d, const double* p, double* nu, std::size_t n) const {
#if GRANVISC_BATCH_DISPATCH
        if (isa_ == BatchIsa::avx512) return detail::batch_avx512(consts_, d, p, nu, n);
        if (isa_ == BatchIsa::avx2) return detail::batch_avx2(consts_, d, p, nu, n);
#endif
        return detail::batch_baseline(consts_, d, p, nu, n);
    }

    /// The MN start: the degree-5 polynomial in t = j / j_max through z(j) at the 6 Chebyshev
    /// nodes, and the fewest Halley steps (1-4) that reach 1e-14 of the scalar root at 257 values
    /// of t in [-1, 1]. Returns false when 4 steps are not enough.
    bool build_mn_start() {
        consts_.mn = model_.mn_cubic();
        const int n = 6;
        double tn[n], zn[n];
        for (int i = 0; i < n; ++i) {
            tn[i] = std::cos(pi * (i + 0.5) / n);
            zn[i] = 1.0 / matsuoka_nakai_radius(consts_.mn, tn[i] * j_max);
        }
        // Newton's divided differences, then expanded to monomials in t.
        double dd[n];
        for (int i = 0; i < n; ++i) dd[i] = zn[i];
        for (int l = 1; l < n; ++l)
            for (int i = n - 1; i >= l; --i) dd[i] = (dd[i] - dd[i - 1]) / (tn[i] - tn[i - l]);
        double c[n] = {0, 0, 0, 0, 0, 0};
        c[0] = dd[n - 1];
        for (int i = n - 2; i >= 0; --i) {  // c(t) <- c(t) (t - tn[i]) + dd[i]
            for (int l = n - 1; l >= 1; --l) c[l] = c[l - 1] - tn[i] * c[l];
            c[0] = -tn[i] * c[0] + dd[i];
        }
        for (int i = 0; i < n; ++i) consts_.mn_start[i] = c[i];
        for (int steps = 1; steps <= 4; ++steps) {
            double worst = 0;
            for (int i = 0; i <= 256; ++i) {
                const double t = -1.0 + i / 128.0, j = t * j_max;
                const double z0 = c[0] + t * (c[1] + t * (c[2] + t * (c[3] + t * (c[4] + t * c[5]))));
                const double z = mn_halley(consts_.mn, consts_.mn.k * j, z0, steps);
                const double ref = 1.0 / matsuoka_nakai_radius(consts_.mn, j);
                const double e = std::fabs(z - ref) / ref;
                worst = e > worst ? e : worst;
                if (!(worst <= 1e-14)) break;
            }
            if (worst <= 1e-14) {
                consts_.mn_steps = steps;
                return true;
            }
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
