// lib/collapse case.hpp: the case's own keys (gravity, the air's) are their one declaration
// (CaseParam), shown as scene keys by scene::param_key, and a value out of a declared range is
// refused once, by the case's validate_ranges, in the scene's words.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include "granvisc/collapse/case.hpp"
#include "granvisc/scene/material_keys.hpp"

namespace rh = granvisc::rheology;
namespace sc = granvisc::scene;
namespace co = granvisc::collapse;
using nlohmann::json;

namespace {
std::string refusal(const sc::Schema& s, const json& file, const json& overrides, const json& typed = json::object()) {
    try {
        sc::resolve(s, file, overrides, typed);
    } catch (const sc::SceneError& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST_CASE("case keys: gravity and the air's are their declaration, refused once by the case's validate_ranges",
          "[scene]") {
    // the keys as the collapse binder makes them (app/collapse_keys.cpp), with a Schema check
    sc::Schema s;
    s.command = "collapse";
    const co::CollapseCase defaults;
    for (const co::CaseParam* p = co::case_params_begin(); p != co::case_params_end(); ++p)
        s.add(sc::param_key(*p, co::field(*p, defaults)));
    const sc::Schema unchecked = s;
    s.checks.push_back([](const json& resolved) {
        co::CollapseCase c;
        for (const co::CaseParam* p = co::case_params_begin(); p != co::case_params_end(); ++p)
            if (const json* x = sc::value_at(resolved, p->key)) co::field(*p, c) = x->get<double>();
        co::validate_ranges(c);
    });
    REQUIRE(s.keys.size() == co::case_param_count);
    for (std::size_t i = 0; i < s.keys.size(); ++i) {
        const co::CaseParam& p = co::case_params_begin()[i];
        const sc::Key& k = s.keys[i];
        INFO(p.key);
        REQUIRE(p.foam.name != nullptr);  // a row without its OpenFOAM column
        CHECK(co::find_case_param(p.key) == &p);
        CHECK(co::find_case_param(p.name) == &p);
        CHECK(rh::find_material_param(p.key) == nullptr);  // declared in one table only
        CHECK((p.field == nullptr) != (p.air_field == nullptr));
        CHECK(k.flag == p.flag);
        CHECK(k.unit == p.unit);
        CHECK(k.help == p.help);
        CHECK(k.min == p.lo);
        CHECK(k.max == p.hi);
        CHECK(k.min_open == p.lo_open);
        CHECK(k.max_open == p.hi_open);
        CHECK(k.validated);
        CHECK(k.value.get<double>() == co::field(p, defaults));
        const std::string path = p.key, sec = path.substr(0, path.find('.')), name = path.substr(path.find('.') + 1);
        const double bad = std::isfinite(p.hi) ? p.hi * 1.5 + 1 : -1.0;
        std::ostringstream shown;
        shown.precision(12);
        shown << bad;
        const std::string unit = *p.unit ? std::string(" ") + p.unit : "";
        const std::string expected =
            path + ": " + shown.str() + unit + " is out of range: expected " + rh::range_text(p);
        CHECK(refusal(s, json{{sec, {{name, bad}}}}, json::object()) == expected);
        CHECK(refusal(s, json::object(), json{{path, bad}}, json{{path, "1.5e0x"}}) ==
              path + ": 1.5e0x" + unit + " is out of range: expected " + rh::range_text(p));
        CHECK(refusal(unchecked, json{{sec, {{name, bad}}}}, json::object()).empty());  // only the struct checks it
        // and validate() refuses it too, naming the field
        co::CollapseCase c;
        co::field(p, c) = bad;
        try {
            co::validate(c);
            FAIL("validate accepted " << bad);
        } catch (const rh::ParameterError& e) {
            CHECK(std::string(e.key) == p.key);
            CHECK(std::string(e.what()).rfind(std::string(p.name) + " = " + shown.str(), 0) == 0);
        }
    }
}
