// granvisc axisym: momentum moved by the VOF's mass fluxes, sweep by sweep (see momentum_transport.hpp).
#include "granvisc/axisym/momentum_transport.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "granvisc/axisym/mixture.hpp"
#include "granvisc/axisym/parallel.hpp"

namespace granvisc::axisym {

using detail::Line;

const rheology::NameTable<MomentumTransportForm>& name_table(MomentumTransportForm) {
    static const rheology::NameTable<MomentumTransportForm> t{
        "momentum transport",
        {{MomentumTransportForm::advective, "advective"}, {MomentumTransportForm::conservative, "conservative"}}};
    return t;
}

namespace {
/// [lo, hi] widened to contain x (a CV's stencil range, for the limiter of advance()).
void widen(double& lo, double& hi, double x) {
    lo = std::min(lo, x);
    hi = std::max(hi, x);
}
}  // namespace

double MomentumTransport::advance(double& m, double v, double out_mass, double out_mom, double dil, double lo,
                                  double hi) {
    const double m1 = m - out_mass + dil;
    double v1 = (m * v - out_mom + dil * v) / m1;
    m += -out_mass + dil;
    if (!(v1 >= lo && v1 <= hi)) {
        const double c = std::isfinite(v1) ? std::clamp(v1, lo, hi) : v;
        if (std::fabs(c - v1) > 1e-12 * (std::fabs(hi) + std::fabs(lo)) || !std::isfinite(v1)) {
#pragma omp atomic
            ++limited_;
        }
        v1 = c;
    }
    return v1;
}

void MomentumTransport::begin(const Grid& g, const std::vector<double>& alpha, const std::vector<double>& u,
                              const std::vector<double>& w, double rho_sand, double rho_air, AdvectionScheme scheme) {
    g_ = &g;
    rho_s_ = rho_sand;
    rho_a_ = rho_air;
    tvd_ = scheme == AdvectionScheme::tvd;
    limited_ = 0;
    u_ = u;
    w_ = w;
    const int nr = g.nr, nz = g.nz;
    auto mc = [&](int i, int j) { return mixture(alpha[g.c(i, j)], rho_s_, rho_a_) * g.r_centre(i) / g.h; };
    mu_.assign(g.u_size(), 0.0);
    mw_.assign(g.w_size(), 0.0);
    for (int j = 0; j < nz; ++j)
        for (int i = 1; i < nr; ++i) mu_[g.u(i, j)] = 0.5 * (mc(i - 1, j) + mc(i, j));
    for (int j = 0; j <= nz; ++j)
        for (int i = 0; i < nr; ++i) {
            if (!g.w_free(j)) continue;
            if (j == 0) mw_[g.w(i, j)] = 0.5 * mc(i, 0);
            else if (j == nz) mw_[g.w(i, j)] = 0.5 * mc(i, nz - 1);
            else mw_[g.w(i, j)] = 0.5 * (mc(i, j - 1) + mc(i, j));
        }
    dil_.assign(g.cells(), 0.0);
    face_.assign(2 * static_cast<std::size_t>(nr + 1) * (nz + 1), 0.0);
}

void MomentumTransport::sweep(const SweepFluxes& s) {
    const Grid& g = *g_;
    const int nr = g.nr;
    const double h = g.h, k = s.dt / h;
    const std::vector<double>& vel = *s.velocity;
    const std::vector<double>& f = *s.sand_flux;
    mf_.resize(vel.size());
    // mass flux of the mixture through each cell face, and each cell's dilation term
    parallel_for(static_cast<std::ptrdiff_t>(vel.size()), [&](std::ptrdiff_t q) {
        const double area =
            s.dir == 0 ? g.r_face(static_cast<int>(q % (nr + 1))) / h : g.r_centre(static_cast<int>(q % nr)) / h;
        mf_[q] = mixture_of(f[q], area * vel[q] * k, rho_s_, rho_a_);  // f: the sand's part of the volume flux
    });
    parallel_for(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t c) {
        const int i = static_cast<int>(c % nr), j = static_cast<int>(c / nr);
        double div;
        if (s.dir == 0) div = (g.r_face(i + 1) * vel[g.u(i + 1, j)] - g.r_face(i) * vel[g.u(i, j)]) / h * k;
        else div = g.r_centre(i) * (vel[g.w(i, j + 1)] - vel[g.w(i, j)]) / h * k;
        dil_[c] = mixture((*s.alpha_c)[c], rho_s_, rho_a_) * div;
    });
    sweep_u(s);
    sweep_w(s);
}

void MomentumTransport::sweep_u(const SweepFluxes& s) {
    const Grid& g = *g_;
    const int nr = g.nr, nz = g.nz;
    const double kdt = s.dt / g.h;
    const std::vector<double>& vel = *s.velocity;
    auto U = [&](int i, int j) { return u_[g.u(i, j)]; };
    double* fm = face_.data();                     // mass flux through the CV faces
    double* fp = face_.data() + face_.size() / 2;  // momentum flux
    tmp_.assign(u_.size(), 0.0);
    if (s.dir == 0) {  // CV faces at the cell centres (i + 1/2) h
        parallel_for(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t c) {
            const int i = static_cast<int>(c % nr), j = static_cast<int>(c / nr);
            const double m = 0.5 * (mf_[g.u(i, j)] + mf_[g.u(i + 1, j)]);
            const double v = 0.5 * (vel[g.u(i, j)] + vel[g.u(i + 1, j)]);
            const Line l{i >= 1 ? U(i - 1, j) : 0.0,      U(i, j), U(i + 1, j),
                         i + 2 <= nr ? U(i + 2, j) : 0.0, i >= 1,  i + 2 <= nr};
            fm[c] = m;
            fp[c] = m * detail::face_value(l, v, kdt, tvd_);
        });
        parallel_for(static_cast<std::ptrdiff_t>(u_.size()), [&](std::ptrdiff_t q) {
            const int i = static_cast<int>(q % (nr + 1)), j = static_cast<int>(q / (nr + 1));
            if (i == 0 || i == nr) {
                tmp_[q] = u_[q];
                return;
            }
            const std::size_t e = g.c(i, j), wc = g.c(i - 1, j);
            const double lo = std::min({U(i - 1, j), U(i, j), U(i + 1, j)}),
                         hi = std::max({U(i - 1, j), U(i, j), U(i + 1, j)});
            tmp_[q] = advance(mu_[q], u_[q], fm[e] - fm[wc], fp[e] - fp[wc], 0.5 * (dil_[wc] + dil_[e]), lo, hi);
        });
    } else {  // CV faces at z = jf h, r = i h: index jf (nr + 1) + i
        const bool open_base = g.w_free(0);
        parallel_for(static_cast<std::ptrdiff_t>(nr + 1) * (nz + 1), [&](std::ptrdiff_t q) {
            const int i = static_cast<int>(q % (nr + 1)), jf = static_cast<int>(q / (nr + 1));
            if (i == 0 || i == nr) {
                fm[q] = fp[q] = 0;
                return;
            }
            const double m = 0.5 * (mf_[g.w(i - 1, jf)] + mf_[g.w(i, jf)]);
            const double v = 0.5 * (vel[g.w(i - 1, jf)] + vel[g.w(i, jf)]);
            double val;
            if (jf == 0) val = (open_base && v > 0) ? 0.0 : U(i, 0);  // inflow through an open base: u = 0
            else if (jf == nz) val = v < 0 ? 0.0 : U(i, nz - 1);      // inflow through the open top: u = 0
            else {
                const Line l{jf >= 2 ? U(i, jf - 2) : 0.0,     U(i, jf - 1), U(i, jf),
                             jf + 1 < nz ? U(i, jf + 1) : 0.0, jf >= 2,      jf + 1 < nz};
                val = detail::face_value(l, v, kdt, tvd_);
            }
            fm[q] = m;
            fp[q] = m * val;
        });
        parallel_for(static_cast<std::ptrdiff_t>(u_.size()), [&](std::ptrdiff_t q) {
            const int i = static_cast<int>(q % (nr + 1)), j = static_cast<int>(q / (nr + 1));
            if (i == 0 || i == nr) {
                tmp_[q] = u_[q];
                return;
            }
            const std::size_t n = static_cast<std::size_t>(j + 1) * (nr + 1) + i,
                              sf = static_cast<std::size_t>(j) * (nr + 1) + i;
            double lo = U(i, j), hi = lo;
            if (j >= 1) widen(lo, hi, U(i, j - 1));
            if (j + 1 < nz) widen(lo, hi, U(i, j + 1));
            if (j + 1 == nz || j == 0) widen(lo, hi, 0.0);  // the boundary value
            const double d = 0.5 * (dil_[g.c(i - 1, j)] + dil_[g.c(i, j)]);
            tmp_[q] = advance(mu_[q], u_[q], fm[n] - fm[sf], fp[n] - fp[sf], d, lo, hi);
        });
    }
    u_.swap(tmp_);
}

void MomentumTransport::sweep_w(const SweepFluxes& s) {
    const Grid& g = *g_;
    const int nr = g.nr, nz = g.nz;
    const double kdt = s.dt / g.h;
    const std::vector<double>& vel = *s.velocity;
    auto W = [&](int i, int j) { return w_[g.w(i, j)]; };
    double* fm = face_.data();
    double* fp = face_.data() + face_.size() / 2;
    tmp_.assign(w_.size(), 0.0);
    // the dilation of a w-CV: half of each of its cells (one cell for the half CVs on the boundary)
    auto dil = [&](int i, int j) {
        if (j == 0) return 0.5 * dil_[g.c(i, 0)];
        if (j == nz) return 0.5 * dil_[g.c(i, nz - 1)];
        return 0.5 * (dil_[g.c(i, j - 1)] + dil_[g.c(i, j)]);
    };
    if (s.dir == 1) {  // CV faces at the cell centres (j + 1/2) h (index c), and the top/base faces
        parallel_for(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t c) {
            const int i = static_cast<int>(c % nr), j = static_cast<int>(c / nr);
            const double m = 0.5 * (mf_[g.w(i, j)] + mf_[g.w(i, j + 1)]);
            const double v = 0.5 * (vel[g.w(i, j)] + vel[g.w(i, j + 1)]);
            const Line l{j >= 1 ? W(i, j - 1) : 0.0,      W(i, j), W(i, j + 1),
                         j + 2 <= nz ? W(i, j + 2) : 0.0, j >= 1,  j + 2 <= nz};
            fm[c] = m;
            fp[c] = m * detail::face_value(l, v, kdt, tvd_);
        });
        parallel_for(static_cast<std::ptrdiff_t>(w_.size()), [&](std::ptrdiff_t q) {
            const int i = static_cast<int>(q % nr), j = static_cast<int>(q / nr);
            if (!g.w_free(j)) {
                tmp_[q] = w_[q];
                return;
            }
            double out_m, out_p;
            // north: the centre of cell j, or the open top (carrying w itself: zero gradient)
            const double nm = j < nz ? fm[g.c(i, j)] : mf_[q], np = j < nz ? fp[g.c(i, j)] : mf_[q] * w_[q];
            const double sm = j > 0 ? fm[g.c(i, j - 1)] : mf_[q], sp = j > 0 ? fp[g.c(i, j - 1)] : mf_[q] * w_[q];
            out_m = nm - sm;
            out_p = np - sp;
            double lo = W(i, j), hi = lo;
            if (j >= 1) widen(lo, hi, W(i, j - 1));
            if (j + 1 <= nz) widen(lo, hi, W(i, j + 1));
            const double d = dil(i, j);
            tmp_[q] = advance(mw_[q], w_[q], out_m, out_p, d, lo, hi);
        });
    } else {  // CV faces at r = i h (index j (nr + 1) + i), z = j h
        parallel_for(static_cast<std::ptrdiff_t>(nr + 1) * (nz + 1), [&](std::ptrdiff_t q) {
            const int i = static_cast<int>(q % (nr + 1)), j = static_cast<int>(q / (nr + 1));
            if (i == 0 || i == nr || !g.w_free(j)) {
                fm[q] = fp[q] = 0;
                return;
            }
            double m, v;
            if (j == nz) {
                m = 0.5 * mf_[g.u(i, nz - 1)];
                v = vel[g.u(i, nz - 1)];
            } else if (j == 0) {
                m = 0.5 * mf_[g.u(i, 0)];
                v = vel[g.u(i, 0)];
            } else {
                m = 0.5 * (mf_[g.u(i, j - 1)] + mf_[g.u(i, j)]);
                v = 0.5 * (vel[g.u(i, j - 1)] + vel[g.u(i, j)]);
            }
            const Line l{i >= 2 ? W(i - 2, j) : 0.0,     W(i - 1, j), W(i, j),
                         i + 1 < nr ? W(i + 1, j) : 0.0, i >= 2,      i + 1 < nr};
            fm[q] = m;
            fp[q] = m * detail::face_value(l, v, kdt, tvd_);
        });
        parallel_for(static_cast<std::ptrdiff_t>(w_.size()), [&](std::ptrdiff_t q) {
            const int i = static_cast<int>(q % nr), j = static_cast<int>(q / nr);
            if (!g.w_free(j)) {
                tmp_[q] = w_[q];
                return;
            }
            const std::size_t e = static_cast<std::size_t>(j) * (nr + 1) + i + 1, wf = e - 1;
            double lo = W(i, j), hi = lo;
            if (i >= 1) widen(lo, hi, W(i - 1, j));
            if (i + 1 < nr) widen(lo, hi, W(i + 1, j));
            const double d = dil(i, j);
            tmp_[q] = advance(mw_[q], w_[q], fm[e] - fm[wf], fp[e] - fp[wf], d, lo, hi);
        });
    }
    w_.swap(tmp_);
}

}  // namespace granvisc::axisym
