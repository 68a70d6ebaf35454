// Self-describing results: every --json document validates against its schema in app/schemas,
// records the build (version, commit), the resolved scene and a unit for every number in it, and
// no unit for a number it does not hold; so does profiles.json of `shallow --out`, whose schema
// holds each key of each mode and refuses what belongs to the other;
// numbers written for OpenFOAM and JSON carry no float noise.
#include <catch2/catch.hpp>

#include <filesystem>
#include <functional>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "json_schema_lite.hpp"
#include "run_cli.hpp"

using granvisc::test::run_cli;
using granvisc::test::SchemaValidator;
using granvisc::test::slurp;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

/// The JSON path of every number in `j` ("[]" for array elements), outside granvisc, units, scene;
/// and of every null (a number slot with nothing to say, or another value left out).
void number_paths(const json& j, const std::string& path, std::set<std::string>& out, std::set<std::string>& nulls) {
    if (j.is_object()) {
        for (const auto& [k, v] : j.items())
            if (!(path.empty() && (k == "granvisc" || k == "units" || k == "scene")))
                number_paths(v, path.empty() ? k : path + "." + k, out, nulls);
    } else if (j.is_array()) {
        for (const auto& v : j) number_paths(v, path + "[]", out, nulls);
    } else if (j.is_number()) {
        out.insert(path);
    } else if (j.is_null()) {
        nulls.insert(path);
    }
}

void check_document(const json& doc, const std::string& name) {
    INFO(name);
    const json schema = json::parse(slurp(std::string(GRANVISC_SOURCE_DIR) + "/app/schemas/" + name + ".schema.json"));
    const auto errors = SchemaValidator(schema).validate(doc);
    for (const auto& e : errors) FAIL_CHECK(e);
    CHECK(doc["document"] == name);
    const std::string version = run_cli("--version").out;
    CHECK(version == "granvisc " + doc["granvisc"]["version"].get<std::string>() + "\n");
    CHECK_FALSE(doc["granvisc"]["commit"].get<std::string>().empty());
    std::set<std::string> paths, nulls;
    number_paths(doc, "", paths, nulls);
    CHECK(paths.size() > 3);
    for (const auto& p : paths) {  // every number has its unit
        INFO("number at " << p);
        CHECK(doc["units"].contains(p));
    }
    for (const auto& [p, unit] : doc["units"].items()) {  // every unit is a number's (or a number slot's, null)
        INFO("unit at " << p);
        CHECK((paths.count(p) == 1 || nulls.count(p) == 1));
    }
}

}  // namespace

TEST_CASE("every --json document validates against its schema and has a unit for every number", "[cli][schema]") {
    const auto tmp = fs::temp_directory_path() / ("granvisc-schema-" + std::to_string(::getpid()));
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    struct Case {
        std::string args, document;
    };
    const std::string csv = (tmp / "in.csv").string();
    { std::ofstream(csv) << "-1,0,1,0,0,0\n1,nan,0,0,0,0\n"; }
    const Case cases[] = {
        {"element --tensor \"-1 0 1 0 0 0\" --models dp,mc,mn,vm,barodesy --json", "element"},
        {"element --table1 --json", "element"},
        {"element --lode-sweep 5 --json", "element"},
        {"element --tensor \"-2 1 1 0 0 0\" --models auto --json", "element"},
        {"element --batch '" + csv + "' --out '" + (tmp / "out.csv").string() + "' --json", "element-batch"},
        {"shallow --mode 1d --nz 16 --json", "shallow-1d"},
        {"shallow --eps 0.05,0.1 --nz 8 --json", "shallow-quasi2d"},
        {"collapse --json", "collapse-case"},
        {"collapse --run --cell 0.02 --t-end 0.05 --models dp,auto --threads 1 --json --out '" +
             (tmp / "run").string() + "'",
         "collapse"},
        {"collapse --openfoam '" + (tmp / "of").string() + "' --write-times 0.1,0.2 --json", "collapse-openfoam"},
        {"collapse --sweep-aspect 0.5,2 --sweep-cells 4 --models dp,mn --sweep-workers 2 --json", "collapse-sweep"},
    };
    for (const auto& c : cases) {
        const auto r = run_cli(c.args);
        INFO(c.args << "\n" << r.err);
        REQUIRE(r.code == 0);
        const json doc = json::parse(r.out);
        check_document(doc, c.document);
        CHECK(doc["scene"].is_object());
    }
    // the output folders record the same
    check_document(json::parse(slurp(tmp / "run" / "summary.json")), "collapse");
    const json of = json::parse(slurp(tmp / "of" / "granvisc.json"));
    CHECK(of["granvisc"]["version"].is_string());
    CHECK(of["scene"]["command"] == "collapse");
    // no float noise: 0.1 and 0.2 give writeInterval 0.1, not 0.09999999999999999; the 5 % contour
    // of h0 = 0.1 m is 0.005, not 0.005000000000000001
    CHECK_THAT(slurp(tmp / "of" / "system" / "controlDict"), Catch::Contains("writeInterval   0.1;"));
    const json run = json::parse(slurp(tmp / "run" / "summary.json"));
    CHECK(run["runs"][0]["contours"][0]["h"].dump() == "0.005");
    CHECK(run["lube_runout"].dump() == "0.324");
    const double beyond = run["runs"][0]["sand_beyond_deposit"];
    CHECK(beyond >= 0);
    CHECK(beyond <= 1);
    fs::remove_all(tmp);
}

TEST_CASE("shallow --out: profiles.json validates against its schema in 1D and quasi-2D, keys astray do not",
          "[cli][schema]") {
    const auto tmp = fs::temp_directory_path() / ("granvisc-profiles-schema-" + std::to_string(::getpid()));
    fs::remove_all(tmp);
    fs::create_directories(tmp);
    const json schema =
        json::parse(slurp(std::string(GRANVISC_SOURCE_DIR) + "/app/schemas/shallow-profiles.schema.json"));
    auto errors = [&](const json& doc) { return SchemaValidator(schema).validate(doc); };
    json profiles[2];
    const std::string runs[2] = {"shallow --mode 1d --nz 16 --models dp,mn", "shallow --eps 0.05,0.1 --nz 8"};
    for (int k = 0; k < 2; ++k) {
        const fs::path dir = tmp / std::to_string(k);
        const auto r = run_cli(runs[k] + " --json --out '" + dir.string() + "'");
        INFO(runs[k] << "\n" << r.err);
        REQUIRE(r.code == 0);
        check_document(json::parse(r.out), k == 0 ? "shallow-1d" : "shallow-quasi2d");
        profiles[k] = json::parse(slurp(dir / "profiles.json"));
        check_document(profiles[k], "shallow-profiles");
        CHECK(profiles[k]["scene"] == json::parse(r.out)["scene"]);
    }
    json& one_d = profiles[0];
    json& quasi2d = profiles[1];
    REQUIRE(one_d["mode"] == "1d");
    REQUIRE(quasi2d["mode"] == "quasi2d");
    // what one mode holds is refused in the other, and so is a key, a unit or a face list astray
    auto refused = [&](json doc, const std::string& what, const std::function<void(json&)>& change) {
        INFO(what);
        change(doc);
        CHECK_FALSE(errors(doc).empty());
    };
    refused(one_d, "1D with an eps", [](json& d) { d["runs"][0]["eps"] = 0.1; });
    refused(one_d, "1D without u_exact", [](json& d) { d["runs"][0]["stations"][0].erase("u_exact"); });
    refused(one_d, "1D, 2 stations", [](json& d) { d["runs"][0]["stations"].push_back(d["runs"][0]["stations"][0]); });
    refused(quasi2d, "quasi-2D without eps", [](json& d) { d["runs"][1].erase("eps"); });
    refused(quasi2d, "quasi-2D with u_exact", [](json& d) {
        json& st = d["runs"][0]["stations"][0];
        st["u_exact"] = st["u"];
    });
    refused(quasi2d, "quasi-2D, u_exact's unit", [](json& d) { d["units"]["runs[].stations[].u_exact[]"] = "m/s"; });
    refused(one_d, "a new key", [](json& d) { d["runs"][0]["stations"][0]["w"] = 1.0; });
    refused(one_d, "a new top-level key", [](json& d) { d["extra"] = 1; });
    refused(one_d, "p in kPa", [](json& d) { d["units"]["runs[].stations[].p[]"] = "kPa"; });
    refused(quasi2d, "a number for a face list", [](json& d) { d["runs"][0]["stations"][1]["tau_xz"] = 1.0; });
    refused(quasi2d, "a null pressure", [](json& d) { d["runs"][0]["stations"][1]["p"][0] = nullptr; });
    // and the unchanged documents pass (the cases above differ from them in one thing each)
    CHECK(errors(one_d).empty());
    CHECK(errors(quasi2d).empty());
    fs::remove_all(tmp);
}
