// granvisc foam: the OpenFOAM case's parameters (see inputs.hpp).
#include "granvisc/foam/inputs.hpp"

#include <limits>

#include "granvisc/rheology/registry.hpp"

namespace granvisc::foam {

std::vector<rheology::Parameter> parameters(Inputs& in) {
    namespace rh = granvisc::rheology;
    constexpr double inf = std::numeric_limits<double>::infinity();
    OpenfoamOptions& o = in.options;
    SlopeScene& sl = o.slope;
    std::vector<rh::Parameter> rows = {
        rh::text("openfoam", in.folder, "write an OpenFOAM v1912 case of this description into DIR (run DIR/Allrun)")
            .optional(),
        rh::choice(
            "openfoam_model", in.model, rh::openfoam_surface_names(),
            [](rh::Surface s) { return std::string(rh::short_name(s)); },
            [](const std::string& s) { return rh::surface_from_name(s, true); },
            "yield surface of the OpenFOAM case (--models: those of --run)"),
        rh::angle("wedge", o.wedge_angle, "OpenFOAM wedge opening angle (null: 5 deg; wedge domain only)")
            .range(0, 10, true)
            .optional(),
        rh::choice("openfoam_domain", o.domain,
                   "OpenFOAM domain: wedge (axisymmetric), quarter (3D quarter of the column, two symmetry planes) or "
                   "slope (3D column on an inclined plane, half domain)"),
        rh::choice("decomposition", o.decomposition,
                   "decomposePar method for --procs: simple (fewest cut faces) or scotch"),
        rh::angle("slope", sl.slope, "slope domain: inclination of the base plane (null: 15 deg)")
            .range(0, 45, false, true)
            .optional()
            .in(rh::ParamGroup::openfoam, "geometry"),
        rh::choice("column", sl.column,
                   "slope domain: the column, a cylinder of radius r0 or a box 2 r0 long (null: cylinder)")
            .optional()
            .in(rh::ParamGroup::openfoam, "geometry"),
        rh::number("column_width", sl.column_width, "m",
                   "slope domain: width of a box column across the slope (null: 2 r0)")
            .range(0, inf, true)
            .optional()
            .in(rh::ParamGroup::openfoam, "geometry"),
        rh::number("column_x", sl.column_x, "m",
                   "slope domain: the column's centre from the upslope wall (null: 1.5 r0)")
            .range(0, inf, true)
            .optional()
            .in(rh::ParamGroup::openfoam, "geometry"),
        rh::number("domain_x", sl.length, "m", "slope domain: length along the slope (null: column_x + 4.5 r0)")
            .range(0, inf, true)
            .optional()
            .in(rh::ParamGroup::openfoam, "geometry"),
        rh::number("domain_y", sl.half_width, "m",
                   "slope domain: half width across the slope, symmetry plane y = 0 (null: 2 r0, a box's "
                   "column_width)")
            .range(0, inf, true)
            .optional()
            .in(rh::ParamGroup::openfoam, "geometry"),
        rh::integer("procs", o.procs, "OpenFOAM MPI processes for Allrun (decomposePar + mpirun)").range(1, 4096),
        rh::choice("solver", o.solver, "OpenFOAM solver"),
        rh::choice(
            "openfoam_time_step", o.time_stepping,
            "OpenFOAM time stepping: viscous-limit (momentum predictor, dt <= min(max_dt, 0.5 cell^2 / nu_max): "
            "robust, tiny steps) or courant (no momentum predictor, dt by the Courant number and max_dt: 70x fewer "
            "steps at 10 mm cells, ~1000x at 1.67 mm)"),
    };
    for (auto& p : rows)
        if (p.section.empty()) p.in(rh::ParamGroup::openfoam);
    return rows;
}

}  // namespace granvisc::foam
