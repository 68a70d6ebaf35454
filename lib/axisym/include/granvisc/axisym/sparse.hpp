// granvisc axisym: compressed sparse row (CSR) matrices with a pattern fixed once.
//
// The momentum and pressure matrices keep their sparsity pattern for the whole run and change
// only their values each time step, so the pattern (and every index into it) is built once:
// PatternBuilder collects (row, col) pairs, build() sorts them, and position(row, col) finds
// the slot an assembler adds into.
#pragma once

#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

namespace granvisc::axisym {

struct Csr {
    int n = 0;
    std::vector<std::int64_t> ptr;   ///< row starts, size n + 1
    std::vector<int> col;            ///< column of each entry, sorted within a row
    std::vector<double> val;         ///< value of each entry
    std::vector<std::int64_t> diag;  ///< position of the diagonal entry of each row
    std::int64_t nnz() const { return ptr.empty() ? 0 : ptr.back(); }
    /// Position of (row, col); -1 when absent.
    std::int64_t position(int row, int c) const;
    void set_zero();
};

/// y = A x (parallel, deterministic).
void multiply(const Csr& a, const double* x, double* y);

/// The same matrix with every row padded to one width (ELLPACK): row i's entries at
/// [i * width, (i + 1) * width), in the CSR's order, padded with (col i, value 0). The sweeps of
/// the multigrid smoother and the products run over fixed-length rows that the compiler
/// unrolls; the padding changes no sum (s - 0 x = s), so results equal the CSR's bit for bit.
struct Ell {
    int n = 0, width = 0;
    std::vector<int> col;
    std::vector<double> val;
    /// The pattern of `a` (values copied too).
    static Ell from(const Csr& a);
    /// Copy the values of `a`, which has the pattern this was built from.
    void assign_values(const Csr& a);
};

/// y = A x (parallel, deterministic; bitwise equal to the CSR product).
/// f(std::integral_constant<int, W>{}) with W = width when it is one the grids use (5: pressure,
/// 9: momentum), so that row loops over a.width unroll; else W = 0 (the width at run time).
template <class F>
decltype(auto) with_fixed_width(int width, F&& f) {
    switch (width) {
        case 5: return f(std::integral_constant<int, 5>{});
        case 9: return f(std::integral_constant<int, 9>{});
        default: return f(std::integral_constant<int, 0>{});
    }
}

void multiply(const Ell& a, const double* x, double* y);
/// r = b - A x (bitwise equal to the product followed by the difference).
void residual(const Ell& a, const double* b, const double* x, double* r);
/// y = A x and returns x . y, in one pass (the sum bitwise equal to parallel_sum's).
double multiply_dot(const Ell& a, const double* x, double* y);

class PatternBuilder {
public:
    explicit PatternBuilder(int n) : n_(n) {}
    void add(int row, int col) { pairs_.emplace_back(row, col); }
    /// Every row gets its diagonal; values are zero.
    Csr build();

private:
    int n_;
    std::vector<std::pair<int, int>> pairs_;
};

}  // namespace granvisc::axisym
