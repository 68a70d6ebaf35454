// granvisc rheology kernel: principal values and directions of a symmetric 3x3 tensor.
//
// Cyclic Jacobi rotations (Golub & Van Loan, Matrix Computations, section 8.5): each rotation
// zeroes one off-diagonal entry; sweeps repeat until the off-diagonal part is below round-off.
// Jacobi computes every eigenvalue with an absolute error of a few eps * ||A||, also for
// (nearly) repeated eigenvalues where the trigonometric closed form loses half the digits
// (theta -> +-30 deg). It is used to check yield conditions and to build Barodesy's tensor
// exponential, not in the viscosity hot loop.
#ifndef GRANVISC_RHEOLOGY_PRINCIPAL_HPP
#define GRANVISC_RHEOLOGY_PRINCIPAL_HPP

#include <cmath>

#include "tensor.hpp"

namespace granvisc {
namespace rheology {

/// Eigen-decomposition A = sum_k value[k] v_k v_k^T, values sorted descending.
struct Principal {
    double value[3] = {0, 0, 0};
    double vector[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  ///< vector[k] is the k-th eigenvector
};

inline Principal principal(const Sym3& t) {
    double a[3][3] = {{t.xx, t.xy, t.xz}, {t.xy, t.yy, t.yz}, {t.xz, t.yz, t.zz}};
    double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // columns are eigenvectors
    for (int sweep = 0; sweep < 50; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if (off <= 1e-36 * diag || off == 0.0) break;
        for (int p = 0; p < 2; ++p)
            for (int q = p + 1; q < 3; ++q) {
                if (a[p][q] == 0.0) continue;
                const double tau = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                const double tt = (tau >= 0 ? 1.0 : -1.0) / (std::fabs(tau) + std::sqrt(1.0 + tau * tau));
                const double c = 1.0 / std::sqrt(1.0 + tt * tt), s = tt * c;
                for (int k = 0; k < 3; ++k) {  // A <- A J
                    const double akp = a[k][p], akq = a[k][q];
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for (int k = 0; k < 3; ++k) {  // A <- J^T A
                    const double apk = a[p][k], aqk = a[q][k];
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
                for (int k = 0; k < 3; ++k) {
                    const double vkp = v[k][p], vkq = v[k][q];
                    v[k][p] = c * vkp - s * vkq;
                    v[k][q] = s * vkp + c * vkq;
                }
            }
    }
    int order[3] = {0, 1, 2};
    for (int i = 0; i < 2; ++i)
        for (int j = i + 1; j < 3; ++j)
            if (a[order[j]][order[j]] > a[order[i]][order[i]]) {
                const int tmp = order[i];
                order[i] = order[j];
                order[j] = tmp;
            }
    Principal out;
    for (int k = 0; k < 3; ++k) {
        out.value[k] = a[order[k]][order[k]];
        for (int i = 0; i < 3; ++i) out.vector[k][i] = v[i][order[k]];
    }
    return out;
}

/// Rebuild sum_k f(value[k]) v_k v_k^T: an isotropic tensor function (used for exp in Barodesy).
template <class F>
Sym3 spectral_map(const Principal& pr, F f) {
    Sym3 out;
    for (int k = 0; k < 3; ++k) {
        const double fk = f(pr.value[k]);
        const double* e = pr.vector[k];
        out.xx += fk * e[0] * e[0];
        out.yy += fk * e[1] * e[1];
        out.zz += fk * e[2] * e[2];
        out.xy += fk * e[0] * e[1];
        out.xz += fk * e[0] * e[2];
        out.yz += fk * e[1] * e[2];
    }
    return out;
}

}  // namespace rheology
}  // namespace granvisc

#endif
