// granvisc axisym: the momentum stage, with the complete viscous term implicit.
//
// Predictor of an incremental pressure-correction scheme, on the staggered faces:
//   rho^{n+1} (u* - u~)/dt = -grad p^n - rho^{n+1} g e_z + div(2 eta D(u*)),
// where u~ is the transported velocity: by default (advective form) u~ = u^n - dt (u^n . grad) u^n;
// in the conservative form the velocity that the VOF's mass fluxes left in each control volume,
// (rho u)~ / rho^{n+1} (momentum_transport.hpp, handed in as u_transported).
// The viscous term is the whole of div(2 eta D), including the cross terms du/dz + dw/dr and the
// hoop term -2 eta u / r^2. It is discretised from the dissipation (per radian)
//   Q(u) = sum_cells 2 eta (D_rr^2 + D_zz^2) V + sum_u-faces 2 eta (u/r)^2 V
//        + sum_corners eta (du/dz + dw/dr)^2 V f,                        (2 eta D:D dV)
// (f: the corner's share of its control area, properties.hpp corner_shear); the viscous matrix is
// the Hessian of Q/2, a sum of rank-one terms w_e a_e a_e^T, hence symmetric positive semi-
// definite by construction, and with the mass term rho V/dt positive definite. Conjugate
// gradients (linear_solver.hpp) solve the coupled (u, w) system at once. The advection is
// explicit, from u^n and w^n, with TVD face values by default or first-order upwind (advection.hpp).
// Gravity and grad p^n enter at the faces exactly as in the projection (balanced force), so a
// fluid at rest in hydrostatic balance gets no force. Boundaries: see grid.hpp/properties.hpp.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "granvisc/axisym/advection.hpp"
#include "granvisc/axisym/grid.hpp"
#include "granvisc/axisym/linear_solver.hpp"
#include "granvisc/axisym/properties.hpp"
#include "granvisc/axisym/sparse.hpp"

namespace granvisc::axisym {

class Momentum {
public:
    Momentum(const Grid& g, const LinearSolverOptions& options);
    /// u, w: in u^n, out u*. p: p^n in cells. with_advection: include (u.grad)u, by `scheme`, in
    /// advective form; or, given u_transported and w_transported, take them as u~ (conservative form).
    SolveStats solve(const Properties& pr, const std::vector<double>& p, double gravity, double dt, bool with_advection,
                     AdvectionScheme scheme, std::vector<double>& u, std::vector<double>& w,
                     const std::vector<double>* u_transported = nullptr,
                     const std::vector<double>* w_transported = nullptr);
    /// Solve the last system again with the viscosity in pr (a Picard correction of the lagged
    /// viscosity): the same right-hand side and dt, from the last solution. u, w: out u*.
    SolveStats resolve(const Properties& pr, std::vector<double>& u, std::vector<double>& w);
    /// What a solve carries to the next one: its initial guess (the last step's increment and dt).
    struct Guess {
        std::vector<double> increment;
        double dt = 0;
    };
    Guess guess() const { return {last_increment_, last_dt_}; }
    void set_guess(Guess g) {
        last_increment_ = std::move(g.increment);
        last_dt_ = g.dt;
    }
    /// The system solve() solves, without solving it: the matrix (returned), rhs() and the
    /// initial guess initial_guess() (for benchmarks of the linear solvers; the same arguments as solve()).
    const Csr& system(const Properties& pr, const std::vector<double>& p, double gravity, double dt,
                      bool with_advection, AdvectionScheme scheme, const std::vector<double>& u,
                      const std::vector<double>& w, const std::vector<double>* u_transported = nullptr,
                      const std::vector<double>* w_transported = nullptr);
    const std::vector<double>& rhs() const { return rhs_; }
    const std::vector<double>& initial_guess() const { return x_; }
    /// The viscous matrix alone (Hessian of Q/2) for the eta in pr: for tests.
    const Csr& assemble(const Properties& pr, double dt, bool with_mass);
    int unknowns() const { return a_.n; }
    /// Unknown number of u-face k / w-face k (-1: a Dirichlet face).
    const std::vector<int>& u_id() const { return uid_; }
    const std::vector<int>& w_id() const { return wid_; }

private:
    struct Element {
        std::int8_t n = 0;
        std::int8_t kind = 0;      // 0: cell (2 eta V), 1: u-face hoop (2 eta V), 2: corner (eta V f)
        std::uint32_t source = 0;  // cell, u-face or corner index
        double volume = 0;         // V (times f for corners)
        int id[4] = {0, 0, 0, 0};
        double coef[4] = {0, 0, 0, 0};
        std::int32_t pos[16] = {};
    };
    Grid g_;
    std::vector<int> uid_, wid_;
    std::vector<Element> elements_;
    std::vector<std::int64_t> row_elements_ptr_;  // row r's elements: [ptr[r], ptr[r + 1]) of row_elements_
    std::vector<std::uint32_t> row_elements_;     // (element << 2) | a: the row is the element's a-th unknown
    Csr a_;
    std::unique_ptr<LinearSolver> solver_;
    std::vector<double> rhs_, x_, adv_u_, adv_w_;
    AdvectionWork adv_work_;
    // initial guess: u^n plus the last step's increment u* - u^n, scaled by dt / dt_prev
    std::vector<double> last_increment_;
    double last_dt_ = 0;
    std::vector<double> start_;  // the initial guess of the last solve (its increment's base)
    /// x_ -> u, w.
    void unpack(std::vector<double>& u, std::vector<double>& w) const;
};

}  // namespace granvisc::axisym
