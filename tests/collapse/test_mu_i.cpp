// granvisc collapse: the low cylinder with mu(I) on a coarse grid (lib/axisym/README.md, "With mu(I)").
//   - Jop et al.'s mu(I) with the paper's friction as mu_s (sin 36.5 deg, Jop et al.'s mu_2 - mu_s
//     and I_0, rho_s 2650 kg/m^3, d = 0.5 mm) at 10 mm: MC's and MN's body (the 5, 10, 20 mm
//     contours) against DP's within the band measured by examples/collapse_mu_i.py;
//   - the well-posedness diagnostic of those runs: that law is ill-posed at every I, so every
//     flowing sand cell counts as ill-posed;
//   - `auto` under mu(I) chooses by the same rule (the DP pilot's 95% Lode-angle bound, the
//     surfaces' stress error at the law's mu_s) and says so in its reason.
#include <catch2/catch.hpp>

#include <cmath>

#include "granvisc/axisym/threads.hpp"
#include "granvisc/collapse/pilot.hpp"
#include "granvisc/collapse/run.hpp"

using namespace granvisc::axisym;
using namespace granvisc::collapse;
namespace co = granvisc::collapse;
namespace rh = granvisc::rheology;

namespace {
/// The low cylinder at `cell` with lib/axisym/README.md's mu(I) for the paper's sand.
co::CollapseCase low_mu_i(double cell) {
    co::CollapseCase c = co::preset("cylinder-low");
    c.numerics.cell = cell;
    rh::FrictionParams& f = c.sand.friction;
    f.law = rh::FrictionLaw::mu_i;
    f.mu_s = std::sin(f.phi);           // 36.5 deg: the paper's friction, quasi-static
    f.mu_2 = f.mu_s + (0.643 - 0.382);  // Jop et al.'s mu_2 - mu_s
    f.i_0 = 0.279;                      // Jop et al.
    f.rho_s = 2650.0;                   // quartz
    f.grain_diameter = 0.5e-3;
    return c;
}
}  // namespace

TEST_CASE("low cylinder with mu(I) at 10 mm: MC and MN change the body within the measured band", "[collapse][mu_i]") {
    set_threads(1);
    const co::CollapseCase c = low_mu_i(0.01);
    RunSettings s;
    s.diagnostics = DiagnosticSet::from_names({"profiles", "well_posedness"});
    const std::vector<double> levels = {0.005, 0.01, 0.02};
    const RunResult dp = run_collapse(c, rh::Surface::drucker_prager, s);
    REQUIRE(dp.completed());
    // the diagnostic: no well-posed range, so the flowing cells are all ill-posed
    REQUIRE(dp.snapshots.front().well_posed);
    const WellPosedShares& w = *dp.snapshots.front().well_posed;
    CHECK(std::isnan(w.i_1n));
    CHECK(w.well_posed == Approx(0.0).margin(1e-15));
    CHECK(w.ill_posed + w.at_rest == Approx(1.0));
    CHECK(w.ill_posed > 0);
    const Grid g = case_grid(c);
    for (rh::Surface surface : {rh::Surface::mohr_coulomb, rh::Surface::matsuoka_nakai}) {
        const RunResult r = run_collapse(c, surface, s);
        REQUIRE(r.completed());
        const DepositDifference d =
            deposit_difference(g, dp.h_final, r.h_final, c.runout_threshold, dp.r_start, levels);
        double largest = 0;
        for (std::size_t l = 0; l < levels.size(); ++l) {
            INFO(r.model << ": " << 1e3 * levels[l] << " mm contour " << 100 * d.contours[l] << "% against DP");
            // examples/collapse_mu_i.py (lib/axisym/README.md, "With mu(I)"): the low cylinder's
            // body under this law moves by at most 0.81% (MC 0.66%) for d = 0.1-2 mm at 10 and
            // 5 mm; here (d = 0.5 mm, 10 mm) MC -0.58, -0.54, -0.27% and MN -0.66, -0.61, -0.30%.
            // The band, 1.5%, is about twice the largest; the paper's "< 1%" question is asked of
            // the finer meshes in the README.
            CHECK(std::fabs(d.contours[l]) < 0.015);
            largest = std::fmax(largest, std::fabs(d.contours[l]));
        }
        CHECK(largest > 1e-3);  // the surfaces differ (measured: 0.58% MC, 0.66% MN)
    }
}

TEST_CASE("auto under mu(I) chooses by the constant-friction rule at the law's mu_s and says so",
          "[collapse][mu_i][auto]") {
    set_threads(1);
    co::CollapseCase c = low_mu_i(5e-3);
    c.numerics.t_end = 0.1;
    c.numerics.write_times = {0.1};
    const double tol = 0.01;
    const auto p = choose_by_pilot(c, RunSettings{}, tol);
    REQUIRE(p);
    INFO(p->choice.reason);
    CHECK(rule_friction(c.sand.friction) == c.sand.friction.mu_s);
    // the same rule: the surfaces' stress error at the pilot's Lode-angle bound, at mu_s
    const rh::SurfaceChoice same = rh::choose_surface(p->choice.theta_max, c.sand.friction.mu_s, tol, "");
    CHECK(p->choice.surface == same.surface);
    CHECK(p->choice.stress_error_mn == Approx(same.stress_error_mn));
    CHECK(p->choice.reason.find("friction mu_i: the same rule") != std::string::npos);
    CHECK(p->choice.reason.find("mu_s = 0.5948") != std::string::npos);
    // constant friction: the rule at sin(phi), no such note
    co::CollapseCase k = c;
    k.sand.friction.law = rh::FrictionLaw::constant;
    CHECK(rule_friction(k.sand.friction) == std::sin(k.sand.friction.phi));
}
