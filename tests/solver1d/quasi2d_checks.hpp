// tests/solver1d: checks both quasi-2D formulations' results share (march and transient).
#pragma once

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <granvisc/rheology/lode.hpp>
#include <granvisc/solver1d/ida.hpp>
#include <granvisc/solver1d/march.hpp>

namespace granvisc::test {

/// Every station's depth, velocity and basal stress finite (depth > 0), and the statistics too.
inline void require_finite(const solver1d::MarchResult& r) {
    REQUIRE(!r.stations.empty());
    for (const auto& s : r.stations) {
        REQUIRE(std::isfinite(s.depth));
        REQUIRE(std::isfinite(s.mean_velocity));
        REQUIRE(std::isfinite(s.basal_shear_stress));
        REQUIRE(s.depth > 0);
    }
    REQUIRE(std::isfinite(r.lode_max));
    REQUIRE(std::isfinite(r.lode_eq45_at_max));
    REQUIRE(std::isfinite(r.power_fraction_5deg));
}

/// An extreme eps (1e-4 or 1): finite, |theta| <= 30 deg, and the shallowness warning exactly
/// when eps is above the limit (otherwise no warning and a tiny Lode angle).
inline void check_extreme_eps(const solver1d::MarchResult& r, const solver1d::SpreadingParams& sp) {
    require_finite(r);
    CHECK(r.lode_max <= rheology::pi / 6 + 1e-12);
    if (sp.eps > sp.shallow_eps_max) {
        REQUIRE(r.warnings.size() == 1);
        CHECK(r.warnings[0].find("shallowness assumption") != std::string::npos);
    } else {
        CHECK(r.warnings.empty());
        CHECK(r.lode_max < 0.001);
    }
}

/// check_extreme_eps for eps = 1e-4 and 1, DP and MN: `solve(prm, sp)` returns the MarchResult.
template <class Solve>
void check_extreme_eps_cases(Solve&& solve) {
    for (double eps : {1e-4, 1.0}) {
        for (auto s : {rheology::Surface::drucker_prager, rheology::Surface::matsuoka_nakai}) {
            solver1d::LayerParams prm;
            prm.viscosity.surface = s;
            solver1d::SpreadingParams sp;
            sp.eps = eps;
            INFO("eps = " << eps << ", " << rheology::short_name(s));
            check_extreme_eps(solve(prm, sp), sp);
        }
    }
}

/// `solve` (with too few IDA steps allowed) must fail with an IdaError that names the flag,
/// IDA_TOO_MUCH_WORK, and where it got to: `where` ("x [m] = ", "t [s] = ") and reached > 0.
template <class Solve>
void check_ida_failure(Solve&& solve, const std::string& where) {
    try {
        solve();
        FAIL("expected an IdaError");
    } catch (const solver1d::IdaError& e) {
        const std::string m = e.what();
        CHECK(m.find("IDASolve failed with IDA_TOO_MUCH_WORK") != std::string::npos);
        CHECK(m.find(where) != std::string::npos);
        CHECK(e.reached > 0.0);
    }
}

}  // namespace granvisc::test
