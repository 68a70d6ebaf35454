// granvisc axisym: order of accuracy of the explicit momentum advection (advection.hpp).
//
// A smooth monotone radial-velocity profile u(z) = eps (1 + tanh((z - z0) / s)) / 2 is carried by a
// uniform axial velocity w = W through an open pipe (linear advection: du/dt + W du/dz = 0, exact
// solution u(z - W t)), stepped with explicit Euler u^{n+1} = u^n - dt a_u at a fixed Courant
// number W dt / h = 0.3, as the momentum stage does. eps is small so that the profile's own
// radial self-advection (near the axis) is negligible; the error is measured in the middle column
// and away from the inflow at the base (where u = 0 enters). First-order upwind must show first
// order, the TVD (van Leer, Lax-Wendroff) scheme second order.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "granvisc/axisym/advection.hpp"
#include "granvisc/axisym/momentum_transport.hpp"
#include "granvisc/axisym/vof.hpp"

using namespace granvisc::axisym;

namespace {

constexpr double kEps = 1e-3, kZ0 = 0.35, kWidth = 0.1, kW = 1.0, kT = 0.3;
// not 1/2: there the van Leer scheme reduces to Fromm's, whose leading (dispersive) error vanishes
constexpr double kCourant = 0.3;

double profile(double z) { return kEps * 0.5 * (1.0 + std::tanh((z - kZ0) / kWidth)); }

struct Errors {
    double l1 = 0, max = 0;
};

/// conservative: the same profile moved by momentum_transport.hpp in the VOF's sweeps (one fluid).
Errors advect(int nz, AdvectionScheme scheme, bool conservative = false) {
    const Grid g{4, nz, 1.0 / nz, BaseBoundary::open};
    std::vector<double> u(g.u_size(), 0.0), w(g.w_size(), kW), a_u(g.u_size()), a_w(g.w_size());
    for (int j = 0; j < nz; ++j)
        for (int i = 1; i < g.nr; ++i) u[g.u(i, j)] = profile(g.z_centre(j));
    const double dt = kCourant * g.h / kW;
    const int steps = static_cast<int>(std::lround(kT / dt));
    std::vector<double> alpha(g.cells(), 0.0);
    MomentumTransport t;
    for (int n = 0; n < steps; ++n) {
        if (conservative) {
            t.begin(g, alpha, u, w, 1430.0, 1.0, scheme);
            VofStats st;
            advect_volume_fraction(g, alpha, u, w, dt, n % 2 == 0, 0.5, st, [&](const SweepFluxes& s) { t.sweep(s); });
            u = t.u();
            w = t.w();
            continue;
        }
        momentum_advection(g, u, w, dt, scheme, a_u, a_w);
        for (std::size_t k = 0; k < u.size(); ++k) u[k] -= dt * a_u[k];
    }
    Errors e;
    int m = 0;
    for (int j = 0; j < nz; ++j) {
        const double z = g.z_centre(j);
        if (z < 0.4 || z > 0.95) continue;
        const double err = std::fabs(u[g.u(2, j)] - profile(z - kW * kT)) / kEps;
        e.l1 += err;
        e.max = std::max(e.max, err);
        ++m;
    }
    e.l1 /= m;
    return e;
}

}  // namespace

TEST_CASE("momentum advection: upwind is first order, tvd second order (advected tanh profile)",
          "[axisym][advection]") {
    std::vector<Errors> up, tvd;
    for (int nz : {64, 128, 256}) {
        up.push_back(advect(nz, AdvectionScheme::upwind));
        tvd.push_back(advect(nz, AdvectionScheme::tvd));
    }
    for (int k = 0; k + 1 < 3; ++k) {
        const double order_up = std::log2(up[k].l1 / up[k + 1].l1);
        const double order_tvd = std::log2(tvd[k].l1 / tvd[k + 1].l1);
        const double order_tvd_max = std::log2(tvd[k].max / tvd[k + 1].max);
        INFO("cells " << (64 << k) << " -> " << (128 << k) << ": upwind L1 " << up[k].l1 << " -> " << up[k + 1].l1
                      << " (order " << order_up << "), tvd L1 " << tvd[k].l1 << " -> " << tvd[k + 1].l1 << " (order "
                      << order_tvd << "), tvd max order " << order_tvd_max);
        CHECK(order_up > 0.8);
        CHECK(order_up < 1.2);
        CHECK(order_tvd > 1.8);
        CHECK(order_tvd_max > 1.7);
    }
    // and far smaller errors at the same resolution
    CHECK(tvd.back().l1 < 0.1 * up.back().l1);
}

TEST_CASE("conservative momentum transport: upwind first order, tvd second order (same profile)",
          "[axisym][advection][transport]") {
    std::vector<Errors> up, tvd;
    for (int nz : {64, 128, 256}) {
        up.push_back(advect(nz, AdvectionScheme::upwind, true));
        tvd.push_back(advect(nz, AdvectionScheme::tvd, true));
    }
    for (int k = 0; k + 1 < 3; ++k) {
        const double order_up = std::log2(up[k].l1 / up[k + 1].l1);
        const double order_tvd = std::log2(tvd[k].l1 / tvd[k + 1].l1);
        INFO("cells " << (64 << k) << " -> " << (128 << k) << ": upwind L1 " << up[k].l1 << " -> " << up[k + 1].l1
                      << " (order " << order_up << "), tvd L1 " << tvd[k].l1 << " -> " << tvd[k + 1].l1 << " (order "
                      << order_tvd << ")");
        CHECK(order_up > 0.8);
        CHECK(order_up < 1.2);
        CHECK(order_tvd > 1.8);
    }
    CHECK(tvd.back().l1 < 0.1 * up.back().l1);
}

TEST_CASE("momentum advection: a uniform velocity is not accelerated by any fluxes", "[axisym][advection]") {
    // w = const with an arbitrary (divergent) radial velocity: (v . grad) w = 0 exactly
    const Grid g{8, 6, 0.01, BaseBoundary::wall};
    std::vector<double> u(g.u_size(), 0.0), w(g.w_size(), 0.0), a_u(g.u_size()), a_w(g.w_size());
    for (int j = 0; j < g.nz; ++j)
        for (int i = 1; i < g.nr; ++i) u[g.u(i, j)] = std::sin(3.0 * i + 7.0 * j);
    for (int j = 1; j <= g.nz; ++j)
        for (int i = 0; i < g.nr; ++i) w[g.w(i, j)] = 0.7;
    for (auto scheme : {AdvectionScheme::upwind, AdvectionScheme::tvd}) {
        momentum_advection(g, u, w, 1e-3, scheme, a_u, a_w);
        for (int j = 2; j < g.nz; ++j)  // away from the wall base, where w = 0 is the neighbour
            for (int i = 0; i < g.nr; ++i) CHECK(std::fabs(a_w[g.w(i, j)]) < 1e-12);
    }
}
