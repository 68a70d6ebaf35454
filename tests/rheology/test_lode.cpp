// The Lode angle (eq. 12): convention, accuracy near +-30 deg, at rest, scale, rounded input.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "granvisc/rheology/lode.hpp"
#include "granvisc/rheology/principal.hpp"
#include "random_tensors.hpp"

using namespace granvisc::rheology;
using Catch::Matchers::WithinAbs;

namespace {
constexpr double deg = pi / 180.0;

/// An independent reference: theta from Jacobi's sorted eigenvalues d1 >= d2 >= d3 of dev(D),
/// tan(theta) = -sqrt(3) d2 / (d1 - d3), well conditioned everywhere (no arcsin).
double theta_from_eigenvalues(const Sym3& d) {
    const Principal p = principal(deviator(d));
    return std::atan2(-sqrt3 * p.value[1], p.value[0] - p.value[2]);
}

double theta_naive_eq12(const Sym3& d) {  // eq. 12 exactly as printed, on the tensor as given
    const double s = invariant3(d) / 2 * std::pow(3 / -invariant2(d), 1.5);
    return std::asin(std::fmax(-1.0, std::fmin(1.0, s))) / 3;
}
}  // namespace

TEST_CASE("paper's convention: triaxial compression -30 deg, shear 0, extension +30 deg", "[lode]") {
    CHECK_THAT(lode_angle(Sym3::diagonal(-2, 1, 1)), WithinAbs(-30 * deg, 1e-15));
    CHECK_THAT(lode_angle(Sym3::diagonal(-1, 0, 1)), WithinAbs(0, 1e-16));
    CHECK_THAT(lode_angle(Sym3::diagonal(2, -1, -1)), WithinAbs(30 * deg, 1e-15));
    CHECK(deformation_type(deviatoric_invariants(Sym3::diagonal(-2, 1, 1))) == DeformationType::triaxial_compression);
    CHECK(deformation_type(deviatoric_invariants(Sym3::diagonal(-3, 1, 2))) ==
          DeformationType::true_triaxial_compression);
    CHECK(deformation_type(deviatoric_invariants(Sym3::diagonal(-1, 0, 1))) == DeformationType::isochoric_shear);
    CHECK(deformation_type(deviatoric_invariants(Sym3::diagonal(3, -1, -2))) ==
          DeformationType::true_triaxial_extension);
    CHECK(deformation_type(deviatoric_invariants(Sym3::diagonal(2, -1, -1))) == DeformationType::triaxial_extension);
}

TEST_CASE("Lode angle agrees with the eigenvalue formula to 1e-13 rad, also within 1e-6 of +-30 deg", "[lode]") {
    std::mt19937_64 g(3);
    double worst = 0;
    for (int n = 0; n < 100000; ++n) {
        const Sym3 d = granvisc::test::random_deviatoric(g);
        worst = std::fmax(worst, std::fabs(lode_angle(d) - theta_from_eigenvalues(d)));
    }
    CHECK(worst < 1e-13);
}

TEST_CASE("near +-30 deg the accurate angle beats eq. 12's arcsin by orders of magnitude", "[lode]") {
    // diag(-2, 1 + e, 1 - e): theta + 30 deg = O(e); arcsin loses sqrt(eps) ~ 1e-8 rad here.
    for (double e : {1e-9, 1e-11, 1e-13}) {
        const Sym3 d = Sym3::diagonal(-2, 1 + e, 1 - e);
        const double ref = theta_from_eigenvalues(d);
        CHECK_THAT(lode_angle(d), WithinAbs(ref, 1e-14));
    }
    // A rotated exact triaxial compression: naive arcsin error ~1e-8, ours ~1e-15.
    const Sym3 txc = Sym3::diagonal(-2, 1, 1);
    double q[3][3];
    std::mt19937_64 g(4);
    double worst = 0, naive_worst = 0;
    for (int n = 0; n < 1000; ++n) {
        granvisc::test::random_rotation(g, q);
        const Sym3 r = deviator(granvisc::test::rotate(txc, q));
        worst = std::fmax(worst, std::fabs(lode_angle(r) + 30 * deg));
        naive_worst = std::fmax(naive_worst, std::fabs(theta_naive_eq12(r) + 30 * deg));
    }
    INFO("accurate " << worst << " rad, eq. 12's arcsin " << naive_worst << " rad");
    CHECK(naive_worst > 1e-10);  // the pitfall: half the digits lost
    CHECK(worst < 1e-14);
    CHECK(worst < 1e-3 * naive_worst);
}

TEST_CASE("rounded input (-1.155, 0.577, 0.577): the deviator gives -30 deg, eq. 12 naively -29.2 deg", "[lode]") {
    const Sym3 d = Sym3::diagonal(-1.155, 0.577, 0.577);
    CHECK(std::fabs(lode_angle(d) + 30 * deg) < 0.5 * deg);
    CHECK(std::fabs(theta_naive_eq12(d) / deg - (-29.2)) < 0.05);  // the pitfall the projection avoids
}

TEST_CASE("at rest the Lode angle is defined (0) and flagged, and the angle is scale invariant", "[lode]") {
    const DeviatoricInvariants z = deviatoric_invariants(Sym3{});
    CHECK(z.at_rest);
    CHECK(z.theta == 0.0);
    CHECK(z.norm == 0.0);
    const DeviatoricInvariants iso = deviatoric_invariants(Sym3::diagonal(5, 5, 5));  // pure expansion
    CHECK(iso.at_rest);
    const Sym3 d{0.3, -0.7, 0.4, 0.2, -0.1, 0.05};
    const double ref = lode_angle(d);
    for (double s : {1e-300, 1e-200, 1e-100, 1e100, 1e200, 1e300}) {
        CHECK_THAT(lode_angle(s * d), WithinAbs(ref, 1e-15));
        CHECK(std::isfinite(deviatoric_invariants(s * d).norm));
    }
}

TEST_CASE("theta -> 0 with |I3| down to 1e-300 stays finite and tends to 0 continuously", "[lode]") {
    for (double e : {1e-20, 1e-100, 1e-300}) {
        const Sym3 d = Sym3::diagonal(1, -1 - e, e);
        const double t = lode_angle(d);
        CHECK(std::isfinite(t));
        CHECK(std::fabs(t) < 1e-15);
    }
}
