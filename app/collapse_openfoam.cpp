// granvisc collapse --openfoam DIR: the OpenFOAM case of the same description (granvisc::foam).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "collapse_inputs.hpp"
#include "granvisc/rheology/constants.hpp"
#include "granvisc/foam/case_report.hpp"
#include "granvisc/foam/case_writer.hpp"
#include "provenance.hpp"
#include "scene_cli.hpp"

namespace granvisc::app {

namespace {

namespace co = granvisc::collapse;
namespace rh = granvisc::rheology;

/// The OpenFOAM domain and its keys; refuses keys that the chosen domain does not use.
granvisc::foam::OpenfoamOptions domain_options(const CollapseInputs& in) {
    namespace gf = granvisc::foam;
    auto given = [&](const char* path) { return SceneBinder::is_set(in.scene, path); };
    gf::OpenfoamOptions fo = in.foam;  // procs and the slope lengths, bound to their keys
    fo.domain = parse_flag("--openfoam-domain", [&] { return gf::parse_domain(in.domain); });
    if (given("output.wedge_deg") && fo.domain != gf::Domain::wedge)
        throw UsageError("--wedge-deg " + fmt(in.wedge_deg) + ": the " + gf::domain_name(fo.domain) +
                         " domain is 3D, it has no wedge (expected --openfoam-domain wedge)");
    for (const char* key : {"geometry.slope_deg", "geometry.column", "geometry.column_width", "geometry.column_x",
                            "geometry.domain_x", "geometry.domain_y"})
        if (given(key) && fo.domain != gf::Domain::slope)
            throw UsageError(std::string(key) + ": a key of the slope domain, expected --openfoam-domain slope (not " +
                             gf::domain_name(fo.domain) + ")");
    fo.slope.column = parse_flag("--column", [&] { return gf::parse_column_shape(in.column); });
    if (given("geometry.column_width") && fo.slope.column != gf::ColumnShape::box)
        throw UsageError("--column-width " + fmt(in.foam.slope.column_width) +
                         " m: the width of a box column, expected --column box");
    if (given("geometry.slope_deg")) fo.slope.slope = in.slope_deg * rheology::pi / 180.0;
    fo.decomposition = parse_flag("--decomposition", [&] { return gf::parse_decomposition(in.decomposition); });
    return fo;
}

}  // namespace

void write_openfoam_case(co::CollapseCase c, const CollapseInputs& in) {
    if (in.run) throw UsageError("--openfoam and --run: choose one (the OpenFOAM case runs with its ./Allrun)");
    const std::vector<std::string> known = rh::openfoam_surface_names();  // the surfaces with a plug-in model
    if (std::find(known.begin(), known.end(), in.model) == known.end())
        throw UsageError("--model: " + rh::unknown_name_message("yield surface", in.model, known));
    c.sand.surface = rh::surface_from_name(in.model, true);
    granvisc::foam::OpenfoamOptions fo = domain_options(in);
    if (SceneBinder::is_set(in.scene, "output.wedge_deg")) fo.wedge_angle = in.wedge_deg * rheology::pi / 180.0;
    fo.solver = granvisc::foam::parse_solver(in.solver);
    fo.time_stepping = granvisc::foam::parse_time_stepping(in.openfoam_time_step);
    if (in.dry_run) {
        granvisc::foam::validate_for_openfoam(c, fo);
        dry_run_stop(true);
        return;
    }
    const granvisc::foam::WrittenCase w = granvisc::foam::write_case(
        c, fo, in.openfoam, in.force,
        {{"granvisc-scene.json", in.scene.dump(2) + "\n"},
         {"granvisc.json", described({{"case", c.name}}, "collapse-openfoam", in.scene).dump(2) + "\n"}});
    fo = granvisc::foam::with_defaults(fo, c);
    if (in.json) print_json(described(granvisc::foam::case_report_json(c, fo, w), "collapse-openfoam", in.scene));
    else std::cout << granvisc::foam::case_report_text(c, fo, w);
}

}  // namespace granvisc::app
