// granvisc axisym: conjugate gradients for the SPD systems of a time step, with a choice of
// preconditioner (swappable: --linear-solver):
//   multigrid  aggregation multigrid on the structured grid: unknowns are grouped 2 x 2 by
//              their (component, i, j) grid index, the coarse operators are Galerkin
//              products P^T A P with piecewise-constant P (so coefficient jumps of 1e8 between
//              static sand and air are inherited exactly, not re-discretised), a symmetric
//              block Gauss-Seidel smoother in two colours of fixed blocks (forward before,
//              backward after the coarse correction; unknowns numbered by grid position so the
//              matrix is banded; the result does not depend on the thread count)
//              and a dense Cholesky solve on the coarsest level. A V-cycle, or a W-cycle on
//              the finest w_levels levels and a V-cycle below them.
//              The sweeps and products run over a fixed-width (ELL) copy of each level's
//              matrix, and each thread advances two blocks of one colour in lockstep (a sweep
//              is a chain of dependent operations; two independent chains keep a core busy):
//              both change no operation, so results equal the plain CSR loops' bit for bit.
//   jacobi     the diagonal (for comparison); its products run over the same fixed-width rows.
//   ldlt       Eigen's SimplicialLDLT direct solve (for comparison and tests).
// Convergence: ||b - A x||_2 <= rel_tol ||b||_2 (or abs_tol). Both matrices of the collapse
// solver are symmetric positive definite (see momentum.hpp and projection.hpp).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "granvisc/axisym/sparse.hpp"
#include "granvisc/rheology/names.hpp"

namespace granvisc::axisym {

enum class Preconditioner { multigrid, jacobi, ldlt };
/// Its names (rheology/names.hpp): multigrid, jacobi, ldlt.
const rheology::NameTable<Preconditioner>& name_table(Preconditioner);

struct LinearSolverOptions {
    Preconditioner preconditioner = Preconditioner::multigrid;  ///< see above
    double rel_tol = 1e-8;                                      ///< relative residual ||r|| / ||b|| to reach; (0, 1)
    double abs_tol = 1e-300;   ///< absolute residual that also counts as converged; >= 0
    int max_iterations = 500;  ///< CG iterations before the solve counts as failed; >= 1
    int smoothing_sweeps = 1;  ///< Gauss-Seidel sweeps before and after the coarse correction; >= 1
    int coarse_size = 64;      ///< unknowns at or below which a level is solved directly; >= 4
    /// the finest levels whose coarse correction is made twice: a W-cycle on them, a V-cycle below
    /// (0: a V-cycle; at least the number of levels: a W-cycle); >= 0
    int w_levels = 0;
    double coarse_scale = 1.0;  ///< over-correction factor of the coarse-grid correction; (0, 3)
    /// multigrid: the preconditioner (coarse levels, smoother copies) is rebuilt from the matrix
    /// at least every setup_interval solves (1: every solve; CG's products always use the current
    /// matrix); >= 1
    int setup_interval = 1;
    /// ... and as soon as a solve takes more than setup_growth times the CG iterations of the
    /// first solve with the current preconditioner; >= 1
    double setup_growth = 1.25;
};
void validate(const LinearSolverOptions& o);

/// Grid index of an unknown, used to aggregate it: component (0 = p or u, 1 = w), i, j.
struct UnknownKey {
    int component = 0, i = 0, j = 0;
};

struct SolveStats {
    int iterations = 0;
    double residual = 0;  ///< final ||r|| / ||b||
    bool converged = false;
};

class LinearSolver {
public:
    /// `pattern`: the matrix's sparsity (values ignored); keys: one per unknown.
    LinearSolver(const Csr& pattern, std::vector<UnknownKey> keys, LinearSolverOptions options);
    ~LinearSolver();
    LinearSolver(const LinearSolver&) = delete;
    LinearSolver& operator=(const LinearSolver&) = delete;
    /// Solve A x = b with x as initial guess. A must have the pattern given at construction.
    SolveStats solve(const Csr& a, const std::vector<double>& b, std::vector<double>& x);
    const LinearSolverOptions& options() const { return options_; }
    int levels() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    LinearSolverOptions options_;
};

}  // namespace granvisc::axisym
