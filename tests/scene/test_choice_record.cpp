// scene/choice_record.hpp: the one JSON record of an `auto` choice (rheology/surface_choice.hpp),
// which the element, shallow and collapse reports all write.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>
#include <string>

#include "granvisc/scene/choice_record.hpp"

namespace rh = granvisc::rheology;
namespace sc = granvisc::scene;
using nlohmann::json;

TEST_CASE("auto's record: its six keys, the short name, the bound in degrees, the values as chosen", "[scene][auto]") {
    rh::SurfaceChoice ch;
    ch.surface = rh::Surface::matsuoka_nakai;
    ch.theta_max = rh::pi / 6;
    ch.stress_error_mc = 0.25;
    ch.stress_error_mn = 0.125;
    ch.tolerance = 0.02;
    ch.reason = "a reason";
    const json j = sc::choice_record(ch);
    REQUIRE(j.is_object());
    std::set<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.insert(k);
    CHECK(keys == std::set<std::string>{"chosen", "reason", "lode_bound_deg", "stress_error_mc_vs_dp",
                                        "stress_error_mn_vs_dp", "tolerance"});
    CHECK(j["chosen"] == "mn");
    CHECK(j["reason"] == "a reason");
    CHECK_THAT(j["lode_bound_deg"].get<double>(), Catch::Matchers::WithinRel(30.0, 1e-15));
    CHECK(j["stress_error_mc_vs_dp"] == 0.25);
    CHECK(j["stress_error_mn_vs_dp"] == 0.125);
    CHECK(j["tolerance"] == 0.02);
    ch.surface = rh::Surface::drucker_prager;
    CHECK(sc::choice_record(ch)["chosen"] == "dp");
}

TEST_CASE("auto's record of choose_surface: DP in shear, MN in triaxial compression, with their errors",
          "[scene][auto]") {
    const double mu = std::sin(36.5 * rh::pi / 180);
    const json shear = sc::choice_record(rh::choose_surface(0.0, mu, 0.01, "shear"));
    CHECK(shear["chosen"] == "dp");
    CHECK(shear["lode_bound_deg"] == 0.0);
    CHECK(shear["stress_error_mc_vs_dp"].get<double>() < 1e-12);
    const json compression = sc::choice_record(rh::choose_surface(-rh::pi / 6, mu, 0.01, "triaxial compression"));
    CHECK(compression["chosen"] == "mn");
    CHECK_THAT(compression["lode_bound_deg"].get<double>(), Catch::Matchers::WithinRel(30.0, 1e-15));
    CHECK(compression["stress_error_mc_vs_dp"].get<double>() ==
          rh::stress_difference_vs_dp(rh::Surface::mohr_coulomb, mu, rh::pi / 6));
    CHECK(compression["reason"].get<std::string>().find("triaxial compression") != std::string::npos);
}
