// scene/material_keys.hpp: the material keys are their declaration (rheology/material.hpp), and
// a scene value out of a declared range is refused once, by the parameter struct's validation,
// worded as a scene refusal (the key's path, the value as typed, the range).
#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "granvisc/rheology/well_posedness.hpp"
#include "granvisc/scene/material_keys.hpp"

namespace rh = granvisc::rheology;
namespace sc = granvisc::scene;
using nlohmann::json;

namespace {
sc::Schema all_material_keys(const rh::ViscosityParams& defaults = {}) {
    sc::Schema s;
    s.command = "element";
    sc::add_material_keys(s, defaults);
    return s;
}
std::string refusal(const sc::Schema& s, const json& file, const json& overrides, const json& typed = json::object()) {
    try {
        sc::resolve(s, file, overrides, typed);
    } catch (const sc::SceneError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("material keys: the schema's keys are the declaration's, with the struct's defaults", "[scene]") {
    const sc::Schema s = all_material_keys();
    REQUIRE(s.keys.size() == rh::material_param_count);
    const std::string table = sc::markdown_table(s);
    for (std::size_t i = 0; i < s.keys.size(); ++i) {
        const rh::MaterialParam& p = rh::material_params_begin()[i];
        const sc::Key& k = s.keys[i];
        INFO(p.key);
        CHECK(k.path == p.key);
        CHECK(k.flag == p.flag);
        CHECK(k.unit == p.unit);
        CHECK(k.help == p.help);
        CHECK(k.type == sc::Type::number);
        CHECK(k.min == p.lo);
        CHECK(k.max == p.hi);
        CHECK(k.min_open == p.lo_open);
        CHECK(k.max_open == p.hi_open);
        CHECK(k.validated);
        if (p.optional) CHECK(k.value.is_null());
        else CHECK(k.value.get<double>() == rh::typed_value(p, rh::ViscosityParams{}));
        // the schema's table shows the range in the declaration's words
        CHECK_THAT(table, Catch::Contains("| `" + std::string(p.key) + "` | number | " + p.unit + " | "));
        CHECK_THAT(table, Catch::Contains(" | " + rh::range_text(p) + " | `" + p.flag + "` | " + p.help + " |"));
    }
}

TEST_CASE("material keys: a subset keeps its order and takes the defaults of the struct it fills", "[scene]") {
    rh::ViscosityParams v;
    v.nu_max = 0.01;
    v.friction.phi = 30.0 * rh::pi / 180.0;
    sc::Schema s;
    sc::add_material_keys(s, v, {"nu_max", "phi", "material.rho"});
    REQUIRE(s.keys.size() == 3);
    CHECK(s.keys[0].path == "material.nu_max");
    CHECK(s.keys[0].value.get<double>() == 0.01);
    CHECK(s.keys[1].path == "material.phi_deg");
    CHECK(s.keys[1].value.get<double>() == Approx(30.0).epsilon(1e-15));
    CHECK(s.keys[2].path == "material.rho");
    CHECK_THROWS_AS(sc::add_material_keys(s, v, {"air_rho"}), std::logic_error);
}

TEST_CASE("material keys: a resolved scene fills the struct, degrees into radians, the rest left alone", "[scene]") {
    sc::Schema s;
    s.command = "shallow";
    sc::add_material_keys(s, rh::ViscosityParams{}, {"phi", "mu_s", "i_1n"});
    const json r = sc::resolve(s, json{{"material", {{"phi_deg", 30}, {"mu_s", 0.4}}}}, json::object());
    rh::ViscosityParams v;
    v.rho = 1600;
    sc::material_from_scene(r, v);
    CHECK(v.friction.phi == 30.0 * rh::pi / 180.0);
    CHECK(v.friction.mu_s == 0.4);
    CHECK(v.friction.i_1n == 0.0);  // null: not given
    CHECK(v.rho == 1600);           // not a key of this schema
}

TEST_CASE("material keys: each range is refused once, by the struct's validation, in the scene's words", "[scene]") {
    const sc::Schema s = all_material_keys();
    for (const rh::MaterialParam* p = rh::material_params_begin(); p != rh::material_params_end(); ++p) {
        const std::string path = p->key, name = path.substr(path.find('.') + 1);
        const double bad = std::isfinite(p->hi) ? p->hi * 1.5 + 1 : -1.0;  // above hi, or below lo = 0
        std::ostringstream shown;
        shown.precision(12);
        shown << bad;
        const std::string unit = *p->unit ? std::string(" ") + p->unit : "";
        INFO(path);
        // from a file: the value as read
        CHECK(refusal(s, json{{"material", {{name, bad}}}}, json::object()) ==
              path + ": " + shown.str() + unit + " is out of range: expected " + rh::range_text(*p));
        // from a flag: the value as typed
        CHECK(refusal(s, json::object(), json{{path, bad}}, json{{path, "1.5e0x"}}) ==
              path + ": 1.5e0x" + unit + " is out of range: expected " + rh::range_text(*p));
    }
    // The optional I_1^N: null is "not given", 0 given is refused.
    CHECK(refusal(s, json{{"material", {{"i_1n", nullptr}}}}, json::object()).empty());
    CHECK(refusal(s, json{{"material", {{"i_1n", 0}}}}, json::object()) ==
          "material.i_1n: 0 is out of range: expected > 0");
}

TEST_CASE("material keys: resolve leaves a validated key's range to the struct", "[scene]") {
    // A key marked validated that no parameter struct declares: nothing checks its range, so
    // resolve's own check is not what refuses the declared ones.
    sc::Schema s;
    s.command = "element";
    sc::Key k = sc::number_key("material.other", 1.0, "", "not declared", "--other", 0, 1);
    k.validated = true;
    s.add(k);
    CHECK_NOTHROW(sc::resolve(s, json{{"material", {{"other", 5}}}}, json::object()));
    k.validated = false;
    sc::Schema t;
    t.command = "element";
    t.add(k);
    CHECK(refusal(t, json{{"material", {{"other", 5}}}}, json::object()) ==
          "material.other: 5 is out of range: expected [0, 1]");
}

TEST_CASE("material keys: the regularised law's I_1^N, when not given, is the lower root of C(I)", "[scene]") {
    rh::FrictionParams f;
    f.law = rh::FrictionLaw::mu_i_regularised;
    const json absent = json::object(), given = json{{"material", {{"i_1n", 1e-3}}}};
    rh::FrictionParams d = f;
    sc::default_i1n(absent, d);
    CHECK(d.i_1n == rh::well_posed_i1n(f));
    CHECK(d.i_1n > 0);
    rh::FrictionParams g = f;  // given: left as the scene set it
    sc::default_i1n(given, g);
    CHECK(g.i_1n == f.i_1n);
    rh::FrictionParams pair = f;  // mu_d <= mu_s: left to rheology::validate, which names both
    pair.mu_d = pair.mu_s;
    sc::default_i1n(absent, pair);
    CHECK(pair.i_1n == f.i_1n);
    rh::FrictionParams other = f;  // another law has no I_1^N
    other.law = rh::FrictionLaw::mu_i;
    sc::default_i1n(absent, other);
    CHECK(other.i_1n == f.i_1n);
}
