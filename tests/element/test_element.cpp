// tests/element: the element test library: projections of user input and the reported quantities.
#include <catch2/catch.hpp>

#include <cmath>

#include "granvisc/element/element.hpp"

using namespace granvisc;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("rounded paper input: trace removed with a warning, theta within 0.5 deg of -30", "[element]") {
    element::Setup s;
    const double l[3][3] = {{-1.155, 0, 0}, {0, 0.577, 0}, {0, 0, 0.577}};
    const element::Report r = element::evaluate(l, s);
    REQUIRE(!r.warnings.empty());
    CHECK_THAT(r.warnings.front(), Catch::Contains("trace"));
    CHECK_THAT(r.tensor.trace_removed, WithinAbs(-0.001, 1e-15));
    CHECK(std::fabs(r.tensor.theta * 180 / rheology::pi + 30) < 0.5);
    CHECK_THAT(r.tensor.i1, WithinAbs(0, 1e-15));
}

TEST_CASE("non-symmetric input: the symmetric part is used, with a warning", "[element]") {
    element::Setup s;
    const double l[3][3] = {{0, 0, 1}, {0, 0, 0}, {0, 0, 0}};  // du/dz = 1: simple shear
    const element::Report r = element::evaluate(l, s);
    CHECK_THAT(r.warnings.front(), Catch::Contains("not symmetric"));
    CHECK_THAT(r.tensor.d.xz, WithinRel(0.5, 1e-15));
    CHECK_THAT(r.tensor.norm, WithinRel(0.5, 1e-15));
    CHECK(r.tensor.type == rheology::DeformationType::isochoric_shear);
    for (const auto& m : r.results) CHECK_THAT(m.tdev_relative_to_dp, WithinRel(1.0, 1e-14));
}

TEST_CASE("at rest: no NaN in the stress, nu = nu_max, flagged", "[element][hard]") {
    element::Setup s;
    s.models = {rheology::Surface::von_mises, rheology::Surface::drucker_prager, rheology::Surface::mohr_coulomb,
                rheology::Surface::matsuoka_nakai, element::Model::barodesy()};
    s.p = 10;
    const element::Report r = element::evaluate(rheology::Sym3{}, s);
    CHECK(r.at_rest);
    for (const auto& m : r.results) {
        CHECK(m.t.xx == -10.0);
        CHECK(m.tdev_norm_over_p == 0.0);
        if (!m.model.is_barodesy()) {
            CHECK(m.nu == s.viscosity.nu_max);
            CHECK(m.nu_clipped);
            CHECK(m.yield_residual < 0);  // inside the surface
        }
    }
}

TEST_CASE("Table 1 column ||T||/p is ||T_dev - p/3 I||/p, not eq. 8 of T", "[element][table1]") {
    element::Setup s;
    const element::Report r = element::evaluate(element::table1_tensors()[1], s);
    const auto& dp = r.results[0];
    CHECK_THAT(dp.t_paper_over_p, WithinAbs(0.721, 0.0005));
    CHECK_THAT(dp.t_norm_over_p, WithinRel(std::sqrt(dp.tdev_norm_over_p * dp.tdev_norm_over_p + 1.5), 1e-14));
}

TEST_CASE("lode sweep: unit tensors span -30 ... 30 deg and DP is a circle", "[element]") {
    element::Setup s;
    const auto sweep = element::lode_sweep(13, s);
    REQUIRE(sweep.size() == 13);
    CHECK_THAT(sweep.front().theta, WithinAbs(-rheology::pi / 6, 1e-15));
    CHECK_THAT(sweep.back().theta, WithinAbs(rheology::pi / 6, 1e-15));
    for (const auto& pt : sweep) {
        CHECK_THAT(rheology::lode_angle(rheology::unit_strain_rate(pt.theta)), WithinAbs(pt.theta, 1e-14));
        CHECK_THAT(pt.radius[0], WithinRel(std::sin(36.5 * rheology::pi / 180), 1e-14));
    }
    CHECK(sweep.front().radius[1] > sweep.back().radius[1]);  // MC: compression above extension
}

TEST_CASE("bad setup values are refused naming the value", "[element][params]") {
    element::Setup s;
    s.p = -1;
    CHECK_THROWS_WITH(element::evaluate(rheology::Sym3::diagonal(-1, 0, 1), s), Catch::Contains("p = -1"));
    s = element::Setup{};
    CHECK_THROWS_WITH(element::model_from_name("mcc"), "unknown yield surface 'mcc' (known: vm, dp, mc, mn, barodesy)");
}
