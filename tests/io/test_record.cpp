// io/record.hpp: a record keeps the unit of every number where it is written, by the number's
// path ("[]" for each element of a list), and refuses a number without a unit.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "granvisc/io/record.hpp"

namespace io = granvisc::io;
using nlohmann::json;

TEST_CASE("record: each number's unit at its path, through records, lists of records and lists", "[io][record]") {
    io::Record stage;
    stage.put("t", 0.5, "s").count("cells", 12);
    std::vector<io::Record> runs = {
        io::Record().put("runout", 0.3, "m").put("snapshots", std::vector<io::Record>{stage}),
        io::Record().put("runout", 0.31, "m")};
    io::Record doc;
    doc.put("case", "cylinder-low").put("cell", 0.005, "m").put("write_times", json{0.1, 0.2}, "s");
    doc.put("D", json{{1, 0}, {0, -1}}, "1/s").put("runs", runs).put("stage", stage).put("on", true);
    CHECK(doc["cell"] == 0.005);
    CHECK(doc["runs"][1]["runout"] == 0.31);
    const std::map<std::string, std::string> expected = {
        {"cell", "m"},          {"write_times[]", "s"},        {"D[][]", "1/s"},
        {"runs[].runout", "m"}, {"runs[].snapshots[].t", "s"}, {"runs[].snapshots[].cells", "count"},
        {"stage.t", "s"},       {"stage.cells", "count"}};
    CHECK(doc.units() == expected);
    CHECK(doc.units_json()["stage.cells"] == "count");
}

TEST_CASE("record: a non-finite number is written null, its unit kept, and a number needs a unit", "[io][record]") {
    io::Record r;
    r.put("lube_runout", std::nan(""), "m").put("contours", json{0.1, INFINITY}, "m");
    CHECK(r["lube_runout"].is_null());
    CHECK(r["contours"][1].is_null());
    CHECK(r.units().at("lube_runout") == "m");
    CHECK_THROWS_AS(r.put("n", json(3)), std::logic_error);              // a number without its unit
    CHECK_THROWS_AS(r.put("l", json{"a", 1}), std::logic_error);         // also inside a list
    CHECK_THROWS_AS(r.put("o", json{{"a", 1}}, "m"), std::logic_error);  // an object: a Record
    CHECK_NOTHROW(r.put("names", json{"dp", "mn"}));
    // one path, one unit
    io::Record a, b;
    a.put("x", 1.0, "m");
    b.put("x", 1.0, "s");
    CHECK_THROWS_AS(io::Record().put("l", std::vector<io::Record>{a, b}), std::logic_error);
}
