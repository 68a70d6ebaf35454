// granvisc axisym: preconditioned conjugate gradients; the preconditioners (multigrid, Jacobi,
// the direct LDLT solve) are implementations of one interface, PreconditionerMethod (see
// linear_solver.hpp for the method and its conventions).
#include "granvisc/axisym/linear_solver.hpp"

#include <Eigen/Dense>
#include <Eigen/Sparse>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "granvisc/axisym/multigrid.hpp"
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
    require(o.w_levels >= 0, "w_levels", o.w_levels, ">= 0");
    require(o.coarse_scale > 0 && o.coarse_scale < 3, "coarse_scale", o.coarse_scale, "in (0, 3)");
    require(o.setup_interval >= 1, "setup_interval", o.setup_interval, ">= 1");
    require(o.setup_growth >= 1 && std::isfinite(o.setup_growth), "setup_growth", o.setup_growth, ">= 1");
}

namespace {

/// One chunk of step_x_r: x += alpha p, r -= alpha q, the sum of r^2 in eight lanes.
double step_chunk(std::ptrdiff_t n, double alpha, double* __restrict x, double* __restrict r,
                  const double* __restrict p, const double* __restrict q) {
    double acc[8] = {};
    std::ptrdiff_t k = 0;
    for (; k + 8 <= n; k += 8)
        for (int l = 0; l < 8; ++l) {
            x[k + l] += alpha * p[k + l];
            r[k + l] -= alpha * q[k + l];
            acc[l] += r[k + l] * r[k + l];
        }
    double s = ((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]));
    for (; k < n; ++k) {
        x[k] += alpha * p[k];
        r[k] -= alpha * q[k];
        s += r[k] * r[k];
    }
    return s;
}

/// CG's update x += alpha p, r -= alpha q in one pass; returns ||r||^2 (summed as
/// parallel_sum_lanes does: fixed chunks, eight lanes each).
double step_x_r(std::ptrdiff_t n, double alpha, double* x, double* r, const double* p, const double* q) {
    std::array<double, kReductionChunks> part{};
    parallel_chunks(n, kReductionChunks, [&](int c, std::ptrdiff_t b, std::ptrdiff_t e) {
        part[static_cast<std::size_t>(c)] = step_chunk(e - b, alpha, x + b, r + b, p + b, q + b);
    });
    double s = 0;
    for (double v : part) s += v;
    return s;
}

/// What conjugate gradients asks of a preconditioner M ~ A, in the method's own vector layout
/// (of size(), into which gather() puts the unknowns): take new values of A (the pattern it was
/// built for), the products with A and z = M^{-1} r. An exact one (the direct solve) replaces CG.
class PreconditionerMethod {
public:
    virtual ~PreconditionerMethod() = default;
    /// Take the values of `a` (the pattern given at construction); without `rebuild` a method may
    /// keep the preconditioner it built from an earlier matrix (the products use `a`'s values).
    virtual void update(const Csr& a, bool rebuild) = 0;
    virtual std::size_t size() const = 0;
    virtual void gather(const double* compact, double* v) const = 0;
    virtual void scatter(const double* v, double* compact) const = 0;
    virtual void multiply(const double* x, double* y) const = 0;
    /// y = A x and returns x . y.
    virtual double multiply_dot(const double* x, double* y) const = 0;
    /// z = M^{-1} r.
    virtual void apply(const double* r, double* z) = 0;
    /// apply() solves A z = r exactly (CG is not needed).
    virtual bool exact() const { return false; }
    /// The exact solve succeeded (only asked of an exact method).
    virtual bool ok() const { return true; }
    virtual int levels() const { return 0; }
};

/// The diagonal: z = r / diag(A); products over fixed-width rows (bitwise the CSR's).
class JacobiMethod final : public PreconditionerMethod {
public:
    explicit JacobiMethod(const Csr& pattern) : a_(Ell::from(pattern)), inv_(static_cast<std::size_t>(pattern.n)) {}
    void update(const Csr& a, bool) override {
        a_.assign_values(a);
        parallel_for(a.n, [&](std::ptrdiff_t i) { inv_[i] = 1.0 / a.val[a.diag[i]]; });
    }
    std::size_t size() const override { return static_cast<std::size_t>(a_.n); }
    void gather(const double* c, double* v) const override { std::copy(c, c + a_.n, v); }
    void scatter(const double* v, double* c) const override { std::copy(v, v + a_.n, c); }
    void multiply(const double* x, double* y) const override { axisym::multiply(a_, x, y); }
    double multiply_dot(const double* x, double* y) const override { return axisym::multiply_dot(a_, x, y); }
    void apply(const double* r, double* z) override {
        parallel_for(a_.n, [&](std::ptrdiff_t i) { z[i] = r[i] * inv_[i]; });
    }

private:
    Ell a_;
    std::vector<double> inv_;
};

/// Eigen's SimplicialLDLT: the pattern analysed once, the values factorised at every update.
class LdltMethod final : public PreconditionerMethod {
public:
    explicit LdltMethod(const Csr& pattern) : n_(pattern.n) {}
    void update(const Csr& a, bool) override {
        csr_ = &a;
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
    std::size_t size() const override { return static_cast<std::size_t>(n_); }
    void gather(const double* c, double* v) const override { std::copy(c, c + n_, v); }
    void scatter(const double* v, double* c) const override { std::copy(v, v + n_, c); }
    void multiply(const double* x, double* y) const override { axisym::multiply(*csr_, x, y); }
    double multiply_dot(const double* x, double* y) const override {
        multiply(x, y);
        return parallel_sum(n_, [&](std::ptrdiff_t k) { return x[k] * y[k]; });
    }
    void apply(const double* r, double* z) override {
        Eigen::Map<const Eigen::VectorXd> rr(r, n_);
        Eigen::VectorXd zz = direct_.solve(rr);
        std::copy(zz.data(), zz.data() + n_, z);
    }
    bool exact() const override { return true; }
    bool ok() const override { return direct_.info() == Eigen::Success; }

private:
    int n_;
    const Csr* csr_ = nullptr;
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> direct_;
    bool analysed_ = false;
};

/// Aggregation multigrid on the structured grid, one V- or W-cycle per application (multigrid.hpp).
class MultigridMethod final : public PreconditionerMethod {
public:
    MultigridMethod(const Csr& pattern, const std::vector<UnknownKey>& keys, const LinearSolverOptions& o)
        : mg_(pattern, keys, o) {}
    void update(const Csr& a, bool rebuild) override { mg_.update(a, rebuild); }
    std::size_t size() const override { return mg_.size(); }
    void gather(const double* c, double* v) const override { mg_.gather(c, v); }
    void scatter(const double* v, double* c) const override { mg_.scatter(v, c); }
    void multiply(const double* x, double* y) const override { mg_.multiply(x, y); }
    double multiply_dot(const double* x, double* y) const override { return mg_.multiply_dot(x, y); }
    void apply(const double* r, double* z) override { mg_.apply(r, z); }
    int levels() const override { return mg_.levels(); }

private:
    StructuredMultigrid mg_;
};

}  // namespace

struct LinearSolver::Impl {
    std::unique_ptr<PreconditionerMethod> method;
    std::vector<double> b, x, r, z, p, q;  // in the method's layout
    // the preconditioner's age: solves since it was built, the iterations of the first of them
    // and of the last
    int age = 0, first_iterations = 0, last_iterations = 0;
    bool built = false;
};

LinearSolver::LinearSolver(const Csr& pattern, std::vector<UnknownKey> keys, LinearSolverOptions options)
    : impl_(std::make_unique<Impl>()), options_(options) {
    validate(options_);
    if (static_cast<int>(keys.size()) != pattern.n) throw std::logic_error("LinearSolver: one key per unknown");
    switch (options_.preconditioner) {
        case Preconditioner::multigrid:
            impl_->method = std::make_unique<MultigridMethod>(pattern, keys, options_);
            break;
        case Preconditioner::jacobi: impl_->method = std::make_unique<JacobiMethod>(pattern); break;
        case Preconditioner::ldlt: impl_->method = std::make_unique<LdltMethod>(pattern); break;
    }
    const std::size_t n = impl_->method->size();
    for (auto* v : {&impl_->b, &impl_->x, &impl_->r, &impl_->z, &impl_->p, &impl_->q}) v->assign(n, 0.0);
}

LinearSolver::~LinearSolver() = default;

int LinearSolver::levels() const { return impl_->method->levels(); }

SolveStats LinearSolver::solve(const Csr& a, const std::vector<double>& b_in, std::vector<double>& x_out) {
    Impl& m = *impl_;
    PreconditionerMethod& pc = *m.method;
    const LinearSolverOptions& o = options_;
    SolveStats st;
    const auto n = static_cast<std::ptrdiff_t>(pc.size());
    const double bn = std::sqrt(parallel_sum(a.n, [&](std::ptrdiff_t k) { return b_in[k] * b_in[k]; }));
    if (!(bn > 0)) {
        std::fill(x_out.begin(), x_out.end(), 0.0);
        st.converged = true;
        return st;
    }
    // rebuild the preconditioner when it is setup_interval solves old or the iterations have
    // grown by setup_growth since it was built
    const bool rebuild =
        !m.built || m.age >= o.setup_interval || m.last_iterations > o.setup_growth * std::max(1, m.first_iterations);
    pc.update(a, rebuild);
    if (rebuild) m.age = 0;
    m.built = true;
    ++m.age;
    std::vector<double>&b = m.b, &x = m.x, &r = m.r, &z = m.z, &p = m.p, &q = m.q;
    pc.gather(b_in.data(), b.data());
    if (pc.exact()) {
        pc.apply(b.data(), x.data());
        pc.scatter(x.data(), x_out.data());
        pc.multiply(x.data(), r.data());
        const double rn = std::sqrt(parallel_sum(n, [&](std::ptrdiff_t i) { return (b[i] - r[i]) * (b[i] - r[i]); }));
        st.residual = rn / bn;
        st.converged = pc.ok() && std::isfinite(st.residual);
        st.iterations = 1;
        return st;
    }
    auto dot = [&](const std::vector<double>& u, const std::vector<double>& v) {
        const double *uu = u.data(), *vv = v.data();
        return parallel_sum_lanes(n, [&](std::ptrdiff_t k) { return uu[k] * vv[k]; });
    };
    pc.gather(x_out.data(), x.data());
    pc.multiply(x.data(), r.data());
    parallel_for(n, [&](std::ptrdiff_t i) { r[i] = b[i] - r[i]; });
    double rn = std::sqrt(dot(r, r));
    st.residual = rn / bn;
    auto done = [&] {
        pc.scatter(x.data(), x_out.data());
        m.last_iterations = st.iterations;
        if (m.age == 1) m.first_iterations = st.iterations;
        return st;
    };
    if (rn <= o.rel_tol * bn || rn <= o.abs_tol) {
        st.converged = true;
        return done();
    }
    pc.apply(r.data(), z.data());
    p = z;
    double rz = dot(r, z);
    for (int it = 1; it <= o.max_iterations; ++it) {
        const double pq = pc.multiply_dot(p.data(), q.data());
        if (!(pq > 0) || !std::isfinite(pq)) break;  // not SPD or broken down
        const double alpha = rz / pq;
        // x += alpha p, r -= alpha q and ||r||^2 in one pass (the same sum as dot(r, r))
        rn = std::sqrt(step_x_r(n, alpha, x.data(), r.data(), p.data(), q.data()));
        st.iterations = it;
        st.residual = rn / bn;
        if (rn <= o.rel_tol * bn || rn <= o.abs_tol) {
            st.converged = true;
            return done();
        }
        if (!std::isfinite(rn)) break;
        pc.apply(r.data(), z.data());
        const double rz_new = dot(r, z);
        const double beta = rz_new / rz;
        rz = rz_new;
        double* pw = p.data();
        const double* zz = z.data();
        parallel_for(n, [&](std::ptrdiff_t i) { pw[i] = zz[i] + beta * pw[i]; });
    }
    return done();
}

}  // namespace granvisc::axisym
