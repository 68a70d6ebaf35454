// Friction laws: mu(I) of Jop et al. (2006) and the partially regularised law of Barker & Gray (2017).
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "granvisc/rheology/rheology.hpp"

using namespace granvisc::rheology;
using Catch::Matchers::WithinRel;

TEST_CASE("mu(I): mu_s at rest, (mu_s + mu_2)/2 at I = I_0, mu_2 as I -> inf, monotone", "[friction]") {
    FrictionParams f;
    f.law = FrictionLaw::mu_i;
    CHECK(friction_coefficient(f, 0.0) == f.mu_s);
    CHECK_THAT(friction_coefficient(f, f.i_0), WithinRel(0.5 * (f.mu_s + f.mu_2), 1e-15));
    CHECK(friction_coefficient(f, std::numeric_limits<double>::infinity()) == f.mu_2);
    double prev = 0;
    for (double i = 1e-6; i < 1e3; i *= 1.5) {
        const double m = friction_coefficient(f, i);
        CHECK(m > prev);
        CHECK(m < f.mu_2);
        prev = m;
    }
}

TEST_CASE("inertial number I = 2||D|| d / sqrt(p / rho_s) with ||D|| of eq. 8", "[friction]") {
    FrictionParams f;
    f.law = FrictionLaw::mu_i;
    f.grain_diameter = 1e-3;
    f.rho_s = 2500;
    // simple shear du/dz = 10 1/s: ||D|| = 5, |gamma_dot| = 10; p = 250 Pa: sqrt(p/rho_s) = sqrt(0.1)
    CHECK_THAT(inertial_number(5.0, 250.0, f), WithinRel(10 * 1e-3 / std::sqrt(0.1), 1e-15));
    CHECK(inertial_number(0.0, 250.0, f) == 0.0);
    CHECK(std::isinf(inertial_number(1.0, 0.0, f)));
}

TEST_CASE("regularised mu(I): continuous at I_1^N, -> 0 as I -> 0, equals the mu_inf law above", "[friction]") {
    FrictionParams f;
    f.law = FrictionLaw::mu_i_regularised;
    f.mu_s = 0.342;
    f.mu_d = 0.557;
    f.mu_inf = 0.05;
    f.i_0 = 0.069;
    f.alpha_reg = 1.9;
    f.i_1n = 1e-3;
    const double below = friction_coefficient(f, f.i_1n * (1 - 1e-12)), at = friction_coefficient(f, f.i_1n);
    CHECK_THAT(below, WithinRel(at, 1e-10));
    CHECK_THAT(at, WithinRel((f.mu_s * f.i_0 + f.mu_d * f.i_1n + f.mu_inf * f.i_1n * f.i_1n) / (f.i_0 + f.i_1n), 1e-15));
    CHECK(friction_coefficient(f, 1e-300) < 0.1);
    CHECK(friction_coefficient(f, 0.0) == 0.0);
    // the low-I branch: mu^2 ln(A_minus / I) = alpha
    const double a_minus = f.i_1n * std::exp(f.alpha_reg / (at * at));
    const double i = 1e-6, m = friction_coefficient(f, i);
    CHECK_THAT(m * m * std::log(a_minus / i), WithinRel(f.alpha_reg, 1e-12));
}

TEST_CASE("mu(I) feeds every yield surface: viscosity with I from the kernel satisfies the yield condition", "[friction][yield]") {
    for (Surface s : {Surface::drucker_prager, Surface::mohr_coulomb, Surface::matsuoka_nakai}) {
        ViscosityParams p;
        p.surface = s;
        p.friction.law = FrictionLaw::mu_i;
        const Sym3 d{0.2, -0.5, 0.3, 0.1, 0.4, -0.2};
        const YieldViscosity yv = yield_viscosity(p, d, 500.0);
        CHECK(yv.inertial_number > 0);
        CHECK(yv.mu > p.friction.mu_s);
        CHECK(std::fabs(yield_residual(p, yv, d)) < 1e-13);
    }
}
