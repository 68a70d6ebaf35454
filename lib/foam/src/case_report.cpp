#include "granvisc/foam/case_report.hpp"

#include "granvisc/foam/domain.hpp"
#include "granvisc/io/number.hpp"
#include "granvisc/rheology/constants.hpp"
#include "granvisc/rheology/registry.hpp"

namespace granvisc::foam {

using nlohmann::json;

namespace {
double degrees(double rad) { return rad * 180.0 / rheology::pi; }
double case_max_delta_t(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    return max_delta_t(c.numerics.cell, c.sand.nu_max, c.numerics.max_dt, o);
}
}  // namespace

json case_report_json(const collapse::CollapseCase& c, const OpenfoamOptions& o, const WrittenCase& w) {
    const bool wedge = o.domain == Domain::wedge;
    json j = {{"case", c.name},
              {"dir", w.dir.string()},
              {"model", w.model},
              {"friction", rheology::to_string(c.sand.friction.law)},
              {"solver", w.solver},
              {"procs", o.procs},
              {"decomposition", rheology::name_of(o.decomposition)},
              {"domain", w.domain},
              {"cells", w.cells},
              {"wedge_deg", wedge ? json(degrees(o.wedge_angle)) : json(nullptr)},
              {"time_stepping", rheology::name_of(o.time_stepping)},
              {"cells_r", w.cells_r},
              {"cells_z", w.cells_z},
              {"cell", c.numerics.cell},
              {"write_interval", w.write_interval},
              {"max_delta_t", case_max_delta_t(c, o)},
              {"sand_volume_wedge", w.sand_volume_wedge},
              {"sand_volume", w.sand_volume},
              {"files", w.files},
              {"run", "cd " + w.dir.string() + " && ./Allrun"}};
    if (o.domain == Domain::slope)
        j["slope"] = {{"slope_deg", degrees(o.slope.slope)},  {"column", rheology::name_of(o.slope.column)},
                      {"column_width", o.slope.column_width}, {"column_x", o.slope.column_x},
                      {"domain_x", o.slope.length},           {"domain_y", o.slope.half_width}};
    if (!wedge) j["cells_xyz"] = {w.cells_x, w.cells_y, w.cells_z};
    return j;
}

std::string case_report_text(const collapse::CollapseCase& c, const OpenfoamOptions& o, const WrittenCase& w) {
    const std::string mesh = o.domain == Domain::wedge
                                 ? "wedge " + io::significant(degrees(o.wedge_angle)) + " deg, " +
                                       std::to_string(w.cells_r) + " x " + std::to_string(w.cells_z) + " cells"
                                 : w.domain + " domain, " + std::to_string(w.cells_x) + " x " +
                                       std::to_string(w.cells_y) + " x " + std::to_string(w.cells_z) + " cells";
    return "OpenFOAM case " + w.dir.string() + ": " + c.name + ", " + w.model + " (friction " +
           rheology::to_string(c.sand.friction.law) + "), " + w.solver + " on " + std::to_string(o.procs) +
           " process(es), " + mesh + ", time step " + rheology::name_of(o.time_stepping) + " (maxDeltaT " +
           io::significant(case_max_delta_t(c, o)) + " s), " + std::to_string(w.files.size()) + " files\nrun it: cd " +
           w.dir.string() + " && ./Allrun\n";
}

}  // namespace granvisc::foam
