// Every registered yield surface through every command that takes surfaces by name: element,
// shallow, collapse --run (one coarse step) and collapse --openfoam. A surface registered in
// registry.hpp but missing from one of them fails here.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

#include "granvisc/rheology/registry.hpp"
#include "run_cli.hpp"

using granvisc::test::run_cli;
using nlohmann::json;
namespace rh = granvisc::rheology;

TEST_CASE("registered surfaces: each runs in element, shallow, collapse --run and collapse --openfoam",
          "[cli][registry]") {
    const auto tmp = std::filesystem::temp_directory_path() / ("granvisc-registry-" + std::to_string(::getpid()));
    std::filesystem::remove_all(tmp);
    std::filesystem::create_directories(tmp);
    for (const rh::SurfaceInfo& e : rh::surface_registry) {
        const std::string name = e.name;
        INFO("surface " << name);
        const auto el = run_cli("element --tensor '-2 1 1 0 0 0' --models " + name + " --tau-y 1 --json");
        CHECK(el.code == 0);
        if (el.code == 0) CHECK(json::parse(el.out)["results"][0]["model"] == name);
        if (!e.granular) {  // the solvers and OpenFOAM take pressure-dependent surfaces only
            const auto r = run_cli("collapse --run --models " + name);
            CHECK(r.code == 2);
            CHECK_THAT(r.err, Catch::Contains("\"" + name + "\""));
            continue;
        }
        const auto sh = run_cli("shallow --eps 0.05 --models dp," + name + " --nz 8 --stations 5 --json");
        CHECK(sh.code == 0);
        const auto co = run_cli(
            "collapse --run --case cylinder-low --cell 0.02 --t-end 0.002 --max-dt 0.002 --threads 1 "
            "--diagnostics profiles --models " +
            name + " --json");
        CHECK(co.code == 0);
        if (co.code == 0) CHECK(json::parse(co.out)["runs"][0]["model"] == name);
        const auto dir = tmp / ("foam-" + name);
        const auto fo =
            run_cli("collapse --case cylinder-low --cell 0.02 --model " + name + " --openfoam '" + dir.string() + "'");
        CHECK(fo.code == 0);
        CHECK_THAT(granvisc::test::slurp(dir / "constant" / "transportProperties"), Catch::Contains(e.openfoam_model));
    }
    std::filesystem::remove_all(tmp);
}
