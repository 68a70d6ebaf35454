// granvisc axisym: verification of the solver against exact solutions.
//   - a layered column of sand and air at rest stays at rest (hydrostatic balance);
//   - axisymmetric Poiseuille flow in a pipe, w(r) = -rho g (R^2 - r^2) / (4 eta), converges at
//     second order;
//   - Bingham (yield-stress) flow in a pipe, from the kernel's von Mises surface mixed with a
//     Newtonian phase (eq. 37), against the analytic plug-flow solution (Bird, Dai & Yarusso
//     1983): plug radius r_p = 2 tau / G, w = -[G (R^2 - r^2) / (4 eta_p) - tau (R - r) / eta_p];
//   - a thin viscous film with a free surface on the no-slip base (Huppert 1982, "The propagation
//     of two-dimensional and axisymmetric viscous gravity currents over a rigid horizontal
//     surface", J. Fluid Mech. 121:43-58): lubrication theory gives, for a constant volume V of
//     a fluid of viscosity nu, h_t = g / (3 nu r) (r h^3 h_r)_r with the similarity solution
//       h = a (1 - (r / r_N)^2)^(1/3),  a = 4 V / (3 pi r_N^2),
//       r_N = xi_N (g V^3 t / (3 nu))^(1/8),  xi_N = (1024 / (81 pi^3))^(1/8) = 0.894;
//     its moment int h r^3 dr / int h r dr = 3/7 r_N^2 measures r_N without a threshold.
//   - a sand sheet sliding on the no-slip base (Coulomb's sliding block): u = U0 - a t, a = mu g
//     with the weight of the air above the sheet added to the sheet's, also for a sheet thinner
//     than a cell.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "granvisc/axisym/diagnostics.hpp"
#include "granvisc/axisym/solver.hpp"
#include "helpers.hpp"

using namespace granvisc::axisym;

TEST_CASE("hydrostatic column: sand under air at rest stays at rest", "[axisym][hydrostatic]") {
    Grid g{16, 16, 0.01, BaseBoundary::wall};
    for (auto form : {MomentumTransportForm::conservative, MomentumTransportForm::advective})
        for (double interface : {0.08, 0.085}) {  // on a cell face, and through a row of cells
            INFO(granvisc::rheology::name_of(form) << " momentum transport, interface at z = " << interface);
            std::vector<double> alpha(g.cells(), 0.0);
            for (int j = 0; j < g.nz; ++j)
                for (int i = 0; i < g.nr; ++i) alpha[g.c(i, j)] = std::clamp((interface - g.z_face(j)) / g.h, 0.0, 1.0);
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
    // with both wall rules: the outer wall is a wall along its whole length, to the open ends of
    // the pipe (a rule that left the ends' corners out broke the flow's uniformity along the pipe
    // and the mixture separated into a false plug: plug velocity 0.027 instead of 0.0625)
    const int nr = 32;
    Grid g{nr, 4, 1.0 / nr, BaseBoundary::open};
    Materials m;
    m.sand.surface = granvisc::rheology::Surface::von_mises;
    m.sand.tau_y = 0.5;  // mixture at alpha = 1/2: tau = 0.25 Pa
    m.sand.rho = 1.0;
    m.sand.nu_min = 0.0;
    m.sand.nu_max = 1e3;  // regularisation: plug viscosity ~ 500 eta_p
    m.rho_air = 1.0;
    m.nu_air = 2.0;  // eta_p = 1 Pa s
    for (const WallViscosity rule : {WallViscosity::wall, WallViscosity::cell_mean}) {
        SolverOptions o;
        o.gravity = 1.0;  // G = rho g = 1 Pa/m
        o.max_dt = 1.0;
        o.max_courant = 5.0;
        o.wall_viscosity = rule;
        Simulation s(g, m, o, std::vector<double>(g.cells(), 0.5));
        s.initialise();
        for (int n = 0; n < 200; ++n) s.step(1.0);
        const double tau = 0.25, eta_p = 1.0, G = 1.0, R = 1.0, rp = 2 * tau / G;
        auto exact = [&](double r) {
            r = std::max(r, rp);
            return -(G * (R * R - r * r) / (4 * eta_p) - tau * (R - r) / eta_p);
        };
        double err = 0, alpha_dev = 0;
        for (int i = 0; i < nr; ++i) err = std::max(err, std::fabs(s.w()[g.w(i, 2)] - exact(g.r_centre(i))));
        for (double a : s.alpha()) alpha_dev = std::max(alpha_dev, std::fabs(a - 0.5));
        const double w_plug = exact(0.0);
        INFO("wall rule " << granvisc::rheology::name_of(rule) << ": plug velocity " << s.w()[g.w(0, 2)] << " exact "
                          << w_plug << ", max error " << err << ", largest |alpha - 1/2| " << alpha_dev);
        CHECK(s.w()[g.w(0, 2)] == Approx(w_plug).epsilon(0.03));
        CHECK(err < 0.03 * std::fabs(w_plug));
        CHECK(alpha_dev < 1e-9);  // the mixture stays uniform
    }
}

namespace {
/// The fluid flux of the similarity profile (a = 5 mm, r_N = 45 mm, frozen) in the quasi-steady
/// Stokes flow granvisc computes on it, against lubrication theory's q = -g h^3 h_r / (3 nu):
/// the ratio of d/dt int h r^3 dr = 2 int q r^2 dr of the two.
double film_flux_ratio(double cell) {
    const double a = 5e-3, rn = 45e-3, nu = 0.01, g0 = 9.81;
    Grid g{static_cast<int>(std::lround(0.05 / cell)), static_cast<int>(std::lround(0.012 / cell)), cell,
           BaseBoundary::wall};
    auto height = [&](double r) { return r < rn ? a * std::cbrt(1 - r * r / (rn * rn)) : 0.0; };
    std::vector<double> alpha(g.cells(), 0.0);
    const int sub = 64;  // the r-weighted share of each cell below the surface
    for (int j = 0; j < g.nz; ++j)
        for (int i = 0; i < g.nr; ++i) {
            double in = 0, all = 0;
            for (int q = 0; q < sub; ++q) {
                const double r = g.r_face(i) + (q + 0.5) * cell / sub;
                in += r * std::clamp((height(r) - g.z_face(j)) / cell, 0.0, 1.0);
                all += r;
            }
            alpha[g.c(i, j)] = in / all;
        }
    SolverOptions o;
    o.momentum_advection = false;  // Reynolds number ~2e-4 for this profile: Stokes flow
    Simulation s(g, test::viscous_fluid(nu, 1000.0), o, alpha);
    s.initialise();
    // both fluxes as sums over the u-faces of q r^2 (the faces' dr cancels in the ratio)
    double lub = 0;
    for (int i = 1; i < g.nr && g.r_face(i) < rn; ++i) {  // q = 0 beyond the front
        const double r = g.r_face(i), h = height(r);
        const double hr = -2 * a * r / (3 * rn * rn) * std::pow(1 - r * r / (rn * rn), -2.0 / 3.0);
        lub += -g0 / (3 * nu) * h * h * h * hr * r * r;
    }
    auto solver_flux = [&] {  // every face, also those of the cells the front cuts
        double sum = 0;
        for (int i = 1; i < g.nr; ++i) {
            double q = 0;
            for (int j = 0; j < g.nz; ++j)
                q += s.u()[g.u(i, j)] * 0.5 * (alpha[g.c(i - 1, j)] + alpha[g.c(i, j)]) * cell;
            sum += q * g.r_face(i) * g.r_face(i);
        }
        return sum;
    };
    double num = 0, before = 0;
    for (int it = 0; it < 40; ++it) {  // pseudo-time steps with the interface frozen, to the steady flow
        s.update_properties();
        s.momentum(0.5);
        s.projection(0.5);
        before = num;
        num = solver_flux();
    }
    const double last_change = std::fabs(num / before - 1);
    INFO("cell " << cell << ": relative change of the flux in the last pseudo-step " << last_change);
    CHECK(last_change < 1e-3);
    return num / lub;
}
}  // namespace

TEST_CASE(
    "thin viscous film: the flux of Huppert's profile converges at second order, to within 5% of lubrication theory",
    "[axisym][huppert]") {
    // 2.5, 5 and 10 cells across the 5 mm film. The Stokes flux is not the lubrication flux: in
    // the bulk the O(eps^2) correction (eps = a / r_N = 0.11) is about -1%, and near the front,
    // where h_r grows without bound, lubrication theory fails and the correction diverges
    // logarithmically in this weighting; cut off where eps h_r ~ 1 it gives ~ +1.6%. So the
    // limit is an empirical window around 1, not a bound. Measured: 1.351, 1.116, 1.049, order
    // 1.83, extrapolated 1.023.
    const double f2 = film_flux_ratio(2e-3), f1 = film_flux_ratio(1e-3), f05 = film_flux_ratio(5e-4);
    const double order = std::log2((f2 - f1) / (f1 - f05));
    const double limit = f05 - (f1 - f05) / (std::pow(2.0, order) - 1);
    INFO("flux / lubrication flux " << f2 << " " << f1 << " " << f05 << ", order " << order << ", extrapolated "
                                    << limit);
    CHECK(order > 1.5);
    CHECK(order < 2.5);
    CHECK(limit > 1.0);
    CHECK(limit < 1.05);
    CHECK(std::fabs(f05 - 1) < 0.06);
}

TEST_CASE("viscous gravity current: r_N follows Huppert's similarity solution within 2.5%", "[axisym][huppert]") {
    // A cylinder of fluid (radius and height 20 mm, nu = 0.01 m^2/s; Reynolds number ~0.1 in the
    // slump, < 2e-3 from t = 2 s) on the no-slip base slumps and spreads; r_N(t) -> xi_N (g V^3 t
    // / (3 nu))^(1/8), checked at t = 2, 4, 8 s on 2 mm cells. The bound, 2.5%, is the 2 mm
    // mesh's discretisation error (OpenFOAM on the same mesh is as far from Huppert's; the
    // margins are in tests/README.md). The spreading rate d(r_N^8)/dt, which magnifies r_N's
    // errors eightfold, is not checked here: it is a known defect (air trapped under the
    // advancing front, lib/axisym/README.md, "Limitations"; bench_huppert reports it).
    const test::HuppertSpread run = test::huppert_spread(2e-3);
    REQUIRE(run.finite);
    for (std::size_t k = 0; k < run.times.size(); ++k) {
        INFO("t = " << run.times[k] << " s: r_N = " << run.r_n[k] << " m, Huppert " << run.r_huppert[k] << " m");
        CHECK(run.r_n[k] == Approx(run.r_huppert[k]).epsilon(0.025));
    }
    CHECK(run.volume_error < 1e-6);
}

namespace {
/// Coulomb's sliding block on 5 mm cells in a 1 x 0.03 m domain: a sand sheet of thickness hs, r
/// in [0.8, 0.95] m, set sliding radially at U0 = 0.5 m/s on the no-slip base (the r-faces of the
/// rows holding sand, inside the sheet; its two edge faces start at rest, and the first step's
/// projection makes the field divergence-free). The largest |u - (U0 - a t)| of the middle's
/// sand-weighted velocity (r in [0.85, 0.90]) at t = 0.01, ..., 0.06 s, a the exact deceleration
/// with the air's weight (test::sliding_deceleration); NaN when a step is not finite or the middle
/// holds no sand.
double sliding_sheet_error(Materials m, SolverOptions o, double hs) {
    const double cell = 5e-3, u0 = 0.5, r_a = 0.8, r_b = 0.95;
    const Grid g{200, 6, cell, BaseBoundary::wall};
    auto in_sheet = [&](int i) { return g.r_centre(i) > r_a && g.r_centre(i) < r_b; };
    std::vector<double> alpha(g.cells(), 0.0);
    for (int j = 0; j < g.nz; ++j)
        for (int i = 0; i < g.nr; ++i)
            if (in_sheet(i)) alpha[g.c(i, j)] = std::clamp((hs - g.z_face(j)) / cell, 0.0, 1.0);
    Simulation s(g, m, o, alpha);
    s.initialise();
    std::vector<double> u = s.u();
    for (int j = 0; j < g.nz && g.z_face(j) < hs; ++j)
        for (int i = 1; i < g.nr; ++i)
            if (in_sheet(i - 1) && in_sheet(i)) u[g.u(i, j)] = u0;
    s.set_state(s.alpha(), u, s.w(), s.p(), 0.0, 0);
    const double decel = test::sliding_deceleration(std::sin(m.sand.friction.phi), o.gravity, m.sand.rho, hs, m.rho_air,
                                                    g.nz * cell - hs, 0.875);
    double dt = 0, worst = 0;
    for (int k = 1; k <= 6; ++k) {
        const double t_out = 0.01 * k;
        while (s.time() < t_out - 1e-12) {
            dt = std::min(s.stable_dt(dt), t_out - s.time());
            if (!s.step(dt).finite) return std::nan("");
        }
        double sa = 0;
        const double um = test::sand_radial_velocity(g, s, 0.85, 0.90, sa);
        if (!(sa > 0)) return std::nan("");
        worst = std::max(worst, std::fabs(um - std::max(0.0, u0 - decel * s.time())));
    }
    return worst;
}
}  // namespace

TEST_CASE("a sand sheet sliding on the no-slip base decelerates at mu g (Coulomb's sliding block), for DP, MC and MN",
          "[axisym][sliding]") {
    // A sheet 10 mm thick (sliding_sheet_error above). The base carries Coulomb's friction mu p
    // wherever it slides (the wall rule, properties.hpp), p = rho_s g h plus the weight of the 20 mm
    // of air above up to the open top (0.14% of it), and the sheet, sliding outward at r = 0.875 m,
    // yields as it stretches at u/r (test::sliding_deceleration): so away from the sheet's edges
    // u(t) = U0 - mu g (1 + 0.0014 + 0.0115) t until it stops at 0.085 s; in simple shear (theta =
    // 0) MC and MN give the same mu = sin(phi) as DP. 5 mm cells, Courant 0.5, dt <= 2e-4 s; the
    // middle (r in [0.85, 0.90]) at t = 0.01-0.06 s. The bound, 2.5e-3 m/s (0.5% of U0), is the
    // discretisation's error of the 5 mm cells with some room: two cells across the sheet resolve
    // its stretching work to about 80% (2.5 mm cells halve the error), and the first steps after
    // the impulsive start leave an offset of 3.7e-4 (backward Euler) to 9e-4 m/s (BDF2). The lagged
    // viscosity alone (viscosity_corrections = 0) is 3.6e-3 m/s off: a sheet that slows down gets
    // too little friction (solver.hpp). The cell-mean base corners (--wall-viscosity cell-mean)
    // carry about twice Coulomb's friction (the wall-rule test in test_parts.cpp), so that run must
    // exceed 1e-2 m/s: the test tells the two rules apart.
    struct Run {
        granvisc::rheology::Surface surface;
        WallViscosity wall;
    };
    for (const Run run : {Run{granvisc::rheology::Surface::drucker_prager, WallViscosity::wall},
                          Run{granvisc::rheology::Surface::mohr_coulomb, WallViscosity::wall},
                          Run{granvisc::rheology::Surface::matsuoka_nakai, WallViscosity::wall},
                          Run{granvisc::rheology::Surface::drucker_prager, WallViscosity::cell_mean}}) {
        Materials m = test::paper_materials();
        m.sand.surface = run.surface;
        SolverOptions o;
        o.max_courant = 0.5;
        o.max_dt = 2e-4;
        o.wall_viscosity = run.wall;
        const double worst = sliding_sheet_error(m, o, 0.01);
        REQUIRE(std::isfinite(worst));
        INFO(granvisc::rheology::long_name(run.surface)
             << ", " << granvisc::rheology::name_of(run.wall) << ": largest |u - exact| = " << worst << " m/s");
        if (run.wall == WallViscosity::wall) CHECK(worst < 2.5e-3);
        else CHECK(worst > 1e-2);  // the cell mean's excess friction shows
    }
}

TEST_CASE("a sand sheet thinner than a cell slides to rest at mu g too", "[axisym][sliding]") {
    // As above with the sheet 2 mm thick in 5 mm cells (alpha = 0.4 in the base row, air above):
    // the base's friction is mu times the sheet's weight and the 28 mm of air above it (1% of it;
    // properties.hpp, the wall rule), and its stretching adds 0.25%, so the middle decelerates at
    // mu g (1 + 0.0098 + 0.0025), as the sand
    // thrown beyond a collapse's front should when it lands. The bound, 1e-2 m/s (2% of U0), is
    // looser than the thicker sheet's: the wall rule gives a layer thinner than a cell 0.97-1.0
    // of Coulomb's friction (the test "a sand layer thinner than a cell gets the base's Coulomb
    // friction of its weight"), so the sheet slides a little faster. Counting the fraction twice
    // (the mixture of a viscosity already evaluated at the fraction's weight) would decelerate
    // it at about 0.3 mu g, far outside the bound.
    SolverOptions o;
    o.max_courant = 0.5;
    o.max_dt = 2e-4;
    const double worst = sliding_sheet_error(test::paper_materials(), o, 0.4 * 5e-3);
    REQUIRE(std::isfinite(worst));
    INFO("largest |u - exact| = " << worst << " m/s");
    CHECK(worst < 1e-2);
}
