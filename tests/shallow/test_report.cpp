// tests/shallow: the report of `granvisc shallow` (report.hpp) on hand-made results:
//   - every documented key present, angles converted to degrees, x/L = x eps / H, eq. 45's
//     printed form 3x the evaluated one, the outlet the last station, null for what is not finite;
//   - the 1D text: the case line of a known layer, a row of a known run, the warning only when
//     not steady;
//   - the warnings shown: all of DP's, of the other surfaces only those DP cannot share;
//   - the quasi-2D text: the header of each formulation, one row per run, the threshold line
//     either way, auto's choices.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "granvisc/shallow/report.hpp"

using namespace granvisc;
using namespace granvisc::solver1d;
using namespace granvisc::shallow;
namespace rh = granvisc::rheology;
using nlohmann::json;

namespace {
constexpr double deg = rh::pi / 180.0;

/// A completed quasi-2D run: two stations, max|theta| 0.1 rad at x = 0.5 m, two histogram bins.
SweepRun hand_run(double eps, rh::Surface model) {
    SweepRun r;
    r.eps = eps;
    r.model = model;
    MarchResult& m = r.result;
    auto station = [](double x, double depth, double width, double mean, double surface, double basal, double lode) {
        Station s;
        s.x = x;
        s.depth = depth;
        s.width_ratio = width;
        s.mean_velocity = mean;
        s.surface_velocity = surface;
        s.basal_shear_stress = basal;
        s.lode_max = lode;
        return s;
    };
    m.stations = {station(0, 0.05, 1, 2, 3, 4, 0), station(1, 0.04, 2, 1.5, 2.5, 3.5, 0.1)};
    m.lode_max = 0.1;
    m.lode_max_x = 0.5;
    m.lode_max_zh = 0.9;
    m.lode_at_max = -0.1;
    m.lode_eq45_at_max = -0.12;
    m.lode_bin_edges = {-0.1, 0, 0.1};
    m.power = {1, 3};
    m.power_fraction_5deg = 0.75;
    m.stats.steps = 42;
    m.wall_s = 0.25;
    m.warnings = {"eps = 0.5 > 0.2: the shallowness assumption ...", "no steady state within t_max",
                  "the flow turned subcritical at x = 1"};
    r.flux_rel_diff_vs_dp = 0.002;
    r.basal_shear_rel_diff_vs_dp = -0.001;
    return r;
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}
}  // namespace

TEST_CASE("report: IDA's counters and the layer's parameters, slope in degrees", "[solver1d][report]") {
    IdaStats st;
    st.steps = 7;
    st.last_order = 3;
    const json s = stats_json(st);
    for (const char* k : {"steps", "residual_evals", "jacobian_evals", "linear_iters", "nonlinear_iters",
                          "nonlinear_conv_fails", "error_test_fails", "last_order"})
        CHECK(s.at(k).is_number_integer());
    CHECK(s["steps"] == 7);
    CHECK(s["last_order"] == 3);

    LayerParams layer;
    layer.slope = 0.5;
    layer.viscosity.mn_calibration = rh::MnCalibration::meridian;
    SpreadingParams spread;
    spread.width_shape = WidthShape::linear;
    const json p = params_json(layer, spread);
    CHECK(p["slope_deg"].get<double>() == Approx(0.5 / deg));
    CHECK(p["mn_calibration"] == "meridian");
    CHECK(p["width_shape"] == "linear");
    for (const char* k : {"depth", "gravity", "rho", "rho_s", "grain_diameter", "mu_s", "mu_2", "i_0", "nu_min",
                          "nu_max", "width_ratio", "length_factor", "shallow_eps_max"})
        CHECK(p.at(k).is_number());
    CHECK(p["mu_2"].get<double>() == layer.viscosity.friction.mu_2);
    CHECK(p["norm"].get<std::string>().find("sqrt(tr(A^2)/2)") != std::string::npos);
}

TEST_CASE("report: a 1D run against Bagnold, null where there is no Bagnold solution", "[solver1d][report]") {
    LayerParams layer;
    Layer1dOptions opt;
    opt.nz = 32;
    Layer1dResult r;
    r.error_max = 1e-3;
    r.surface_velocity = 4.4752534;
    r.lode_max = 0.01;
    r.t_steady = 0.5;
    r.steady = true;
    r.stats.steps = 10;
    r.wall_s = 0.01;
    granvisc::io::Record run = layer1d_run_json(rh::Surface::mohr_coulomb, r, layer, opt);
    json j = run;
    CHECK(j["model"] == "mc");
    CHECK(j["nz"] == 32);
    CHECK(j["lode_max_deg"].get<double>() == Approx(0.01 / deg));
    CHECK(j["surface_velocity_exact"].get<double>() == bagnold_velocity(layer, layer.depth, layer.depth));
    CHECK(j["stats"]["steps"] == 10);
    const json doc = layer1d_json({run}, layer, SpreadingParams{}, opt);
    CHECK(doc["mode"] == "1d");
    CHECK(doc["bagnold_inertial_number"].get<double>() == Approx(bagnold_inertial_number(layer)));
    CHECK(doc["options"]["nz"] == 32);
    CHECK(doc["runs"].size() == 1);
    CHECK(doc["params"].contains("slope_deg"));

    layer.slope = 10 * deg;  // tan(zeta) < mu_s: no steady uniform flow
    r.error_max = NAN;
    j = layer1d_run_json(rh::Surface::drucker_prager, r, layer, opt);
    CHECK(j["error_max_rel"].is_null());
    CHECK(j["surface_velocity_exact"].is_null());
    CHECK(layer1d_json({}, layer, SpreadingParams{}, opt)["bagnold_inertial_number"].is_null());
}

TEST_CASE("report: the 1D text, its case line, a row, the warning only when not steady", "[solver1d][report]") {
    const LayerParams layer;
    Layer1dOptions opt;
    const auto head = lines(layer1d_text_header(layer, opt));
    REQUIRE(head.size() == 4);
    CHECK(head[1] ==
          "  slope 25 deg, depth 0.05 m, mu(I) (mu_s 0.382, mu_2 0.643, I_0 0.279), N_z 64, rtol 1e-06, "
          "atol 1e-09");
    CHECK(head[2].find("  Bagnold: I = 0.133") == 0);
    CHECK(head[3].find("  model  error_max/u_s") == 0);
    Layer1dResult r;
    r.error_max = 1e-3;
    r.surface_velocity = 4.4752534;
    r.t_steady = 0.5;
    r.stats.steps = 10;
    r.wall_s = 0.01;
    CHECK(layer1d_text_row(rh::Surface::drucker_prager, r) ==
          "  dp     0.001      4.475253   0                0.5        10   0.01\n");
    r.steady = true;
    CHECK(layer1d_warning(rh::Surface::drucker_prager, r).empty());
    r.steady = false;
    CHECK(layer1d_warning(rh::Surface::matsuoka_nakai, r).find("mn: no steady state") == 0);
}

TEST_CASE("report: all of DP's warnings, of the others only those DP cannot share", "[solver1d][report]") {
    SweepResult res;
    res.runs = {hand_run(0.5, rh::Surface::drucker_prager), hand_run(0.5, rh::Surface::mohr_coulomb)};
    const auto w = sweep_warnings(res);
    REQUIRE(w.size() == 5);
    CHECK(w[0] == res.runs[0].result.warnings[0]);  // the shallowness warning, once (DP's)
    CHECK(w[3] == "mc: no steady state within t_max");
    CHECK(w[4] == "mc: the flow turned subcritical at x = 1");
}

TEST_CASE("report: a quasi-2D run in degrees, x/L = x eps / H, the outlet its last station", "[solver1d][report]") {
    LayerParams layer;
    layer.depth = 0.05;
    SpreadingParams spread;
    SweepRun r = hand_run(0.1, rh::Surface::matsuoka_nakai);
    json j = sweep_run_json(r, layer, spread);
    CHECK(j["model"] == "mn");
    CHECK(j["lode_max_deg"].get<double>() == Approx(0.1 / deg));
    CHECK(j["lode_signed_deg"].get<double>() == Approx(-0.1 / deg));
    CHECK(j["lode_max_at"]["x_over_L"].get<double>() == Approx(0.5 * 0.1 / 0.05));
    CHECK(j["lode_max_at"]["z_over_h"].get<double>() == 0.9);
    CHECK(j["lode_eq45_deg"].get<double>() == Approx(0.12 / deg));
    CHECK(j["lode_eq45_printed_deg"].get<double>() == Approx(3 * 0.12 / deg));
    REQUIRE(j["dissipation_histogram"].size() == 2);
    CHECK(j["dissipation_histogram"][1]["theta_hi_deg"].get<double>() == Approx(0.1 / deg));
    CHECK(j["dissipation_histogram"][1]["power_W"] == 3.0);
    CHECK(j["depth_out"] == 0.04);
    CHECK(j["mean_velocity_out"] == 1.5);
    CHECK(j["basal_shear_stress_out"] == 3.5);
    REQUIRE(j["stations"].size() == 2);
    CHECK(j["stations"][1]["lode_max_deg"].get<double>() == Approx(0.1 / deg));
    CHECK(j["shallow"] == true);
    for (const char* k : {"froude_inlet", "froude_outlet", "t_steady", "steady_rate", "wall_s"})
        CHECK(j.at(k).is_number());
    CHECK(j["warnings"].size() == 3);
    r.eps = 0.3;  // above shallow_eps_max 0.2
    r.flux_rel_diff_vs_dp = NAN;
    j = sweep_run_json(r, layer, spread);
    CHECK(j["shallow"] == false);
    CHECK(j["flux_rel_diff_vs_dp"].is_null());
}

TEST_CASE("report: the quasi-2D document, auto's choices in degrees, null for a missing fit", "[solver1d][report]") {
    const LayerParams layer;
    const SpreadingParams spread;
    MarchOptions march;
    march.formulation = Formulation::march;
    const SweepParams sweep;
    AutoSweep s;
    s.result.runs = {hand_run(0.01, rh::Surface::drucker_prager)};
    s.result.lode_exponent = NAN;
    s.result.lode_exponent_all = 1.0;
    s.result.eps_threshold = NAN;
    rheology::SurfaceChoice ch;
    ch.surface = rh::Surface::matsuoka_nakai;
    ch.theta_max = 0.2;
    ch.reason = "why";
    s.choices = {{0.01, ch}};
    const json doc = sweep_json(s, layer, spread, march, sweep, {"dp", "auto"});
    CHECK(doc["mode"] == "quasi2d");
    CHECK(doc["runs"].size() == 1);
    CHECK(doc["lode_exponent"].is_null());
    CHECK(doc["lode_exponent_all_eps"] == 1.0);
    CHECK(doc["eps_threshold"].is_null());
    CHECK(doc["options"]["formulation"] == "march");
    CHECK(doc["options"]["linear_solver"] == "spgmr");
    CHECK(doc["effects"]["yield_surfaces"] == json({"dp", "auto"}));
    CHECK(doc["effects"]["viscosity_cap"] == json({layer.viscosity.nu_min, layer.viscosity.nu_max}));
    REQUIRE(doc["auto"].size() == 1);
    CHECK(doc["auto"][0]["chosen"] == "mn");
    CHECK(doc["auto"][0]["lode_bound_deg"].get<double>() == Approx(0.2 / deg));
    CHECK(doc["auto"][0]["eps"] == 0.01);
    CHECK(doc["params"]["depth"] == layer.depth);
}

TEST_CASE("report: the quasi-2D text, a row per run, the threshold either way, auto's lines", "[solver1d][report]") {
    const LayerParams layer;
    const SpreadingParams spread;
    MarchOptions march;
    SweepParams sweep;
    sweep.threads = 3;
    AutoSweep s;
    s.result.runs = {hand_run(0.01, rh::Surface::drucker_prager), hand_run(0.01, rh::Surface::mohr_coulomb)};
    s.result.lode_exponent = 0.98;
    s.result.lode_exponent_all = 0.9;
    s.result.eps_threshold = 0.38;
    s.result.wall_s = 1.5;
    auto t = lines(sweep_text(s, layer, spread, march, sweep));
    REQUIRE(t.size() == 8);
    CHECK(t[0].find("time-dependent on N_x stations") != std::string::npos);
    CHECK(t[1].find("N_x 16 (x-stretch 10), steady tol 1e-06, spgmr") != std::string::npos);
    // x/L = 0.5 m 0.01 / 0.05 m; eq. 45 0.12 rad = 6.875 deg
    CHECK(t[3] == "  0.01     dp     5.73 deg  (0.9, 0.1)   6.875   0.75            0.002       -0.001     42  0.25");
    CHECK(t[4].find("  0.01     mc     5.73 deg") == 0);
    CHECK(t[5] == "  max|theta| ~ eps^s: s = 0.98 (DP, eps <= 0.02), 0.9 over all eps");
    CHECK(t[6].find("  MC or MN differ from DP by more than 1% above eps = 0.38") == 0);
    CHECK(t[7] == "  total 1.5 s on 3 threads");

    march.formulation = Formulation::march;
    s.result.eps_threshold = NAN;
    rheology::SurfaceChoice ch;
    ch.reason = "why";
    s.choices = {{0.01, ch}};
    t = lines(sweep_text(s, layer, spread, march, sweep));
    REQUIRE(t.size() == 9);
    CHECK(t[0].find("marched downslope") != std::string::npos);
    CHECK(t[1].find(", 100 stations") != std::string::npos);
    CHECK(t[6].find("  MC and MN stay within 1% of DP over the sweep") == 0);
    CHECK(t[7] == "  auto, eps = 0.01: dp: why");
}
