// granvisc solver1d: the transient quasi-2D formulation (equations, discretisation and limits in
// transient.hpp).
#include "granvisc/solver1d/transient.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

#include "granvisc/solver1d/quasi2d_stats.hpp"

namespace granvisc::solver1d {

std::vector<double> station_positions(double x_end, int nx, double stretch) {
    std::vector<double> x(nx + 1, 0.0);
    const double q = std::pow(stretch, 1.0 / std::max(nx - 1, 1));  // spacing ratio of neighbours
    double sum = 0, dx = 1;
    for (int i = 1; i <= nx; ++i) {
        sum += dx;
        x[i] = sum;
        dx *= q;
    }
    for (int i = 1; i <= nx; ++i) x[i] *= x_end / sum;
    x[nx] = x_end;
    return x;
}

std::array<double, 3> upwind_weights(double x0, double x1, double x2, bool second) {
    const double h1 = x0 - x1;
    if (!second) return {1.0 / h1, -1.0 / h1, 0.0};
    const double h2 = x1 - x2;
    return {(2.0 * h1 + h2) / (h1 * (h1 + h2)), -(h1 + h2) / (h1 * h2), h1 / (h2 * (h1 + h2))};
}

void face_strain_rates(const StationKinematics& kin, rheology::Sym3* out) {
    const int n = kin.nz;
    const bool second = kin.u[2] != nullptr;
    const double c0 = kin.weight[0], c1 = kin.weight[1], c2 = second ? kin.weight[2] : 0.0;
    const double* a = kin.u[0];
    const double* b = kin.u[1];
    const double* e = second ? kin.u[2] : kin.u[1];  // weight 0 when first order
    const double h = kin.h[0] * kin.h_scale;
    const double hx = (c0 * kin.h[0] + c1 * kin.h[1] + (second ? c2 * kin.h[2] : 0.0)) * kin.h_scale;
    const double us = kin.u_scale;
    for (int f = 0; f <= n; ++f) {
        auto face_u = [&](const double* v) { return f == 0 ? v[0] : (f == n ? v[n + 1] : 0.5 * (v[f] + v[f + 1])); };
        const double spacing = (f == 0 || f == n) ? 0.5 / n : 1.0 / n;
        const double sigma = static_cast<double>(f) / n;
        const double usigma = us * (a[f + 1] - a[f]) / spacing;                     // dU/dsigma [m/s]
        const double ux = us * (c0 * face_u(a) + c1 * face_u(b) + c2 * face_u(e));  // dU/dx|_sigma
        rheology::Sym3 d;
        d.xx = ux - sigma * (hx / h) * usigma;  // du/dx at fixed z
        d.yy = us * face_u(a) * kin.spread;
        d.zz = -(d.xx + d.yy);
        d.xz = 0.5 * usigma / h;
        out[f] = d;
    }
}

namespace {

/// The const problem (scaled unknowns, see transient.hpp).
struct Problem : Quasi2dScales {  // H, L, U0, sin(zeta), g cos(zeta), forcing
    const LayerParams* prm = nullptr;
    int n = 0, nx = 0, m = 0;              ///< N_z, N_x, unknowns per station (N_z + 3)
    double dsigma = 0;                     ///< 1 / N_z
    std::vector<double> xs;                ///< station positions x_i / L, i = 0..N_x
    std::vector<std::array<double, 3>> c;  ///< upwind weights per station (times L), second order from i = 2
    std::vector<double> inlet;             ///< the inlet station (m scaled values)
    std::vector<double> w, beta;           ///< b(x_i)/b(0) and L b'/b at stations 0..N_x
    const double* station(const double* y, int i) const { return i == 0 ? inlet.data() : y + (i - 1) * m; }
};

struct Workspace {
    std::vector<rheology::Sym3> d;
    std::vector<double> flux, grad, g, omega;
};

struct BlockPreconditioner;

struct UserData {
    const Problem* pb;
    Workspace* ws;
    BlockPreconditioner* pre = nullptr;
};

/// The face tensors of station i (1..N_x) into ws.d.
void station_faces(const Problem& pb, const double* y, int i, Workspace& ws) {
    const int n = pb.n;
    const double* yi = pb.station(y, i);
    const double* y1 = pb.station(y, i - 1);
    const double* y2 = i >= 2 ? pb.station(y, i - 2) : nullptr;
    StationKinematics kin;
    kin.nz = n;
    for (int j = 0; j < 3; ++j) kin.weight[j] = pb.c[i][j] / pb.L;
    kin.spread = pb.beta[i] / pb.L;
    kin.u[0] = yi;
    kin.u[1] = y1;
    kin.u[2] = y2;
    kin.h[0] = yi[n + 2];
    kin.h[1] = y1[n + 2];
    kin.h[2] = y2 ? y2[n + 2] : 0.0;
    kin.u_scale = pb.U0;
    kin.h_scale = pb.H;
    face_strain_rates(kin, ws.d.data());
}

/// F(t, y, y') into res. With frozen_omega (N_x (N_z + 1) values) the "local" part used by the
/// preconditioner's coloured difference quotients: omega held at those values and the mass
/// rows set to 0 (both are added analytically, see precond_setup). omega_out / gc_out, when
/// given, receive omega at the faces and the cell du^/dsigma (N_x (N_z + 1) values each).
int residual_core(const Problem& pb, Workspace& ws, const double* y, const double* dy, double* res,
                  const double* frozen_omega, double* omega_out, double* gc_out) {
    const int n = pb.n;
    const auto& prm = *pb.prm;
    const rheology::ViscosityModel model(prm.viscosity);  // constants once per residual
    const double g = prm.gravity;
    for (int i = 1; i <= pb.nx; ++i) {
        const double* yi = pb.station(y, i);
        const double* y1 = pb.station(y, i - 1);
        const double* y2 = pb.station(y, i >= 2 ? i - 2 : 0);
        const double c0 = pb.c[i][0], c1 = pb.c[i][1], c2 = pb.c[i][2];
        const double h = yi[n + 2], h1 = y1[n + 2], h2 = y2[n + 2];
        if (!(h > 0.0) || !std::isfinite(h)) return 1;  // recoverable: IDA retries a smaller step
        const double hx = c0 * h + c1 * h1 + c2 * h2;
        station_faces(pb, y, i, ws);
        for (int f = 0; f <= n; ++f) {
            const double sigma = f * pb.dsigma;
            const double p = std::fmax(prm.viscosity.rho * pb.g_cos * pb.H * h * (1.0 - sigma), 0.0);
            const double nu = model.kinematic_viscosity(ws.d[f], p);  // the full tensor
            ws.flux[f] = nu * 2.0 * ws.d[f].xz;                       // tau_xz / rho [m^2/s^2]
            const double s = (f == 0 || f == n) ? 0.5 * pb.dsigma : pb.dsigma;
            ws.grad[f] = (yi[f + 1] - yi[f]) / s;  // dU^/dsigma
        }
        // (1/b) d(b h U)/dx per cell, their depth integral (the mass row) and omega
        const double wi = pb.w[i], w1 = pb.w[i - 1], w2 = pb.w[i >= 2 ? i - 2 : 0];
        double gsum = 0;
        for (int k = 1; k <= n; ++k) {
            ws.g[k] = (c0 * wi * h * yi[k] + c1 * w1 * h1 * y1[k] + c2 * w2 * h2 * y2[k]) / wi;
            gsum += ws.g[k] * pb.dsigma;
        }
        const long off = static_cast<long>(i - 1) * (n + 1);
        if (frozen_omega) {
            std::copy(frozen_omega + off, frozen_omega + off + n + 1, ws.omega.begin());
        } else {
            ws.omega[0] = 0.0;
            for (int k = 1; k <= n; ++k) ws.omega[k] = ws.omega[k - 1] + (gsum - ws.g[k]) * pb.dsigma;
        }
        if (omega_out) std::copy(ws.omega.begin(), ws.omega.end(), omega_out + off);
        double* r = res + (i - 1) * pb.m;
        for (int k = 1; k <= n; ++k) {
            const double ux = c0 * yi[k] + c1 * y1[k] + c2 * y2[k];
            const double gc = 0.5 * (ws.grad[k - 1] + ws.grad[k]);
            if (gc_out) gc_out[off + k] = gc;
            const double oc = 0.5 * (ws.omega[k - 1] + ws.omega[k]);
            const double accel =
                g * pb.sin_z - pb.g_cos * (pb.H / pb.L) * hx + (ws.flux[k] - ws.flux[k - 1]) / (pb.H * h * pb.dsigma);
            r[k] = dy[(i - 1) * pb.m + k] + yi[k] * ux + oc * gc / h - pb.forcing * accel;
        }
        r[0] = yi[0];                                                       // no slip at the bed
        r[n + 1] = yi[n + 1] - yi[n];                                       // stress-free surface
        r[n + 2] = frozen_omega ? 0.0 : dy[(i - 1) * pb.m + n + 2] + gsum;  // mass: h_t + (1/b) d(b q)/dx = 0
        for (int j = 0; j < pb.m; ++j)
            if (!std::isfinite(r[j])) return 1;  // recoverable: IDA retries a smaller step
    }
    return 0;
}

int residual(double, N_Vector yy, N_Vector yp, N_Vector rr, void* user) {
    const auto& ud = *static_cast<const UserData*>(user);
    return residual_core(*ud.pb, *ud.ws, N_VGetArrayPointer(yy), N_VGetArrayPointer(yp), N_VGetArrayPointer(rr),
                         nullptr, nullptr, nullptr);
}

/// The iteration matrix J = dF/dy + c_j dF/dy' of the residual is block lower triangular: the
/// upwind stencil couples station i to i-1 and i-2 only, and dF/dy' = diag(id). Its blocks
/// J_ii, J_i,i-1, J_i,i-2 (m x m) are assembled in two parts:
///   * the local part (everything but omega's dependence on the state and the mass rows), whose
///     row k depends on the columns k-1..k+1 and h only: 12 coloured difference quotients
///     (stations j = s mod 3, columns c = colour mod 3, and the h column, perturbed together);
///   * analytically, the mass rows (linear in the cell values: d(gsum)/dU_j = dsigma dG_j/dU_j) and
///     omega's part of the advection, (gc_k / h) d omega_c,k / dG_j dG_j/dy, with
///     d omega_c,k / dG_j = dsigma^2 (k - 1/2) - (dsigma/2) ([j <= k-1] + [j <= k]).
/// J z = r is then solved exactly by block forward substitution (LU of each J_ii): as SPGMR's
/// left preconditioner it makes the Krylov iteration converge in about one step.
struct BlockPreconditioner {
    int nx = 0, m = 0;
    std::vector<Eigen::MatrixXd> diag, sub1, sub2;  ///< J_ii (then LU'd), J_i,i-1, J_i,i-2
    std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> lu;
    std::vector<double> y0, omega, gc, r0, r1;
    const double* id = nullptr;  ///< IDASetId's vector (1 differential, 0 algebraic)
    long residual_evals = 0;     ///< residual evaluations of the difference quotients (IDA does not count them)

    BlockPreconditioner(int nx_, int m_)
        : nx(nx_),
          m(m_),
          diag(nx_, Eigen::MatrixXd::Zero(m_, m_)),
          sub1(nx_, Eigen::MatrixXd::Zero(m_, m_)),
          sub2(nx_, Eigen::MatrixXd::Zero(m_, m_)),
          lu(nx_),
          y0(static_cast<std::size_t>(nx_) * m_),
          omega(static_cast<std::size_t>(nx_) * (m_ - 2)),
          gc(omega.size()),
          r0(static_cast<std::size_t>(nx_) * m_),
          r1(r0.size()) {}
};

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

/// The scaled problem: the stations, their upwind weights and widths, and the inlet station.
Problem make_problem(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt) {
    const int n = opt.nz;
    Problem pb;
    pb.prm = &prm;
    pb.n = n;
    pb.nx = opt.nx;
    pb.m = n + 3;
    pb.dsigma = 1.0 / n;
    static_cast<Quasi2dScales&>(pb) = quasi2d_scales(prm, spread);
    pb.xs = station_positions(spread.length_factor, opt.nx, opt.x_stretch);
    pb.c.assign(opt.nx + 1, {0.0, 0.0, 0.0});
    for (int i = 1; i <= opt.nx; ++i)
        pb.c[i] = upwind_weights(pb.xs[i], pb.xs[i - 1], i >= 2 ? pb.xs[i - 2] : 0.0, i >= 2);
    pb.w.resize(opt.nx + 1);
    pb.beta.resize(opt.nx + 1);
    for (int i = 0; i <= opt.nx; ++i) width_profile(spread, pb.xs[i], pb.w[i], pb.beta[i]);
    // The inlet: the plane layer's discrete equilibrium (face gradients = the exact Bagnold
    // du/dz, as in march.cpp), scaled by U0 and H.
    pb.inlet.assign(pb.m, 0.0);
    const double i_num = bagnold_inertial_number(prm);
    const double phi_s = prm.viscosity.rho / prm.viscosity.friction.rho_s;
    for (int k = 1; k <= n; ++k) {
        const double zf = (k - 1) * pb.dsigma * prm.depth;
        const double spacing = (k == 1 ? 0.5 : 1.0) * pb.dsigma * prm.depth;
        const double dudz = (i_num / prm.viscosity.friction.grain_diameter) *
                            std::sqrt(phi_s * pb.g_cos * std::fmax(prm.depth - zf, 0.0));
        pb.inlet[k] = pb.inlet[k - 1] + dudz * spacing / pb.U0;
    }
    pb.inlet[n + 1] = pb.inlet[n];
    pb.inlet[n + 2] = 1.0;
    return pb;
}

/// The initial state (the local plane equilibrium carrying the inlet's flux, transient.hpp),
/// which unknowns are differential (id) and their sign constraints (u >= 0, h > 0).
void initial_state(const Problem& pb, double* y, double* id, double* constraints) {
    const int n = pb.n;
    for (int i = 1; i <= pb.nx; ++i) {
        const double hi = std::pow(1.0 / pb.w[i], 0.4);
        const double su = std::pow(hi, 1.5);
        double* s = y + (i - 1) * pb.m;
        double* is = id + (i - 1) * pb.m;
        double* cs = constraints + (i - 1) * pb.m;
        for (int k = 0; k <= n + 1; ++k) {
            s[k] = pb.inlet[k] * su;
            is[k] = (k == 0 || k == n + 1) ? 0.0 : 1.0;
            cs[k] = k == 0 ? 0.0 : 1.0;  // u >= 0
        }
        s[n + 2] = hi;
        is[n + 2] = 1.0;
        cs[n + 2] = 2.0;  // h > 0
    }
}

/// Integrates with output times doubling from 1/4 L/U0 until the largest |y'| of the
/// differential unknowns falls below opt.steady_tol, or t_max. Sets steady, steady_rate and
/// t_steady.
void integrate_to_steady(Ida& ida, const Problem& pb, const MarchOptions& opt, Vector& y, Vector& yp, const Vector& id,
                         MarchResult& res) {
    const double t_ref = pb.L / pb.U0;  // [s] per unit of scaled time
    const long size = static_cast<long>(pb.nx) * pb.m;
    double t = 0, tout = 0.25;
    while (true) {
        const int flag = IDASolve(ida.get(), tout, &t, y.get(), yp.get(), IDA_NORMAL);
        ida.check(flag, "IDASolve", t * t_ref);  // t: where IDA stopped
        double rate = 0;
        for (long j = 0; j < size; ++j)
            if (id[j] > 0) rate = std::fmax(rate, std::fabs(yp[j]));
        res.steady_rate = rate;
        if (rate < opt.steady_tol) {
            res.steady = true;
            break;
        }
        if (tout >= opt.t_max) {
            res.steady = false;
            break;
        }
        tout = std::fmin(2.0 * tout, opt.t_max);
    }
    res.t_steady = t * t_ref;
}

/// The stations and statistics of the final state, with the very tensors the residual hands
/// to the kernel; the outlet Froude number.
void final_statistics(const Problem& pb, const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt,
                      const double* y, Workspace& ws, MarchResult& res) {
    const int n = pb.n;
    Quasi2dStatistics statistics(prm, spread, opt, pb.L, res);
    const rheology::ViscosityModel model(prm.viscosity);
    std::vector<FaceSample> faces(n + 1);
    for (int i = 0; i <= opt.nx; ++i) {
        const double* yi = pb.station(y, i);
        if (i == 0) {  // the inlet: uniform upstream, D_xx = 0
            StationKinematics kin;
            kin.nz = n;
            kin.weight[0] = 1.0;  // u[0] == u[1]: D_xx = 0 whatever the weights
            kin.weight[1] = -1.0;
            kin.spread = pb.beta[0] / pb.L;
            kin.u[0] = kin.u[1] = yi;
            kin.h[0] = kin.h[1] = yi[n + 2];
            kin.u_scale = pb.U0;
            kin.h_scale = pb.H;
            face_strain_rates(kin, ws.d.data());
        } else {
            station_faces(pb, y, i, ws);
        }
        const double h = yi[n + 2];
        double su = 0;
        for (int k = 1; k <= n; ++k) su += yi[k];
        Station st;
        st.x = pb.xs[i] * pb.L;
        st.depth = h * pb.H;
        st.width_ratio = pb.w[i];
        st.mean_velocity = pb.U0 * su * pb.dsigma;
        st.surface_velocity = pb.U0 * yi[n + 1];
        for (int f = 0; f <= n; ++f) {
            const double p = std::fmax(prm.viscosity.rho * pb.g_cos * pb.H * h * (1.0 - f * pb.dsigma), 0.0);
            faces[f] = FaceSample{ws.d[f], p, model.kinematic_viscosity(ws.d[f], p)};
        }
        st.basal_shear_stress = prm.viscosity.rho * faces[0].nu * 2.0 * faces[0].d.xz;
        statistics.add(st, faces, i == 0 ? 0.0 : (pb.xs[i] - pb.xs[i - 1]) * pb.L);
    }
    statistics.finish();
    const Station& last = res.stations.back();
    res.froude_outlet = last.mean_velocity / std::sqrt(pb.g_cos * last.depth);
}

/// The final fields in SI units (stations, u per station, depths, b'/b), for the caller.
void export_state(const Problem& pb, const double* y, TransientState& state) {
    state.nz = pb.n;
    state.x.clear();
    for (double x : pb.xs) state.x.push_back(x * pb.L);
    state.u_scale = pb.U0;
    state.u.clear();
    state.h.clear();
    state.spread.clear();
    for (int i = 0; i <= pb.nx; ++i) {
        const double* yi = pb.station(y, i);
        state.u.insert(state.u.end(), yi, yi + pb.n + 2);
        state.h.push_back(yi[pb.n + 2] * pb.H);
        state.spread.push_back(pb.beta[i] / pb.L);
    }
}

}  // namespace

double inlet_froude(const LayerParams& prm) {
    return quasi2d_scales(prm, SpreadingParams{}).froude_inlet();  // independent of eps and the width
}

void require_supercritical_inlet(const LayerParams& prm) {
    const double fr = inlet_froude(prm);
    if (fr > 1.0) return;
    std::ostringstream s;
    s.precision(3);
    s << "slope = " << prm.slope * 180.0 / rheology::pi << " deg: the inlet Froude number is " << fr
      << ", expected > 1 (a supercritical inlet) for the transient quasi-2D formulation, whose "
         "upwind outflow cannot take an upstream-running wave; use a steeper slope, or "
         "--formulation march (no hydrostatic gradient)";
    throw std::invalid_argument(s.str());
}

MarchResult solve_transient(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt) {
    return solve_transient(prm, spread, opt, nullptr);
}

MarchResult solve_transient(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt,
                            TransientState* state) {
    validate_quasi2d(prm, spread, opt);
    require_supercritical_inlet(prm);
    const auto start = std::chrono::steady_clock::now();
    const Problem pb = make_problem(prm, spread, opt);
    const int n = pb.n;
    Workspace ws;
    ws.d.assign(n + 1, rheology::Sym3{});
    ws.flux.assign(n + 1, 0.0);
    ws.grad.assign(n + 1, 0.0);
    ws.g.assign(n + 1, 0.0);
    ws.omega.assign(n + 1, 0.0);
    UserData ud{&pb, &ws};

    const long size = static_cast<long>(opt.nx) * pb.m;
    Context ctx;
    Vector y(ctx, size), yp(ctx, size), id(ctx, size), constraints(ctx, size), r0(ctx, size);
    initial_state(pb, y.data(), id.data(), constraints.data());
    // y' from the residual at y' = 0 (it is linear in y' with unit coefficients), then IDACalcIC
    if (residual(0.0, y.get(), yp.get(), r0.get(), &ud) != 0)
        throw std::runtime_error("transient quasi-2D: the initial state gives a non-finite residual");
    for (long j = 0; j < size; ++j) yp[j] = id[j] > 0 ? -r0[j] : 0.0;

    // IDA with the banded direct solver or SPGMR with the block preconditioner
    Ida ida(ctx, "t [s]");
    void* mem = ida.get();
    ida.check(IDAInit(mem, residual, 0.0, y.get(), yp.get()), "IDAInit", 0.0);
    ida.check(IDASStolerances(mem, opt.ida.rtol, opt.ida.atol), "IDASStolerances", 0.0);
    ida.check(IDASetUserData(mem, &ud), "IDASetUserData", 0.0);
    const bool krylov = opt.linear_solver == TransientSolver::spgmr;
    LinearSystem ls = krylov ? LinearSystem(ctx, y, LinearSystem::Kind::spgmr, 5)
                             : LinearSystem(ctx, y, LinearSystem::Kind::band, pb.m - 1, 3 * pb.m - 1);
    BlockPreconditioner pre(krylov ? opt.nx : 0, pb.m);
    pre.id = id.data();
    ud.pre = &pre;
    ida.check(IDASetLinearSolver(mem, ls.solver(), ls.matrix()), "IDASetLinearSolver", 0.0);
    if (krylov) ida.check(IDASetPreconditioner(mem, precond_setup, precond_solve), "IDASetPreconditioner", 0.0);
    ida.check(IDASetId(mem, id.get()), "IDASetId", 0.0);
    ida.check(IDASetConstraints(mem, constraints.get()), "IDASetConstraints", 0.0);
    ida.check(IDASetMaxNumSteps(mem, opt.ida.max_steps), "IDASetMaxNumSteps", 0.0);
    ida.check(IDASetMaxOrd(mem, opt.ida.max_order), "IDASetMaxOrd", 0.0);
    ida.check(IDACalcIC(mem, IDA_YA_YDP_INIT, 1e-3), "IDACalcIC", 0.0);
    ida.check(IDAGetConsistentIC(mem, y.get(), yp.get()), "IDAGetConsistentIC", 0.0);

    MarchResult res;
    res.formulation = Formulation::transient;
    integrate_to_steady(ida, pb, opt, y, yp, id, res);
    res.froude_inlet = pb.froude_inlet();
    add_shallowness_warning(spread, res.warnings);
    if (!res.steady) {
        std::ostringstream s;
        s << "no steady state within t_max = " << opt.t_max << " L/U0 at eps = " << spread.eps << " (rate "
          << res.steady_rate << " > steady_tol " << opt.steady_tol << "): the statistics are those of the last state";
        res.warnings.push_back(s.str());
    }

    final_statistics(pb, prm, spread, opt, y.data(), ws, res);
    if (!(res.froude_outlet > 1.0)) {
        std::ostringstream s;
        s << "the flow turned subcritical downstream at eps = " << spread.eps << " (outlet Froude number "
          << res.froude_outlet
          << " <= 1): the upwind outflow is no valid outlet condition, the steady state is not valid";
        res.warnings.push_back(s.str());
    }
    if (state) export_state(pb, y.data(), *state);
    res.stats = ida.stats();
    res.stats.residual_evals += pre.residual_evals;
    res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return res;
}

}  // namespace granvisc::solver1d
