// granvisc collapse: `yield_surface auto` for a collapse (pilot.hpp):
//   - the pilot's cell is 10 mm where that divides the domain, else the case's own;
//   - the choice follows the tolerance: DP when any DP error is accepted, MN when none is
//     (the pilot's flow has Lode angles away from 0); its record names the chosen surface;
//   - a stop request ends the pilot without a choice.
#include <catch2/catch.hpp>

#include <cmath>

#include "granvisc/collapse/pilot.hpp"
#include "granvisc/axisym/threads.hpp"

using namespace granvisc::axisym;
using namespace granvisc::collapse;
namespace co = granvisc::collapse;
namespace rh = granvisc::rheology;

namespace {
/// The low cylinder, its first 0.1 s only.
co::CollapseCase short_low(double cell) {
    co::CollapseCase c = co::preset("cylinder-low");
    c.numerics.cell = cell;
    c.numerics.t_end = 0.1;
    c.numerics.write_times = {0.1};
    return c;
}
}  // namespace

TEST_CASE("the pilot's cell is 10 mm where it divides the domain, else the case's own", "[collapse][auto]") {
    CHECK(pilot_cell(short_low(5e-3)) == 0.01);
    CHECK(pilot_cell(short_low(0.02)) == 0.02);
    co::CollapseCase c = short_low(5e-3);
    c.geometry.domain_r = 0.505;  // 101 cells of 5 mm, 50.5 of 10 mm
    CHECK(pilot_cell(c) == 5e-3);
}

TEST_CASE("auto picks DP when its error is accepted and MN when it is not", "[collapse][auto]") {
    set_threads(1);
    const co::CollapseCase c = short_low(5e-3);
    const auto lax = choose_by_pilot(c, RunSettings{}, 0.99);
    REQUIRE(lax);
    CHECK(lax->choice.surface == rh::Surface::drucker_prager);
    CHECK(lax->record["chosen"] == "dp");
    CHECK(lax->record["pilot"]["cell"].get<double>() == 0.01);
    CHECK(lax->choice.reason.find("at 10 mm cells") != std::string::npos);
    CHECK(lax->choice.theta_max > 0);
    const auto strict = choose_by_pilot(c, RunSettings{}, 1e-9);
    REQUIRE(strict);
    CHECK(strict->choice.surface == rh::Surface::matsuoka_nakai);
    CHECK(strict->record["chosen"] == "mn");
    CHECK(strict->record["lode_bound_deg"].get<double>() == Approx(lax->record["lode_bound_deg"].get<double>()));
}

TEST_CASE("a stop request ends the pilot without a choice", "[collapse][auto]") {
    CHECK(!choose_by_pilot(short_low(0.02), RunSettings{}, 0.01, [] { return true; }));
}
