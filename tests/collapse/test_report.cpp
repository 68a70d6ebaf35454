// granvisc collapse: the report of a collapse (report.hpp) on hand-made runs:
//   - the case's derived numbers (aspect ratio, body volume, grid, Lube et al.'s runout, null for
//     a ring) and each friction law's coefficients, no more;
//   - a run's relative runout, iterations per step, contours of its deposit, null dissipation
//     share when none was computed;
//   - deposits compared only between completed runs, zero for equal deposits;
//   - the text table: one row per run, "-" where a ring has no Lube runout, the output folder.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "granvisc/collapse/report.hpp"

using namespace granvisc::axisym;
using namespace granvisc::collapse;
namespace co = granvisc::collapse;
namespace rh = granvisc::rheology;

namespace {
co::CollapseCase low_10mm() {
    co::CollapseCase c = co::preset("cylinder-low");
    c.numerics.cell = 0.01;
    return c;
}

/// A completed run whose deposit is h0/2 out to `front` and nothing beyond.
RunResult flat_run(const std::string& model, const Grid& g, double front) {
    RunResult r;
    r.model = model;
    r.runout = front;
    r.final_height = 0.05;
    r.steps = 4;
    r.momentum_iterations = 10;
    r.pressure_iterations = 6;
    for (int i = 0; i < g.nr; ++i) r.h_final.push_back(g.r_centre(i) < front ? 0.05 : 0.0);
    return r;
}
}  // namespace

TEST_CASE("the case report derives aspect ratio, volume, grid and Lube's runout (null for a ring)",
          "[collapse][report]") {
    const co::CollapseCase c = low_10mm();
    const auto j = case_json(c);
    CHECK(j["aspect_ratio"].get<double>() == Approx(0.5));
    CHECK(j["sand_volume"].get<double>() == Approx(M_PI * 0.2 * 0.2 * 0.1));
    CHECK(j["cells_r"] == 50);
    CHECK(j["cells_z"] == 20);
    CHECK(j["phi_deg"].get<double>() == Approx(36.5));
    CHECK(j["lube_runout"].get<double>() == Approx(0.2 * (1 + 1.24 * 0.5)));  // a < 1.7
    CHECK(case_json(co::preset("ring"))["lube_runout"].is_null());
    CHECK(std::isnan(lube_runout_or_nan(co::preset("ring"))));
}

TEST_CASE("the friction report names each law's own coefficients only", "[collapse][report]") {
    rh::FrictionParams f;
    f.phi = 30 * M_PI / 180;
    auto j = friction_json(f);
    CHECK(j["law"] == "constant");
    CHECK(j["mu"].get<double>() == Approx(0.5));
    CHECK(!j.contains("mu_s"));
    f.law = rh::FrictionLaw::mu_i;
    j = friction_json(f);
    CHECK(j["mu_2"].get<double>() == f.mu_2);
    CHECK(!j.contains("mu_d"));
    CHECK(!j.contains("mu"));
    f.law = rh::FrictionLaw::mu_i_regularised;
    j = friction_json(f);
    CHECK(j.contains("i_1n"));
    CHECK(j["alpha_reg"].get<double>() == f.alpha_reg);
    CHECK(!j.contains("mu_2"));
}

TEST_CASE("a run's report: relative runout, iterations per step, deposit contours", "[collapse][report]") {
    const co::CollapseCase c = low_10mm();
    const Grid g = case_grid(c);
    const RunResult r = flat_run("dp", g, 0.3);
    const auto levels = deposit_levels(c, {0.1, 0.3});
    REQUIRE(levels.size() == 2);
    CHECK(levels[0] == Approx(0.01));
    const auto j = run_json(r, c, g, levels);
    CHECK(j["relative_runout"].get<double>() == Approx((0.3 - 0.2) / 0.2));
    CHECK(j["momentum_iterations_per_step"].get<double>() == Approx(2.5));
    CHECK(j["pressure_iterations_per_step"].get<double>() == Approx(1.5));
    CHECK(j["dissipation_fraction_lode_5deg"].is_null());  // no histogram computed
    CHECK(!j.contains("dissipation"));
    REQUIRE(j["contours"].size() == 2);
    CHECK(j["contours"][0]["r"].get<double>() == Approx(0.3).margin(g.h));  // h falls from h0/2 to 0 there
    CHECK(j["contours"][1]["r"].get<double>() == Approx(0.3).margin(g.h));
}

TEST_CASE("deposits are compared only between completed runs, equal deposits by zero", "[collapse][report]") {
    const co::CollapseCase c = low_10mm();
    const Grid g = case_grid(c);
    std::vector<RunResult> runs = {flat_run("dp", g, 0.3), flat_run("mn", g, 0.3), flat_run("mc", g, 0.32)};
    const auto levels = deposit_levels(c, {0.1});
    auto d = deposit_differences(runs, g, c, levels);
    REQUIRE(d.size() == 3);
    CHECK(!d[0]);
    REQUIRE(d[1]);
    CHECK(d[1]->runout == 0);
    CHECK(d[1]->volume == 0);
    REQUIRE(d[2]);
    CHECK(d[2]->runout > 0);
    const auto s = summary_json(c, runs, RunSettings{}, g, levels, d);
    CHECK(s["runs"][1]["deposit_difference"]["reference"] == "dp");
    CHECK(s["runs"][2]["deposit_difference"]["runout"].get<double>() == Approx(d[2]->runout));
    CHECK(!s["runs"][0].contains("deposit_difference"));
    runs[2].status = RunStatus::blow_up;
    runs[2].status_message = "blow-up: non-finite velocity";
    d = deposit_differences(runs, g, c, levels);
    CHECK(!d[2]);
    CHECK(!deposit_json(d[2], "dp"));
}

TEST_CASE("the text report: one row per run, no Lube comparison for a ring, the output folder", "[collapse][report]") {
    co::CollapseCase c = co::preset("ring");
    c.numerics.cell = 0.01;
    const Grid g = case_grid(c);
    std::vector<RunResult> runs = {flat_run("dp", g, 0.4), flat_run("mn", g, 0.4)};
    const auto levels = deposit_levels(c, {0.1});
    const auto d = deposit_differences(runs, g, c, levels);
    const std::string t = summary_text(c, runs, RunSettings{}, "ring-out", d);
    CHECK(t.find("collapse ring: h0 = 0.1 m, r0 = 0.1 m, a = 1, cell 10 mm (60 x 20)") == 0);
    CHECK(t.find("not compared for a ring") != std::string::npos);
    CHECK(t.find("\ndp    0.4000     -          ") != std::string::npos);
    CHECK(t.find("\nmn    0.4000     -          ") != std::string::npos);
    CHECK(t.find("mn against dp: runout +0.00%") != std::string::npos);
    CHECK(t.substr(t.size() - 18) == "\noutput: ring-out\n");
    CHECK(summary_text(c, runs, RunSettings{}, "", d).find("output:") == std::string::npos);
}

TEST_CASE("the summary's record of the outputs: the folder or null, the VTK format, auto's choice when given",
          "[collapse]") {
    granvisc::io::Record s;
    add_outputs_json(s, "", "xml", nullptr, std::nullopt);
    CHECK(s["output"].is_null());
    CHECK(s["vtk"] == nlohmann::json({{"format", "xml"}, {"nonfinite", nlohmann::json::array()}}));
    CHECK(!s.contains("auto"));
    granvisc::io::Record t;
    add_outputs_json(t, "low5mm", "legacy", nullptr, granvisc::io::Record().put("chosen", "dp"));
    CHECK(t["output"] == "low5mm");
    CHECK(t["vtk"]["format"] == "legacy");
    CHECK(!t["vtk"].contains("collections"));
    CHECK(t["auto"] == nlohmann::json({{"chosen", "dp"}}));
}

TEST_CASE("the progress line: this run's ETA, and all runs' with each one to come as long as this one", "[collapse]") {
    Progress p;
    p.step = 12;
    p.t = 0.125;
    p.dt = 2.5e-4;
    p.wall_s = 10;
    p.eta_s = 30;
    // run 1 of 3: itself 30 s more, then two runs of 10 + 30 s each
    CHECK(progress_text("dp", 0, 3, p) ==
          "dp (1/3): step 12  t = 0.1250 s  dt = 2.50e-04 s  wall 10.0 s  ETA 30 s, all models 110 s   ");
    CHECK(progress_text("mn", 2, 3, p) ==
          "mn (3/3): step 12  t = 0.1250 s  dt = 2.50e-04 s  wall 10.0 s  ETA 30 s, all models 30 s   ");
}
