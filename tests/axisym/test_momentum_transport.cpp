// granvisc axisym: momentum moved with the VOF's mass fluxes (momentum_transport.hpp).
//   - a uniform velocity stays uniform, to round-off, whatever the density field;
//   - the CV masses after the sweeps are the means of their half cells' masses after the VOF
//     (the transport is consistent with the volume fraction);
//   - sand moving into air carries its own velocity (the advective form keeps the air's).
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "granvisc/axisym/advection.hpp"
#include "granvisc/axisym/momentum_transport.hpp"
#include "granvisc/axisym/properties.hpp"
#include "granvisc/axisym/vof.hpp"

using namespace granvisc::axisym;

namespace {
std::vector<double> blob(const Grid& g, double rc, double zc, double rad) {
    std::vector<double> a(g.cells(), 0.0);
    for (int j = 0; j < g.nz; ++j)
        for (int i = 0; i < g.nr; ++i) {
            int in = 0;
            for (int sj = 0; sj < 8; ++sj)
                for (int si = 0; si < 8; ++si) {
                    const double r = (i + (si + 0.5) / 8) * g.h, z = (j + (sj + 0.5) / 8) * g.h;
                    in += std::hypot(r - rc, z - zc) < rad;
                }
            a[g.c(i, j)] = in / 64.0;
        }
    return a;
}
}  // namespace

TEST_CASE("momentum transport: a uniform axial velocity stays uniform through sand and air", "[axisym][transport]") {
    Grid g{24, 32, 0.01, BaseBoundary::open};
    std::vector<double> alpha = blob(g, 0.1, 0.12, 0.06);
    std::vector<double> u(g.u_size(), 0.0), w(g.w_size(), 0.7);
    for (AdvectionScheme sch : {AdvectionScheme::upwind, AdvectionScheme::tvd}) {
        std::vector<double> a = alpha;
        MomentumTransport t;
        for (int step = 0; step < 10; ++step) {
            t.begin(g, a, u, w, 1430.0, 1.0, sch);
            VofStats st;
            advect_volume_fraction(g, a, u, w, 0.006, step % 2 == 0, 0.5, st,
                                   [&](const SweepFluxes& s) { t.sweep(s); });
            double err = 0;
            for (double v : t.w()) err = std::max(err, std::fabs(v - 0.7));
            for (double v : t.u()) err = std::max(err, std::fabs(v));
            CHECK(err < 1e-12);
        }
    }
}

TEST_CASE("momentum transport: the CV masses are the mass-weighted face densities of the new alpha",
          "[axisym][transport]") {
    Grid g{24, 32, 0.01, BaseBoundary::wall};
    std::vector<double> alpha = blob(g, 0.08, 0.1, 0.07);
    // a discretely divergence-free field from a random stream function psi at the corners
    // (psi = 0 on every boundary): u = -(psi_{j+1} - psi_j) / (r_i h), w = (psi_{i+1} - psi_i) / (r_c h)
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    std::vector<double> psi(static_cast<std::size_t>(g.nr + 1) * (g.nz + 1), 0.0);
    auto P = [&](int i, int j) -> double& { return psi[static_cast<std::size_t>(j) * (g.nr + 1) + i]; };
    for (int mode = 1; mode <= 3; ++mode) {
        const double amp = U(rng) * 2e-3, kr = mode * M_PI / g.nr, kz = (4 - mode) * M_PI / g.nz;
        for (int j = 1; j < g.nz; ++j)
            for (int i = 1; i < g.nr; ++i) P(i, j) += amp * std::sin(kr * i) * std::sin(kz * j) * (1 + 0.3 * U(rng));
    }
    std::vector<double> u(g.u_size(), 0.0), w(g.w_size(), 0.0);
    for (int j = 0; j < g.nz; ++j)
        for (int i = 1; i < g.nr; ++i) u[g.u(i, j)] = -(P(i, j + 1) - P(i, j)) / (g.r_face(i) * g.h);
    for (int j = 1; j < g.nz; ++j)
        for (int i = 0; i < g.nr; ++i) w[g.w(i, j)] = (P(i + 1, j) - P(i, j)) / (g.r_centre(i) * g.h);
    double vmax0 = 0;
    for (double v : u) vmax0 = std::max(vmax0, std::fabs(v));
    for (double v : w) vmax0 = std::max(vmax0, std::fabs(v));
    REQUIRE(vmax0 > 0.1);
    const double dt = 0.4 * g.h / vmax0;
    Materials m;
    m.sand.rho = 1430.0;
    m.rho_air = 1.0;
    MomentumTransport t;
    t.begin(g, alpha, u, w, m.sand.rho, m.rho_air, AdvectionScheme::tvd);
    VofStats st;
    Properties pr;
    pr.resize(g);
    double err_u = 0, err_w = 0;
    int sweeps = 0;
    // after every sweep (alpha is updated in place, clipped only after both): the CV masses are
    // the mass-weighted face densities of the intermediate alpha
    advect_volume_fraction(g, alpha, u, w, dt, true, 0.5, st, [&](const SweepFluxes& s) {
        t.sweep(s);
        ++sweeps;
        compute_density(g, alpha, m, pr, true);
        for (int j = 0; j < g.nz; ++j)
            for (int i = 1; i < g.nr; ++i)
                err_u = std::max(err_u,
                                 std::fabs(t.mass_u()[g.u(i, j)] / (g.r_face(i) / g.h) - pr.rho_u[g.u(i, j)]) / 1430.0);
        for (int j = 1; j <= g.nz; ++j)
            for (int i = 0; i < g.nr; ++i) {
                const double vol = (j == g.nz ? 0.5 : 1.0) * g.r_centre(i) / g.h;
                err_w = std::max(err_w, std::fabs(t.mass_w()[g.w(i, j)] / vol - pr.rho_w[g.w(i, j)]) / 1430.0);
            }
    });
    REQUIRE(sweeps == 2);
    REQUIRE(st.clipped < 1e-12);  // else the cells' masses were changed after the sweeps
    CHECK(err_u < 1e-12);
    CHECK(err_w < 1e-12);
    // and the transported velocities stay within the range of the old ones
    double vmax = 0;
    for (double v : t.u()) vmax = std::max(vmax, std::fabs(v));
    for (double v : t.w()) vmax = std::max(vmax, std::fabs(v));
    CHECK(vmax <= vmax0);
}

TEST_CASE("momentum transport: sand moving into still air brings its own velocity", "[axisym][transport]") {
    // a sand slab at r < 0.1 m moving outward at 1 m/s into still air (a compressive field, as at a
    // front that the air ahead escapes from sideways): after the step the faces that the sand has
    // filled carry (nearly) the sand's velocity; the advective form, which keeps a face's old
    // velocity and adds u du/dr, leaves them far slower
    Grid g{40, 4, 0.005, BaseBoundary::wall};
    std::vector<double> alpha(g.cells(), 0.0), u(g.u_size(), 0.0), w(g.w_size(), 0.0);
    for (int j = 0; j < g.nz; ++j) {
        for (int i = 0; i < 20; ++i) alpha[g.c(i, j)] = 1.0;
        for (int i = 1; i <= 20; ++i) u[g.u(i, j)] = 1.0;
    }
    const double dt = 0.0024;  // Courant 0.48: the sand front moves half a cell
    MomentumTransport t;
    t.begin(g, alpha, u, w, 1430.0, 1.0, AdvectionScheme::tvd);
    std::vector<double> a = alpha;
    VofStats st;
    advect_volume_fraction(g, a, u, w, dt, true, 0.5, st, [&](const SweepFluxes& s) { t.sweep(s); });
    std::vector<double> adv_u(g.u_size()), adv_w(g.w_size());
    momentum_advection(g, u, w, dt, AdvectionScheme::tvd, adv_u, adv_w);
    for (int j = 0; j < g.nz; ++j) {
        const std::size_t f = g.u(21, j);  // the face half a cell ahead of the old front
        INFO("alpha of cell 20: " << a[g.c(20, j)]);
        CHECK(a[g.c(20, j)] > 0.4);
        CHECK(t.u()[f] > 0.9);
        CHECK(t.u()[f] <= 1.0);
        CHECK(u[f] - dt * adv_u[f] < 0.7);  // the advective form's face velocity
    }
    for (double v : t.u()) CHECK((v >= 0.0 && v <= 1.0));
}
