// tests/shallow: `auto` for the inclined layer (auto_choice.hpp):
//   - 1D runs DP for auto (plane shear: every surface coincides), once; a sweep always has DP;
//   - per epsilon, the choice is choose_surface at the DP run's 95% dissipation quantile with
//     mu = tan(zeta): DP just above the largest stress error there, MN just below it; failed
//     and non-DP runs give no choice;
//   - the sweep runs again with MN only when an epsilon needs it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "granvisc/shallow/auto_choice.hpp"

using namespace granvisc;
using namespace granvisc::solver1d;
using namespace granvisc::shallow;
namespace rh = granvisc::rheology;

namespace {
constexpr double deg = rh::pi / 180.0;
const rh::Surface dp = rh::Surface::drucker_prager, mc = rh::Surface::mohr_coulomb, mn = rh::Surface::matsuoka_nakai;

/// A completed run whose power is dissipated uniformly at |theta| in [lo, hi] [deg] (two bins, +-).
SweepRun dissipating(double eps, rh::Surface model, double lo, double hi) {
    SweepRun r;
    r.eps = eps;
    r.model = model;
    r.result.lode_bin_edges = {-hi * deg, -lo * deg, lo * deg, hi * deg};
    r.result.power = {1.0, 0.0, 1.0};
    return r;
}
}  // namespace

TEST_CASE("auto: a 1D run adds DP once, a sweep always has DP first or where named", "[solver1d][auto]") {
    CHECK(layer1d_models({}, true) == std::vector<rh::Surface>{dp});
    CHECK(layer1d_models({mc}, true) == std::vector<rh::Surface>{mc, dp});
    CHECK(layer1d_models({mn, dp}, true) == std::vector<rh::Surface>{mn, dp});
    CHECK(layer1d_models({mc}, false) == std::vector<rh::Surface>{mc});
    CHECK(layer1d_models({}, false).empty());
    CHECK(sweep_models({mc, mn}) == std::vector<rh::Surface>{dp, mc, mn});
    CHECK(sweep_models({mc, dp}) == std::vector<rh::Surface>{mc, dp});
    CHECK(sweep_models({}) == std::vector<rh::Surface>{dp});
}

TEST_CASE("auto: per eps, DP just above the stress error at the 95% quantile, MN just below it", "[solver1d][auto]") {
    LayerParams layer;
    layer.slope = 30 * deg;
    SweepResult res;
    res.runs = {dissipating(0.01, dp, 4, 6), dissipating(0.01, mc, 20, 30)};
    const double q95 =
        rheology::dissipation_quantile(res.runs[0].result.lode_bin_edges, res.runs[0].result.power, 0.95);
    CHECK(q95 == Approx(5.9 * deg).epsilon(1e-9));  // 4 + 0.95 (6 - 4) deg
    const double mu = std::tan(layer.slope);        // not sin(phi): the Bagnold layer's mu
    const double e =
        std::fmax(rheology::stress_difference_vs_dp(mc, mu, q95), rheology::stress_difference_vs_dp(mn, mu, q95));
    REQUIRE(e > 0.01);

    auto above = choose_per_eps(res, layer, 1.001 * e);
    REQUIRE(above.size() == 1);  // the MC run gives no choice
    CHECK(above[0].eps == 0.01);
    CHECK(above[0].choice.surface == dp);
    CHECK(above[0].choice.theta_max == Approx(q95));
    CHECK(above[0].choice.reason.find("eps = 0.01") != std::string::npos);
    auto below = choose_per_eps(res, layer, 0.999 * e);
    REQUIRE(below.size() == 1);
    CHECK(below[0].choice.surface == mn);
    CHECK(below[0].choice.tolerance == 0.999 * e);

    layer.viscosity.mn_calibration = rh::MnCalibration::meridian;  // passed on: MN's error changes
    CHECK(choose_per_eps(res, layer, 0.01)[0].choice.stress_error_mn !=
          Approx(below[0].choice.stress_error_mn).epsilon(1e-6));

    res.runs[0].error = "IDASolve failed";
    CHECK(choose_per_eps(res, layer, 0.01).empty());
}

TEST_CASE("auto: the sweep runs again with MN only where an eps needs it", "[solver1d][auto]") {
    LayerParams layer;
    SpreadingParams spread;
    MarchOptions march;
    march.formulation = Formulation::march;
    march.nz = 16;
    march.stations = 10;
    SweepParams sweep;
    sweep.models = {dp};
    sweep.threads = 1;

    sweep.eps = {0.01};  // |theta| ~ 1 deg where the power goes: DP
    AutoSweep s = run_sweep_with_auto(layer, spread, march, sweep, true);
    REQUIRE(s.choices.size() == 1);
    CHECK(s.choices[0].choice.surface == dp);
    CHECK(s.models == std::vector<rh::Surface>{dp});
    CHECK(s.result.runs.size() == 1);

    sweep.eps = {0.01, 0.5};  // |theta| ~ 20 deg at eps = 0.5: MN, run at every eps
    s = run_sweep_with_auto(layer, spread, march, sweep, true);
    REQUIRE(s.choices.size() == 2);
    CHECK(s.choices[1].choice.surface == mn);
    CHECK(s.models == std::vector<rh::Surface>{dp, mn});
    REQUIRE(s.result.runs.size() == 4);
    CHECK(s.result.runs[1].model == mn);
    CHECK(s.result.runs[3].model == mn);

    s = run_sweep_with_auto(layer, spread, march, sweep, false);  // without auto: as asked
    CHECK(s.choices.empty());
    CHECK(s.result.runs.size() == 2);
}
