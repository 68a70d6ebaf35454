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

Ell Ell::from(const Csr& a) {
    Ell e;
    e.n = a.n;
    for (int i = 0; i < a.n; ++i) e.width = std::max(e.width, static_cast<int>(a.ptr[i + 1] - a.ptr[i]));
    e.col.resize(static_cast<std::size_t>(a.n) * e.width);
    e.val.assign(e.col.size(), 0.0);
    for (int i = 0; i < a.n; ++i) {
        const std::int64_t len = a.ptr[i + 1] - a.ptr[i];
        for (int k = 0; k < e.width; ++k)
            e.col[static_cast<std::size_t>(i) * e.width + k] = k < len ? a.col[a.ptr[i] + k] : i;
    }
    e.assign_values(a);
    return e;
}

void Ell::assign_values(const Csr& a) {
    parallel_for(a.n, [&](std::ptrdiff_t i) {
        const std::int64_t b = a.ptr[i], len = a.ptr[i + 1] - b;
        double* v = val.data() + i * width;
        for (std::int64_t k = 0; k < len; ++k) v[k] = a.val[b + k];
    });
}

namespace {
template <int W>
double row_product(const Ell& a, const double* x, std::ptrdiff_t i) {
    const int w = W > 0 ? W : a.width;
    const int* c = a.col.data() + i * w;
    const double* v = a.val.data() + i * w;
    double s = 0;
    for (int k = 0; k < w; ++k) s += v[k] * x[c[k]];
    return s;
}

/// f(row) with row the product of one row of `a`, its width fixed where with_fixed_width can.
template <class F>
auto with_width(const Ell& a, F&& f) {
    return with_fixed_width(a.width, [&](auto width) {
        return f([&](const double* x, std::ptrdiff_t i) { return row_product<decltype(width)::value>(a, x, i); });
    });
}
}  // namespace

void multiply(const Ell& a, const double* x, double* y) {
    with_width(a, [&](auto row) { parallel_for(a.n, [&](std::ptrdiff_t i) { y[i] = row(x, i); }); });
}

void residual(const Ell& a, const double* b, const double* x, double* r) {
    with_width(a, [&](auto row) { parallel_for(a.n, [&](std::ptrdiff_t i) { r[i] = b[i] - row(x, i); }); });
}

double multiply_dot(const Ell& a, const double* x, double* y) {
    return with_width(a, [&](auto row) {
        return parallel_sum(a.n, [&](std::ptrdiff_t i) {
            y[i] = row(x, i);
            return x[i] * y[i];
        });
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
