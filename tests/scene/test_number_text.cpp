// scene::parse_number_text and parse_flag_value: every numeric flag's text, parsed strictly.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "granvisc/scene/number_text.hpp"
#include "granvisc/scene/scene.hpp"

namespace sc = granvisc::scene;

TEST_CASE("parse_number_text: decimal notation and fractions are numbers", "[scene]") {
    for (auto [text, value] : {std::pair{"1", 1.0},
                               {"-2.5", -2.5},
                               {"+3", 3.0},
                               {".5", 0.5},
                               {"5.", 5.0},
                               {"1e3", 1e3},
                               {"1E-3", 1e-3},
                               {"1/600", 1.0 / 600},
                               {"-1/4", -0.25},
                               {"0", 0.0},
                               {"0e999", 0.0},
                               {"1.7976931348623157e308", 1.7976931348623157e308}}) {
        INFO(text);
        const auto r = sc::parse_number_text(text);
        REQUIRE(r.ok);
        CHECK(r.value == value);
    }
    const auto d = sc::parse_number_text("1e-320");  // a denormal is a value (its key's range decides)
    REQUIRE(d.ok);
    CHECK(d.value > 0);
    CHECK(d.value < 1e-310);
}

TEST_CASE("parse_number_text: anything else is refused with the reason", "[scene]") {
    for (const char* text :
         {"",  " 1", "1 ",   "0x10",  "0X1p3", "inf", "-inf", "nan",   "NaN",   "infinity", "1e", "e5",
          ".", "-",  "1..2", "1e5.5", "1,5",   "1/",  "/2",   "1/2/3", "1/0x2", "1\n",      "١"})
        CHECK(sc::parse_number_text(text).why == "is not a number");
    CHECK_THAT(sc::parse_number_text("1e400").why, Catch::StartsWith("is out of range"));
    CHECK_THAT(sc::parse_number_text("-1e400").why, Catch::StartsWith("is out of range"));
    CHECK_THAT(sc::parse_number_text("1e300/1e-300").why, Catch::StartsWith("is out of range"));
    CHECK_THAT(sc::parse_number_text("1e-400").why, Catch::StartsWith("is too small to be represented"));
    CHECK_THAT(sc::parse_number_text("1e-200/1e200").why, Catch::StartsWith("is too small to be represented"));
    CHECK(sc::parse_number_text("1/0").why == "divides by zero");
    CHECK(sc::parse_number_text("1/2", false).why == "is not a number");
}

TEST_CASE("integer flags: the range is checked before the conversion, naming the value as typed", "[scene]") {
    int n = 10;
    sc::Schema s;
    s.command = "t";
    s.add(granvisc::rheology::integer("n", n, "count").range(2, 1000).in(granvisc::rheology::ParamGroup::numerics));
    auto refusal = [&](const std::string& text) -> std::string {
        try {
            sc::resolve(s, nullptr, {{"numerics.n", text}});
        } catch (const sc::SceneError& e) {
            return e.what();
        }
        return "";
    };
    CHECK(refusal("1e300") == "numerics.n: 1e300 is out of range: expected [2, 1000]");
    CHECK(refusal("-9e18") == "numerics.n: -9e18 is out of range: expected [2, 1000]");
    CHECK(refusal("1e6") == "numerics.n: 1e6 is out of range: expected [2, 1000]");
    CHECK(refusal("2.5") == "--n '2.5' is not a whole number");
    CHECK(refusal("0x10") == "--n '0x10' is not a number");
    CHECK(refusal("1e3").empty());
    const auto v = sc::resolve(s, nullptr, {{"numerics.n", "1e3"}});
    CHECK(sc::at(v.scene, "numerics.n").is_number_integer());
    CHECK(sc::at(v.scene, "numerics.n").get<long long>() == 1000);
    CHECK(n == 1000);  // written into the field
}

TEST_CASE("parse_flag_value: booleans and strings are checked too", "[scene]") {
    namespace rh = granvisc::rheology;
    bool json = false;
    std::string svg;
    double p = 1.0;
    const rh::Parameter b = rh::boolean("json", json, "").in(rh::ParamGroup::output);
    CHECK(sc::parse_flag_value(b, "true") == true);
    CHECK(sc::parse_flag_value(b, "off") == false);
    CHECK_THROWS_WITH(sc::parse_flag_value(b, "2"), "--json '2': expected true or false");
    const rh::Parameter t = rh::text("svg", svg, "").optional().in(rh::ParamGroup::output);
    CHECK_THROWS_WITH(sc::parse_flag_value(t, "\xff.svg"), "--svg '\xff.svg': expected UTF-8 text");
    const rh::Parameter n = rh::number("p", p, "Pa", "").range(0, 1e9);
    CHECK_THROWS_WITH(sc::parse_flag_value(n, "1\n2"), "--p '1\\n2' is not a number");
    CHECK_THROWS_WITH(sc::parse_flag_value(n, std::string(5000, '9') + "x"),
                      Catch::Contains("(5001 characters)") && Catch::StartsWith("--p '999"));
    // a renamed flag is named as typed
    CHECK_THROWS_WITH(sc::parse_flag_value(n, "x", "--old-p"), "--old-p 'x' is not a number");
}
