// granvisc collapse: the library structs from the bound inputs (names to enums, degrees to
// radians, the preset's geometry under the geometry keys), every value checked before any
// computation.
#include <cmath>
#include <string>
#include <utility>

#include "cli_common.hpp"
#include "collapse_inputs.hpp"
#include "granvisc/io/quote.hpp"
#include "granvisc/scene/material_keys.hpp"

namespace granvisc::app {

namespace ax = granvisc::axisym;
namespace co = granvisc::collapse;
namespace rh = granvisc::rheology;

/// The case: the bound sand, air and numerics on the preset's geometry, then every geometry key
/// the scene (or a flag) set. Throws UsageError / invalid_argument.
co::CollapseCase make_case(const CollapseInputs& in) {
    auto given = [&](const char* path) { return SceneBinder::is_set(in.scene, path); };
    co::CollapseCase c = in.c;
    c.name = in.case_name;
    auto& g = c.geometry = co::preset(in.case_name).geometry;
    if (given("geometry.shape")) {
        g.shape = in.shape == "ring" ? co::Shape::ring : co::Shape::cylinder;  // the key allows these two
        if (g.shape == co::Shape::cylinder) g.r_inner = 0.0;                   // a ring preset's r_inner is a ring's
    }
    for (auto [path, field] : {std::pair{"geometry.h0", &co::Geometry::h0},
                               {"geometry.r0", &co::Geometry::r0},
                               {"geometry.r_inner", &co::Geometry::r_inner},
                               {"geometry.domain_r", &co::Geometry::domain_r},
                               {"geometry.domain_z", &co::Geometry::domain_z}})
        if (given(path)) g.*field = in.geometry.*field;
    c.sand.friction.law = parse_flag("--friction", [&] { return rh::friction_law_from_name(in.friction); });
    // the regularised law's I_1^N when not given; mu_d <= mu_s is left to co::validate below
    scene::default_i1n(in.scene, c.sand.friction);
    c.sand.mn_calibration = rh::mn_calibration_from_name(in.mn_calibration);  // a name the scene key allows
    co::validate(c);  // std::invalid_argument naming the field -> exit 2
    return c;
}

std::vector<rh::Surface> parse_models(const std::vector<std::string>& names) {
    std::vector<rh::Surface> v;
    for (const auto& m : names) {
        if (m == "auto") continue;  // resolved by the pilot run
        try {
            v.push_back(rh::surface_from_name(m, true));
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("--models: ") + e.what());
        }
    }
    return v;
}

ax::RunSettings make_settings(const CollapseInputs& in, bool have_out) {
    ax::RunSettings s = in.settings;
    s.air_viscous_stress = !in.inviscid_air;
    s.diagnostics = parse_flag("--diagnostics", [&] { return ax::DiagnosticSet::from_names(in.diagnostics); });
    if (!have_out) s.diagnostics.vtk = false;  // nowhere to write fields: do not compute them
    s.solver.momentum_solver.preconditioner =
        parse_flag("--linear-solver", [&] { return ax::preconditioner_from_string(in.linear_solver); });
    s.solver.pressure_solver.preconditioner = s.solver.momentum_solver.preconditioner;
    s.solver.advection = parse_flag("--advection", [&] { return ax::advection_scheme_from_string(in.advection); });
    s.solver.momentum_transport =
        parse_flag("--momentum-transport", [&] { return ax::momentum_transport_from_string(in.momentum_transport); });
    s.solver.wall_viscosity =
        parse_flag("--wall-viscosity", [&] { return ax::wall_viscosity_from_string(in.wall_viscosity); });
    s.solver.time_scheme = parse_flag("--time-scheme", [&] { return ax::time_scheme_from_string(in.time_scheme); });
    ax::validate(s.solver.momentum_solver);
    ax::validate(s.solver.pressure_solver);
    ax::validate(s);
    if (in.threads < 0) throw UsageError("--threads " + std::to_string(in.threads) + ": expected >= 0 (0: automatic)");
    return s;
}

/// Keys that only one way of running uses, refused where they would be ignored.
void refuse_ignored_keys(const CollapseInputs& in, const SceneBinder& b) {
    const bool foam = SceneBinder::is_set(in.scene, "output.openfoam");
    if (foam) {
        for (const char* path : {"effects.yield_surface", "output.folder", "output.clean_staging"})
            if (SceneBinder::is_set(in.scene, path) && b.changed(in.scene, path))
                throw UsageError(
                    std::string(b.schema().find(path)->flag) + " " + io::shown(scene::at(in.scene, path).dump()) +
                    ": not used by --openfoam (it writes one case: its surface is --model, its folder --openfoam)");
        return;
    }
    if (b.changed(in.scene, "output.openfoam_domain") && in.domain != "wedge")
        throw UsageError(
            "--openfoam-domain " + in.domain + (in.run ? " with --run" : "") +
            ": granvisc's own solver is axisymmetric; write the 3D case with --openfoam DIR and run its Allrun");
    for (const char* path :
         {"output.openfoam_model", "output.wedge_deg", "output.procs", "output.solver", "output.openfoam_time_step",
          "output.openfoam_domain", "output.decomposition", "geometry.slope_deg", "geometry.column",
          "geometry.column_width", "geometry.column_x", "geometry.domain_x", "geometry.domain_y"})
        if (b.changed(in.scene, path))
            throw UsageError(std::string(b.schema().find(path)->flag) + " " +
                             io::shown(scene::at(in.scene, path).dump()) +
                             ": an OpenFOAM setting, used only with --openfoam DIR");
}

}  // namespace granvisc::app
