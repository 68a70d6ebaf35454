// tests/solver1d: the 1D mode of the inclined-layer IDA solver.
// Checks: convergence to the exact Bagnold profile (Jop et al. 2006) at the predicted order 3/2;
// the exact steady stress balance tau(0) = rho g sin(zeta) H; DP = MC = MN in plane shear
// (theta = 0 exactly); below the static angle the capped Newtonian film and u ~ 1/nu_max;
// a creeping flow just above it; IDA failures and bad parameters as errors.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <granvisc/solver1d/layer1d.hpp>

using namespace granvisc;
using namespace granvisc::solver1d;

namespace {
constexpr double deg = rheology::pi / 180.0;
}

TEST_CASE("1D: the error against Bagnold's profile falls at the observed order 3/2 for N_z = 16 ... 1024",
          "[solver1d][slow]") {
    LayerParams prm;
    std::vector<double> err;
    const std::vector<int> nz{16, 32, 64, 128, 256, 512, 1024};
    for (int n : nz) {
        Layer1dOptions opt;
        opt.nz = n;
        const auto r = solve_layer1d(prm, opt);
        REQUIRE(r.steady);
        REQUIRE(std::isfinite(r.error_max));
        CHECK(r.capped_faces <= 1);  // only the top face (D = 0 there by the stress-free row)
        // steady state: tau(0) = rho g sin(zeta) H for any rheology
        CHECK(r.basal_shear_stress ==
              Approx(prm.viscosity.rho * prm.gravity * std::sin(prm.slope) * prm.depth).epsilon(1e-5));
        err.push_back(r.error_max);
    }
    // the scheme's order: 3/2 in the max norm, limited by du/dz ~ (H - z)^(1/2) at the surface
    for (std::size_t k = 1; k < err.size(); ++k) {
        const double order = std::log2(err[k - 1] / err[k]);
        INFO("N_z = " << nz[k] << ", error " << err[k] << ", observed order " << order);
        CHECK(order > 1.35);
        CHECK(order < 1.8);
    }
    const double overall = std::log(err.front() / err.back()) / std::log(64.0);
    CHECK(overall == Approx(1.5).margin(0.1));
    CHECK(err.back() < 2e-6);
}

TEST_CASE("1D: DP, MC and MN give the same flow, theta = 0 exactly in simple shear", "[solver1d]") {
    std::vector<std::vector<double>> u;
    for (auto s :
         {rheology::Surface::drucker_prager, rheology::Surface::mohr_coulomb, rheology::Surface::matsuoka_nakai}) {
        LayerParams prm;
        prm.viscosity.surface = s;
        Layer1dOptions opt;
        opt.nz = 64;
        const auto r = solve_layer1d(prm, opt);
        REQUIRE(r.steady);
        CHECK(r.lode_max == 0.0);
        u.push_back(r.u);
    }
    double diff = 0, scale = 0;
    for (std::size_t i = 0; i < u[0].size(); ++i) {
        scale = std::fmax(scale, u[0][i]);
        diff = std::fmax(diff, std::fabs(u[1][i] - u[0][i]));
        diff = std::fmax(diff, std::fabs(u[2][i] - u[0][i]));
    }
    // the viscosities agree to round-off; the flows to the integration tolerance (rtol 1e-6)
    CHECK(diff / scale < 1e-6);
}

TEST_CASE("1D: below the static friction angle the flow arrests up to the cap (u ~ 1/nu_max)", "[solver1d]") {
    LayerParams prm;
    prm.slope = 20.0 * deg;  // tan 20 = 0.364 < mu_s = 0.382
    double us[2];
    int k = 0;
    for (double nu_max : {0.01, 0.1}) {
        prm.viscosity.nu_max = nu_max;
        Layer1dOptions opt;
        opt.nz = 64;
        const auto r = solve_layer1d(prm, opt);
        REQUIRE(r.steady);
        CHECK(r.nu_max_used <= nu_max);
        // the Newtonian film with nu = nu_max: u = g sin(zeta) (H z - z^2/2) / nu_max
        const double gs = prm.gravity * std::sin(prm.slope) / nu_max;
        const double umax = gs * prm.depth * prm.depth / 2;
        for (std::size_t i = 0; i < r.z.size(); ++i) {
            REQUIRE(std::isfinite(r.u[i]));
            CHECK(r.u[i] >= 0.0);
            const double z = r.z[i];
            CHECK(std::fabs(r.u[i] - gs * (prm.depth * z - z * z / 2)) < 1e-3 * umax);
        }
        us[k++] = r.surface_velocity;
    }
    CHECK(us[0] / us[1] == Approx(10.0).epsilon(1e-5));
}

TEST_CASE("1D: just above the static friction angle, a slow creeping flow at the cap", "[solver1d]") {
    LayerParams prm;
    prm.slope = std::atan(prm.viscosity.friction.mu_s) + 0.05 * deg;
    Layer1dOptions opt;
    opt.nz = 64;
    const auto r = solve_layer1d(prm, opt);
    REQUIRE(r.steady);
    CHECK(r.nu_max_used <= prm.viscosity.nu_max);
    CHECK(r.capped_faces > 1);  // the yield viscosity (~0.16 m^2/s at the bed) exceeds the cap
    for (double u : r.u) {
        REQUIRE(std::isfinite(u));
        CHECK(u >= 0.0);
    }
    // the cap makes the layer less viscous than the plastic solution: at least Bagnold's speed
    CHECK(r.surface_velocity >= 0.99 * bagnold_velocity(prm, prm.depth, prm.depth));
    CHECK(r.basal_shear_stress ==
          Approx(prm.viscosity.rho * prm.gravity * std::sin(prm.slope) * prm.depth).epsilon(1e-5));
}

TEST_CASE("1D: an IDA failure names the function, the flag and the time reached", "[solver1d]") {
    LayerParams prm;
    Layer1dOptions opt;
    opt.ida.max_steps = 5;
    try {
        solve_layer1d(prm, opt);
        FAIL("expected an IdaError");
    } catch (const IdaError& e) {
        const std::string m = e.what();
        CHECK(m.find("IDASolve") != std::string::npos);
        CHECK(m.find("IDA_TOO_MUCH_WORK") != std::string::npos);
        CHECK(m.find("t [s] = ") != std::string::npos);
        CHECK(e.flag == "IDA_TOO_MUCH_WORK");
        CHECK(e.reached > 0.0);
    }
}

TEST_CASE("1D: bad parameters are rejected before any work, naming the field", "[solver1d]") {
    LayerParams prm;
    Layer1dOptions opt;
    opt.nz = 2;
    CHECK_THROWS_WITH(solve_layer1d(prm, opt), Catch::StartsWith("nz = 2: expected"));
    opt.nz = 64;
    opt.ida.rtol = 0;
    CHECK_THROWS_WITH(solve_layer1d(prm, opt), Catch::StartsWith("rtol = 0: expected"));
    opt.ida.rtol = 1e-6;
    prm.depth = -1;
    CHECK_THROWS_WITH(solve_layer1d(prm, opt), "depth = -1 m: expected > 0 m");
    prm.depth = 0.05;
    prm.slope = 95 * deg;
    CHECK_THROWS_WITH(solve_layer1d(prm, opt), "slope = 95 deg: expected in (0, 90) deg");
    prm.slope = 25 * deg;
    prm.gravity = 2e4;
    CHECK_THROWS_WITH(solve_layer1d(prm, opt), "gravity = 20000 m/s^2: expected in (0, 10000] m/s^2");
}

TEST_CASE("layer parameters: each declared range is checked by validate(), the defaults within it", "[solver1d]") {
    LayerParams defaults;
    CHECK_NOTHROW(validate(defaults));
    const std::vector<granvisc::rheology::Parameter> rows = layer_parameters(defaults);
    REQUIRE(rows.size() == 3);
    for (const auto& row : rows) {
        INFO(row.name);
        CHECK(granvisc::rheology::in_range(row, row.typed()));
        CHECK(row.default_value.number == row.typed());  // the default is the field's value
        for (const double typed : {row.lo, row.hi, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
            const bool ok = std::isfinite(typed) && (row.lo_open ? typed > row.lo : typed >= row.lo) &&
                            (row.hi_open ? typed < row.hi : typed <= row.hi);
            LayerParams p;
            granvisc::rheology::ParamValue v;
            v.number = typed;
            granvisc::rheology::find_parameter(layer_parameters(p), row.name)->set(v);
            INFO(typed);
            if (ok) CHECK_NOTHROW(validate(p));
            else CHECK_THROWS_AS(validate(p), granvisc::rheology::ParameterError);
        }
    }
    CHECK(granvisc::rheology::find_parameter(rows, "eps") == nullptr);
    // the slope is typed in degrees, held in radians
    LayerParams p;
    granvisc::rheology::ParamValue v;
    v.number = 30;
    granvisc::rheology::find_parameter(layer_parameters(p), "slope")->set(v);
    CHECK(p.slope == 30 * granvisc::rheology::pi / 180.0);
}
