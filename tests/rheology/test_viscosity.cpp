// Viscosities of the yield surfaces (eqs. 24, 28, 30): Table 1, exact values, the yield
// condition for random tensors, continuity, symmetry, scale invariance, at rest, the cap.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>

#include "granvisc/rheology/rheology.hpp"
#include "random_tensors.hpp"

using namespace granvisc::rheology;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double deg = pi / 180.0;

ViscosityParams params(Surface s, double phi_deg = 36.5, MnCalibration c = MnCalibration::isochoric) {
    ViscosityParams p;
    p.surface = s;
    p.friction.phi = phi_deg * deg;
    p.mn_calibration = c;
    return p;
}

/// y = ||T_dev||/p for a unit tensor, from the kernel.
double radius(Surface s, const Sym3& d, double phi_deg = 36.5, MnCalibration c = MnCalibration::isochoric) {
    const YieldViscosity yv = yield_viscosity(params(s, phi_deg, c), d, 1.0);
    return 2 * yv.eta * yv.inv.norm;  // = ||T_dev|| / p
}

/// Independent MN reference: bisection in long double on I1 I2 / I3 = k of T = -I + y * dhat,
/// for principal values dhat (unit eq. 8 norm) - no cubic, no Newton.
double mn_reference(double d1, double d2, double d3, double mu, bool isochoric = true) {
    const long double m2 = static_cast<long double>(mu) * mu;
    const long double k = isochoric ? (9 - 3 * m2) / (1 - m2) : (9 - m2) / (1 - m2);
    auto f = [&](long double y) {
        const long double t1 = -1 + y * d1, t2 = -1 + y * d2, t3 = -1 + y * d3;
        return (t1 + t2 + t3) * (t1 * t2 + t2 * t3 + t3 * t1) / (t1 * t2 * t3) - k;
    };
    // f < 0 inside the surface (y = 0: f = 9 - k < 0); f -> +inf at the tension cut-off where the
    // largest principal stress reaches 0, y = 1 / max(d): bracket [0, 1/max(d)).
    long double lo = 0.0L, hi = (1 - 1e-12L) / std::max({d1, d2, d3});
    for (int i = 0; i < 200; ++i) {
        const long double mid = (lo + hi) / 2;
        (f(mid) < 0 ? lo : hi) = mid;
    }
    return static_cast<double>((lo + hi) / 2);
}
}  // namespace

TEST_CASE("Table 1: published values to the paper's rounding", "[viscosity][table1]") {
    // To one unit of the last printed digit (the paper truncates some: 0.7037 is printed 0.703).
    // Rows: strain D/||D||, then for DP, MC, MN: eta||D||/p, ||T_dev||/p, ||T||/p (Table 1's column,
    // reproduced by ||T_dev - (p/3) I||/p).
    const double s3 = 1 / sqrt3;
    struct Row {
        Sym3 d;
        double eta[3], tdev[3], t[3];
    };
    const Row rows[3] = {
        {Sym3::diagonal(-2 * s3, s3, s3),
         {0.297, 0.428, 0.380},
         {0.595, 0.857, 0.760 /* printed 0.756, see below */},
         {0.721, 0.949, 0.862}},
        {Sym3::diagonal(-1, 0, 1), {0.297, 0.297, 0.297}, {0.595, 0.595, 0.595}, {0.721, 0.721, 0.721}},
        {Sym3::diagonal(2 * s3, -s3, -s3), {0.297, 0.287, 0.264}, {0.595, 0.573, 0.528}, {0.721, 0.703, 0.667}},
    };
    const Surface surf[3] = {Surface::drucker_prager, Surface::mohr_coulomb, Surface::matsuoka_nakai};
    for (const Row& r : rows)
        for (int m = 0; m < 3; ++m) {
            const ViscosityParams p = params(surf[m]);
            const YieldViscosity yv = yield_viscosity(p, r.d, 1.0);
            const Sym3 t = aligned_stress(yv.eta, r.d, 1.0);
            const Sym3 tdev = deviator(t);
            CHECK_THAT(yv.eta * yv.inv.norm, WithinAbs(r.eta[m], 0.001));
            CHECK_THAT(norm(tdev), WithinAbs(r.tdev[m], 0.001));
            CHECK_THAT(norm(tdev - (1.0 / 3.0) * Sym3::identity()), WithinAbs(r.t[m], 0.001));
        }
    // The MN triaxial-compression ||T_dev||/p is printed as 0.756 (ratio 1.27), which contradicts the
    // row's own eta||D||/p = 0.380 (-> 0.760) and ||T||/p = 0.862 (-> sqrt(0.760^2 + 1/6)); the yield
    // condition decides: the value on the MN surface is 0.7596, which is what Table 1's other columns say.
    const double y = radius(Surface::matsuoka_nakai, rows[0].d);
    CHECK(std::fabs(y - 0.756) > 0.003);
    CHECK_THAT(std::sqrt(y * y + 1.0 / 6.0), WithinAbs(0.862, 0.0005));  // the row's ||T||/p, from the kernel
    CHECK_THAT(y / 2, WithinAbs(0.380, 0.0005));                         // the row's eta||D||/p
    // Relative columns (1, 1.44, 1.27->1.28; 1, 0.96, 0.89) and ||T|| ratios (1.32, 1.20; 0.98, 0.925).
    const double dp = std::sin(36.5 * deg);
    CHECK_THAT(radius(Surface::mohr_coulomb, rows[0].d) / dp, WithinAbs(1.44, 0.005));
    CHECK_THAT(radius(Surface::mohr_coulomb, rows[2].d) / dp, WithinAbs(0.96, 0.005));
    CHECK_THAT(radius(Surface::matsuoka_nakai, rows[2].d) / dp, WithinAbs(0.89, 0.005));
    auto tn = [](double yy) { return std::sqrt(yy * yy + 1.0 / 6.0); };
    CHECK_THAT(tn(radius(Surface::mohr_coulomb, rows[0].d)) / tn(dp), WithinAbs(1.32, 0.005));
    CHECK_THAT(tn(radius(Surface::matsuoka_nakai, rows[0].d)) / tn(dp), WithinAbs(1.20, 0.005));
    CHECK_THAT(tn(radius(Surface::mohr_coulomb, rows[2].d)) / tn(dp), WithinAbs(0.98, 0.005));
    CHECK_THAT(tn(radius(Surface::matsuoka_nakai, rows[2].d)) / tn(dp), WithinAbs(0.925, 0.0005));
    // "To yield the high stresses of MC with DP, a friction angle of 59 deg would be required."
    CHECK_THAT(std::asin(radius(Surface::mohr_coulomb, rows[0].d)) / deg, WithinAbs(59, 0.5));
}

TEST_CASE("exact tensors of Table 1 against closed forms to 1e-12", "[viscosity][table1]") {
    const double s3 = 1 / sqrt3;
    for (double phi : {10.0, 36.5, 60.0, 80.0}) {
        const double s = std::sin(phi * deg);
        const Sym3 txc = Sym3::diagonal(-2 * s3, s3, s3), txe = Sym3::diagonal(2 * s3, -s3, -s3);
        CHECK_THAT(radius(Surface::drucker_prager, txc, phi), WithinRel(s, 1e-12));
        CHECK_THAT(radius(Surface::mohr_coulomb, txc, phi), WithinRel(2 * sqrt3 * s / (3 - s), 1e-12));
        CHECK_THAT(radius(Surface::mohr_coulomb, txe, phi), WithinRel(2 * sqrt3 * s / (3 + s), 1e-12));
        CHECK_THAT(radius(Surface::matsuoka_nakai, txc, phi), WithinRel(mn_reference(s3, s3, -2 * s3, s), 1e-12));
        CHECK_THAT(radius(Surface::matsuoka_nakai, txe, phi), WithinRel(mn_reference(2 * s3, -s3, -s3, s), 1e-12));
        CHECK_THAT(radius(Surface::matsuoka_nakai, Sym3::diagonal(-1, 0, 1), phi), WithinRel(s, 1e-12));
    }
}

TEST_CASE("every stress satisfies its own yield condition: 1e5 random tensors per surface and friction angle",
          "[viscosity][yield]") {
    std::mt19937_64 g(5);
    std::uniform_real_distribution<double> logmag(-6, 6);
    for (Surface s : {Surface::drucker_prager, Surface::mohr_coulomb, Surface::matsuoka_nakai}) {
        for (double phi : {15.0, 36.5, 60.0}) {
            ViscosityParams p = params(s, phi);
            double worst = 0;
            for (int n = 0; n < 100000; ++n) {
                const Sym3 d = std::pow(10.0, logmag(g)) * granvisc::test::random_deviatoric(g);
                const double pr = std::pow(10.0, logmag(g));
                const YieldViscosity yv = yield_viscosity(p, d, pr);
                worst = std::fmax(worst, std::fabs(yield_residual(p, yv, d)));
            }
            INFO(long_name(s) << " phi = " << phi);
            CHECK(worst < 1e-12);
        }
    }
    // von Mises: ||T_dev|| = tau_y.
    ViscosityParams vm = params(Surface::von_mises);
    vm.tau_y = 250.0;
    double worst = 0;
    for (int n = 0; n < 10000; ++n) {
        const Sym3 d = granvisc::test::random_deviatoric(g);
        worst = std::fmax(worst, std::fabs(yield_residual(vm, yield_viscosity(vm, d, 1e3), d)));
    }
    CHECK(worst < 1e-13);
}

TEST_CASE("the meridian calibration puts MN on MC at theta = +-30 deg (and MN calibrated at 0 on DP)", "[viscosity]") {
    const double s3 = 1 / sqrt3;
    for (double phi : {20.0, 36.5, 50.0}) {
        for (const Sym3& d : {Sym3::diagonal(-2 * s3, s3, s3), Sym3::diagonal(2 * s3, -s3, -s3)}) {
            CHECK_THAT(radius(Surface::matsuoka_nakai, d, phi, MnCalibration::meridian),
                       WithinRel(radius(Surface::mohr_coulomb, d, phi), 1e-12));
        }
        CHECK(radius(Surface::matsuoka_nakai, Sym3::diagonal(-1, 0, 1), phi, MnCalibration::meridian) >
              std::sin(phi * deg) * 1.01);
    }
}

TEST_CASE("DP does not depend on the Lode angle, and MC and MN are isotropic", "[viscosity]") {
    std::mt19937_64 g(6);
    for (int n = 0; n < 2000; ++n) {
        const Sym3 d = granvisc::test::random_deviatoric(g, false);
        CHECK_THAT(radius(Surface::drucker_prager, d), WithinRel(std::sin(36.5 * deg), 1e-15));
        double q[3][3];
        granvisc::test::random_rotation(g, q);
        const Sym3 r = granvisc::test::rotate(d, q);
        for (Surface s : {Surface::mohr_coulomb, Surface::matsuoka_nakai})
            CHECK_THAT(radius(s, r), WithinRel(radius(s, d), 1e-12));
    }
}

TEST_CASE("MC and MN are continuous at theta = +-30 deg and theta = 0", "[viscosity][hard]") {
    using granvisc::test::random_deviatoric;
    for (Surface s : {Surface::mohr_coulomb, Surface::matsuoka_nakai}) {
        for (double sign : {-1.0, 1.0}) {
            const double y30 = radius(s, Sym3::diagonal(-2 * sign, sign, sign));
            for (double e : {1e-4, 1e-8, 1e-12}) {
                const double ye = radius(s, Sym3::diagonal(-2 * sign, sign * (1 + e), sign * (1 - e)));
                CHECK_THAT(ye, WithinRel(y30, 10 * e + 1e-14));
            }
        }
        const double y0 = radius(s, Sym3::diagonal(-1, 0, 1));
        for (double e : {1e-6, 1e-12, 1e-100, 1e-300}) {
            CHECK_THAT(radius(s, Sym3::diagonal(-1, e, 1 - e)), WithinRel(y0, 10 * e + 1e-15));
            CHECK_THAT(radius(s, Sym3::diagonal(-1, -e, 1 + e)), WithinRel(y0, 10 * e + 1e-15));
        }
    }
    // MN at theta = +-1e-9 rad against its theta = 0 value: < 1e-8 relative.
    const double y0 = radius(Surface::matsuoka_nakai, Sym3::diagonal(-1, 0, 1));
    for (double t : {-1e-9, 1e-9}) {
        const double d2 = -2 / sqrt3 * std::sin(t), c = std::cos(t);
        const Sym3 d = Sym3::diagonal(0.5 * (-d2 + 2 * c), d2, 0.5 * (-d2 - 2 * c));
        CHECK_THAT(lode_angle(d), WithinAbs(t, 1e-15));
        CHECK(std::fabs(radius(Surface::matsuoka_nakai, d) / y0 - 1) < 1e-8);
    }
}

TEST_CASE("scale invariance: eta ||D|| / p unchanged over 1e-200 ... 1e200", "[viscosity][hard]") {
    const Sym3 d{0.3, -0.9, 0.6, 0.25, -0.1, 0.4};
    for (Surface s : {Surface::drucker_prager, Surface::mohr_coulomb, Surface::matsuoka_nakai}) {
        const ViscosityParams p = params(s);
        const YieldViscosity ref = yield_viscosity(p, d, 1.0);
        const double r0 = ref.eta * ref.inv.norm;
        for (double k : {1e-200, 1e-100, 1e-10, 1e10, 1e100, 1e200}) {
            const YieldViscosity yv = yield_viscosity(p, k * d, k);
            INFO(long_name(s) << " scale " << k);
            CHECK(std::isfinite(yv.eta));
            CHECK_THAT(yv.eta * yv.inv.norm / k, WithinRel(r0, 1e-12));
        }
    }
}

TEST_CASE("at rest: no NaN, nu = nu_max, hydrostatic stress, and p = 0 gives nu_min", "[viscosity][hard]") {
    for (Surface s : {Surface::drucker_prager, Surface::mohr_coulomb, Surface::matsuoka_nakai}) {
        ViscosityParams p = params(s);
        const YieldViscosity yv = yield_viscosity(p, Sym3{}, 100.0);
        CHECK(yv.at_rest);
        CHECK(kinematic_viscosity(p, Sym3{}, 100.0) == p.nu_max);
        const Sym3 t = aligned_stress(yv.eta, Sym3{}, 100.0);
        CHECK(t.xx == -100.0);
        CHECK(t.xy == 0.0);
        // below a documented floor
        p.strain_rate_floor = 1e-9;
        CHECK(kinematic_viscosity(p, 1e-10 * Sym3::diagonal(-1, 0, 1), 100.0) == p.nu_max);
        // no pressure, no friction
        CHECK(kinematic_viscosity(p, Sym3::diagonal(-1, 0, 1), 0.0) == p.nu_min);
        CHECK(kinematic_viscosity(p, Sym3::diagonal(-1, 0, 1), -5.0) == p.nu_min);  // floored at p_min = 0
    }
}

TEST_CASE("the cap: nu = clamp(eta/rho, nu_min, nu_max)", "[viscosity]") {
    ViscosityParams p = params(Surface::drucker_prager);
    const Sym3 d = Sym3::diagonal(-1, 0, 1);  // ||D|| = 1
    // eta = sin(phi) p / 2; nu = eta / 1430
    const double p_mid = 2 * 1430 * 0.01 / std::sin(36.5 * deg);
    CHECK_THAT(kinematic_viscosity(p, d, p_mid), WithinRel(0.01, 1e-14));
    CHECK(kinematic_viscosity(p, d, 1e9) == 1.0);
    CHECK(kinematic_viscosity(p, d, 1e-9) == 1e-5);
    CHECK_THAT(dynamic_viscosity(p, d, p_mid), WithinRel(14.30, 1e-14));
}

TEST_CASE("validation names the field and the range", "[viscosity][params]") {
    ViscosityParams p;
    p.friction.phi = 95 * deg;
    CHECK_THROWS_WITH(validate(p), Catch::Contains("phi = 95") && Catch::Contains("(0, 90) deg"));
    p = ViscosityParams{};
    p.nu_max = 1e-6;
    CHECK_THROWS_WITH(validate(p), Catch::Contains("nu_max"));
    p = ViscosityParams{};
    p.surface = Surface::von_mises;
    CHECK_THROWS_WITH(validate(p), Catch::Contains("tau_y"));
    p = ViscosityParams{};
    p.friction.law = FrictionLaw::mu_i_regularised;
    CHECK_THROWS_WITH(validate(p), Catch::Contains("i_1n"));
}
