// granvisc solver1d: the transient quasi-2D formulation's block preconditioner (see
// BlockPreconditioner in transient_problem.hpp).
#include <algorithm>
#include <cmath>

#include "transient_problem.hpp"

namespace granvisc::solver1d::transient_detail {

int precond_setup(double, N_Vector yy, N_Vector yp, N_Vector, double cj, void* user) {
    auto& ud = *static_cast<UserData*>(user);
    const Problem& pb = *ud.pb;
    BlockPreconditioner& P = *ud.pre;
    const int m = P.m, nx = P.nx, n = pb.n;
    double* y = N_VGetArrayPointer(yy);  // perturbed in place, restored from the copy y0
    const double* dy = N_VGetArrayPointer(yp);
    const double srur = std::sqrt(std::numeric_limits<double>::epsilon());
    std::copy(y, y + static_cast<long>(nx) * m, P.y0.begin());
    // omega and gc of the state, then the local residual with omega frozen there
    if (residual_core(pb, *ud.ws, y, dy, P.r1.data(), nullptr, P.omega.data(), P.gc.data()) != 0) return 1;
    if (residual_core(pb, *ud.ws, y, dy, P.r0.data(), P.omega.data(), nullptr, nullptr) != 0) return 1;
    P.residual_evals += 2;
    for (int j = 0; j < nx; ++j) {
        P.diag[j].setZero();
        P.sub1[j].setZero();
        P.sub2[j].setZero();
    }
    for (int s = 0; s < 3; ++s) {
        for (int colour = 0; colour < 4; ++colour) {
            auto in_colour = [&](int c) { return colour == 3 ? c == n + 2 : (c <= n + 1 && c % 3 == colour); };
            for (int j = s; j < nx; j += 3)
                for (int c = 0; c < m; ++c)
                    if (in_colour(c)) {
                        double& v = y[static_cast<long>(j) * m + c];
                        v += srur * std::fmax(std::fabs(v), 1e-3);
                    }
            const int flag = residual_core(pb, *ud.ws, y, dy, P.r1.data(), P.omega.data(), nullptr, nullptr);
            ++P.residual_evals;
            for (int j = s; j < nx; j += 3)
                for (int c = 0; c < m; ++c) {
                    if (!in_colour(c)) continue;
                    const long idx = static_cast<long>(j) * m + c;
                    const double dinc = y[idx] - P.y0[idx];  // the increment as represented
                    y[idx] = P.y0[idx];
                    if (flag != 0) continue;
                    const int lo = c == n + 2 ? 0 : std::max(c - 1, 0);
                    const int hi = c == n + 2 ? n + 1 : std::min(c + 1, n + 1);
                    for (int b = 0; b < 3 && j + b < nx; ++b) {
                        Eigen::MatrixXd& A = b == 0 ? P.diag[j] : (b == 1 ? P.sub1[j + 1] : P.sub2[j + 2]);
                        const long row0 = static_cast<long>(j + b) * m;
                        for (int a = lo; a <= hi; ++a) A(a, c) = (P.r1[row0 + a] - P.r0[row0 + a]) / dinc;
                    }
                }
            if (flag != 0) return 1;  // recoverable: IDA retries
        }
    }
    // the analytic part: mass rows and omega's dependence (through the cell fluxes G_j)
    for (int i = 1; i <= nx; ++i) {
        const int I = i - 1;
        const double* yi = pb.station(y, i);
        const double* y1 = pb.station(y, i - 1);
        const double* y2 = pb.station(y, i >= 2 ? i - 2 : 0);
        const double h = yi[n + 2], h1 = y1[n + 2], h2 = y2[n + 2];
        const double wi = pb.w[i], w1 = pb.w[i - 1], w2 = pb.w[i >= 2 ? i - 2 : 0];
        const double c0 = pb.c[i][0], c1 = pb.c[i][1] * w1 / wi, c2 = pb.c[i][2] * w2 / wi;
        const bool up1 = i - 1 >= 1, up2 = i - 2 >= 1;  // the upstream station is an unknown
        const double de = pb.dsigma;
        double s0 = 0, s1 = 0, s2 = 0;
        for (int j = 1; j <= n; ++j) {
            s0 += yi[j];
            s1 += y1[j];
            s2 += y2[j];
        }
        Eigen::MatrixXd& D = P.diag[I];
        for (int j = 1; j <= n; ++j) D(n + 2, j) = de * c0 * h;
        D(n + 2, n + 2) = de * c0 * s0;
        if (up1) {
            for (int j = 1; j <= n; ++j) P.sub1[I](n + 2, j) = de * c1 * h1;
            P.sub1[I](n + 2, n + 2) = de * c1 * s1;
        }
        if (up2) {
            for (int j = 1; j <= n; ++j) P.sub2[I](n + 2, j) = de * c2 * h2;
            P.sub2[I](n + 2, n + 2) = de * c2 * s2;
        }
        const long off = static_cast<long>(I) * (n + 1);
        for (int k = 1; k <= n; ++k) {
            const double q = P.gc[off + k] / h;
            for (int j = 1; j <= n; ++j) {
                const double a =
                    q * (de * de * (k - 0.5) - 0.5 * de * ((j <= k - 1 ? 1.0 : 0.0) + (j <= k ? 1.0 : 0.0)));
                D(k, j) += a * c0 * h;
                D(k, n + 2) += a * c0 * yi[j];
                if (up1) {
                    P.sub1[I](k, j) += a * c1 * h1;
                    P.sub1[I](k, n + 2) += a * c1 * y1[j];
                }
                if (up2) {
                    P.sub2[I](k, j) += a * c2 * h2;
                    P.sub2[I](k, n + 2) += a * c2 * y2[j];
                }
            }
        }
    }
    for (int j = 0; j < nx; ++j) {
        for (int a = 0; a < m; ++a) P.diag[j](a, a) += cj * P.id[static_cast<long>(j) * m + a];
        P.lu[j].compute(P.diag[j]);
    }
    return 0;
}

int precond_solve(double, N_Vector, N_Vector, N_Vector, N_Vector rvec, N_Vector zvec, double, double, void* user) {
    const BlockPreconditioner& P = *static_cast<UserData*>(user)->pre;
    const int m = P.m;
    const double* r = N_VGetArrayPointer(rvec);
    double* z = N_VGetArrayPointer(zvec);
    Eigen::VectorXd b(m);
    for (int i = 0; i < P.nx; ++i) {
        b = Eigen::Map<const Eigen::VectorXd>(r + static_cast<long>(i) * m, m);
        if (i >= 1) b.noalias() -= P.sub1[i] * Eigen::Map<const Eigen::VectorXd>(z + static_cast<long>(i - 1) * m, m);
        if (i >= 2) b.noalias() -= P.sub2[i] * Eigen::Map<const Eigen::VectorXd>(z + static_cast<long>(i - 2) * m, m);
        Eigen::Map<Eigen::VectorXd>(z + static_cast<long>(i) * m, m) = P.lu[i].solve(b);
    }
    for (long j = 0; j < static_cast<long>(P.nx) * m; ++j)
        if (!std::isfinite(z[j])) return 1;
    return 0;
}

}  // namespace granvisc::solver1d::transient_detail
