// granvisc axisym: the projection stage (incremental pressure correction with variable density).
//
// With u* from the momentum stage and phi = p^{n+1} - p^n in cells:
//   sum_faces c_f (phi_P - phi_nb) = - sum_faces A_f u*_f . n_out,   c_f = A_f dt / (rho_f d_f),
//   u^{n+1}_f = u*_f - dt / rho_f (grad phi)_f,   p^{n+1} = p^n + phi,
// A_f = r_f h (per radian), d_f = h between centres, h/2 to an open boundary where p = 0 (the
// top, and an open base). The matrix is the 5-point variable-coefficient Laplacian with the
// axisymmetric weights, symmetric positive definite thanks to the Dirichlet top. After the
// projection sum_faces A_f u_f . n = 0 in every cell to the solver tolerance.
//
// p is the full mechanical pressure (positive in compression, 0 at the open top), the pressure
// that enters the rheology (floored at 0 by the kernel). Before the first step it is the
// hydrostatic pressure of the initial density field: hydrostatic() projects the gravity field,
//   sum_faces c_f (p_P - p_nb) = - sum_faces A_f (-g dt e_z)_f . n_out,
// which is p = rho g (depth) for a layered fluid, and the discrete balance that keeps a fluid at
// rest (momentum.hpp uses the same face gradient and face density).
#pragma once

#include <memory>
#include <vector>

#include "granvisc/axisym/grid.hpp"
#include "granvisc/axisym/linear_solver.hpp"
#include "granvisc/axisym/properties.hpp"
#include "granvisc/axisym/sparse.hpp"

namespace granvisc::axisym {

class Projection {
public:
    Projection(const Grid& g, const LinearSolverOptions& options);
    /// u, w: in u*, out u^{n+1}; p: in p^n, out p^{n+1}.
    SolveStats project(const Properties& pr, double dt, std::vector<double>& u, std::vector<double>& w,
                       std::vector<double>& p);
    /// The system project() solves for phi (from phi = 0), without solving it: the matrix
    /// (returned) and rhs() (for benchmarks of the linear solvers).
    const Csr& system(const Properties& pr, double dt, const std::vector<double>& u, const std::vector<double>& w);
    const std::vector<double>& rhs() const { return rhs_; }
    /// p of a fluid at rest under gravity for the densities in pr.
    SolveStats hydrostatic(const Properties& pr, double gravity, std::vector<double>& p);
    /// Largest |sum_faces A_f u_f . n| / (V / h) in any cell [1/s x h]: the discrete divergence.
    double max_divergence(const std::vector<double>& u, const std::vector<double>& w) const;

private:
    void assemble(const Properties& pr, double dt);
    Grid g_;
    Csr a_;
    std::unique_ptr<LinearSolver> solver_;
    std::vector<double> rhs_, phi_;
};

}  // namespace granvisc::axisym
