// rheology/material.hpp: each declared range is refused by validate(), once, naming the
// parameter, the value as the user types it and the range; its bounds are where it says.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <tuple>
#include <string>
#include <vector>

#include "granvisc/rheology/params.hpp"

namespace rh = granvisc::rheology;

namespace {
std::vector<const rh::MaterialParam*> rows() {
    std::vector<const rh::MaterialParam*> v;
    for (const rh::MaterialParam* p = rh::material_params_begin(); p != rh::material_params_end(); ++p) v.push_back(p);
    return v;
}
/// Values just outside each finite bound (the bound itself when it is open), and NaN.
std::vector<double> outside(const rh::MaterialParam& p) {
    std::vector<double> v{std::nan("")};
    const auto step = [](double b) { return 1e-3 * std::fmax(std::fabs(b), 1.0); };
    if (std::isfinite(p.lo)) v.push_back(p.lo_open ? p.lo : p.lo - step(p.lo));
    if (std::isfinite(p.hi)) v.push_back(p.hi_open ? p.hi : p.hi + step(p.hi));
    return v;
}
/// The refusal of validate(), or "" when it accepts; `who` gets the parameter it names.
std::string refusal(const rh::ViscosityParams& v, const rh::MaterialParam** who) {
    try {
        rh::validate(v);
    } catch (const rh::ParameterError& e) {
        *who = e.param;
        return e.what();
    } catch (const std::invalid_argument& e) {
        return std::string("not a range: ") + e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("material: the table declares each field once, and its defaults are in range", "[material]") {
    CHECK(rows().size() == rh::material_param_count);
    for (const auto* p : rows()) {
        INFO(p->key);
        CHECK(rh::find_material_param(p->key) == p);
        CHECK(rh::find_material_param(p->name) == p);
        CHECK((p->field == nullptr) != (p->friction_field == nullptr));
        CHECK(std::string(p->key).rfind("material.", 0) == 0);
        CHECK(std::string(p->flag).rfind("--", 0) == 0);
        for (const auto* q : rows())
            if (q != p) {
                CHECK(std::string(q->key) != p->key);
                CHECK(std::string(q->flag) != p->flag);
                CHECK((q->field != p->field || q->friction_field != p->friction_field));
            }
    }
    CHECK_NOTHROW(rh::validate_ranges(rh::ViscosityParams{}));
    CHECK(rh::find_material_param("material.air_rho") == nullptr);
}

TEST_CASE("material: each range is refused by validate(), naming the parameter, the value and the range",
          "[material]") {
    for (const auto* p : rows()) {
        for (double x : outside(*p)) {
            for (rh::FrictionLaw law : {rh::FrictionLaw::constant, rh::FrictionLaw::mu_i_regularised}) {
                rh::ViscosityParams v;
                v.friction.law = law;
                v.friction.i_1n = 0.05;
                if (p->optional && x == 0.0) continue;  // 0: not given (the law's condition, below)
                rh::set_typed_value(*p, v, x);
                INFO(p->key << " = " << x);
                const rh::MaterialParam* who = nullptr;
                const std::string m = refusal(v, &who);
                CHECK(who == p);           // refused by its own range, whatever the law
                std::ostringstream typed;  // the value as typed: degrees for phi
                typed.precision(12);
                typed << x;
                CHECK(m.rfind(std::string(p->name) + " = " + typed.str(), 0) == 0);
                CHECK(m.find(": expected ") != std::string::npos);
                CHECK(m.find(rh::range_text(*p)) != std::string::npos);
                CHECK(m.find('\n') == std::string::npos);
            }
        }
    }
    // The words, for the three kinds of range (interval, bound, degrees) and the physical one.
    const auto words = [](const char* name, double x) {
        rh::ViscosityParams v;
        rh::set_typed_value(*rh::find_material_param(name), v, x);
        const rh::MaterialParam* who = nullptr;
        return refusal(v, &who);
    };
    CHECK(words("mu_s", 1) == "mu_s = 1: expected in (0, 1)");
    CHECK(words("grain_diameter", 0) == "grain_diameter = 0 m: expected > 0 m");
    CHECK(words("nu_min", -1e-6) == "nu_min = -1e-06 m^2/s: expected >= 0 m^2/s");
    CHECK(words("phi", 95) == "phi = 95 deg: expected in (0, 90) deg");
    CHECK(words("phi", 0) == "phi = 0 deg: expected in (0, 90) deg");
    CHECK(words("rho", 0.005) == "rho = 0.005 kg/m^3: expected in [0.01, 30000] kg/m^3");
    CHECK(words("rho_s", 3.1e4) == "rho_s = 31000 kg/m^3: expected in [0.01, 30000] kg/m^3");
}

TEST_CASE("material: a closed bound is accepted, an open one refused, just inside both are accepted", "[material]") {
    for (const auto* p : rows()) {
        INFO(p->key);
        for (const auto& [bound, open, inward] : {std::tuple{p->lo, p->lo_open, +1.0}, {p->hi, p->hi_open, -1.0}}) {
            if (!std::isfinite(bound)) continue;
            rh::ViscosityParams v;
            rh::set_typed_value(*p, v, bound);
            if (p->optional && bound == 0.0) {  // 0: not given, so accepted; check_range refuses it as a value
                CHECK_NOTHROW(rh::validate_ranges(v));
                CHECK_THROWS_AS(rh::check_range(*p, bound), rh::ParameterError);
            } else if (open) {
                CHECK_THROWS_AS(rh::validate_ranges(v), rh::ParameterError);
            } else {
                CHECK_NOTHROW(rh::validate_ranges(v));
            }
            rh::set_typed_value(*p, v, bound + inward * 1e-6 * std::fmax(std::fabs(bound), 1.0));
            CHECK_NOTHROW(rh::validate_ranges(v));
        }
    }
}

TEST_CASE("material: the conditions between fields and of the law follow the ranges", "[material]") {
    rh::ViscosityParams v;
    v.nu_max = v.nu_min;  // in its range (> 0), not above nu_min
    CHECK_THROWS_WITH(rh::validate(v), "nu_max = 1e-05: expected > nu_min m^2/s");
    v = rh::ViscosityParams{};
    v.friction.law = rh::FrictionLaw::mu_i;
    v.friction.mu_2 = 0.3;  // in (0, 1), below mu_s
    CHECK_THROWS_WITH(rh::validate(v), "mu_2 = 0.3: expected in (mu_s = 0.382, 1)");
    v.friction.law = rh::FrictionLaw::constant;  // mu_2 is not used: its range is all that counts
    CHECK_NOTHROW(rh::validate(v));
    v.friction.law = rh::FrictionLaw::mu_i_regularised;  // i_1n = 0: not given
    CHECK_THROWS_WITH(rh::validate(v), Catch::StartsWith("i_1n = 0: expected > 0"));
}

TEST_CASE("material: degrees are typed, radians stored, as the kernel computes them", "[material]") {
    const rh::MaterialParam& phi = *rh::find_material_param("phi");
    rh::ViscosityParams v;
    rh::set_typed_value(phi, v, 30.0);
    CHECK(v.friction.phi == 30.0 * rh::pi / 180.0);  // the same rounding as every caller's conversion
    CHECK(rh::typed_value(phi, rh::ViscosityParams{}) == 36.5);
    const rh::MaterialParam& rho = *rh::find_material_param("material.rho");
    rh::set_typed_value(rho, v, 1600.0);
    CHECK(v.rho == 1600.0);
    CHECK(rh::typed_value(rho, v) == 1600.0);
}

TEST_CASE("material: each row declares its OpenFOAM entry, and the plug-in reads each for a law that uses it",
          "[material][openfoam]") {
    std::vector<int> orders;
    std::set<std::string> names;
    for (const auto* p : rows()) {
        INFO(p->key);
        REQUIRE(p->foam.name != nullptr);  // a row without its OpenFOAM column ("" when it has none)
        REQUIRE(p->foam.note != nullptr);
        int dims[7];
        CHECK(rh::foam_dimensions(p->unit, dims));  // the writer and the plug-in know its unit
        if (p->foam.read == rh::FoamRead::none) {
            CHECK(std::string(p->foam.name).empty());
            continue;
        }
        CHECK_FALSE(std::string(p->foam.name).empty());
        CHECK(names.insert(p->foam.name).second);
        orders.push_back(p->foam.order);
        bool read = false;
        for (const rh::FrictionLawInfo& law : rh::friction_law_registry) {
            read |= rh::foam_reads(*p, law.law);
            // what the plug-in requires of a law is what the law uses (phi: of every law)
            if (p->foam.read == rh::FoamRead::by_law) CHECK(rh::foam_reads(*p, law.law) == rh::law_uses(*p, law.law));
        }
        CHECK(read);  // an entry no law reads would be written and never read
    }
    std::vector<int> expected(orders.size());
    for (std::size_t i = 0; i < expected.size(); ++i) expected[i] = static_cast<int>(i);
    std::sort(orders.begin(), orders.end());
    CHECK(orders == expected);  // one position each
    std::vector<const rh::MaterialParam*> in_order = rh::foam_entries();
    REQUIRE(in_order.size() == names.size());
    for (std::size_t i = 0; i < in_order.size(); ++i) CHECK(in_order[i]->foam.order == static_cast<int>(i));
    // every field a friction law's registry entry names is a row the plug-in reads for it
    for (const rh::FrictionLawInfo& law : rh::friction_law_registry) {
        std::istringstream list(law.parameters);
        std::string name;
        while (std::getline(list >> std::ws, name, ',')) {
            INFO(law.name << ": " << name);
            const rh::MaterialParam* p = rh::find_material_param(name);
            REQUIRE(p != nullptr);
            CHECK(rh::foam_reads(*p, law.law));
            CHECK(rh::law_uses(*p, law.law));
        }
    }
    CHECK(rh::names_field("mu_s, mu_2, i_0", "mu_2"));
    CHECK(rh::names_field("mu_s, mu_2, i_0", "i_0"));
    CHECK_FALSE(rh::names_field("mu_s, mu_2, i_0", "mu"));
    CHECK_FALSE(rh::names_field("mu_s, mu_2, i_0", "mu_2, i_0"));
    CHECK_FALSE(rh::names_field("", "phi"));
}

TEST_CASE("material: tau_y is declared, optional, and required of von Mises only", "[material]") {
    const rh::MaterialParam& tau = *rh::find_material_param("tau_y");
    CHECK(std::string(tau.key) == "material.tau_y");
    CHECK(tau.optional);
    rh::ViscosityParams v;
    CHECK_NOTHROW(rh::validate(v));  // 0: not given, and DP does not use it
    v.surface = rh::Surface::von_mises;
    CHECK_THROWS_WITH(rh::validate(v), "tau_y = 0: expected > 0 Pa for von Mises");
    v.tau_y = -5;
    CHECK_THROWS_WITH(rh::validate(v), "tau_y = -5 Pa: expected > 0 Pa");
    v.surface = rh::Surface::drucker_prager;  // its range holds whatever the surface
    CHECK_THROWS_AS(rh::validate(v), rh::ParameterError);
    v.tau_y = 20;
    CHECK_NOTHROW(rh::validate(v));
}
