// granvisc axisym: compressed sparse row (CSR) matrices with a pattern fixed once.
//
// The momentum and pressure matrices keep their sparsity pattern for the whole run and change
// only their values each time step, so the pattern (and every index into it) is built once:
// PatternBuilder collects (row, col) pairs, build() sorts them, and position(row, col) finds
// the slot an assembler adds into.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

namespace granvisc::axisym {

struct Csr {
    int n = 0;
    std::vector<std::int64_t> ptr;  ///< row starts, size n + 1
    std::vector<int> col;           ///< column of each entry, sorted within a row
    std::vector<double> val;        ///< value of each entry
    std::vector<std::int64_t> diag; ///< position of the diagonal entry of each row
    std::int64_t nnz() const { return ptr.empty() ? 0 : ptr.back(); }
    /// Position of (row, col); -1 when absent.
    std::int64_t position(int row, int c) const;
    void set_zero();
};

/// y = A x (parallel, deterministic).
void multiply(const Csr& a, const double* x, double* y);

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
