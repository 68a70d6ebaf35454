// tests/element: the geometry of Fig. 3 (deviatoric_plane.hpp): where a stress is drawn, the
// strain rates of the sweep, and the curves of Drucker-Prager (a circle) and Mohr-Coulomb.
#include <catch2/catch.hpp>

#include <cmath>

#include "granvisc/element/deviatoric_plane.hpp"

using namespace granvisc;
using namespace granvisc::element;
namespace rh = granvisc::rheology;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("deviatoric plane: a stress is drawn at distance ||T_dev||/p, sigma_1 (compression) up",
          "[element][figure]") {
    const double p = 100;
    // triaxial compression along x: sigma_1 = -T_xx is the largest, drawn on the vertical axis
    const rh::Sym3 t = rh::Sym3::diagonal(-p - 20, -p + 10, -p + 10);
    const PlanePoint q = plane_point(t, p);
    CHECK_THAT(q.x, WithinAbs(0, 1e-15));
    CHECK(q.y > 0);
    CHECK_THAT(std::hypot(q.x, q.y), WithinRel(rh::scaled_norm(rh::deviator(t)) / p, 1e-14));
    // the same principal stresses with rotated axes: at the same distance
    const rh::Sym3 r{-p + 10, -p - 5, -p - 5, 0, 0, 15};
    const PlanePoint qr = plane_point(r, p);
    CHECK_THAT(std::hypot(qr.x, qr.y), WithinRel(rh::scaled_norm(rh::deviator(r)) / p, 1e-14));
}

TEST_CASE("deviatoric plane: the sweep's strain rates have unit norm, no trace, and D = -sigma_dev",
          "[element][figure]") {
    for (int k = 0; k < 24; ++k) {
        const double w = 2 * rh::pi * k / 24;
        const rh::Sym3 d = plane_strain_rate(w);
        CHECK_THAT(rh::scaled_norm(d), WithinRel(1.0, 1e-14));
        CHECK_THAT(rh::trace(d), WithinAbs(0, 1e-15));
        // an aligned deviatoric stress T_dev = D (sigma_dev = -D) is drawn at polar angle w, radius 1
        const PlanePoint q = plane_point(d, 1.0);
        CHECK_THAT(std::remainder(std::atan2(q.y, q.x) - w, 2 * rh::pi), WithinAbs(0, 1e-12));
        CHECK_THAT(std::hypot(q.x, q.y), WithinRel(1.0, 1e-14));
    }
}

TEST_CASE("deviatoric plane: Drucker-Prager is a circle of radius sin(phi), Mohr-Coulomb touches it in shear",
          "[element][figure]") {
    Setup s;
    s.p = 0;  // drawn at p = 1 Pa
    const double mu = std::sin(s.viscosity.friction.phi);
    const auto dp = plane_curve(rh::Surface::drucker_prager, s, 72);
    REQUIRE(dp.size() == 73);
    for (const auto& q : dp) CHECK_THAT(std::hypot(q.x, q.y), WithinRel(mu, 1e-13));
    const auto mc = plane_curve(rh::Surface::mohr_coulomb, s, 12);
    // w = 90 deg (k = 3): triaxial compression, theta = -30 deg; the radius element::evaluate reports
    Setup one = s;
    one.p = 1;
    one.models = {rh::Surface::mohr_coulomb};
    const Report txc = evaluate(plane_strain_rate(rh::pi / 2), one);
    CHECK_THAT(std::hypot(mc[3].x, mc[3].y), WithinRel(txc.results[0].tdev_norm_over_p, 1e-13));
    CHECK(std::hypot(mc[3].x, mc[3].y) > mu);                        // above DP in compression
    CHECK_THAT(std::hypot(mc[0].x, mc[0].y), WithinRel(mu, 1e-12));  // w = 0: shear, theta = 0
}
