// granvisc axisym: CSR matrices (see sparse.hpp).
#include "granvisc/axisym/sparse.hpp"

#include <algorithm>
#include <stdexcept>

#include "granvisc/axisym/parallel.hpp"

namespace granvisc::axisym {

std::int64_t Csr::position(int row, int c) const {
    const auto b = col.begin() + ptr[row], e = col.begin() + ptr[row + 1];
    const auto it = std::lower_bound(b, e, c);
    return (it != e && *it == c) ? static_cast<std::int64_t>(it - col.begin()) : -1;
}

void Csr::set_zero() { std::fill(val.begin(), val.end(), 0.0); }

void multiply(const Csr& a, const double* x, double* y) {
    parallel_for(a.n, [&](std::ptrdiff_t i) {
        double s = 0;
        for (std::int64_t k = a.ptr[i]; k < a.ptr[i + 1]; ++k) s += a.val[k] * x[a.col[k]];
        y[i] = s;
    });
}

Csr PatternBuilder::build() {
    for (int i = 0; i < n_; ++i) pairs_.emplace_back(i, i);
    std::sort(pairs_.begin(), pairs_.end());
    pairs_.erase(std::unique(pairs_.begin(), pairs_.end()), pairs_.end());
    Csr a;
    a.n = n_;
    a.ptr.assign(n_ + 1, 0);
    a.col.reserve(pairs_.size());
    for (const auto& [r, c] : pairs_) {
        if (r < 0 || r >= n_ || c < 0 || c >= n_) throw std::logic_error("PatternBuilder: index out of range");
        ++a.ptr[r + 1];
        a.col.push_back(c);
    }
    for (int i = 0; i < n_; ++i) a.ptr[i + 1] += a.ptr[i];
    a.val.assign(a.col.size(), 0.0);
    a.diag.resize(n_);
    for (int i = 0; i < n_; ++i) a.diag[i] = a.position(i, i);
    pairs_.clear();
    return a;
}

}  // namespace granvisc::axisym
