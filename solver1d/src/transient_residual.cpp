// granvisc solver1d: the transient quasi-2D formulation's residual - the face tensors of a
// station and F(t, y, y') (equations in transient.hpp).
#include <algorithm>
#include <array>
#include <cmath>

#include "transient_problem.hpp"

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

namespace transient_detail {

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

}  // namespace transient_detail

}  // namespace granvisc::solver1d
