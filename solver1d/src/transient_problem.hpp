// granvisc solver1d: the transient quasi-2D formulation's parts shared by its files (private to
// solver1d): the const problem, the residual F(t, y, y') (transient_residual.cpp), the block
// preconditioner of its iteration matrix (transient_preconditioner.cpp); the driver is
// transient.cpp. Equations, discretisation and limits in transient.hpp.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Dense>

#include "granvisc/solver1d/quasi2d_stats.hpp"
#include "granvisc/solver1d/transient.hpp"

namespace granvisc::solver1d::transient_detail {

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

/// The face tensors of station i (1..N_x) into ws.d.
void station_faces(const Problem& pb, const double* y, int i, Workspace& ws);

/// F(t, y, y') into res. With frozen_omega (N_x (N_z + 1) values) the "local" part used by the
/// preconditioner's coloured difference quotients: omega held at those values and the mass
/// rows set to 0 (both are added analytically, see precond_setup). omega_out / gc_out, when
/// given, receive omega at the faces and the cell du^/dsigma (N_x (N_z + 1) values each).
int residual_core(const Problem& pb, Workspace& ws, const double* y, const double* dy, double* res,
                  const double* frozen_omega, double* omega_out, double* gc_out);

/// IDA's residual function (user data: UserData).
int residual(double t, N_Vector yy, N_Vector yp, N_Vector rr, void* user);

/// IDA's preconditioner: the blocks of J at (y, y', c_j), then J z = r by block forward
/// substitution.
int precond_setup(double t, N_Vector yy, N_Vector yp, N_Vector rr, double cj, void* user);
int precond_solve(double t, N_Vector yy, N_Vector yp, N_Vector rr, N_Vector rvec, N_Vector zvec, double cj,
                  double delta, void* user);

}  // namespace granvisc::solver1d::transient_detail
