// granvisc foam: the report of a written case (case_report.hpp) on a hand-made WrittenCase: the
// JSON's keys and values, null wedge_deg and the slope and cells_xyz keys for a 3D domain, and
// the text's line with the mesh of each domain.
#include <catch2/catch.hpp>

#include <string>

#include "granvisc/foam/case_report.hpp"
#include "granvisc/rheology/constants.hpp"

using namespace granvisc;

namespace {
foam::WrittenCase written_wedge() {
    foam::WrittenCase w;
    w.dir = "out/case";
    w.files = {"system/controlDict", "Allrun"};
    w.model = "granularDruckerPrager";
    w.solver = "interFoam";
    w.domain = "wedge";
    w.cells_r = 80;
    w.cells_z = 30;
    w.cells = 2400;
    w.write_interval = 0.05;
    w.sand_volume_wedge = 1e-3;
    w.sand_volume = 1.1e-3;
    return w;
}
}  // namespace

TEST_CASE("case report: the wedge case's keys hold what was written, the options and the case", "[foam]") {
    collapse::CollapseCase c = collapse::preset("cylinder-low");
    c.numerics.cell = 5e-3;
    foam::OpenfoamOptions o;
    o.procs = 2;
    o.wedge_angle = 3 * rheology::pi / 180;
    const foam::WrittenCase w = written_wedge();
    const nlohmann::json j = foam::case_report_json(c, o, w);
    CHECK(j["case"] == "cylinder-low");
    CHECK(j["dir"] == "out/case");
    CHECK(j["model"] == "granularDruckerPrager");
    CHECK(j["friction"] == "constant");
    CHECK(j["solver"] == "interFoam");
    CHECK(j["procs"] == 2);
    CHECK(j["decomposition"] == "simple");
    CHECK(j["domain"] == "wedge");
    CHECK(j["cells"] == 2400);
    CHECK(j["wedge_deg"].get<double>() == Approx(3).epsilon(1e-15));
    CHECK(j["time_stepping"] == "viscous-limit");
    CHECK(j["cells_r"] == 80);
    CHECK(j["cells_z"] == 30);
    CHECK(j["cell"] == 5e-3);
    CHECK(j["write_interval"] == 0.05);
    CHECK(j["max_delta_t"] == foam::max_delta_t(c.numerics.cell, c.sand.nu_max, c.numerics.max_dt, o));
    CHECK(j["sand_volume_wedge"] == 1e-3);
    CHECK(j["sand_volume"] == 1.1e-3);
    CHECK(j["files"] == nlohmann::json({"system/controlDict", "Allrun"}));
    CHECK(j["run"] == "cd out/case && ./Allrun");
    CHECK(!j.contains("slope"));
    CHECK(!j.contains("cells_xyz"));
    CHECK(j.size() == 20);
    const std::string t = foam::case_report_text(c, o, w);
    CHECK(t.rfind("OpenFOAM case out/case: cylinder-low, granularDruckerPrager (friction constant), interFoam on 2 "
                  "process(es), wedge 3 deg, 80 x 30 cells, time step viscous-limit (maxDeltaT ",
                  0) == 0);
    CHECK(t.find(" s), 2 files\nrun it: cd out/case && ./Allrun\n") != std::string::npos);
}

TEST_CASE("case report: a 3D domain has no wedge angle, its cells in x, y, z and the slope's scene", "[foam]") {
    collapse::CollapseCase c = collapse::preset("cylinder-low");
    foam::OpenfoamOptions o;
    o.domain = foam::Domain::slope;
    o.slope.slope = 20 * rheology::pi / 180;
    o.slope.column = foam::ColumnShape::box;
    o.slope.column_width = 0.4;
    o.slope.column_x = 0.3;
    o.slope.length = 1.2;
    o.slope.half_width = 0.4;
    foam::WrittenCase w = written_wedge();
    w.domain = "slope";
    w.cells_x = 120;
    w.cells_y = 40;
    w.cells_z = 30;
    const nlohmann::json j = foam::case_report_json(c, o, w);
    CHECK(j["wedge_deg"].is_null());
    CHECK(j["cells_xyz"] == nlohmann::json({120, 40, 30}));
    REQUIRE(j.contains("slope"));
    CHECK(j["slope"]["slope_deg"].get<double>() == Approx(20).epsilon(1e-15));
    CHECK(j["slope"]["column"] == "box");
    CHECK(j["slope"]["column_width"] == 0.4);
    CHECK(j["slope"]["column_x"] == 0.3);
    CHECK(j["slope"]["domain_x"] == 1.2);
    CHECK(j["slope"]["domain_y"] == 0.4);
    CHECK(foam::case_report_text(c, o, w).find(", slope domain, 120 x 40 x 30 cells, ") != std::string::npos);
    o.domain = foam::Domain::quarter;
    w.domain = "quarter";
    const nlohmann::json q = foam::case_report_json(c, o, w);
    CHECK(!q.contains("slope"));
    CHECK(q["cells_xyz"] == nlohmann::json({120, 40, 30}));
}
