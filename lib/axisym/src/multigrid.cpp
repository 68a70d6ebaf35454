// granvisc axisym: aggregation multigrid on the structured grid (see multigrid.hpp).
#include "granvisc/axisym/multigrid.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "granvisc/axisym/linear_solver.hpp"
#include "granvisc/axisym/parallel.hpp"

namespace granvisc::axisym {

namespace {

/// A coupling of a row to the unknown of component `comp` at (i + di, j + dj).
struct Offset {
    int comp = 0, di = 0, dj = 0;
    bool operator==(const Offset& o) const { return comp == o.comp && di == o.di && dj == o.dj; }
    bool operator<(const Offset& o) const {
        return comp != o.comp ? comp < o.comp : (dj != o.dj ? dj < o.dj : di < o.di);
    }
};

/// One level's positions: an ni x nj box per component, padded by a halo of one position
/// (x there stays 0); padded position (ip, jp) = (i + 1, j + 1) belongs to colour (ip + jp) % 2,
/// and set s = 2 c + colour holds its positions row by row, entry ip / 2 of row jp.
struct Layout {
    int ncomp = 1, ni = 0, nj = 0;
    std::ptrdiff_t row = 0, set = 0;  // entries in a set's row (padded width / 2), in a set
    int sets() const { return 2 * ncomp; }
    std::size_t size() const { return static_cast<std::size_t>(sets()) * static_cast<std::size_t>(set); }
    std::ptrdiff_t index(int c, int i, int j) const {
        const int ip = i + 1, jp = j + 1;
        return (2 * c + ((ip + jp) & 1)) * set + jp * row + (ip >> 1);
    }
    /// parity of ip of the points of set s in padded row jp
    static int parity(int s, int jp) { return ((s & 1) + jp) & 1; }
    /// their entries [k_begin, k_end) within the row: 1 <= ip = 2 k + q <= ni
    static int k_begin(int q) { return q == 0 ? 1 : 0; }
    int k_end(int q) const { return ((ni - q) >> 1) + 1; }
    static Layout make(int ncomp, int ni, int nj) {
        Layout l;
        l.ncomp = ncomp;
        l.ni = ni;
        l.nj = nj;
        const int pi = (ni + 3) & ~1;  // ni + 2 halo positions, rounded up to even
        l.row = pi / 2;
        l.set = static_cast<std::ptrdiff_t>(nj + 2) * l.row;
        return l;
    }
};

struct Level {
    Layout lay;
    std::vector<std::vector<Offset>> stencil;  // per component, without the diagonal
    int wmax = 0;
    std::vector<std::ptrdiff_t> coef_base;  // set s, entry e: coefficients at coef_base[s] + e * set
    std::vector<double> a, diag;            // the operator (double)
    std::vector<float> af, diagf, inv;      // the smoother's copy; inv = 1 / diag, 0 where inactive
    std::vector<std::uint8_t> active;
    std::vector<std::ptrdiff_t> off;       // flat offset of entry e of set s in a row of parity q: [(2 s + q) wmax + e]
    std::vector<std::vector<int>> before;  // per set: its entries into the sets relaxed before it
    std::vector<int>
        to_coarse;  // coarse entry of (component, child a, b, entry e) [(4 c + 2 b + a) wmax + e]; -1: diagonal
    std::vector<double> b, x, r, b2, x2;
    std::size_t unknowns = 0;  // active points
    int width(int s) const { return static_cast<int>(stencil[static_cast<std::size_t>(s / 2)].size()); }
};

template <class F>
void for_rows(const Layout& lay, F&& f) {
    parallel_rows(lay.nj, static_cast<std::ptrdiff_t>(lay.ni) * lay.nj, [&](int j) { f(j + 1); });
}

// The row kernels: unit-stride loops over the entries [kb, ke) of one row of a set, with the
// stencil's W couplings c[e][k] x_e[k] (x_e = the coupled set's values at the entry's offset).
// Each is compiled for the baseline x86-64, AVX2 + FMA and AVX-512, and the widest the CPU runs
// is chosen once (as the rheology batch does); a row is always done by the same code, whatever
// thread does it, so the results do not depend on the thread count.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define GRANVISC_MG_DISPATCH 1
#define GRANVISC_MG_INLINE inline __attribute__((always_inline))
#else
#define GRANVISC_MG_DISPATCH 0
#define GRANVISC_MG_INLINE inline
#endif

/// x = (b - sum_e c_e x_e) / d (inv = 1 / d; the couplings all to other sets): Jacobi within the set.
template <int W>
GRANVISC_MG_INLINE void relax_body(int w_run, int kb, int ke, double* __restrict x, const double* __restrict b,
                                   const float* __restrict inv, const float* const* c, const double* const* xn) {
    const int w = W > 0 ? W : (W == 0 ? w_run : 0);  // W < 0: no couplings
#pragma GCC ivdep
    for (int k = kb; k < ke; ++k) {
        double s = b[k];
        for (int e = 0; e < w; ++e) s -= static_cast<double>(c[e][k]) * xn[e][k];
        x[k] = s * static_cast<double>(inv[k]);
    }
}

/// r = b - (d x + sum_e c_e x_e), the smoother's (float) operator.
template <int W>
GRANVISC_MG_INLINE void residual_body(int w_run, int kb, int ke, double* __restrict r, const double* __restrict b,
                                      const double* __restrict x, const float* __restrict d, const float* const* c,
                                      const double* const* xn) {
    const int w = W > 0 ? W : w_run;
#pragma GCC ivdep
    for (int k = kb; k < ke; ++k) {
        double s = static_cast<double>(d[k]) * x[k];
        for (int e = 0; e < w; ++e) s += static_cast<double>(c[e][k]) * xn[e][k];
        r[k] = b[k] - s;
    }
}

/// y = d x + sum_e c_e x_e, the operator in double.
template <int W>
GRANVISC_MG_INLINE void product_body(int w_run, int kb, int ke, double* __restrict y, const double* __restrict x,
                                     const double* __restrict d, const double* const* c, const double* const* xn) {
    const int w = W > 0 ? W : w_run;
#pragma GCC ivdep
    for (int k = kb; k < ke; ++k) {
        double s = d[k] * x[k];
        for (int e = 0; e < w; ++e) s += c[e][k] * xn[e][k];
        y[k] = s;
    }
}

using RelaxFn = void (*)(int, int, int, double*, const double*, const float*, const float* const*,
                         const double* const*);
using ResidualFn = void (*)(int, int, int, double*, const double*, const double*, const float*, const float* const*,
                            const double* const*);
using ProductFn = void (*)(int, int, int, double*, const double*, const double*, const double* const*,
                           const double* const*);

struct RowKernels {
    RelaxFn relax;
    ResidualFn residual;
    ProductFn product;
};

// the stencils the grids use: 4 couplings (pressure), 8 (momentum); any other at run time
#define GRANVISC_MG_KERNELS(ATTR, NAME)                                                                                \
    ATTR void relax_##NAME(int w, int kb, int ke, double* x, const double* b, const float* inv, const float* const* c, \
                           const double* const* xn) {                                                                  \
        if (w == 0) relax_body<-1>(0, kb, ke, x, b, inv, c, xn);                                                       \
        else if (w == 4) relax_body<4>(w, kb, ke, x, b, inv, c, xn);                                                   \
        else if (w == 8) relax_body<8>(w, kb, ke, x, b, inv, c, xn);                                                   \
        else relax_body<0>(w, kb, ke, x, b, inv, c, xn);                                                               \
    }                                                                                                                  \
    ATTR void residual_##NAME(int w, int kb, int ke, double* r, const double* b, const double* x, const float* d,      \
                              const float* const* c, const double* const* xn) {                                        \
        if (w == 4) residual_body<4>(w, kb, ke, r, b, x, d, c, xn);                                                    \
        else if (w == 8) residual_body<8>(w, kb, ke, r, b, x, d, c, xn);                                               \
        else residual_body<0>(w, kb, ke, r, b, x, d, c, xn);                                                           \
    }                                                                                                                  \
    ATTR void product_##NAME(int w, int kb, int ke, double* y, const double* x, const double* d,                       \
                             const double* const* c, const double* const* xn) {                                        \
        if (w == 4) product_body<4>(w, kb, ke, y, x, d, c, xn);                                                        \
        else if (w == 8) product_body<8>(w, kb, ke, y, x, d, c, xn);                                                   \
        else product_body<0>(w, kb, ke, y, x, d, c, xn);                                                               \
    }

GRANVISC_MG_KERNELS(, baseline)
#if GRANVISC_MG_DISPATCH
GRANVISC_MG_KERNELS(__attribute__((target("avx2,fma"))), avx2)
GRANVISC_MG_KERNELS(__attribute__((target("avx512f,avx512vl,fma"))), avx512)
#endif
#undef GRANVISC_MG_KERNELS

RowKernels best_kernels() {
#if GRANVISC_MG_DISPATCH
    __builtin_cpu_init();
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl"))
        return {relax_avx512, residual_avx512, product_avx512};
    if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
        return {relax_avx2, residual_avx2, product_avx2};
#endif
    return {relax_baseline, residual_baseline, product_baseline};
}

constexpr int kMaxWidth = 18;  // two components, 3 x 3 positions each, less the diagonal

}  // namespace

struct StructuredMultigrid::Impl {
    LinearSolverOptions o;
    RowKernels kern = best_kernels();
    std::vector<Level> lv;
    std::vector<std::ptrdiff_t> flat;      // compact unknown -> flat index on level 0
    std::vector<std::ptrdiff_t> csr_dest;  // CSR entry -> index into a (>= 0) or diag (-1 - index)
    // the coarsest level, dense
    std::vector<std::ptrdiff_t> coarse_flat;
    Eigen::LLT<Eigen::MatrixXd> llt;
    Eigen::LDLT<Eigen::MatrixXd> ldlt;
    bool use_ldlt = false;
    Eigen::VectorXd cb, cx;

    void galerkin(const Level& f, Level& c);
    void smoother_copy(Level& L);
    void relax(Level& L, int s, const double* b, double* x, bool from_zero);
    void residual(const Level& L, const double* b, const double* x, double* r) const;
    void restrict_to(const Level& f, const Level& c, const double* r, double* b) const;
    void prolong(const Level& f, const Level& c, const double* xc, double* x, double scale) const;
    void cycle(std::size_t l, const double* b, double* x);
};

namespace {
/// Sizes a level's arrays and the flat offsets of its stencil (the stencil and layout set).
void finish_level(Level& L) {
    const Layout& lay = L.lay;
    L.wmax = 0;
    for (const auto& st : L.stencil) L.wmax = std::max(L.wmax, static_cast<int>(st.size()));
    L.coef_base.assign(static_cast<std::size_t>(lay.sets()), 0);
    std::ptrdiff_t total = 0;
    for (int s = 0; s < lay.sets(); ++s) {
        L.coef_base[static_cast<std::size_t>(s)] = total;
        total += L.width(s) * lay.set;
    }
    L.a.assign(static_cast<std::size_t>(total), 0.0);
    L.af.assign(static_cast<std::size_t>(total), 0.0f);
    L.diag.assign(lay.size(), 0.0);
    L.diagf.assign(lay.size(), 0.0f);
    L.inv.assign(lay.size(), 0.0f);
    L.off.assign(static_cast<std::size_t>(lay.sets()) * 2 * static_cast<std::size_t>(L.wmax), 0);
    for (int s = 0; s < lay.sets(); ++s)
        for (int q = 0; q < 2; ++q)
            for (int e = 0; e < L.width(s); ++e) {
                const Offset& t = L.stencil[static_cast<std::size_t>(s / 2)][static_cast<std::size_t>(e)];
                const int s2 = 2 * t.comp + (((s & 1) + t.di + t.dj) & 1);
                L.off[static_cast<std::size_t>((2 * s + q) * L.wmax + e)] =
                    (s2 - s) * lay.set + t.dj * lay.row + ((q + t.di) >> 1);
            }
    L.before.assign(static_cast<std::size_t>(lay.sets()), {});
    for (int s = 0; s < lay.sets(); ++s)
        for (int e = 0; e < L.width(s); ++e) {
            const Offset& t = L.stencil[static_cast<std::size_t>(s / 2)][static_cast<std::size_t>(e)];
            if (2 * t.comp + (((s & 1) + t.di + t.dj) & 1) < s) L.before[static_cast<std::size_t>(s)].push_back(e);
        }
    for (auto* v : {&L.b, &L.x, &L.r, &L.b2, &L.x2}) v->assign(lay.size(), 0.0);
}
}  // namespace

StructuredMultigrid::StructuredMultigrid(const Csr& pattern, const std::vector<UnknownKey>& keys,
                                         const LinearSolverOptions& o)
    : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.o = o;
    int ncomp = 1, ni = 1, nj = 1;
    for (const auto& k : keys) {
        if (k.component < 0 || k.component > 1 || k.i < 0 || k.j < 0)
            throw std::invalid_argument("multigrid: an unknown's key out of range");
        ncomp = std::max(ncomp, k.component + 1);
        ni = std::max(ni, k.i + 1);
        nj = std::max(nj, k.j + 1);
    }
    Level f;
    f.lay = Layout::make(ncomp, ni, nj);
    f.active.assign(f.lay.size(), 0);
    m.flat.resize(keys.size());
    for (std::size_t k = 0; k < keys.size(); ++k) {
        const std::ptrdiff_t p = f.lay.index(keys[k].component, keys[k].i, keys[k].j);
        if (f.active[static_cast<std::size_t>(p)]) throw std::invalid_argument("multigrid: two unknowns share a key");
        f.active[static_cast<std::size_t>(p)] = 1;
        m.flat[k] = p;
    }
    f.unknowns = keys.size();
    // the stencil: every (component, di, dj) a row of each component couples to
    f.stencil.assign(static_cast<std::size_t>(ncomp), {});
    for (int r = 0; r < pattern.n; ++r)
        for (std::int64_t k = pattern.ptr[r]; k < pattern.ptr[r + 1]; ++k) {
            const int c = pattern.col[k];
            if (c == r) continue;
            const UnknownKey &a = keys[static_cast<std::size_t>(r)], &b = keys[static_cast<std::size_t>(c)];
            const Offset t{b.component, b.i - a.i, b.j - a.j};
            if (std::abs(t.di) > 1 || std::abs(t.dj) > 1)
                throw std::invalid_argument("multigrid: unknown " + std::to_string(r) + " couples to " +
                                            std::to_string(c) + ", beyond the next grid position");
            if (t.comp == a.component && ((t.di + t.dj) & 1) == 0)
                throw std::invalid_argument("multigrid: unknown " + std::to_string(r) + " couples to " +
                                            std::to_string(c) + " of its own colour (i + j parity)");
            auto& st = f.stencil[static_cast<std::size_t>(a.component)];
            if (std::find(st.begin(), st.end(), t) == st.end()) st.push_back(t);
        }
    for (auto& st : f.stencil) std::sort(st.begin(), st.end());
    finish_level(f);
    m.csr_dest.resize(static_cast<std::size_t>(pattern.nnz()));
    for (int r = 0; r < pattern.n; ++r) {
        const UnknownKey& a = keys[static_cast<std::size_t>(r)];
        const std::ptrdiff_t p = m.flat[static_cast<std::size_t>(r)];
        const int s = static_cast<int>(p / f.lay.set);
        const auto& st = f.stencil[static_cast<std::size_t>(a.component)];
        for (std::int64_t k = pattern.ptr[r]; k < pattern.ptr[r + 1]; ++k) {
            const int c = pattern.col[k];
            if (c == r) {
                m.csr_dest[static_cast<std::size_t>(k)] = -1 - p;
                continue;
            }
            const UnknownKey& b = keys[static_cast<std::size_t>(c)];
            const Offset t{b.component, b.i - a.i, b.j - a.j};
            const auto e = std::find(st.begin(), st.end(), t) - st.begin();
            m.csr_dest[static_cast<std::size_t>(k)] = f.coef_base[static_cast<std::size_t>(s)] + e * f.lay.set +
                                                      (p - static_cast<std::ptrdiff_t>(s) * f.lay.set);
        }
    }
    m.lv.push_back(std::move(f));
    // coarser levels: 2 x 2 aggregates per component
    for (;;) {
        Level& fl = m.lv.back();
        if (fl.unknowns <= static_cast<std::size_t>(o.coarse_size) || (fl.lay.ni == 1 && fl.lay.nj == 1)) break;
        Level c;
        c.lay = Layout::make(ncomp, (fl.lay.ni + 1) / 2, (fl.lay.nj + 1) / 2);
        c.active.assign(c.lay.size(), 0);
        for (int comp = 0; comp < ncomp; ++comp)
            for (int j = 0; j < fl.lay.nj; ++j)
                for (int i = 0; i < fl.lay.ni; ++i)
                    if (fl.active[static_cast<std::size_t>(fl.lay.index(comp, i, j))])
                        c.active[static_cast<std::size_t>(c.lay.index(comp, i / 2, j / 2))] = 1;
        c.unknowns = static_cast<std::size_t>(std::count(c.active.begin(), c.active.end(), 1));
        // the coarse stencil: where each fine coupling of each kind of child lands
        c.stencil.assign(static_cast<std::size_t>(ncomp), {});
        auto coarse_of = [](int a, int b, const Offset& t) {
            return Offset{t.comp, (a + t.di) >> 1, (b + t.dj) >> 1};  // floor division
        };
        for (int comp = 0; comp < ncomp; ++comp)
            for (int b = 0; b < 2; ++b)
                for (int a = 0; a < 2; ++a)
                    for (const Offset& t : fl.stencil[static_cast<std::size_t>(comp)]) {
                        const Offset ct = coarse_of(a, b, t);
                        if (ct == Offset{comp, 0, 0}) continue;
                        auto& st = c.stencil[static_cast<std::size_t>(comp)];
                        if (std::find(st.begin(), st.end(), ct) == st.end()) st.push_back(ct);
                    }
        for (auto& st : c.stencil) std::sort(st.begin(), st.end());
        finish_level(c);
        fl.to_coarse.assign(static_cast<std::size_t>(4 * ncomp * std::max(1, fl.wmax)), -1);
        for (int comp = 0; comp < ncomp; ++comp)
            for (int b = 0; b < 2; ++b)
                for (int a = 0; a < 2; ++a) {
                    const auto& fst = fl.stencil[static_cast<std::size_t>(comp)];
                    const auto& cst = c.stencil[static_cast<std::size_t>(comp)];
                    for (std::size_t e = 0; e < fst.size(); ++e) {
                        const Offset ct = coarse_of(a, b, fst[e]);
                        const auto it = std::find(cst.begin(), cst.end(), ct);
                        fl.to_coarse[static_cast<std::size_t>((4 * comp + 2 * b + a) * fl.wmax) + e] =
                            it == cst.end() ? -1 : static_cast<int>(it - cst.begin());
                    }
                }
        if (c.unknowns == fl.unknowns) break;  // no further coarsening possible
        m.lv.push_back(std::move(c));
    }
    // the coarsest level's compact numbering
    const Level& cl = m.lv.back();
    for (std::size_t p = 0; p < cl.lay.size(); ++p)
        if (cl.active[p]) m.coarse_flat.push_back(static_cast<std::ptrdiff_t>(p));
    m.cb.resize(static_cast<Eigen::Index>(m.coarse_flat.size()));
    m.cx.resize(static_cast<Eigen::Index>(m.coarse_flat.size()));
}

StructuredMultigrid::~StructuredMultigrid() = default;

std::size_t StructuredMultigrid::size() const { return impl_->lv[0].lay.size(); }
int StructuredMultigrid::levels() const { return static_cast<int>(impl_->lv.size()); }

void StructuredMultigrid::gather(const double* compact, double* v) const {
    const auto& flat = impl_->flat;
    parallel_for(static_cast<std::ptrdiff_t>(flat.size()),
                 [&](std::ptrdiff_t k) { v[flat[static_cast<std::size_t>(k)]] = compact[k]; });
}

void StructuredMultigrid::scatter(const double* v, double* compact) const {
    const auto& flat = impl_->flat;
    parallel_for(static_cast<std::ptrdiff_t>(flat.size()),
                 [&](std::ptrdiff_t k) { compact[k] = v[flat[static_cast<std::size_t>(k)]]; });
}

void StructuredMultigrid::Impl::galerkin(const Level& f, Level& c) {
    // coarse entry (diagonal or coupling) = the sum over the four children (b, a) of the
    // children's entries that land there, in the order (b, a, e): P^T A P for piecewise-constant P
    const Layout &fl = f.lay, &cl = c.lay;
    for (int s = 0; s < cl.sets(); ++s) {
        const int comp = s / 2, wc = c.width(s), wf = f.width(2 * comp);
        for_rows(cl, [&](int jp) {
            const int q = Layout::parity(s, jp), kb = Layout::k_begin(q), ke = cl.k_end(q);
            double* cd = c.diag.data() + static_cast<std::ptrdiff_t>(s) * cl.set + jp * cl.row;
            double* ca = c.a.data() + c.coef_base[static_cast<std::size_t>(s)] + jp * cl.row;
            for (int k = kb; k < ke; ++k) cd[k] = 0.0;
            for (int e = 0; e < wc; ++e)
                for (int k = kb; k < ke; ++k) ca[e * cl.set + k] = 0.0;
            for (int b = 0; b < 2; ++b)
                for (int a = 0; a < 2; ++a) {
                    // fine rows and entries past the box are halo (every value 0 there)
                    const int sf = 2 * comp + ((a + b) & 1);
                    const std::ptrdiff_t t = (2 * jp - 1 + b) * fl.row + q - 1 + a;
                    const double* fd = f.diag.data() + static_cast<std::ptrdiff_t>(sf) * fl.set + t;
                    const double* fa = f.a.data() + f.coef_base[static_cast<std::size_t>(sf)] + t;
                    const int* map = f.to_coarse.data() + (4 * comp + 2 * b + a) * f.wmax;
                    for (int k = kb; k < ke; ++k) cd[k] += fd[2 * k];
                    for (int e = 0; e < wf; ++e) {
                        const double* src = fa + e * fl.set;
                        double* dst = map[e] < 0 ? cd : ca + map[e] * cl.set;
                        for (int k = kb; k < ke; ++k) dst[k] += src[2 * k];
                    }
                }
        });
    }
}

void StructuredMultigrid::Impl::smoother_copy(Level& L) {
    parallel_for(static_cast<std::ptrdiff_t>(L.a.size()), [&](std::ptrdiff_t k) {
        L.af[static_cast<std::size_t>(k)] = static_cast<float>(L.a[static_cast<std::size_t>(k)]);
    });
    parallel_for(static_cast<std::ptrdiff_t>(L.diag.size()), [&](std::ptrdiff_t k) {
        const auto u = static_cast<std::size_t>(k);
        L.diagf[u] = static_cast<float>(L.diag[u]);
        L.inv[u] = L.active[u] ? static_cast<float>(1.0 / L.diag[u]) : 0.0f;
    });
}

void StructuredMultigrid::update(const Csr& a, bool hierarchy) {
    Impl& m = *impl_;
    Level& f = m.lv[0];
    parallel_for(static_cast<std::ptrdiff_t>(m.csr_dest.size()), [&](std::ptrdiff_t k) {
        const std::ptrdiff_t d = m.csr_dest[static_cast<std::size_t>(k)];
        if (d >= 0) f.a[static_cast<std::size_t>(d)] = a.val[static_cast<std::size_t>(k)];
        else f.diag[static_cast<std::size_t>(-1 - d)] = a.val[static_cast<std::size_t>(k)];
    });
    if (!hierarchy) return;
    for (std::size_t l = 0; l + 1 < m.lv.size(); ++l) m.galerkin(m.lv[l], m.lv[l + 1]);
    for (auto& L : m.lv) m.smoother_copy(L);
    const Level& c = m.lv.back();
    const auto n = static_cast<Eigen::Index>(m.coarse_flat.size());
    std::vector<std::ptrdiff_t> compact(c.lay.size(), -1);
    for (Eigen::Index r = 0; r < n; ++r)
        compact[static_cast<std::size_t>(m.coarse_flat[static_cast<std::size_t>(r)])] = r;
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index r = 0; r < n; ++r) {
        const std::ptrdiff_t p = m.coarse_flat[static_cast<std::size_t>(r)];
        const int s = static_cast<int>(p / c.lay.set);
        const std::ptrdiff_t t = p - static_cast<std::ptrdiff_t>(s) * c.lay.set;
        const int jp = static_cast<int>(t / c.lay.row), q = Layout::parity(s, jp);
        d(r, r) = c.diag[static_cast<std::size_t>(p)];
        for (int e = 0; e < c.width(s); ++e) {
            const double v =
                c.a[static_cast<std::size_t>(c.coef_base[static_cast<std::size_t>(s)] + e * c.lay.set + t)];
            const std::ptrdiff_t nb =
                compact[static_cast<std::size_t>(p + c.off[static_cast<std::size_t>((2 * s + q) * c.wmax + e)])];
            if (nb >= 0) d(r, nb) += v;
        }
    }
    m.llt.compute(d);
    m.use_ldlt = m.llt.info() != Eigen::Success;
    if (m.use_ldlt) m.ldlt.compute(d);
}

/// f(w, kb, ke, base, c, xn) for every row of set s: c[e] the row's coefficients of entry e (T:
/// the float or double copy), xn[e] the coupled values of x at the entry's offset; the entries
/// listed in `only` (all when null).
template <class T, class F>
void for_set_rows(const Level& L, const std::vector<T>& coef, int s, const double* x, F&& f,
                  const std::vector<int>* only = nullptr) {
    const Layout& lay = L.lay;
    const int w = only ? static_cast<int>(only->size()) : L.width(s);
    for_rows(lay, [&](int jp) {
        const int q = Layout::parity(s, jp);
        const std::ptrdiff_t base = static_cast<std::ptrdiff_t>(s) * lay.set + jp * lay.row;
        const T* c[kMaxWidth];
        const double* xn[kMaxWidth];
        const std::ptrdiff_t* off = L.off.data() + (2 * s + q) * L.wmax;
        const T* c0 = coef.data() + L.coef_base[static_cast<std::size_t>(s)] + jp * lay.row;
        for (int m = 0; m < w; ++m) {
            const int e = only ? (*only)[static_cast<std::size_t>(m)] : m;
            c[m] = c0 + e * lay.set;
            xn[m] = x + base + off[e];
        }
        f(w, Layout::k_begin(q), lay.k_end(q), base, c, xn);
    });
}

void StructuredMultigrid::Impl::relax(Level& L, int s, const double* b, double* x, bool from_zero) {
    // from x = 0 the sets not yet relaxed contribute nothing: their entries are left out
    for_set_rows(
        L, L.af, s, x,
        [&](int w, int kb, int ke, std::ptrdiff_t base, const float* const* c, const double* const* xn) {
            kern.relax(w, kb, ke, x + base, b + base, L.inv.data() + base, c, xn);
        },
        from_zero ? &L.before[static_cast<std::size_t>(s)] : nullptr);
}

void StructuredMultigrid::Impl::residual(const Level& L, const double* b, const double* x, double* r) const {
    for (int s = 0; s < L.lay.sets(); ++s)
        for_set_rows(L, L.af, s, x,
                     [&](int w, int kb, int ke, std::ptrdiff_t base, const float* const* c, const double* const* xn) {
                         kern.residual(w, kb, ke, r + base, b + base, x + base, L.diagf.data() + base, c, xn);
                     });
}

void StructuredMultigrid::multiply(const double* x, double* y) const {
    const Impl& m = *impl_;
    const Level& L = m.lv[0];
    for (int s = 0; s < L.lay.sets(); ++s)
        for_set_rows(L, L.a, s, x,
                     [&](int w, int kb, int ke, std::ptrdiff_t base, const double* const* c, const double* const* xn) {
                         m.kern.product(w, kb, ke, y + base, x + base, L.diag.data() + base, c, xn);
                     });
}

double StructuredMultigrid::multiply_dot(const double* x, double* y) const {
    multiply(x, y);
    return parallel_sum_lanes(static_cast<std::ptrdiff_t>(size()), [&](std::ptrdiff_t k) { return x[k] * y[k]; });
}

// Coarse entry k of set (c, colour) in padded row jp (parity q) has the fine children (a, b) in
// {0, 1}^2 at fine padded row 2 jp - 1 + b, entry 2 k + q - 1 + a of fine set (c, (a + b) % 2).

void StructuredMultigrid::Impl::restrict_to(const Level& f, const Level& c, const double* r, double* b) const {
    const Layout &fl = f.lay, &cl = c.lay;
    for (int s = 0; s < cl.sets(); ++s) {
        const int comp = s / 2;
        for_rows(cl, [&](int jp) {
            const int q = Layout::parity(s, jp);
            // fine rows past the box are halo rows (r = 0 there), as are fine entries past it
            const double* r0[2][2];
            for (int bb = 0; bb < 2; ++bb)
                for (int a = 0; a < 2; ++a)
                    r0[bb][a] = r + (2 * comp + ((a + bb) & 1)) * fl.set + (2 * jp - 1 + bb) * fl.row + q - 1 + a;
            double* out = b + static_cast<std::ptrdiff_t>(s) * cl.set + jp * cl.row;
            for (int k = Layout::k_begin(q); k < cl.k_end(q); ++k)
                out[k] = (r0[0][0][2 * k] + r0[0][1][2 * k]) + (r0[1][0][2 * k] + r0[1][1][2 * k]);
        });
    }
}

void StructuredMultigrid::Impl::prolong(const Level& f, const Level& c, const double* xc, double* x,
                                        double scale) const {
    // by fine rows: fine entry k of a row of parity q lies at i = 2 k + q - 1, its parent at
    // I = i / 2, i.e. padded ip = k + q: entry (k + q) / 2 of the coarse set of colour
    // (k + q + jp_c) % 2. Pairs of fine entries (m = k + q even, odd) take the two colours' entry
    // m / 2: a unit-stride loop over pairs.
    const Layout &fl = f.lay, &cl = c.lay;
    for (int sf = 0; sf < fl.sets(); ++sf) {
        const int comp = sf / 2;
        for_rows(fl, [&](int jp) {
            const int q = Layout::parity(sf, jp), jpc = (jp - 1) / 2 + 1;
            const int kb = Layout::k_begin(q), ke = fl.k_end(q);
            double* out = x + static_cast<std::ptrdiff_t>(sf) * fl.set + jp * fl.row - q;  // out[m]: fine entry m - q
            const double* even = xc + static_cast<std::ptrdiff_t>(2 * comp + (jpc & 1)) * cl.set + jpc * cl.row;
            const double* odd = xc + static_cast<std::ptrdiff_t>(2 * comp + ((jpc + 1) & 1)) * cl.set + jpc * cl.row;
            int m = kb + q;
            const int me = ke + q;
            if (m & 1) {
                out[m] += scale * odd[m >> 1];
                ++m;
            }
            const int pairs = (me - m) / 2, t0 = m >> 1;
            for (int t = t0; t < t0 + pairs; ++t) {
                out[2 * t] += scale * even[t];
                out[2 * t + 1] += scale * odd[t];
            }
            m += 2 * pairs;
            if (m < me) out[m] += scale * even[m >> 1];
        });
    }
}

void StructuredMultigrid::Impl::cycle(std::size_t l, const double* b, double* x) {
    Level& L = lv[l];
    if (l + 1 == lv.size()) {
        const auto n = static_cast<Eigen::Index>(coarse_flat.size());
        for (Eigen::Index r = 0; r < n; ++r) cb(r) = b[coarse_flat[static_cast<std::size_t>(r)]];
        cx = cb;
        if (use_ldlt) ldlt.solveInPlace(cx);
        else llt.solveInPlace(cx);
        std::fill(x, x + L.lay.size(), 0.0);
        for (Eigen::Index r = 0; r < n; ++r) x[coarse_flat[static_cast<std::size_t>(r)]] = cx(r);
        return;
    }
    const int sets = L.lay.sets();
    for (int sweep = 0; sweep < o.smoothing_sweeps; ++sweep)  // from x = 0 (every point written)
        for (int s = 0; s < sets; ++s) relax(L, s, b, x, sweep == 0);
    residual(L, b, x, L.r.data());
    Level& C = lv[l + 1];
    restrict_to(L, C, L.r.data(), C.b.data());
    cycle(l + 1, C.b.data(), C.x.data());
    if (static_cast<int>(l) < o.w_levels && l + 2 < lv.size()) {  // the W part: a second visit on the residual
        residual(C, C.b.data(), C.x.data(), C.b2.data());
        cycle(l + 1, C.b2.data(), C.x2.data());
        parallel_for(static_cast<std::ptrdiff_t>(C.lay.size()), [&](std::ptrdiff_t k) { C.x[k] += C.x2[k]; });
    }
    prolong(L, C, C.x.data(), x, o.coarse_scale);
    for (int sweep = 0; sweep < o.smoothing_sweeps; ++sweep)
        for (int s = sets - 1; s >= 0; --s) relax(L, s, b, x, false);
}

void StructuredMultigrid::apply(const double* r, double* z) { impl_->cycle(0, r, z); }

}  // namespace granvisc::axisym
