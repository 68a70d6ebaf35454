// tests/solver1d: checks both quasi-2D formulations' results share (march and transient).
#pragma once

#include <catch2/catch.hpp>

#include <algorithm>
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

/// Bagnold's steady uniform layer (Jop et al. 2006, ../shared/REFERENCES.md), written out from
/// its definition: the surface velocity and the depth-averaged velocity (3/5 of it) of depth h.
struct Bagnold {
    double surface_velocity, mean_velocity, basal_shear_stress;
};
inline Bagnold bagnold_exact(const solver1d::LayerParams& prm, double h) {
    const auto& f = prm.viscosity.friction;
    const double tz = std::tan(prm.slope);
    const double i = f.i_0 * (tz - f.mu_s) / (f.mu_2 - tz);
    const double phi_s = prm.viscosity.rho / f.rho_s;
    const double us =
        2.0 / 3.0 * (i / f.grain_diameter) * std::sqrt(phi_s * prm.gravity * std::cos(prm.slope)) * std::pow(h, 1.5);
    return {us, 0.6 * us, prm.viscosity.rho * prm.gravity * std::sin(prm.slope) * h};
}

/// A plane layer (no spreading) at N_z = 1024 is Bagnold's layer at every station: depth H and
/// basal shear stress rho g sin(zeta) H to 1e-12 (the flux row and the force balance hold
/// exactly), the surface velocity to 2e-5 and the mean velocity to 1e-6 (a few times the error
/// of order N_z^-3/2 of the profile, du/dz ~ (H - z)^(1/2), at N_z = 1024).
inline void check_plane_layer_is_bagnold(const solver1d::LayerParams& prm, const solver1d::MarchResult& r) {
    require_finite(r);
    CHECK(r.lode_max == 0.0);
    const Bagnold b = bagnold_exact(prm, prm.depth);
    double worst_h = 0, worst_us = 0, worst_um = 0, worst_tau = 0;
    for (const auto& s : r.stations) {
        worst_h = std::max(worst_h, std::fabs(s.depth / prm.depth - 1));
        worst_us = std::max(worst_us, std::fabs(s.surface_velocity / b.surface_velocity - 1));
        worst_um = std::max(worst_um, std::fabs(s.mean_velocity / b.mean_velocity - 1));
        worst_tau = std::max(worst_tau, std::fabs(s.basal_shear_stress / b.basal_shear_stress - 1));
    }
    INFO("relative errors: depth " << worst_h << ", u_s " << worst_us << ", mean u " << worst_um << ", tau_b "
                                   << worst_tau);
    CHECK(worst_h < 1e-12);
    CHECK(worst_tau < 1e-12);
    CHECK(worst_us < 2e-5);
    CHECK(worst_um < 1e-6);
}

}  // namespace granvisc::test
