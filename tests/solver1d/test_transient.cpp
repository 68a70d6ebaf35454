// tests/solver1d: the transient quasi-2D formulation (transient.hpp), the default.
// Checks: the face tensor is the full D of the solution (D_xx = du/dx at fixed z recovered
// exactly, terrain-following correction included; trace 0) and the reported statistics use
// it; a plane layer (b' = 0) stays at its equilibrium with theta = 0 exactly, DP = MC = MN and
// h constant; max|theta| ~ eps^1 and eq. 45 approaches it as eps -> 0, the steady flux is the
// inlet's at every station; eps = 1e-4 and 1 finish
// without NaN (1 with the shallowness warning); N_x convergence; the Krylov and banded solvers
// agree; N_z = 1024 ([slow]); IDA failures and bad parameters as errors. The other cases use
// small grids.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <granvisc/solver1d/quasi2d_stats.hpp>
#include <granvisc/shallow/sweep.hpp>
#include <granvisc/solver1d/transient.hpp>

#include "quasi2d_checks.hpp"

using namespace granvisc;
using namespace granvisc::solver1d;
using namespace granvisc::shallow;

namespace {

MarchOptions small(int nz = 16, int nx = 8) {
    MarchOptions o;
    o.formulation = Formulation::transient;
    o.nz = nz;
    o.nx = nx;
    return o;
}

using test::require_finite;

double trace_of(const rheology::Sym3& d) { return d.xx + d.yy + d.zz; }

}  // namespace

TEST_CASE("transient: the face tensor has D_xx = du/dx at fixed z (terrain-following), trace 0", "[solver1d]") {
    // u(x, z) = a z + c x on a depth h(x) = h0 + s x: du/dx|_z = c exactly, du/dz = a. On the
    // sigma grid the cell values are u(x_i, sigma_k h_i); every difference used is exact for it.
    const int n = 8;
    const double a = 3.0, c = -0.7, h0 = 0.05, s = -0.004, dx = 0.25, x0 = 1.0, spread = 0.3;
    std::vector<std::vector<double>> u(3, std::vector<double>(n + 2));
    double h[3];
    for (int j = 0; j < 3; ++j) {  // stations i, i-1, i-2
        const double x = x0 - j * dx;
        h[j] = h0 + s * x;
        u[j][0] = c * x;  // the bed value (z = 0)
        for (int k = 1; k <= n; ++k) u[j][k] = a * (k - 0.5) / n * h[j] + c * x;
        u[j][n + 1] = a * h[j] + c * x;  // the surface value
    }
    for (bool second : {false, true}) {
        StationKinematics k;
        k.nz = n;
        const auto w = upwind_weights(x0, x0 - dx, x0 - 2 * dx, second);
        for (int j = 0; j < 3; ++j) k.weight[j] = w[j];
        k.spread = spread;
        k.u[0] = u[0].data();
        k.u[1] = u[1].data();
        k.u[2] = second ? u[2].data() : nullptr;
        k.h[0] = h[0];
        k.h[1] = h[1];
        k.h[2] = h[2];
        std::vector<rheology::Sym3> d(n + 1);
        face_strain_rates(k, d.data());
        for (int f = 0; f <= n; ++f) {
            INFO("second order " << second << ", face " << f);
            const double z = f * h[0] / n;
            CHECK(d[f].xx == Approx(c).margin(1e-12));
            CHECK(d[f].xz == Approx(a / 2).epsilon(1e-12));
            CHECK(d[f].yy == Approx((a * z + c * x0) * spread).margin(1e-12));
            CHECK(std::fabs(trace_of(d[f])) < 1e-14);
            CHECK(d[f].xy == 0.0);
            CHECK(d[f].yz == 0.0);
        }
    }
}

TEST_CASE("transient: the non-uniform upwind weights are exact for quadratics, the stations stretch as asked",
          "[solver1d]") {
    const double x0 = 1.0, x1 = 0.7, x2 = 0.55;  // h1 = 0.3, h2 = 0.15
    const auto w = upwind_weights(x0, x1, x2, true);
    auto f = [](double x) { return 2.0 - 3.0 * x + 5.0 * x * x; };
    CHECK(w[0] * f(x0) + w[1] * f(x1) + w[2] * f(x2) == Approx(-3.0 + 10.0 * x0).epsilon(1e-13));
    CHECK(w[0] + w[1] + w[2] == Approx(0.0).margin(1e-12));
    const auto u = upwind_weights(1.0, 0.5, 0.0, true);  // uniform: (3, -4, 1) / (2 dx)
    CHECK(u[0] == Approx(3.0));
    CHECK(u[1] == Approx(-4.0));
    CHECK(u[2] == Approx(1.0));
    const auto x = station_positions(2.0, 8, 10.0);
    REQUIRE(x.size() == 9);
    CHECK(x.front() == 0.0);
    CHECK(x.back() == 2.0);
    CHECK((x[8] - x[7]) / (x[1] - x[0]) == Approx(10.0).epsilon(1e-12));
    const auto e = station_positions(2.0, 8, 1.0);
    CHECK(e[3] == Approx(0.75).epsilon(1e-14));
}

TEST_CASE("transient: the reported statistics are those of face_strain_rates on the solution", "[solver1d]") {
    LayerParams prm;
    SpreadingParams sp;
    TransientState state;
    const auto r = solve_transient(prm, sp, small(), &state);
    require_finite(r);
    REQUIRE(r.steady);
    const int n = state.nz, m = n + 2;
    REQUIRE(state.h.size() == r.stations.size());
    bool dxx_nonzero = false;
    for (std::size_t i = 1; i < state.h.size(); ++i) {
        StationKinematics k;
        k.nz = n;
        const auto w = upwind_weights(state.x[i], state.x[i - 1], i >= 2 ? state.x[i - 2] : 0.0, i >= 2);
        for (int j = 0; j < 3; ++j) k.weight[j] = w[j];
        k.spread = state.spread[i];
        k.u[0] = state.u.data() + i * m;
        k.u[1] = state.u.data() + (i - 1) * m;
        k.u[2] = i >= 2 ? state.u.data() + (i - 2) * m : nullptr;
        for (int j = 0; j < 3 && j <= static_cast<int>(i); ++j) k.h[j] = state.h[i - j];
        k.u_scale = state.u_scale;
        std::vector<rheology::Sym3> d(n + 1);
        face_strain_rates(k, d.data());
        // first order at station 1: D_xx at the surface face is the difference quotient of u_s
        // along sigma = 1, minus the terrain-following term (du/dsigma there vanishes up to rtol)
        if (i == 1) {
            const double dx = state.x[1] - state.x[0];
            const double hx = (state.h[1] - state.h[0]) / dx;
            const double dudx = state.u_scale * (state.u[m + n + 1] - state.u[n + 1]) / dx;
            const double usigma = state.u_scale * (state.u[m + n + 1] - state.u[m + n]) / (0.5 / n);
            CHECK(d[n].xx == Approx(dudx - hx / state.h[1] * usigma).epsilon(1e-12));
            CHECK(d[n].xx == Approx(dudx).epsilon(1e-4));
        }
        std::vector<FaceSample> faces(n + 1);
        for (int f = 0; f <= n; ++f) {
            CHECK(std::fabs(trace_of(d[f])) <= 1e-12 * (std::fabs(d[f].xz) + std::fabs(d[f].yy) + std::fabs(d[f].xx)));
            dxx_nonzero |= std::fabs(d[f].xx) > 1e-3 * std::fabs(d[f].yy);
            const double p = prm.viscosity.rho * prm.gravity * std::cos(prm.slope) * (state.h[i] - f * state.h[i] / n);
            faces[f] = FaceSample{d[f], std::fmax(p, 0.0),
                                  rheology::kinematic_viscosity(prm.viscosity, d[f], std::fmax(p, 0.0))};
        }
        MarchResult scratch;
        Quasi2dStatistics st(prm, sp, small(), prm.depth / sp.eps, scratch);
        st.add(r.stations[i], faces, state.x[i] - state.x[i - 1]);
        // the statistics, recomputed from this very tensor, give the reported station value
        CHECK(scratch.stations.back().lode_max == Approx(r.stations[i].lode_max).epsilon(1e-12));
    }
    CHECK(dxx_nonzero);  // D_xx is not negligible: the viscosity sees it
}

TEST_CASE("transient: a plane layer stays at its equilibrium, theta = 0 exactly, DP = MC = MN", "[solver1d]") {
    SpreadingParams sp;
    sp.width_ratio = 1.0;  // b' = 0: plane strain
    double h[3], tau[3];
    int j = 0;
    for (auto s :
         {rheology::Surface::drucker_prager, rheology::Surface::mohr_coulomb, rheology::Surface::matsuoka_nakai}) {
        LayerParams prm;
        prm.viscosity.surface = s;
        const auto r = solve_transient(prm, sp, small());
        require_finite(r);
        CHECK(r.steady);
        CHECK(r.lode_max == 0.0);
        for (const auto& st : r.stations) {
            CHECK(st.depth == Approx(prm.depth).epsilon(1e-9));  // h constant
            // uniform steady flow: tau(0) = rho g sin(zeta) h (the discrete equilibrium is exact)
            CHECK(st.basal_shear_stress ==
                  Approx(prm.viscosity.rho * prm.gravity * std::sin(prm.slope) * st.depth).epsilon(1e-6));
        }
        h[j] = r.stations.back().depth;
        tau[j++] = r.stations.back().basal_shear_stress;
    }
    CHECK(h[1] == h[0]);
    CHECK(h[2] == h[0]);
    CHECK(tau[1] == Approx(tau[0]).epsilon(1e-12));  // theta = 0: the three surfaces coincide
    CHECK(tau[2] == Approx(tau[0]).epsilon(1e-12));
}

TEST_CASE("transient: max|theta| ~ eps^1 for eps <= 0.02, and eq. 45 approaches it", "[solver1d]") {
    LayerParams prm;
    SpreadingParams sp;
    SweepParams sw;
    sw.eps = {0.001, 0.002, 0.005, 0.01, 0.02};
    sw.fit_eps_max = 0.02;
    const auto res = run_sweep(prm, sp, small(32, 8), sw);
    std::vector<double> rel[4];  // by model: |eq45 / theta - 1| in ascending eps
    for (const auto& r : res.runs) {
        REQUIRE(r.error.empty());
        require_finite(r.result);
        CHECK(r.result.steady);
        CHECK(r.result.froude_outlet > 1.0);  // supercritical: the outflow needs no condition
        // steady mass balance: the flux b h U_mean is the inlet's at every station (to the steady
        // criterion: h_t < 1e-6 per L/U0 leaves an imbalance of that order times the relaxation time)
        const auto& st = r.result.stations;
        for (const auto& s : st)
            CHECK(s.width_ratio * s.depth * s.mean_velocity ==
                  Approx(st[0].width_ratio * st[0].depth * st[0].mean_velocity).epsilon(1e-5));
        CHECK(r.result.lode_at_max < 0.0);  // lateral extension: two positive rates, theta < 0
        rel[static_cast<int>(r.model)].push_back(std::fabs(r.result.lode_eq45_at_max / r.result.lode_at_max - 1.0));
        CHECK(std::fabs(r.flux_rel_diff_vs_dp) < 0.01);  // MC and MN approach DP as theta -> 0
    }
    INFO("fitted exponent " << res.lode_exponent);
    CHECK(std::fabs(res.lode_exponent - 1.0) < 0.05);
    for (int m = 0; m < 4; ++m) {
        const auto& e = rel[m];
        if (e.empty()) continue;
        INFO("model " << m << ": relative error of eq. 45 at eps = 0.001 ... 0.02: " << e.front() << " ... "
                      << e.back());
        CHECK(e.front() < 1e-3);
        CHECK(e.front() < 0.1 * e.back());  // the leading-order estimate: its error vanishes with eps
    }
}

TEST_CASE("transient: eps = 1e-4 and eps = 1 finish without NaN, eps = 1 with a warning", "[solver1d]") {
    test::check_extreme_eps_cases([](const LayerParams& prm, const SpreadingParams& sp) {
        const auto r = solve_transient(prm, sp, small());
        CHECK(r.steady);
        return r;
    });
}

TEST_CASE("transient: the outlet depth converges in N_x at second order, and max|theta| converges", "[solver1d]") {
    LayerParams prm;
    SpreadingParams sp;
    std::vector<double> h, lode;
    for (int nx : {4, 8, 16, 32}) {
        const auto r = solve_transient(prm, sp, small(16, nx));
        require_finite(r);
        h.push_back(r.stations.back().depth);
        lode.push_back(r.lode_max);
    }
    const double d1 = std::fabs(h[1] - h[0]), d2 = std::fabs(h[2] - h[1]), d3 = std::fabs(h[3] - h[2]);
    INFO("outlet depth changes " << d1 << ", " << d2 << ", " << d3 << "; observed order " << std::log2(d2 / d3));
    CHECK(d3 < d2);
    CHECK(d2 < d1);
    CHECK(std::log2(d2 / d3) > 1.5);  // second-order upwind differences
    const double l2 = std::fabs(lode[2] - lode[1]), l3 = std::fabs(lode[3] - lode[2]);
    INFO("max|theta| changes " << l2 << ", " << l3);
    CHECK(l3 < l2);
}

TEST_CASE("transient: the Krylov (block preconditioner) and banded solvers give the same state", "[solver1d]") {
    LayerParams prm;
    prm.viscosity.surface = rheology::Surface::matsuoka_nakai;
    SpreadingParams sp;
    MarchOptions a = small(), b = small();
    a.linear_solver = TransientSolver::spgmr;
    b.linear_solver = TransientSolver::band;
    const auto ra = solve_transient(prm, sp, a), rb = solve_transient(prm, sp, b);
    CHECK(ra.stations.back().depth == Approx(rb.stations.back().depth).epsilon(1e-6));
    CHECK(ra.stations.back().basal_shear_stress == Approx(rb.stations.back().basal_shear_stress).epsilon(1e-6));
    CHECK(ra.lode_max == Approx(rb.lode_max).epsilon(1e-5));
    CHECK(ra.stats.linear_iters > 0);
    // the block preconditioner is the Newton matrix itself: about one Krylov step per Newton step
    CHECK(ra.stats.linear_iters < 2 * ra.stats.nonlinear_iters);
    CHECK(rb.stats.linear_iters == 0);
}

TEST_CASE("transient: a plane layer at N_z = 1024 is Bagnold's exact layer", "[solver1d][slow]") {
    LayerParams prm;
    SpreadingParams sp;
    sp.width_ratio = 1.0;  // no spreading: the uniform layer
    sp.length_factor = 0.2;
    const auto r = solve_transient(prm, sp, small(1024, 2));  // 13 block LUs of 1027 x 1027 per station
    CHECK(r.steady);
    test::check_plane_layer_is_bagnold(prm, r);
}

TEST_CASE("transient: a run that does not reach the steady state says so", "[solver1d]") {
    LayerParams prm;
    SpreadingParams sp;
    MarchOptions opt = small();
    opt.t_max = 0.5;  // half a flow-through time from the initial state
    const auto r = solve_transient(prm, sp, opt);
    require_finite(r);
    CHECK_FALSE(r.steady);
    CHECK(r.steady_rate >= opt.steady_tol);
    REQUIRE(r.warnings.size() == 1);
    CHECK(r.warnings[0].find("no steady state within t_max") != std::string::npos);
}

TEST_CASE("transient: an IDA failure names the flag and the time reached", "[solver1d]") {
    LayerParams prm;
    SpreadingParams sp;
    MarchOptions opt = small();
    opt.ida.max_steps = 3;
    granvisc::test::check_ida_failure([&] { solve_transient(prm, sp, opt); }, "t [s] = ");
}

TEST_CASE("transient: bad parameters are rejected before any work, naming the field", "[solver1d]") {
    LayerParams prm;
    SpreadingParams sp;
    MarchOptions opt = small();
    opt.nx = 1;
    CHECK_THROWS_WITH(solve_transient(prm, sp, opt), Catch::StartsWith("nx = 1: expected"));
    opt = small();
    opt.steady_tol = 0;
    CHECK_THROWS_WITH(solve_transient(prm, sp, opt), Catch::StartsWith("steady_tol = 0: expected"));
    LayerParams slow;
    slow.slope = 22.0 * rheology::pi / 180.0;  // a Bagnold inlet, but subcritical: Fr = 0.78
    CHECK(inlet_froude(slow) < 1.0);
    CHECK(inlet_froude(prm) > 1.0);
    CHECK_THROWS_WITH(solve_transient(slow, sp, small()), Catch::Contains("expected > 1 (a supercritical inlet)"));
    CHECK_THROWS_WITH(rheology::from_name<Formulation>("implicit"),
                      "unknown formulation 'implicit' (known: transient, march)");
    CHECK_THROWS_WITH(rheology::from_name<TransientSolver>("lu"), "unknown linear solver 'lu' (known: spgmr, band)");
}
