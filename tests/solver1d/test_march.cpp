// tests/solver1d: the quasi-2D march (the reduced formulation, march.hpp) and the epsilon sweep
// run with it (the transient formulation has its own tests, test_transient.cpp).
// Checks: a plane layer (no spreading) keeps its discrete equilibrium, theta = 0 exactly and
// DP = MC = MN; with spreading max|theta| ~ eps^1 (paper eq. 45) and the eq. 45 estimate
// approaches theta as eps -> 0; the steady stress balance at the bed; eps = 1e-4 and 1 finish
// without NaN (eps = 1 with the shallowness warning); N_z = 1024; results independent of the
// thread count; IDA failures and bad parameters as errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

#include <granvisc/solver1d/march.hpp>
#include <granvisc/solver1d/scaling.hpp>
#include <granvisc/shallow/sweep.hpp>

#include "quasi2d_checks.hpp"

using namespace granvisc;
using namespace granvisc::solver1d;
using namespace granvisc::shallow;

namespace {
constexpr double deg = rheology::pi / 180.0;

using test::require_finite;
}  // namespace

TEST_CASE("quasi-2D: eq. 45 estimate of a plane-strain tensor with lateral spreading", "[solver1d]") {
    // D = [[0,0,a],[0,c,0],[a,0,-c]]: theta -> -(sqrt3/2) c/|a| for c << a (leading order)
    rheology::Sym3 d;
    d.xz = 1.0;
    d.yy = 1e-4;
    d.zz = -1e-4;
    const double exact = rheology::lode_angle(d);
    const double est = lode_eq45(d, 0.01, 1.0, 9.81);  // eps and L cancel: D^ scaling
    CHECK(est == Approx(-std::sqrt(3.0) / 2.0 * 1e-4).epsilon(1e-12));
    CHECK(est == Approx(exact).epsilon(1e-3));
    CHECK(lode_eq45(d, 0.5, 3.0, 9.81) == Approx(est).epsilon(1e-12));
}

TEST_CASE("quasi-2D: a plane layer stays in equilibrium with theta = 0, DP = MC = MN", "[solver1d]") {
    SpreadingParams sp;
    sp.width_ratio = 1.0;  // no spreading: plane strain
    MarchOptions opt;
    opt.stations = 20;
    double h[3];
    int k = 0;
    for (auto s :
         {rheology::Surface::drucker_prager, rheology::Surface::mohr_coulomb, rheology::Surface::matsuoka_nakai}) {
        LayerParams prm;
        prm.viscosity.surface = s;
        const auto r = solve_march(prm, sp, opt);
        require_finite(r);
        CHECK(r.lode_max == 0.0);
        for (const auto& st : r.stations) {
            CHECK(st.depth == Approx(prm.depth).epsilon(1e-4));
            // uniform steady flow: tau(0) = rho g sin(zeta) h
            CHECK(st.basal_shear_stress ==
                  Approx(prm.viscosity.rho * prm.gravity * std::sin(prm.slope) * st.depth).epsilon(1e-4));
        }
        h[k++] = r.stations.back().depth;
    }
    CHECK(h[1] == Approx(h[0]).epsilon(1e-9));
    CHECK(h[2] == Approx(h[0]).epsilon(1e-9));
}

TEST_CASE("quasi-2D: max|theta| ~ eps^1 for small eps, and the eq. 45 estimate approaches it", "[solver1d]") {
    LayerParams prm;
    SpreadingParams sp;
    MarchOptions opt;
    opt.formulation = Formulation::march;
    opt.stations = 20;
    SweepParams sw;
    sw.eps = {0.001, 0.002, 0.005, 0.01};
    sw.fit_eps_max = 0.01;
    const auto res = run_sweep(prm, sp, opt, sw);
    std::vector<double> rel[4];  // by model: |eq45 / theta - 1| in ascending eps
    for (const auto& r : res.runs) {
        REQUIRE(r.error.empty());
        require_finite(r.result);
        CHECK(r.result.lode_at_max < 0.0);  // lateral extension: two positive rates, theta < 0
        // eq. 45 is the leading order: its relative error vanishes with eps (checked below)
        INFO("eps " << r.eps << " theta " << r.result.lode_at_max << " eq45 " << r.result.lode_eq45_at_max);
        rel[static_cast<int>(r.model)].push_back(std::fabs(r.result.lode_eq45_at_max / r.result.lode_at_max - 1.0));
        // MC and MN approach DP as theta -> 0
        CHECK(std::fabs(r.flux_rel_diff_vs_dp) < 0.01);
    }
    CHECK(res.lode_exponent == Approx(1.0).margin(0.03));
    for (int m = 0; m < 4; ++m) {
        const auto& e = rel[m];
        if (e.empty()) continue;
        INFO("model " << m << ": relative error of eq. 45 at eps = 0.001 ... 0.01: " << e.front() << " ... "
                      << e.back());
        CHECK(e.front() < 0.02);
        // DP: the inlet is its exact equilibrium, so the error is the leading-order one and
        // vanishes with eps (10x smaller eps: at least 3x smaller). MC and MN adjust from the
        // plane inlet over a relaxation length that does not scale with L; the D_xx of that
        // adjustment is not in eq. 45, so their error does not vanish with eps.
        if (m == static_cast<int>(rheology::Surface::drucker_prager)) CHECK(e.front() < 0.3 * e.back());
    }
}

TEST_CASE("quasi-2D: eps = 1e-4 and eps = 1 finish without NaN, eps = 1 with a warning", "[solver1d]") {
    test::check_extreme_eps_cases([](const LayerParams& prm, const SpreadingParams& sp) {
        MarchOptions opt;
        opt.stations = 20;
        return solve_march(prm, sp, opt);
    });
}

TEST_CASE("quasi-2D: a plane layer at N_z = 1024 is Bagnold's exact layer", "[solver1d][slow]") {
    LayerParams prm;
    SpreadingParams sp;
    sp.width_ratio = 1.0;  // no spreading: the uniform layer
    sp.length_factor = 0.2;
    MarchOptions opt;
    opt.formulation = Formulation::march;
    opt.nz = 1024;
    opt.stations = 4;
    test::check_plane_layer_is_bagnold(prm, solve_march(prm, sp, opt));
}

TEST_CASE("quasi-2D: the sweep does not depend on the thread count", "[solver1d]") {
    LayerParams prm;
    SpreadingParams sp;
    MarchOptions opt;
    opt.formulation = Formulation::march;
    opt.stations = 10;
    SweepParams sw;
    sw.eps = {0.01, 0.05};
    sw.threads = 1;
    const auto a = run_sweep(prm, sp, opt, sw);
    sw.threads = 2;
    const auto b = run_sweep(prm, sp, opt, sw);
    REQUIRE(a.runs.size() == b.runs.size());
    for (std::size_t i = 0; i < a.runs.size(); ++i) {
        CHECK(a.runs[i].result.lode_max == b.runs[i].result.lode_max);
        CHECK(a.runs[i].result.stations.back().depth == b.runs[i].result.stations.back().depth);
        CHECK(a.runs[i].flux_rel_diff_vs_dp == b.runs[i].flux_rel_diff_vs_dp);
    }
}

TEST_CASE("quasi-2D: an IDA failure names the flag and the station reached", "[solver1d]") {
    LayerParams prm;
    SpreadingParams sp;
    MarchOptions opt;
    opt.ida.max_steps = 3;
    granvisc::test::check_ida_failure([&] { solve_march(prm, sp, opt); }, "x [m] = ");
}

TEST_CASE("quasi-2D: bad parameters are rejected before any work, naming the field", "[solver1d]") {
    LayerParams prm;
    SpreadingParams sp;
    MarchOptions opt;
    sp.eps = 0;
    CHECK_THROWS_WITH(solve_march(prm, sp, opt), Catch::StartsWith("eps = 0: expected"));
    sp.eps = 0.01;
    sp.width_ratio = 100;
    CHECK_THROWS_WITH(solve_march(prm, sp, opt), Catch::StartsWith("width_ratio = 100: expected"));
    sp.width_ratio = 2;
    opt.flow_floor = 1.5;
    CHECK_THROWS_WITH(solve_march(prm, sp, opt), Catch::StartsWith("flow_floor = 1.5: expected"));
    opt.flow_floor = 0.1;
    prm.slope = 15 * deg;  // below the static angle: no Bagnold inlet
    CHECK_THROWS_WITH(solve_march(prm, sp, opt), Catch::Contains("mu_s < tan(slope) < mu_2"));
    CHECK_THROWS_WITH(rheology::from_name<WidthShape>("cubic"),
                      "unknown width shape 'cubic' (known: exponential, linear)");
    SweepParams sw;
    sw.models = {rheology::Surface::mohr_coulomb};
    prm.slope = 25 * deg;
    CHECK_THROWS_WITH(run_sweep(prm, sp, opt, sw), Catch::Contains("includes dp"));
}
