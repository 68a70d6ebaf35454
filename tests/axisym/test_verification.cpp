// granvisc axisym: verification of the solver against exact solutions.
//   - a layered column of sand and air at rest stays at rest (hydrostatic balance);
//   - axisymmetric Poiseuille flow in a pipe, w(r) = -rho g (R^2 - r^2) / (4 eta), converges at
//     second order;
//   - Bingham (yield-stress) flow in a pipe, from the kernel's von Mises surface mixed with a
//     Newtonian phase (eq. 37), against the analytic plug-flow solution (Bird, Dai & Yarusso
//     1983): plug radius r_p = 2 tau / G, w = -[G (R^2 - r^2) / (4 eta_p) - tau (R - r) / eta_p].
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "granvisc/axisym/solver.hpp"
#include "helpers.hpp"

using namespace granvisc::axisym;

TEST_CASE("hydrostatic column: sand under air at rest stays at rest", "[axisym][hydrostatic]") {
    Grid g{16, 16, 0.01, BaseBoundary::wall};
    for (auto form : {MomentumTransportForm::conservative, MomentumTransportForm::advective})
    for (double interface : {0.08, 0.085}) {  // on a cell face, and through a row of cells
        INFO(to_string(form) << " momentum transport, interface at z = " << interface);
        std::vector<double> alpha(g.cells(), 0.0);
        for (int j = 0; j < g.nz; ++j)
            for (int i = 0; i < g.nr; ++i)
                alpha[g.c(i, j)] = std::clamp((interface - g.z_face(j)) / g.h, 0.0, 1.0);
        SolverOptions o;
        o.max_dt = 1e-3;
        o.momentum_transport = form;
        Simulation s(g, test::paper_materials(), o, alpha);
        s.initialise();
        // the pressure at the base is the weight of the column above it
        const double p_base = s.p()[g.c(0, 0)];
        const double expect = 1430.0 * 9.81 * (interface - 0.005) + 1.0 * 9.81 * (0.16 - interface);
        CHECK(p_base == Approx(expect).epsilon(1e-6));
        for (int n = 0; n < 20; ++n) s.step(1e-3);
        CHECK(test::max_speed(s) < 1e-8);
    }
}

namespace {
/// Single-phase fluid (the "air" phase, alpha = 0) falling through an open pipe under gravity.
double poiseuille_error(int nr) {
    Grid g{nr, 4, 1.0 / nr, BaseBoundary::open};
    Materials m = test::paper_materials();
    m.rho_air = 1.0;
    m.nu_air = 1.0;
    SolverOptions o;
    o.gravity = 1e-3;
    o.max_dt = 100.0;
    o.max_courant = 5.0;
    Simulation s(g, m, o, std::vector<double>(g.cells(), 0.0));
    s.initialise();
    for (int n = 0; n < 8; ++n) s.step(100.0);
    double err = 0;
    for (int j = 0; j <= g.nz; ++j)
        for (int i = 0; i < g.nr; ++i) {
            const double r = g.r_centre(i);
            const double exact = -1e-3 * (1.0 - r * r) / 4.0;
            err = std::max(err, std::fabs(s.w()[g.w(i, j)] - exact));
        }
    for (double v : s.u()) err = std::max(err, std::fabs(v));
    return err / (1e-3 / 4.0);
}
}  // namespace

TEST_CASE("Poiseuille flow in a pipe converges at second order", "[axisym][poiseuille]") {
    const double e8 = poiseuille_error(8), e16 = poiseuille_error(16), e32 = poiseuille_error(32);
    const double order1 = std::log2(e8 / e16), order2 = std::log2(e16 / e32);
    INFO("relative max errors " << e8 << " " << e16 << " " << e32 << ", orders " << order1 << " " << order2);
    CHECK(e32 < 2e-3);
    CHECK(order1 > 1.8);
    CHECK(order2 > 1.8);
}

TEST_CASE("Bingham pipe flow from the von Mises surface matches the plug-flow solution", "[axisym][bingham]") {
    const int nr = 32;
    Grid g{nr, 4, 1.0 / nr, BaseBoundary::open};
    Materials m;
    m.sand.surface = granvisc::rheology::Surface::von_mises;
    m.sand.tau_y = 0.5;      // mixture at alpha = 1/2: tau = 0.25 Pa
    m.sand.rho = 1.0;
    m.sand.nu_min = 0.0;
    m.sand.nu_max = 1e3;     // regularisation: plug viscosity ~ 500 eta_p
    m.rho_air = 1.0;
    m.nu_air = 2.0;          // eta_p = 1 Pa s
    SolverOptions o;
    o.gravity = 1.0;         // G = rho g = 1 Pa/m
    o.max_dt = 1.0;
    o.max_courant = 5.0;
    Simulation s(g, m, o, std::vector<double>(g.cells(), 0.5));
    s.initialise();
    for (int n = 0; n < 200; ++n) s.step(1.0);
    const double tau = 0.25, eta_p = 1.0, G = 1.0, R = 1.0, rp = 2 * tau / G;
    auto exact = [&](double r) {
        r = std::max(r, rp);
        return -(G * (R * R - r * r) / (4 * eta_p) - tau * (R - r) / eta_p);
    };
    double err = 0;
    for (int i = 0; i < nr; ++i) err = std::max(err, std::fabs(s.w()[g.w(i, 2)] - exact(g.r_centre(i))));
    const double w_plug = exact(0.0);
    INFO("plug velocity " << s.w()[g.w(0, 2)] << " exact " << w_plug << ", max error " << err);
    CHECK(s.w()[g.w(0, 2)] == Approx(w_plug).epsilon(0.03));
    CHECK(err < 0.03 * std::fabs(w_plug));
}
