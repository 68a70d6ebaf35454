// Invariants and the norm (paper eqs. 5-11) against their definitions.
#include <catch2/catch.hpp>

#include <random>

#include "granvisc/rheology/principal.hpp"
#include "granvisc/rheology/tensor.hpp"
#include "random_tensors.hpp"

using namespace granvisc::rheology;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("norm is eq. 8: simple shear du/dz gives |du/dz|/2", "[invariants]") {
    const Sym3 shear{0, 0, 0, 0, 0.5 * 3.0, 0};  // D_xz = (du/dz)/2 with du/dz = 3
    CHECK_THAT(norm(shear), WithinRel(1.5, 1e-15));
    // and it is 1/sqrt(2) of the Frobenius norm
    const Sym3 a{1, 2, 3, 4, 5, 6};
    const double frob = std::sqrt(1 + 4 + 9 + 2 * (16 + 25 + 36));
    CHECK_THAT(norm(a), WithinRel(frob / std::sqrt(2.0), 1e-15));
}

TEST_CASE("I2 = -||D||^2 for deviatoric tensors (eq. 9) and invariants match principal values", "[invariants]") {
    std::mt19937_64 g(1);
    for (int n = 0; n < 2000; ++n) {
        const Sym3 d = granvisc::test::random_deviatoric(g);
        CHECK_THAT(invariant2(d), WithinAbs(-norm_squared(d), 1e-14));
        const Principal pr = principal(d);
        CHECK_THAT(trace(d), WithinAbs(pr.value[0] + pr.value[1] + pr.value[2], 1e-14));
        CHECK_THAT(invariant3(d), WithinAbs(pr.value[0] * pr.value[1] * pr.value[2], 1e-14));
        CHECK(pr.value[0] >= pr.value[1]);
        CHECK(pr.value[1] >= pr.value[2]);
    }
}

TEST_CASE("scaled norm survives magnitudes from 1e-300 to 1e300", "[invariants]") {
    const Sym3 a{1, -2, 1, 0.3, -0.2, 0.1};
    const double ref = norm(a);
    for (double s : {1e-300, 1e-200, 1e-100, 1e100, 1e200, 1e300}) {
        CHECK_THAT(scaled_norm(s * a) / s, WithinRel(ref, 1e-14));
    }
    CHECK(scaled_norm(Sym3{}) == 0.0);
}

TEST_CASE("principal directions reconstruct the tensor", "[invariants]") {
    std::mt19937_64 g(2);
    for (int n = 0; n < 500; ++n) {
        const Sym3 d = granvisc::test::random_deviatoric(g);
        const Sym3 back = spectral_map(principal(d), [](double v) { return v; });
        CHECK(norm(back - d) < 1e-14);
    }
}
