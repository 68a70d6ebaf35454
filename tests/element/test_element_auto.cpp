// tests/element: `auto` for one tensor (element_auto.hpp):
//   - the choice is choose_surface at the tensor's Lode angle with mu = sin(phi): DP in
//     isochoric shear, MN in triaxial compression; DP just above the largest stress error at
//     theta = -30 deg, MN just below it;
//   - the chosen surface is added to the request's models once, the tensor evaluated again, and
//     the choice recorded; without auto, one evaluation and no record.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "granvisc/element/element_auto.hpp"

using namespace granvisc;
using namespace granvisc::element;
namespace rh = granvisc::rheology;

namespace {
const rh::Sym3 txc = rh::Sym3::diagonal(-2, 1, 1);  // theta = -30 deg
rh::Sym3 shear() {
    rh::Sym3 d;
    d.xz = 0.5;  // du/dz = 1 1/s: theta = 0
    return d;
}

std::vector<Model> models_of(const Report& r) {
    std::vector<Model> out;
    for (const auto& m : r.results) out.push_back(m.model);
    return out;
}
}  // namespace

TEST_CASE("auto for a tensor: DP in shear, MN in compression, DP just above MN's threshold", "[element][auto]") {
    Request rq;
    rq.auto_surface = true;
    CHECK(choose_for(evaluate(shear(), rq.setup), rq).surface == rh::Surface::drucker_prager);
    const Report r = evaluate(txc, rq.setup);
    const rheology::SurfaceChoice c = choose_for(r, rq);
    CHECK(c.surface == rh::Surface::matsuoka_nakai);
    CHECK(c.theta_max == Approx(rh::pi / 6));
    const double mu = std::sin(rq.setup.viscosity.friction.phi);
    const double e = std::fmax(rheology::stress_difference_vs_dp(rh::Surface::mohr_coulomb, mu, rh::pi / 6),
                               rheology::stress_difference_vs_dp(rh::Surface::matsuoka_nakai, mu, rh::pi / 6));
    CHECK(e == Approx(0.44).margin(0.01));  // Table 1: MC 1.44 x DP in triaxial compression
    rq.auto_tolerance = 1.001 * e;
    CHECK(choose_for(r, rq).surface == rh::Surface::drucker_prager);
    rq.auto_tolerance = 0.999 * e;
    CHECK(choose_for(r, rq).surface == rh::Surface::matsuoka_nakai);
}

TEST_CASE("auto for a tensor: the choice added once, evaluated again and recorded", "[element][auto]") {
    Request rq;
    int calls = 0;
    auto eval = [&](const Setup& s) {
        ++calls;
        return evaluate(txc, s);
    };
    AutoEvaluation a = evaluate_with_auto(rq, eval);  // no auto: as asked, once
    CHECK(calls == 1);
    CHECK(!a.choice);
    CHECK(models_of(a.report) == rq.setup.models);

    rq.auto_surface = true;
    rq.setup.models = {Model(rh::Surface::drucker_prager), Model(rh::Surface::mohr_coulomb)};
    calls = 0;
    a = evaluate_with_auto(rq, eval);
    CHECK(calls == 2);
    CHECK(models_of(a.report) == std::vector<Model>{Model(rh::Surface::drucker_prager),
                                                    Model(rh::Surface::mohr_coulomb),
                                                    Model(rh::Surface::matsuoka_nakai)});
    CHECK((*a.choice)["chosen"] == "mn");
    CHECK((*a.choice)["lode_bound_deg"].get<double>() == Approx(30));
    CHECK((*a.choice)["tolerance"] == rq.auto_tolerance);
    for (const char* k : {"reason", "stress_error_mc_vs_dp", "stress_error_mn_vs_dp"}) CHECK(a.choice->contains(k));

    rq.setup.models = {Model(rh::Surface::matsuoka_nakai)};  // already there: not twice
    CHECK(models_of(evaluate_with_auto(rq, eval).report) == std::vector<Model>{Model(rh::Surface::matsuoka_nakai)});
    rq.setup.models.clear();  // auto alone: the choice alone
    CHECK(models_of(evaluate_with_auto(rq, eval).report) == std::vector<Model>{Model(rh::Surface::matsuoka_nakai)});
    CHECK(models_of(evaluate_with_auto(rq, [](const Setup& s) { return evaluate(shear(), s); }).report) ==
          std::vector<Model>{Model(rh::Surface::drucker_prager)});
}
