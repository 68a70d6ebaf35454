// granvisc axisym: aggregation multigrid on the structured grid, the preconditioner of
// linear_solver.hpp's conjugate gradients.
//
// The unknowns (component c, i, j) live on one box of grid positions (UnknownKey); a position
// without an unknown (the axis' u, the base's w) is an inactive point that stays 0. Every
// coupling reaches at most one position in i and in j (the 5-point pressure Laplacian, the
// 9-point coupled viscous stencil of momentum.hpp), so a row is a fixed stencil of
// (component, di, dj) offsets and no column indices are stored.
//
// Levels: the unknowns are grouped 2 x 2 by their grid index (i / 2, j / 2) per component;
// the coarse operators are Galerkin products P^T A P with piecewise-constant P (coefficient jumps
// of 1e8 between static sand and air are inherited exactly, not re-discretised), and again
// reach one position: every level has the same kind of stencil. The coarsest level (at most
// coarse_size unknowns) is solved by a dense Cholesky factorisation.
//
// Smoother: multi-colour Gauss-Seidel. A component's positions are split by the parity of
// i + j (red, black); the 5-point couplings of a component join only red to black, so each
// (component, colour) set is relaxed at once (Jacobi within the set, Gauss-Seidel between the
// sets). Forward before the coarse correction in the order (c0 red, c0 black, c1 red, c1 black),
// backward after it: a symmetric preconditioner. Each set is stored contiguously, row by row
// (red-black ordering), so a row of a set is a unit-stride loop with fixed offsets that the
// compiler vectorises; rows are independent, so the result does not depend on the thread count.
//
// Storage: the operator in double (for CG's products and the Galerkin products), the smoother's
// copy of every level in float (half the memory traffic of the sweeps; the preconditioner needs
// no more than float's 7 digits, CG's residual is computed in double).
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "granvisc/axisym/sparse.hpp"

namespace granvisc::axisym {

struct LinearSolverOptions;
struct UnknownKey;

class StructuredMultigrid {
public:
    /// `pattern`: the matrix's sparsity (values ignored); keys: one per unknown. Throws
    /// std::invalid_argument when a coupling reaches beyond the next grid position.
    StructuredMultigrid(const Csr& pattern, const std::vector<UnknownKey>& keys, const LinearSolverOptions& o);
    ~StructuredMultigrid();
    StructuredMultigrid(const StructuredMultigrid&) = delete;
    StructuredMultigrid& operator=(const StructuredMultigrid&) = delete;

    /// Length of a vector in the grid layout (inactive points and a halo included, all 0).
    std::size_t size() const;
    /// Unknowns in the pattern's numbering -> the grid layout (the rest left as it is) and back.
    void gather(const double* compact, double* v) const;
    void scatter(const double* v, double* compact) const;
    /// Take the values of `a` (the pattern given at construction): the operator and, with
    /// `hierarchy`, the preconditioner built from it (the Galerkin products, the smoother's
    /// copies and the coarsest factorisation); without, the preconditioner stays the one built
    /// from an earlier operator (still symmetric positive definite, so CG still converges).
    void update(const Csr& a, bool hierarchy = true);
    /// y = A x (double; y's inactive points are 0).
    void multiply(const double* x, double* y) const;
    /// y = A x and returns x . y.
    double multiply_dot(const double* x, double* y) const;
    /// z = M^{-1} r: one cycle (a W-cycle on the finest w_levels levels, a V-cycle below) from z = 0.
    void apply(const double* r, double* z);
    int levels() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace granvisc::axisym
