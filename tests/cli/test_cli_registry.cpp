// Every registered yield surface through every command that takes surfaces by name: element,
// shallow, collapse --run (one coarse step) and collapse --openfoam. A surface registered in
// registry.hpp but missing from one of them fails here, and so does one that reaches the OpenFOAM
// case writer but has no model in the plug-in (lib/foam/plugin/granularModels.C). An unknown name
// is refused by each of them, and by the C interface, in the registry's words. The --json documents
// of each surface validate against their schemas (app/schemas), which take any registered name.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>
#include <vector>

#include "granvisc.h"
#include "granvisc/rheology/registry.hpp"
#include "json_schema_lite.hpp"
#include "run_cli.hpp"

using granvisc::test::run_cli;
using nlohmann::json;
namespace rh = granvisc::rheology;

namespace {

/// The schema errors of a --json document (none when it validates against app/schemas/NAME).
std::vector<std::string> schema_errors(const std::string& out, const std::string& name) {
    const json schema =
        json::parse(granvisc::test::slurp(std::string(GRANVISC_SOURCE_DIR) + "/app/schemas/" + name + ".schema.json"));
    return granvisc::test::SchemaValidator(schema).validate(json::parse(out));
}

}  // namespace

TEST_CASE("registered surfaces: each runs in element, shallow, collapse --run and collapse --openfoam",
          "[cli][registry]") {
    const auto tmp = std::filesystem::temp_directory_path() / ("granvisc-registry-" + std::to_string(::getpid()));
    std::filesystem::remove_all(tmp);
    std::filesystem::create_directories(tmp);
    const std::string plugin_models =
        granvisc::test::slurp(std::filesystem::path(GRANVISC_SOURCE_DIR) / "lib/foam/plugin/granularModels.C");
    for (const rh::SurfaceInfo& e : rh::surface_registry) {
        const std::string name = e.name;
        INFO("surface " << name);
        const auto el = run_cli("element --tensor '-2 1 1 0 0 0' --models " + name + " --tau-y 1 --json");
        CHECK(el.code == 0);
        if (el.code == 0) {
            CHECK(json::parse(el.out)["results"][0]["model"] == name);
            CHECK(schema_errors(el.out, "element").empty());
        }
        if (!e.granular) {  // the solvers and OpenFOAM take pressure-dependent surfaces only
            const auto r = run_cli("collapse --run --models " + name);
            CHECK(r.code == 2);
            CHECK_THAT(r.err, Catch::Contains(
                                  rh::unknown_name_message(rh::surface_kind, name, rh::surface_names(true, {"auto"}))));
            continue;
        }
        const auto sh = run_cli("shallow --eps 0.05 --models dp," + name + " --nz 8 --stations 5 --json");
        CHECK(sh.code == 0);
        if (sh.code == 0) CHECK(schema_errors(sh.out, "shallow-quasi2d").empty());
        const auto co = run_cli(
            "collapse --run --case cylinder-low --cell 0.02 --t-end 0.002 --max-dt 0.002 --threads 1 "
            "--diagnostics profiles --models " +
            name + " --json");
        CHECK(co.code == 0);
        if (co.code == 0) {
            CHECK(json::parse(co.out)["runs"][0]["model"] == name);
            CHECK(schema_errors(co.out, "collapse").empty());
        }
        const auto dir = tmp / ("foam-" + name);
        const auto fo = run_cli("collapse --case cylinder-low --cell 0.02 --openfoam-model " + name + " --openfoam '" +
                                dir.string() + "'");
        CHECK(fo.code == 0);
        // the case names the registry's plug-in model, and the plug-in defines a model of that name
        REQUIRE(std::string(e.openfoam_model) != "");
        CHECK_THAT(granvisc::test::slurp(dir / "constant" / "transportProperties"),
                   Catch::Contains(std::string("transportModel  ") + e.openfoam_model + ";"));
        CHECK_THAT(plugin_models, Catch::Contains(std::string("makeGranularViscosityModel(") + e.openfoam_model + ","));
    }
    std::filesystem::remove_all(tmp);
}

TEST_CASE(
    "an unknown surface name is refused in the registry's words by element, shallow, collapse and the C "
    "interface",
    "[cli][registry]") {
    const auto words = [](const std::vector<std::string>& known) {
        return rh::unknown_name_message(rh::surface_kind, "xx", known);
    };
    const auto el = run_cli("element --tensor '-2 1 1 0 0 0' --models xx");
    CHECK(el.code == 2);
    CHECK_THAT(el.err,
               Catch::Contains("effects.yield_surface[0]: " + words(rh::surface_names(false, {"barodesy", "auto"}))));
    const auto sh = run_cli("shallow --eps 0.05 --models dp,xx");
    CHECK(sh.code == 2);
    CHECK_THAT(sh.err, Catch::Contains("effects.yield_surface[1]: " + words(rh::surface_names(true, {"auto"}))));
    const auto co = run_cli("collapse --run --models xx");
    CHECK(co.code == 2);
    CHECK_THAT(co.err, Catch::Contains("effects.yield_surface[0]: " + words(rh::surface_names(true, {"auto"}))));
    const auto fo = run_cli("collapse --openfoam-model xx --openfoam never-written");
    CHECK(fo.code == 2);
    CHECK_THAT(fo.err, Catch::Contains("output.openfoam_model: " + words(rh::openfoam_surface_names())));
    CHECK(granvisc_evaluate(nullptr, "xx", 0, 0, nullptr, nullptr, 0, nullptr, nullptr, nullptr, nullptr, nullptr) ==
          2);
    CHECK(std::string(granvisc_last_error()) == words(rh::surface_names()));
    CHECK(std::string(granvisc_surface_names()) == rh::join_names(rh::surface_names()));
}
