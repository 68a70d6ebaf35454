// Barodesy's critical-state stress (eqs. 17-19) and the associated flow rule (eq. 20), Fig. 2.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "granvisc/rheology/rheology.hpp"
#include "random_tensors.hpp"

using namespace granvisc::rheology;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double deg = pi / 180.0;
const double mu = std::sin(36.5 * deg);
const double k = matsuoka_nakai_k(mu, MnCalibration::isochoric);
}  // namespace

TEST_CASE("Barodesy: pressure p, coaxial with D, on the MN surface in triaxial compression and extension",
          "[barodesy]") {
    std::mt19937_64 g(7);
    for (int n = 0; n < 500; ++n) {
        const Sym3 d = granvisc::test::random_deviatoric(g);
        const Sym3 t = barodesy_stress(d, 200.0, k);
        CHECK_THAT(-trace(t) / 3, WithinRel(200.0, 1e-13));
        // coaxial: T D = D T (the commutator vanishes)
        const double c01 = (t.xx * d.xy + t.xy * d.yy + t.xz * d.yz) - (d.xx * t.xy + d.xy * t.yy + d.xz * t.yz);
        CHECK(std::fabs(c01) < 1e-10 * 200);
    }
    for (const Sym3& d : {Sym3::diagonal(-2, 1, 1), Sym3::diagonal(2, -1, -1)}) {
        const Sym3 t = barodesy_stress(d, 1.0, k);
        CHECK(std::fabs(yield_residual(Surface::matsuoka_nakai, t, mu, 0.0)) < 1e-12);
        CHECK_THAT(deviatoric_angle(t, d), WithinAbs(0.0, 1e-7));  // aligned at the meridians
    }
    // compression: the compressed direction carries the largest compressive stress
    const Sym3 t = barodesy_stress(Sym3::diagonal(-2, 1, 1), 1.0, k);
    CHECK(t.xx < t.yy);
}

TEST_CASE("Barodesy is not aligned in shear (Fig. 2): a few degrees between T_dev and D", "[barodesy]") {
    const Sym3 d = Sym3::diagonal(-1, 0, 1);
    const double a = deviatoric_angle(barodesy_stress(d, 1.0, k), d) / deg;
    CHECK(a > 1.0);
    CHECK(a < 30.0);
}

TEST_CASE("associated flow rule: DP normal aligned, MN normal aligned only at the meridians", "[flow_rule]") {
    ViscosityParams p;
    p.surface = Surface::matsuoka_nakai;
    const Sym3 shear = Sym3::diagonal(-1, 0.3, 0.7);
    const YieldViscosity yv = yield_viscosity(p, shear, 1.0);
    const Sym3 t = aligned_stress(yv.eta, shear, 1.0);
    const double a_mn = deviatoric_angle(matsuoka_nakai_normal(t), shear);
    const double ang = std::fmin(a_mn, pi - a_mn);
    CHECK(ang > 0.5 * deg);
    const double a_dp = deviatoric_angle(drucker_prager_normal(t, mu), shear);
    CHECK(std::fmin(a_dp, pi - a_dp) < 1e-7);
    const Sym3 txc = Sym3::diagonal(-2, 1, 1);
    const YieldViscosity y2 = yield_viscosity(p, txc, 1.0);
    const double a2 = deviatoric_angle(matsuoka_nakai_normal(aligned_stress(y2.eta, txc, 1.0)), txc);
    CHECK(std::fmin(a2, pi - a2) < 1e-7);
}
