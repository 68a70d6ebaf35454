// granvisc axisym: preconditioned conjugate gradients; the preconditioners (multigrid, Jacobi,
// the direct LDLT solve) are implementations of one interface, PreconditionerMethod (see
// linear_solver.hpp for the method and its conventions).
#include "granvisc/axisym/linear_solver.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>
#include <type_traits>

#include "granvisc/axisym/parallel.hpp"
#include "granvisc/rheology/params.hpp"

namespace granvisc::axisym {

const rheology::NameTable<Preconditioner>& name_table(Preconditioner) {
    static const rheology::NameTable<Preconditioner> t{
        "linear solver",
        {{Preconditioner::multigrid, "multigrid"}, {Preconditioner::jacobi, "jacobi"}, {Preconditioner::ldlt, "ldlt"}}};
    return t;
}

void validate(const LinearSolverOptions& o) {
    using rheology::detail::require;
    require(o.rel_tol > 0 && o.rel_tol < 1, "rel_tol", o.rel_tol, "in (0, 1)");
    require(o.abs_tol >= 0 && std::isfinite(o.abs_tol), "abs_tol", o.abs_tol, ">= 0");
    require(o.max_iterations >= 1, "max_iterations", o.max_iterations, ">= 1");
    require(o.smoothing_sweeps >= 1, "smoothing_sweeps", o.smoothing_sweeps, ">= 1");
    require(o.coarse_size >= 4, "coarse_size", o.coarse_size, ">= 4");
    require(o.coarse_scale > 0 && o.coarse_scale < 3, "coarse_scale", o.coarse_scale, "in (0, 3)");
}

namespace {

double dot(const std::vector<double>& a, const std::vector<double>& b) {
    return parallel_sum(static_cast<std::ptrdiff_t>(a.size()), [&](std::ptrdiff_t k) { return a[k] * b[k]; });
}

/// Number of Gauss-Seidel blocks of a level, fixed by its size and bandwidth only (so the result
/// does not depend on the thread count): blocks of one colour (even or odd) never couple, which
/// needs blocks at least one bandwidth long; an even number, or 1.
int gs_blocks(const Csr& a) {
    int bw = 0;
    for (int i = 0; i < a.n; ++i)
        for (std::int64_t k = a.ptr[i]; k < a.ptr[i + 1]; ++k) bw = std::max(bw, std::abs(a.col[k] - i));
    int nb = std::min(16, a.n / std::max(1, 2 * bw + 2));
    if (nb < 2) return 1;
    return nb - nb % 2;
}

/// One Gauss-Seidel pass over G blocks of rows [beg[g], end[g]) of a fixed-width matrix (W = 0:
/// width at run time) that do not couple (blocks of one colour): the blocks advance in
/// lockstep, a row of each in turn. A row waits for the row before it (its sum needs that row's
/// new value), so one block alone is a chain of dependent floating-point operations; G
/// independent chains keep the core busy. Every row does the same arithmetic in the same order
/// as a block done alone, so the result does not depend on G.
template <int W, int G>
void gauss_seidel_rows(const Ell& a, const double* inv, const double* b, double* x, const std::ptrdiff_t* beg,
                       const std::ptrdiff_t* end, bool forward) {
    const int w = W > 0 ? W : a.width;
    auto row = [&](std::ptrdiff_t i) {
        const int* c = a.col.data() + i * w;
        const double* v = a.val.data() + i * w;
        double s = b[i];
        for (int k = 0; k < w; ++k) s -= v[k] * x[c[k]];
        x[i] += s * inv[i];
    };
    std::ptrdiff_t m = end[0] - beg[0];
    for (int g = 1; g < G; ++g) m = std::min(m, end[g] - beg[g]);
    if (forward) {
        for (std::ptrdiff_t t = 0; t < m; ++t)
            for (int g = 0; g < G; ++g) row(beg[g] + t);
        for (int g = 0; g < G; ++g)
            for (std::ptrdiff_t i = beg[g] + m; i < end[g]; ++i) row(i);
    } else {
        for (std::ptrdiff_t t = 1; t <= m; ++t)
            for (int g = 0; g < G; ++g) row(end[g] - t);
        for (int g = 0; g < G; ++g)
            for (std::ptrdiff_t i = end[g] - m - 1; i >= beg[g]; --i) row(i);
    }
}

/// Blocks of one colour advanced in lockstep by one thread (see gauss_seidel_rows).
constexpr int kLockstep = 2;

struct Level {
    Csr own;  // coarse levels own their matrix; level 0 points to the caller's
    const Csr* a = nullptr;
    std::vector<int> agg;  // fine unknown -> coarse unknown (not on the coarsest level)
    // Galerkin product P^T A P with piecewise-constant P: coarse entry k sums the fine entries
    // galerkin_src[galerkin_ptr[k] .. galerkin_ptr[k + 1]), ascending (a parallel gather)
    std::vector<std::int64_t> galerkin_ptr, galerkin_src;
    std::vector<std::int64_t> child_ptr;  // coarse unknown -> its fine unknowns (on the next level)
    std::vector<int> child;
    Ell ell;  // the same matrix in fixed-width rows, for the sweeps and products
    std::vector<double> r, b, x, b2, x2, inv_diag;
    int blocks = 1;
};

/// What conjugate gradients asks of a preconditioner M ~ A: take new values of A (the pattern
/// it was built for) and apply z = M^{-1} r. An exact one (the direct solve) replaces CG.
class PreconditionerMethod {
public:
    virtual ~PreconditionerMethod() = default;
    /// Take the values of `a` (the pattern given at construction).
    virtual void update(const Csr& a) = 0;
    /// z = M^{-1} r.
    virtual void apply(const double* r, double* z) = 0;
    /// A in fixed-width rows for CG's products; nullptr: apply() solves A z = r exactly.
    virtual const Ell* matrix() const = 0;
    /// The exact solve succeeded (only asked of an exact method).
    virtual bool ok() const { return true; }
    virtual int levels() const { return 0; }
};

/// The diagonal: z = r / diag(A).
class JacobiMethod final : public PreconditionerMethod {
public:
    explicit JacobiMethod(const Csr& pattern) : a_(Ell::from(pattern)) {}
    void update(const Csr& a) override {
        csr_ = &a;
        a_.assign_values(a);
    }
    void apply(const double* r, double* z) override {
        const Csr& a = *csr_;
        parallel_for(a.n, [&](std::ptrdiff_t i) { z[i] = r[i] / a.val[a.diag[i]]; });
    }
    const Ell* matrix() const override { return &a_; }

private:
    Ell a_;
    const Csr* csr_ = nullptr;
};

/// Eigen's SimplicialLDLT: the pattern analysed once, the values factorised at every update.
class LdltMethod final : public PreconditionerMethod {
public:
    void update(const Csr& a) override {
        Eigen::SparseMatrix<double> s(a.n, a.n);
        std::vector<Eigen::Triplet<double>> t;
        t.reserve(a.nnz());
        for (int i = 0; i < a.n; ++i)
            for (std::int64_t k = a.ptr[i]; k < a.ptr[i + 1]; ++k) t.emplace_back(i, a.col[k], a.val[k]);
        s.setFromTriplets(t.begin(), t.end());
        if (!analysed_) {
            direct_.analyzePattern(s);
            analysed_ = true;
        }
        direct_.factorize(s);
    }
    void apply(const double* r, double* z) override {
        const Eigen::Index n = direct_.rows();
        Eigen::Map<const Eigen::VectorXd> rr(r, n);
        Eigen::VectorXd zz = direct_.solve(rr);
        std::copy(zz.data(), zz.data() + n, z);
    }
    const Ell* matrix() const override { return nullptr; }
    bool ok() const override { return direct_.info() == Eigen::Success; }

private:
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct_;
    bool analysed_ = false;
};

/// Aggregation multigrid, one V- or W-cycle per application (linear_solver.hpp).
class MultigridMethod final : public PreconditionerMethod {
public:
    MultigridMethod(const Csr& pattern, std::vector<UnknownKey> keys, const LinearSolverOptions& o) : o_(o) {
        build(pattern, std::move(keys));
    }
    void update(const Csr& a) override;
    void apply(const double* r, double* z) override { cycle(0, r, z); }
    const Ell* matrix() const override { return &lv_[0].ell; }
    int levels() const override { return static_cast<int>(lv_.size()); }

private:
    void build(const Csr& pattern, std::vector<UnknownKey> keys);
    void smooth(Level& L, const double* b, double* x, bool forward);
    void cycle(std::size_t l, const double* b, double* x);

    LinearSolverOptions o_;
    std::vector<Level> lv_;
    Eigen::LLT<Eigen::MatrixXd> llt_;
    Eigen::LDLT<Eigen::MatrixXd> ldlt_dense_;
    bool use_ldlt_dense_ = false;
};

void MultigridMethod::build(const Csr& pattern, std::vector<UnknownKey> keys) {
    const LinearSolverOptions& o = o_;
    lv_.clear();
    lv_.emplace_back();
    lv_[0].a = &pattern;
    for (;;) {
        Level& f = lv_.back();
        const int n = f.a->n;
        f.r.assign(n, 0.0);
        f.inv_diag.assign(n, 0.0);
        f.b.assign(n, 0.0);
        f.x.assign(n, 0.0);
        f.b2.assign(n, 0.0);
        f.x2.assign(n, 0.0);
        f.blocks = gs_blocks(*f.a);
        f.ell = Ell::from(*f.a);
        if (n <= o.coarse_size) break;
        std::map<std::tuple<int, int, int>, int> index;
        for (const auto& k : keys) index.emplace(std::make_tuple(k.j / 2, k.i / 2, k.component), 0);
        const int nc = static_cast<int>(index.size());
        if (nc == n) break;  // no further coarsening possible
        int next = 0;
        std::vector<UnknownKey> ckeys(nc);
        for (auto& [key, id] : index) {
            id = next++;
            ckeys[id] = {std::get<2>(key), std::get<1>(key), std::get<0>(key)};
        }
        f.agg.resize(n);
        for (int i = 0; i < n; ++i) f.agg[i] = index[std::make_tuple(keys[i].j / 2, keys[i].i / 2, keys[i].component)];
        PatternBuilder pb(nc);
        const Csr& fa = *f.a;
        for (int i = 0; i < n; ++i)
            for (std::int64_t k = fa.ptr[i]; k < fa.ptr[i + 1]; ++k) pb.add(f.agg[i], f.agg[fa.col[k]]);
        Level c;
        c.own = pb.build();
        std::vector<std::int64_t> coarse_entry(static_cast<std::size_t>(fa.nnz()));  // fine entry -> coarse entry
        for (int i = 0; i < n; ++i)
            for (std::int64_t k = fa.ptr[i]; k < fa.ptr[i + 1]; ++k)
                coarse_entry[k] = c.own.position(f.agg[i], f.agg[fa.col[k]]);
        f.galerkin_ptr.assign(static_cast<std::size_t>(c.own.nnz()) + 1, 0);
        for (std::int64_t k = 0; k < fa.nnz(); ++k) ++f.galerkin_ptr[coarse_entry[k] + 1];
        for (std::size_t k = 1; k < f.galerkin_ptr.size(); ++k) f.galerkin_ptr[k] += f.galerkin_ptr[k - 1];
        f.galerkin_src.resize(static_cast<std::size_t>(fa.nnz()));
        std::vector<std::int64_t> slot(f.galerkin_ptr.begin(), f.galerkin_ptr.end() - 1);
        for (std::int64_t k = 0; k < fa.nnz(); ++k) f.galerkin_src[slot[coarse_entry[k]]++] = k;
        f.child_ptr.assign(nc + 1, 0);
        for (int i = 0; i < n; ++i) ++f.child_ptr[f.agg[i] + 1];
        for (int k = 0; k < nc; ++k) f.child_ptr[k + 1] += f.child_ptr[k];
        f.child.resize(n);
        std::vector<std::int64_t> fill(f.child_ptr.begin(), f.child_ptr.end() - 1);
        for (int i = 0; i < n; ++i) f.child[fill[f.agg[i]]++] = i;
        keys = std::move(ckeys);
        lv_.push_back(std::move(c));
        lv_.back().a = &lv_.back().own;
        // the vector may have reallocated: re-point the owned matrices
        for (std::size_t l = 1; l < lv_.size(); ++l) lv_[l].a = &lv_[l].own;
    }
}

void MultigridMethod::update(const Csr& a) {
    lv_[0].a = &a;
    for (std::size_t l = 0; l + 1 < lv_.size(); ++l) {
        const Csr& fa = *lv_[l].a;
        Csr& ca = lv_[l + 1].own;
        const auto& ptr = lv_[l].galerkin_ptr;
        const auto& src = lv_[l].galerkin_src;
        parallel_for(ca.nnz(), [&](std::ptrdiff_t k) {
            double v = 0;
            for (std::int64_t m = ptr[k]; m < ptr[k + 1]; ++m) v += fa.val[src[m]];
            ca.val[k] = v;
        });
    }
    for (auto& L : lv_) {
        const Csr& la = *L.a;
        parallel_for(la.n, [&](std::ptrdiff_t i) { L.inv_diag[i] = 1.0 / la.val[la.diag[i]]; });
        L.ell.assign_values(la);
    }
    const Csr& c = *lv_.back().a;
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(c.n, c.n);
    for (int i = 0; i < c.n; ++i)
        for (std::int64_t k = c.ptr[i]; k < c.ptr[i + 1]; ++k) d(i, c.col[k]) = c.val[k];
    llt_.compute(d);
    use_ldlt_dense_ = llt_.info() != Eigen::Success;
    if (use_ldlt_dense_) ldlt_dense_.compute(d);
}

void MultigridMethod::smooth(Level& L, const double* b, double* x, bool forward) {
    // multiplicative block Gauss-Seidel in two colours: the even blocks (in parallel), then the
    // odd ones; backward = the adjoint (odd blocks first, rows in reverse), so that forward
    // before and backward after the coarse correction make a symmetric preconditioner.
    const int n = L.ell.n, nb = L.blocks;
    const double* inv = L.inv_diag.data();
    const Ell& e = L.ell;
    auto bound = [&](int blk) { return static_cast<std::ptrdiff_t>(n) * blk / nb; };
    // blocks first, first + 2, ... first + 2 (count - 1)
    auto blocks = [&](int first, int count) {
        std::ptrdiff_t beg[kLockstep], end[kLockstep];
        for (int g = 0; g < count; ++g) {
            beg[g] = bound(first + 2 * g);
            end[g] = bound(first + 2 * g + 1);
        }
        auto run = [&](auto width, auto group) {
            gauss_seidel_rows<decltype(width)::value, decltype(group)::value>(e, inv, b, x, beg, end, forward);
        };
        auto with_group = [&](auto width) {
            if (count == kLockstep) return run(width, std::integral_constant<int, kLockstep>{});
            for (int g = 0; g < count; ++g)
                gauss_seidel_rows<decltype(width)::value, 1>(e, inv, b, x, beg + g, end + g, forward);
        };
        with_fixed_width(e.width, with_group);
    };
    if (nb == 1) {
        blocks(0, 1);
        return;
    }
    const int per_colour = nb / 2, groups = (per_colour + kLockstep - 1) / kLockstep;
    for (int pass = 0; pass < 2; ++pass) {
        const int colour = forward ? pass : 1 - pass;
#pragma omp parallel for schedule(static) if (n >= kParallelThreshold)
        for (int grp = 0; grp < groups; ++grp) {
            const int first = grp * kLockstep, count = std::min(kLockstep, per_colour - first);
            blocks(colour + 2 * first, count);
        }
    }
}

void MultigridMethod::cycle(std::size_t l, const double* b, double* x) {
    const LinearSolverOptions& o = o_;
    Level& L = lv_[l];
    const int n = L.a->n;
    if (l + 1 == lv_.size()) {
        Eigen::Map<const Eigen::VectorXd> bb(b, n);
        Eigen::Map<Eigen::VectorXd> xx(x, n);
        xx = use_ldlt_dense_ ? Eigen::VectorXd(ldlt_dense_.solve(bb)) : Eigen::VectorXd(llt_.solve(bb));
        return;
    }
    std::fill(x, x + n, 0.0);
    for (int s = 0; s < o.smoothing_sweeps; ++s) smooth(L, b, x, true);
    residual(L.ell, b, x, L.r.data());
    Level& C = lv_[l + 1];
    const int nc = C.a->n;
    parallel_for(nc, [&](std::ptrdiff_t k) {
        double s = 0;
        for (std::int64_t m = L.child_ptr[k]; m < L.child_ptr[k + 1]; ++m) s += L.r[L.child[m]];
        C.b[k] = s;
    });
    cycle(l + 1, C.b.data(), C.x.data());
    if (o.w_cycle && l + 2 < lv_.size()) {
        multiply(C.ell, C.x.data(), C.b2.data());
        parallel_for(nc, [&](std::ptrdiff_t k) { C.b2[k] = C.b[k] - C.b2[k]; });
        cycle(l + 1, C.b2.data(), C.x2.data());
        parallel_for(nc, [&](std::ptrdiff_t k) { C.x[k] += C.x2[k]; });
    }
    const double sc = o.coarse_scale;
    parallel_for(n, [&](std::ptrdiff_t i) { x[i] += sc * C.x[L.agg[i]]; });
    for (int s = 0; s < o.smoothing_sweeps; ++s) smooth(L, b, x, false);
}

}  // namespace

struct LinearSolver::Impl {
    std::unique_ptr<PreconditionerMethod> method;
    std::vector<double> r, z, p, q;
};

LinearSolver::LinearSolver(const Csr& pattern, std::vector<UnknownKey> keys, LinearSolverOptions options)
    : impl_(std::make_unique<Impl>()), options_(options) {
    validate(options_);
    if (static_cast<int>(keys.size()) != pattern.n) throw std::logic_error("LinearSolver: one key per unknown");
    switch (options_.preconditioner) {
        case Preconditioner::multigrid:
            impl_->method = std::make_unique<MultigridMethod>(pattern, std::move(keys), options_);
            break;
        case Preconditioner::jacobi: impl_->method = std::make_unique<JacobiMethod>(pattern); break;
        case Preconditioner::ldlt: impl_->method = std::make_unique<LdltMethod>(); break;
    }
    impl_->r.assign(pattern.n, 0.0);
    impl_->z.assign(pattern.n, 0.0);
    impl_->p.assign(pattern.n, 0.0);
    impl_->q.assign(pattern.n, 0.0);
}

LinearSolver::~LinearSolver() = default;

int LinearSolver::levels() const { return impl_->method->levels(); }

SolveStats LinearSolver::solve(const Csr& a, const std::vector<double>& b, std::vector<double>& x) {
    Impl& m = *impl_;
    PreconditionerMethod& pc = *m.method;
    const LinearSolverOptions& o = options_;
    SolveStats st;
    const int n = a.n;
    const double bn = std::sqrt(dot(b, b));
    if (!(bn > 0)) {
        std::fill(x.begin(), x.end(), 0.0);
        st.converged = true;
        return st;
    }
    pc.update(a);
    const Ell* ea = pc.matrix();  // CG's products over fixed-width rows (bitwise the CSR's)
    if (!ea) {                    // an exact solve
        pc.apply(b.data(), x.data());
        multiply(a, x.data(), m.r.data());
        for (int i = 0; i < n; ++i) m.r[i] = b[i] - m.r[i];
        st.residual = std::sqrt(dot(m.r, m.r)) / bn;
        st.converged = pc.ok() && std::isfinite(st.residual);
        st.iterations = 1;
        return st;
    }
    residual(*ea, b.data(), x.data(), m.r.data());
    double rn = std::sqrt(dot(m.r, m.r));
    st.residual = rn / bn;
    if (rn <= o.rel_tol * bn || rn <= o.abs_tol) {
        st.converged = true;
        return st;
    }
    pc.apply(m.r.data(), m.z.data());
    m.p = m.z;
    double rz = dot(m.r, m.z);
    for (int it = 1; it <= o.max_iterations; ++it) {
        const double pq = multiply_dot(*ea, m.p.data(), m.q.data());
        if (!(pq > 0) || !std::isfinite(pq)) break;  // not SPD or broken down
        const double alpha = rz / pq;
        // x += alpha p, r -= alpha q and ||r||^2 in one pass (the same sum as dot(r, r))
        rn = std::sqrt(parallel_sum(n, [&](std::ptrdiff_t i) {
            x[i] += alpha * m.p[i];
            m.r[i] -= alpha * m.q[i];
            return m.r[i] * m.r[i];
        }));
        st.iterations = it;
        st.residual = rn / bn;
        if (rn <= o.rel_tol * bn || rn <= o.abs_tol) {
            st.converged = true;
            return st;
        }
        if (!std::isfinite(rn)) break;
        pc.apply(m.r.data(), m.z.data());
        const double rz_new = dot(m.r, m.z);
        const double beta = rz_new / rz;
        rz = rz_new;
        parallel_for(n, [&](std::ptrdiff_t i) { m.p[i] = m.z[i] + beta * m.p[i]; });
    }
    return st;
}

}  // namespace granvisc::axisym
