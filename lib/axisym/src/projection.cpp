// granvisc axisym: the pressure projection (see projection.hpp).
#include "granvisc/axisym/projection.hpp"

#include <algorithm>
#include <cmath>

#include "granvisc/axisym/parallel.hpp"

namespace granvisc::axisym {

Projection::Projection(const Grid& g, const LinearSolverOptions& options) : g_(g) {
    const int nr = g.nr, nz = g.nz;
    PatternBuilder pb(static_cast<int>(g.cells()));
    std::vector<UnknownKey> keys;
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nr; ++i) {
            const int k = static_cast<int>(g.c(i, j));
            if (i > 0) pb.add(k, k - 1);
            if (i < nr - 1) pb.add(k, k + 1);
            if (j > 0) pb.add(k, k - nr);
            if (j < nz - 1) pb.add(k, k + nr);
            keys.push_back({0, i, j});
        }
    a_ = pb.build();
    solver_ = std::make_unique<LinearSolver>(a_, std::move(keys), options);
    rhs_.assign(g.cells(), 0.0);
    phi_.assign(g.cells(), 0.0);
}

void Projection::assemble(const Properties& pr, double dt) {
    const Grid& g = g_;
    const int nr = g.nr, nz = g.nz;
    const bool open_base = g.base == BaseBoundary::open;
    parallel_for(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % nr), j = static_cast<int>(k / nr);
        const double ce = i < nr - 1 ? g.r_face(i + 1) * dt / pr.rho_u[g.u(i + 1, j)] : 0.0;
        const double cw = i > 0 ? g.r_face(i) * dt / pr.rho_u[g.u(i, j)] : 0.0;
        const double cn = g.r_centre(i) * dt / pr.rho_w[g.w(i, j + 1)] * (j < nz - 1 ? 1.0 : 2.0);
        const double cs = j > 0 ? g.r_centre(i) * dt / pr.rho_w[g.w(i, j)]
                                : (open_base ? 2.0 * g.r_centre(i) * dt / pr.rho_w[g.w(i, 0)] : 0.0);
        const std::int64_t b = a_.ptr[k];
        // entries sorted by column: k - nr, k - 1, k, k + 1, k + nr
        std::int64_t m = b;
        if (j > 0) a_.val[m++] = -cs;
        if (i > 0) a_.val[m++] = -cw;
        a_.val[m++] = ce + cw + cn + cs;
        if (i < nr - 1) a_.val[m++] = -ce;
        if (j < nz - 1) a_.val[m++] = -cn;
    });
}

namespace {
double divergence(const Grid& g, const std::vector<double>& u, const std::vector<double>& w, int i, int j) {
    // sum_faces A_f u_f . n / h  (A = r h)
    return g.r_face(i + 1) * u[g.u(i + 1, j)] - g.r_face(i) * u[g.u(i, j)] +
           g.r_centre(i) * (w[g.w(i, j + 1)] - w[g.w(i, j)]);
}
}  // namespace

const Csr& Projection::system(const Properties& pr, double dt, const std::vector<double>& u,
                              const std::vector<double>& w) {
    const Grid& g = g_;
    assemble(pr, dt);
    // c_f = r_f dt / rho_f (A_f / d_f = r_f); the rhs is - sum_f A_f u*_f . n = -h sum r u . n
    parallel_for(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % g.nr), j = static_cast<int>(k / g.nr);
        rhs_[k] = -g.h * divergence(g, u, w, i, j);
    });
    return a_;
}

SolveStats Projection::project(const Properties& pr, double dt, std::vector<double>& u, std::vector<double>& w,
                               std::vector<double>& p) {
    const Grid& g = g_;
    const int nr = g.nr, nz = g.nz;
    const double ih = 1.0 / g.h;
    system(pr, dt, u, w);
    std::fill(phi_.begin(), phi_.end(), 0.0);
    const SolveStats st = solver_->solve(a_, rhs_, phi_);
    parallel_for(static_cast<std::ptrdiff_t>(g.u_size()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % (nr + 1)), j = static_cast<int>(k / (nr + 1));
        if (i == 0 || i == nr) return;
        u[k] -= dt / pr.rho_u[k] * (phi_[g.c(i, j)] - phi_[g.c(i - 1, j)]) * ih;
    });
    parallel_for(static_cast<std::ptrdiff_t>(g.w_size()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % nr), j = static_cast<int>(k / nr);
        if (!g.w_free(j)) return;
        double grad;
        if (j == nz) grad = (0.0 - phi_[g.c(i, nz - 1)]) * 2.0 * ih;
        else if (j == 0) grad = (phi_[g.c(i, 0)] - 0.0) * 2.0 * ih;
        else grad = (phi_[g.c(i, j)] - phi_[g.c(i, j - 1)]) * ih;
        w[k] -= dt / pr.rho_w[k] * grad;
    });
    parallel_for(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) { p[k] += phi_[k]; });
    return st;
}

SolveStats Projection::hydrostatic(const Properties& pr, double gravity, std::vector<double>& p) {
    const Grid& g = g_;
    std::vector<double> u(g.u_size(), 0.0), w(g.w_size(), 0.0);
    for (int j = 0; j <= g.nz; ++j)
        for (int i = 0; i < g.nr; ++i)
            if (g.w_free(j)) w[g.w(i, j)] = -gravity;  // u* = -g dt e_z with dt = 1
    std::fill(p.begin(), p.end(), 0.0);
    return project(pr, 1.0, u, w, p);
}

double Projection::max_divergence(const std::vector<double>& u, const std::vector<double>& w) const {
    const Grid& g = g_;
    return parallel_max(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % g.nr), j = static_cast<int>(k / g.nr);
        return std::fabs(divergence(g, u, w, i, j)) / g.r_centre(i);
    });
}

}  // namespace granvisc::axisym
