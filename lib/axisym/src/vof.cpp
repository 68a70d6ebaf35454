// granvisc axisym: PLIC volume-of-fluid advection (see vof.hpp).
#include "granvisc/axisym/vof.hpp"

#include <algorithm>
#include <cmath>

#include "granvisc/axisym/parallel.hpp"

namespace granvisc::axisym {

double line_area(double nx, double ny, double a) {
    if (nx < 0) {
        a -= nx;
        nx = -nx;
    }
    if (ny < 0) {
        a -= ny;
        ny = -ny;
    }
    const double s = nx + ny;
    if (!(s > 0)) return a >= 0 ? 1.0 : 0.0;
    nx /= s;
    ny /= s;
    a /= s;
    if (a <= 0) return 0.0;
    if (a >= 1) return 1.0;
    double area;
    if (nx < 1e-10) area = a / ny;
    else if (ny < 1e-10) area = a / nx;
    else {
        double v = a * a;
        const double ax = a - nx, ay = a - ny;
        if (ax > 0) v -= ax * ax;
        if (ay > 0) v -= ay * ay;
        area = v / (2.0 * nx * ny);
    }
    return std::clamp(area, 0.0, 1.0);
}

double line_constant(double nx, double ny, double c) {
    double n1 = std::fabs(nx), n2 = std::fabs(ny);
    const double s = n1 + n2;
    c = std::clamp(c, 0.0, 1.0);
    if (!(s > 0)) return c;  // no interface direction: unused
    if (n1 > n2) std::swap(n1, n2);
    double a;
    const double v1 = n1 / 2.0;
    if (c <= v1 / n2) a = std::sqrt(2.0 * c * n1 * n2);
    else if (c <= 1.0 - v1 / n2) a = c * n2 + v1;
    else a = n1 + n2 - std::sqrt(2.0 * n1 * n2 * (1.0 - c));
    if (nx < 0) a += nx;
    if (ny < 0) a += ny;
    return a;
}

namespace {

/// Youngs gradient (sum of |components|, in fraction per cell) below which a cell has no interface.
constexpr double kNoInterface = 1e-9;

/// The r-weighted area int (i0 + x) dA of {x0 <= x <= x1, y0 <= y <= y1, nx x + ny y <= a} in
/// cell-local coordinates (x radial, y axial, both in [0, 1]); i0 = r_left / h of the cell.
double weighted_cut_area(double nx, double ny, double a, double i0, double x0, double x1, double y0, double y1) {
    double px[8], py[8];
    const double rx[4] = {x0, x1, x1, x0}, ry[4] = {y0, y0, y1, y1};
    int m = 0;
    for (int k = 0; k < 4; ++k) {  // Sutherland-Hodgman against one half-plane
        const int l = (k + 1) % 4;
        const double dk = nx * rx[k] + ny * ry[k] - a, dl = nx * rx[l] + ny * ry[l] - a;
        if (dk <= 0) {
            px[m] = rx[k];
            py[m] = ry[k];
            ++m;
        }
        if ((dk < 0 && dl > 0) || (dk > 0 && dl < 0)) {
            const double t = dk / (dk - dl);
            px[m] = rx[k] + t * (rx[l] - rx[k]);
            py[m] = ry[k] + t * (ry[l] - ry[k]);
            ++m;
        }
    }
    if (m < 3) return 0.0;
    double area = 0, mx = 0;
    for (int k = 0; k < m; ++k) {
        const int l = (k + 1) % m;
        const double cr = px[k] * py[l] - px[l] * py[k];
        area += cr;
        mx += (px[k] + px[l]) * cr;
    }
    return std::max(0.0, i0 * 0.5 * area + mx / 6.0);
}

/// Weighted volume int (i0 + x) dA of the whole rectangle.
double weighted_rect(double i0, double x0, double x1, double y0, double y1) {
    return (y1 - y0) * (i0 * (x1 - x0) + 0.5 * (x1 * x1 - x0 * x0));
}

/// The line constant a for which the r-weighted sand fraction of the cell is c (Illinois
/// regula falsi from the planar constant's bracket; to 1e-14 in fraction).
double weighted_line_constant(double nx, double ny, double c, double i0) {
    const double vol = weighted_rect(i0, 0, 1, 0, 1);
    double lo = std::min(0.0, nx) + std::min(0.0, ny), hi = std::max(0.0, nx) + std::max(0.0, ny);
    double flo = -c, fhi = 1.0 - c;
    int side = 0;
    double a = line_constant(nx, ny, c);
    for (int it = 0; it < 60; ++it) {
        const double f = weighted_cut_area(nx, ny, a, i0, 0, 1, 0, 1) / vol - c;
        if (std::fabs(f) < 1e-14) break;
        if (f < 0) {
            lo = a;
            flo = f;
            if (side == -1) fhi *= 0.5;
            side = -1;
        } else {
            hi = a;
            fhi = f;
            if (side == 1) flo *= 0.5;
            side = 1;
        }
        a = (lo * fhi - hi * flo) / (fhi - flo);
        if (!(a > lo && a < hi)) a = 0.5 * (lo + hi);
    }
    return a;
}

/// Sand fraction (r-weighted) of the strip [x0, x1] x [y0, y1] of a cell.
double strip_fraction(double alpha, double nx, double ny, double a, double i0, double x0, double x1, double y0,
                      double y1) {
    if (alpha <= 0.0) return 0.0;
    if (alpha >= 1.0) return 1.0;
    if (nx == 0.0 && ny == 0.0) return alpha;
    const double v = weighted_rect(i0, x0, x1, y0, y1);
    return v > 0 ? std::clamp(weighted_cut_area(nx, ny, a, i0, x0, x1, y0, y1) / v, 0.0, 1.0) : alpha;
}

/// One sweep in direction dir (0: r, 1: z) with Courant-safe dt.
void sweep(const Grid& g, std::vector<double>& alpha, const std::vector<double>& vel, double dt, int dir,
           const std::vector<double>& alpha_c, std::vector<double>& nrm_r, std::vector<double>& nrm_z,
           std::vector<double>& line, std::vector<double>& flux) {
    const int nr = g.nr, nz = g.nz;
    const double h = g.h;
    auto a_at = [&](int i, int j) {
        i = std::clamp(i, 0, nr - 1);  // mirror at the axis, zero gradient elsewhere
        j = std::clamp(j, 0, nz - 1);
        return alpha[g.c(i, j)];
    };
    // reconstruction (Youngs normal, pointing out of the sand, and line constant)
    parallel_for(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % nr), j = static_cast<int>(k / nr);
        const double c = alpha[k];
        if (c <= 0.0 || c >= 1.0) {
            nrm_r[k] = nrm_z[k] = 0.0;
            line[k] = 0.0;
            return;
        }
        const double gr = (a_at(i + 1, j + 1) + 2 * a_at(i + 1, j) + a_at(i + 1, j - 1)) -
                          (a_at(i - 1, j + 1) + 2 * a_at(i - 1, j) + a_at(i - 1, j - 1));
        const double gz = (a_at(i + 1, j + 1) + 2 * a_at(i, j + 1) + a_at(i - 1, j + 1)) -
                          (a_at(i + 1, j - 1) + 2 * a_at(i, j - 1) + a_at(i - 1, j - 1));
        double nx = -gr, ny = -gz;
        const double s = std::fabs(nx) + std::fabs(ny);
        // a gradient at round-off level is no interface (a uniform mixture): the strip then
        // carries the cell's own fraction, instead of a line of arbitrary direction
        if (s > kNoInterface) {
            nx /= s;
            ny /= s;
        } else {
            nx = ny = 0.0;
        }
        nrm_r[k] = nx;
        nrm_z[k] = ny;
        line[k] = (nx == 0.0 && ny == 0.0) ? 0.0 : weighted_line_constant(nx, ny, c, static_cast<double>(i));
    });
    // face fluxes F_f / (h^2) (sand volume per radian, divided by h^2)
    if (dir == 0) {
        parallel_for(static_cast<std::ptrdiff_t>(g.u_size()), [&](std::ptrdiff_t k) {
            const int i = static_cast<int>(k % (nr + 1)), j = static_cast<int>(k / (nr + 1));
            const double v = vel[k];
            if (i == 0 || i == nr || v == 0.0) {
                flux[k] = 0.0;
                return;
            }
            // strip width s (in cells) whose annular volume is the volume flux A u dt = i h^2 u dt
            const double co = std::fabs(v) * dt / h, fi = static_cast<double>(i);
            double f;
            if (v > 0) {  // upwind cell i - 1, strip [1 - s, 1]
                const double s = fi - std::sqrt(std::max(0.0, fi * fi - 2.0 * fi * co));
                const std::size_t up = g.c(i - 1, j);
                f = strip_fraction(alpha[up], nrm_r[up], nrm_z[up], line[up], fi - 1.0, 1.0 - s, 1.0, 0.0, 1.0);
            } else {  // upwind cell i, strip [0, s]
                const double s = -fi + std::sqrt(fi * fi + 2.0 * fi * co);
                const std::size_t up = g.c(i, j);
                f = strip_fraction(alpha[up], nrm_r[up], nrm_z[up], line[up], fi, 0.0, s, 0.0, 1.0);
            }
            flux[k] = g.r_face(i) / h * v * dt / h * f;  // (A u dt f) / h^2 with A = r h
        });
    } else {
        parallel_for(static_cast<std::ptrdiff_t>(g.w_size()), [&](std::ptrdiff_t k) {
            const int i = static_cast<int>(k % nr), j = static_cast<int>(k / nr);
            const double v = vel[k];
            if (v == 0.0 || (j == 0 && !g.w_free(0))) {
                flux[k] = 0.0;
                return;
            }
            const double s = std::fabs(v) * dt / h;
            double f;
            if ((j == 0 && v > 0) || (j == nz && v < 0)) {
                f = alpha[g.c(i, j == 0 ? 0 : nz - 1)];  // inflow: zero-gradient alpha
            } else {
                const std::size_t up = v > 0 ? g.c(i, j - 1) : g.c(i, j);
                const double y0 = v > 0 ? 1.0 - s : 0.0;
                f = strip_fraction(alpha[up], nrm_r[up], nrm_z[up], line[up], static_cast<double>(i), 0.0, 1.0, y0,
                                   y0 + s);
            }
            flux[k] = g.r_centre(i) / h * v * dt / h * f;
        });
    }
    parallel_for(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % nr), j = static_cast<int>(k / nr);
        const double vol = g.r_centre(i) / h;  // V / h^3
        double net, div;
        if (dir == 0) {
            net = flux[g.u(i + 1, j)] - flux[g.u(i, j)];
            div = (g.r_face(i + 1) * vel[g.u(i + 1, j)] - g.r_face(i) * vel[g.u(i, j)]) / (h * h) * dt;
        } else {
            net = flux[g.w(i, j + 1)] - flux[g.w(i, j)];
            div = g.r_centre(i) * (vel[g.w(i, j + 1)] - vel[g.w(i, j)]) / (h * h) * dt;
        }
        alpha[k] = alpha[k] + (-net + alpha_c[k] * div) / vol;
    });
}

}  // namespace

void advect_volume_fraction(const Grid& g, std::vector<double>& alpha, const std::vector<double>& u,
                            const std::vector<double>& w, double dt, bool r_first, double max_sweep_courant,
                            VofStats& stats, const SweepObserver& observer) {
    const double umax =
        parallel_max(static_cast<std::ptrdiff_t>(u.size()), [&](std::ptrdiff_t k) { return std::fabs(u[k]); });
    const double wmax =
        parallel_max(static_cast<std::ptrdiff_t>(w.size()), [&](std::ptrdiff_t k) { return std::fabs(w[k]); });
    const double co = std::max(umax, wmax) * dt / g.h;
    const int n = std::max(1, static_cast<int>(std::ceil(co / max_sweep_courant)));
    stats.substeps = n;
    stats.max_sweep_courant = co / n;
    const double sdt = dt / n;
    std::vector<double> alpha_c(alpha.size()), nr_(alpha.size()), nz_(alpha.size()), line(alpha.size());
    std::vector<double> fu(u.size()), fw(w.size());
    double clipped = 0;
    for (int s = 0; s < n; ++s) {
        for (std::size_t k = 0; k < alpha.size(); ++k) alpha_c[k] = alpha[k] > 0.5 ? 1.0 : 0.0;
        const bool rf = (s % 2 == 0) ? r_first : !r_first;
        for (int pass = 0; pass < 2; ++pass) {
            const int dir = (pass == 0) == rf ? 0 : 1;
            if (dir == 0) sweep(g, alpha, u, sdt, 0, alpha_c, nr_, nz_, line, fu);
            else sweep(g, alpha, w, sdt, 1, alpha_c, nr_, nz_, line, fw);
            if (observer) observer(SweepFluxes{dir, sdt, dir == 0 ? &u : &w, dir == 0 ? &fu : &fw, &alpha_c});
        }
        for (double& a : alpha) {
            const double c = std::clamp(a, 0.0, 1.0);
            clipped = std::max(clipped, std::fabs(a - c));
            a = c;
        }
    }
    stats.clipped = clipped;
}

}  // namespace granvisc::axisym
