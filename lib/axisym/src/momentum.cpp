// granvisc axisym: implicit momentum predictor (see momentum.hpp).
#include "granvisc/axisym/momentum.hpp"

#include <cmath>
#include <stdexcept>

#include "granvisc/axisym/parallel.hpp"

namespace granvisc::axisym {

Momentum::Momentum(const Grid& g, const LinearSolverOptions& options) : g_(g) {
    const int nr = g.nr, nz = g.nz;
    uid_.assign(g.u_size(), -1);
    wid_.assign(g.w_size(), -1);
    std::vector<UnknownKey> keys;
    int n = 0;
    // interleaved by grid position (j, i, component): a banded matrix, so that the block
    // Gauss-Seidel smoother of linear_solver.cpp can run its blocks in two colours
    for (int j = 0; j <= nz; ++j)
        for (int i = 0; i <= nr; ++i) {
            if (j < nz && i > 0 && i < nr) {
                uid_[g.u(i, j)] = n++;
                keys.push_back({0, i, j});
            }
            if (i < nr && g.w_free(j)) {
                wid_[g.w(i, j)] = n++;
                keys.push_back({1, i, j});
            }
        }
    auto id_of = [&](const StencilTerm& t) { return t.component == 0 ? uid_[t.index] : wid_[t.index]; };
    const double h = g.h, ih = 1.0 / h;
    auto push = [&](Element e) {
        int m = 0;  // drop Dirichlet terms
        for (int a = 0; a < e.n; ++a)
            if (e.id[a] >= 0) {
                e.id[m] = e.id[a];
                e.coef[m] = e.coef[a];
                ++m;
            }
        e.n = static_cast<std::int8_t>(m);
        if (m > 0) elements_.push_back(e);
    };
    for (int j = 0; j < nz; ++j)
        for (int i = 0; i < nr; ++i) {
            Element e;
            e.kind = 0;
            e.source = static_cast<std::uint32_t>(g.c(i, j));
            e.volume = g.cell_volume(i);
            e.n = 2;
            e.id[0] = uid_[g.u(i + 1, j)];
            e.coef[0] = ih;
            e.id[1] = uid_[g.u(i, j)];
            e.coef[1] = -ih;
            push(e);
            e.n = 2;
            e.id[0] = wid_[g.w(i, j + 1)];
            e.coef[0] = ih;
            e.id[1] = wid_[g.w(i, j)];
            e.coef[1] = -ih;
            push(e);
        }
    for (int j = 0; j < nz; ++j)
        for (int i = 1; i < nr; ++i) {
            Element e;
            e.kind = 1;
            e.source = static_cast<std::uint32_t>(g.u(i, j));
            e.volume = g.r_face(i) * h * h;
            e.n = 1;
            e.id[0] = uid_[g.u(i, j)];
            e.coef[0] = 1.0 / g.r_face(i);
            push(e);
        }
    for (int j = 0; j <= nz; ++j)
        for (int i = 1; i <= nr; ++i) {
            const CornerStencil s = corner_shear(g, i, j);
            if (s.n == 0 || s.fraction == 0) continue;
            Element e;
            e.kind = 2;
            e.source = static_cast<std::uint32_t>(corner_index(g, i, j));
            e.volume = g.r_face(i) * h * h * s.fraction;
            e.n = static_cast<std::int8_t>(s.n);
            for (int a = 0; a < s.n; ++a) {
                e.id[a] = id_of(s.t[a]);
                e.coef[a] = s.t[a].coef;
            }
            push(e);
        }
    PatternBuilder pb(n);
    for (const auto& e : elements_)
        for (int a = 0; a < e.n; ++a)
            for (int b = 0; b < e.n; ++b) pb.add(e.id[a], e.id[b]);
    a_ = pb.build();
    for (auto& e : elements_)
        for (int a = 0; a < e.n; ++a)
            for (int b = 0; b < e.n; ++b) e.pos[a * e.n + b] = static_cast<std::int32_t>(a_.position(e.id[a], e.id[b]));
    // each row's elements, in the elements' order: (element << 2) | the row's place a in it
    row_elements_ptr_.assign(static_cast<std::size_t>(n) + 1, 0);
    for (const auto& e : elements_)
        for (int a = 0; a < e.n; ++a) ++row_elements_ptr_[static_cast<std::size_t>(e.id[a]) + 1];
    for (int r = 0; r < n; ++r) row_elements_ptr_[r + 1] += row_elements_ptr_[r];
    row_elements_.resize(static_cast<std::size_t>(row_elements_ptr_[n]));
    std::vector<std::int64_t> fill(row_elements_ptr_.begin(), row_elements_ptr_.end() - 1);
    for (std::size_t k = 0; k < elements_.size(); ++k)
        for (int a = 0; a < elements_[k].n; ++a)
            row_elements_[static_cast<std::size_t>(fill[elements_[k].id[a]]++)] =
                static_cast<std::uint32_t>(k << 2) | static_cast<std::uint32_t>(a);
    solver_ = std::make_unique<LinearSolver>(a_, std::move(keys), options);
    rhs_.assign(n, 0.0);
    x_.assign(n, 0.0);
    adv_u_.assign(g.u_size(), 0.0);
    adv_w_.assign(g.w_size(), 0.0);
}

const Csr& Momentum::assemble(const Properties& pr, double dt, bool with_mass) {
    // row by row (in parallel): each row takes its elements' terms w_e c_a c_b in the elements'
    // order, the order a loop over the elements would add them in
    parallel_for(a_.n, [&](std::ptrdiff_t r) {
        for (std::int64_t k = a_.ptr[r]; k < a_.ptr[r + 1]; ++k) a_.val[k] = 0.0;
        for (std::int64_t m = row_elements_ptr_[r]; m < row_elements_ptr_[r + 1]; ++m) {
            const std::uint32_t code = row_elements_[m];
            const Element& e = elements_[code >> 2];
            const int a = static_cast<int>(code & 3u);
            double wgt;
            switch (e.kind) {
                case 0: wgt = 2.0 * pr.eta[e.source] * e.volume; break;
                case 1: wgt = 2.0 * pr.eta_u[e.source] * e.volume; break;
                default: wgt = pr.eta_corner[e.source] * e.volume; break;
            }
            const double wa = wgt * e.coef[a];
            for (int b = 0; b < e.n; ++b) a_.val[e.pos[a * e.n + b]] += wa * e.coef[b];
        }
    });
    if (with_mass) {
        const Grid& g = g_;
        parallel_for(static_cast<std::ptrdiff_t>(uid_.size()), [&](std::ptrdiff_t k) {
            if (uid_[k] < 0) return;
            const int i = static_cast<int>(k % (g.nr + 1));
            a_.val[a_.diag[uid_[k]]] += pr.rho_u[k] * g.r_face(i) * g.h * g.h / dt;
        });
        parallel_for(static_cast<std::ptrdiff_t>(wid_.size()), [&](std::ptrdiff_t k) {
            if (wid_[k] < 0) return;
            const int i = static_cast<int>(k % g.nr), j = static_cast<int>(k / g.nr);
            const double half = (j == 0 || j == g.nz) ? 0.5 : 1.0;
            a_.val[a_.diag[wid_[k]]] += pr.rho_w[k] * g.cell_volume(i) * half / dt;
        });
    }
    return a_;
}

const Csr& Momentum::system(const Properties& pr, const std::vector<double>& p, double gravity, double dt,
                            bool with_advection, AdvectionScheme scheme, const std::vector<double>& u,
                            const std::vector<double>& w, const std::vector<double>* u_tr,
                            const std::vector<double>* w_tr) {
    const Grid& g = g_;
    const int nr = g.nr, nz = g.nz;
    const double h = g.h, ih = 1.0 / h;
    assemble(pr, dt, true);
    if (with_advection && !u_tr) momentum_advection(g, u, w, dt, scheme, adv_u_, adv_w_, adv_work_);
    else {
        std::fill(adv_u_.begin(), adv_u_.end(), 0.0);
        std::fill(adv_w_.begin(), adv_w_.end(), 0.0);
    }
    parallel_for(static_cast<std::ptrdiff_t>(g.u_size()), [&](std::ptrdiff_t k) {
        const int id = uid_[k];
        if (id < 0) return;
        const int i = static_cast<int>(k % (nr + 1)), j = static_cast<int>(k / (nr + 1));
        const double vol = g.r_face(i) * h * h;
        const double dpdr = (p[g.c(i, j)] - p[g.c(i - 1, j)]) * ih;
        rhs_[id] = vol * (pr.rho_u[k] * ((u_tr ? (*u_tr)[k] : u[k]) / dt - adv_u_[k]) - dpdr);
        x_[id] = u[k];
    });
    parallel_for(static_cast<std::ptrdiff_t>(g.w_size()), [&](std::ptrdiff_t k) {
        const int id = wid_[k];
        if (id < 0) return;
        const int i = static_cast<int>(k % nr), j = static_cast<int>(k / nr);
        double dpdz, half = 1.0;
        if (j == nz) {
            dpdz = (0.0 - p[g.c(i, nz - 1)]) * 2.0 * ih;
            half = 0.5;
        } else if (j == 0) {
            dpdz = (p[g.c(i, 0)] - 0.0) * 2.0 * ih;
            half = 0.5;
        } else dpdz = (p[g.c(i, j)] - p[g.c(i, j - 1)]) * ih;
        const double vol = g.cell_volume(i) * half;
        rhs_[id] = vol * (pr.rho_w[k] * ((w_tr ? (*w_tr)[k] : w[k]) / dt - adv_w_[k] - gravity) - dpdz);
        x_[id] = w[k];
    });
    // initial guess: u^n + (dt / dt_prev) (u*_prev - u^{n-1}) (the acceleration changes slowly)
    start_ = x_;
    if (last_dt_ > 0 && last_increment_.size() == x_.size()) {
        const double s = dt / last_dt_;
        parallel_for(static_cast<std::ptrdiff_t>(x_.size()),
                     [&](std::ptrdiff_t k) { x_[k] += s * last_increment_[k]; });
    }
    return a_;
}

SolveStats Momentum::solve(const Properties& pr, const std::vector<double>& p, double gravity, double dt,
                           bool with_advection, AdvectionScheme scheme, std::vector<double>& u, std::vector<double>& w,
                           const std::vector<double>* u_tr, const std::vector<double>* w_tr) {
    system(pr, p, gravity, dt, with_advection, scheme, u, w, u_tr, w_tr);
    const SolveStats st = solver_->solve(a_, rhs_, x_);
    last_increment_.resize(x_.size());
    parallel_for(static_cast<std::ptrdiff_t>(x_.size()),
                 [&](std::ptrdiff_t k) { last_increment_[k] = x_[k] - start_[k]; });
    last_dt_ = dt;
    unpack(u, w);
    return st;
}

SolveStats Momentum::resolve(const Properties& pr, std::vector<double>& u, std::vector<double>& w) {
    assemble(pr, last_dt_, true);
    const SolveStats st = solver_->solve(a_, rhs_, x_);
    parallel_for(static_cast<std::ptrdiff_t>(x_.size()),
                 [&](std::ptrdiff_t k) { last_increment_[k] = x_[k] - start_[k]; });
    unpack(u, w);
    return st;
}

void Momentum::unpack(std::vector<double>& u, std::vector<double>& w) const {
    parallel_for(static_cast<std::ptrdiff_t>(g_.u_size()),
                 [&](std::ptrdiff_t k) { u[k] = uid_[k] >= 0 ? x_[uid_[k]] : 0.0; });
    parallel_for(static_cast<std::ptrdiff_t>(g_.w_size()),
                 [&](std::ptrdiff_t k) { w[k] = wid_[k] >= 0 ? x_[wid_[k]] : 0.0; });
}

}  // namespace granvisc::axisym
