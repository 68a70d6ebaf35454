// granvisc collapse: the study's parameters and the structs made from them (see inputs.hpp).
#include "granvisc/collapse/inputs.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "granvisc/axisym/solver_parameters.hpp"
#include "granvisc/rheology/material.hpp"
#include "granvisc/rheology/registry.hpp"

namespace granvisc::collapse {

namespace rh = granvisc::rheology;
using rh::Parameter;
using rh::ParamGroup;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

void append(std::vector<Parameter>& to, std::vector<Parameter> rows) {
    for (auto& p : rows) to.push_back(std::move(p));
}

Parameter in_group(Parameter p, ParamGroup g, const std::string& section = "") {
    p.in(g, section);
    return p;
}

}  // namespace

std::vector<Parameter> parameters(Inputs& in) {
    std::vector<Parameter> rows;
    rows.push_back(in_group(rh::text("case", in.case_name, "preset: the paper's low cylinder, tall cylinder or ring",
                                     {"cylinder-low", "cylinder-tall", "ring"}),
                            ParamGroup::geometry));
    append(rows, geometry_parameters(in.geometry));
    rows.push_back(gravity_parameter(in.c));
    append(rows,
           rh::select_parameters(rh::material_parameters(in.c.sand),
                                 {"phi", "rho", "nu_min", "nu_max", "p_min", "strain_rate_floor", "grain_diameter",
                                  "rho_s", "mu_s", "mu_2", "i_0", "mu_d", "mu_inf", "alpha_reg", "i_1n"}));
    append(rows, air_parameters(in.c.air));
    rows.push_back(in_group(rh::names("yield_surface", in.models, rh::surface_names(true, {"auto"}),
                                      "yield surfaces to run; auto: chosen from a coarse DP pilot run")
                                .named_by("--models"),
                            ParamGroup::effects));
    rows.push_back(in_group(
        rh::number("auto_tolerance", in.auto_tolerance, "", "relative ||T_dev|| error that auto accepts from DP")
            .range(0, 1, true, true)
            .named_by("--auto-tol"),
        ParamGroup::effects));
    append(rows, rh::effect_parameters(in.c.sand));
    rows.push_back(
        in_group(rh::boolean("inviscid_air", in.inviscid_air, "neglect the air's viscous stress (eta_air = 0)"),
                 ParamGroup::effects));
    rows.push_back(in_group(rh::names("diagnostics", in.diagnostics,
                                      {"all", "none", "profiles", "vtk", "lode_field", "dissipation", "shear_bands",
                                       "stress_ratios", "well_posedness"},
                                      "diagnostics to compute (the others are not)"),
                            ParamGroup::effects));
    append(rows, numerics_parameters(in.c.numerics));
    append(rows, axisym::solver_parameters(in.settings.solver));
    rows.push_back(
        in_group(rh::integer("threads", in.threads,
                             "threads (0: the cores other processes leave idle; results do not depend on it)")
                     .range(0, 256),
                 ParamGroup::numerics));
    const std::vector<Parameter> run = run_parameters(in.settings);
    append(rows, rh::select_parameters(run, {"max_steps", "max_wall_s", "checkpoint_every_s"}));
    rows.push_back(runout_threshold_parameter(in.c));
    rows.push_back(in_group(rh::numbers("contour_levels", in.contour_levels, "",
                                        "deposit contours reported per run and compared between models, as fractions "
                                        "of h0")
                                .range(0, 1, true),
                            ParamGroup::output));
    append(rows, rh::select_parameters(run, {"lode_field_time"}));
    rows.push_back(in_group(rh::text("vtk_format", in.vtk_format,
                                     "fields as VTK XML image data (.vti, one .pvd time series per model) or legacy "
                                     "ASCII .vtk",
                                     {"xml", "legacy"}),
                            ParamGroup::output));
    rows.push_back(in_group(rh::boolean("run", in.run, "simulate the case with granvisc's axisymmetric solver"),
                            ParamGroup::output));
    rows.push_back(
        in_group(rh::text("folder", in.out, "output folder (created fresh; refused if it exists, unless --force)")
                     .optional()
                     .named_by("--out"),
                 ParamGroup::output));
    rows.push_back(in_group(rh::boolean("force", in.force, "replace an existing output folder"), ParamGroup::output));
    rows.push_back(in_group(rh::boolean("clean_staging", in.clean_staging,
                                        "remove the staging folders (.NAME.tmp-PID-N beside --out) of runs that were "
                                        "killed, with the restart states --resume goes on from; without it they are "
                                        "named in a warning"),
                            ParamGroup::output));
    rows.push_back(
        in_group(rh::boolean("json", in.json, "print one JSON summary on stdout instead of text"), ParamGroup::output));
    return rows;
}

std::vector<Parameter> sweep_parameters(SweepInputs& in) {
    AspectSweepParams& p = in.params;
    return {
        in_group(rh::numbers("sweep_aspect", p.aspects, "",
                             "aspect ratios a = h0/r0 of a sweep over cylinders made from the case (null: no sweep); "
                             "each > 0, increasing")
                     .range(0, inf, true)
                     .optional(),
                 ParamGroup::sweep, "geometry"),
        in_group(rh::choice("sweep_held_fixed", p.held, "what the sweep keeps of the case: its volume or its r0")
                     .named_by("--sweep-hold"),
                 ParamGroup::sweep, "geometry"),
        in_group(rh::number("sweep_cells", p.cells, "", "sweep: cells per reference length (--sweep-cells-along)")
                     .range(2, 10000),
                 ParamGroup::sweep, "numerics"),
        in_group(rh::choice("sweep_cells_along", p.along,
                            "sweep: the reference length of the cell: h0, r0, or the shorter of the two"),
                 ParamGroup::sweep, "numerics"),
        in_group(
            rh::number("sweep_t_factor", p.t_factor, "", "sweep: t_end = factor x sqrt(h0/g)").range(0, 1000, true),
            ParamGroup::sweep, "numerics"),
        in_group(rh::integer("sweep_workers", in.workers,
                             "sweep: collapses run at the same time, each on --threads threads (0: the idle cores, one "
                             "thread each)")
                     .range(0, 256),
                 ParamGroup::sweep, "numerics"),
        in_group(rh::number("sweep_tol", p.tol, "",
                            "sweep: the change of the deposit (runout or body contour) against DP that matters")
                     .range(0, 1, true, true),
                 ParamGroup::sweep, "output"),
    };
}

CollapseCase make_case(const Inputs& in, const scene::Resolution& r) {
    CollapseCase c = in.c;
    c.name = in.case_name;
    Geometry& g = c.geometry = preset(in.case_name).geometry;
    if (r.set("geometry.shape")) {
        g.shape = in.geometry.shape;
        if (g.shape == Shape::cylinder) g.r_inner = 0.0;  // a ring preset's r_inner is a ring's
    }
    for (auto [path, field] : {std::pair{"geometry.h0", &Geometry::h0},
                               {"geometry.r0", &Geometry::r0},
                               {"geometry.r_inner", &Geometry::r_inner},
                               {"geometry.domain_r", &Geometry::domain_r},
                               {"geometry.domain_z", &Geometry::domain_z}})
        if (r.set(path)) g.*field = in.geometry.*field;
    // the law's orders named by key or flag, and the regularised law's I_1^N when not given
    scene::default_i1n(r, c.sand.friction);
    validate(c);
    return c;
}

std::vector<rh::Surface> named_surfaces(const std::vector<std::string>& names, bool& want_auto) {
    std::vector<rh::Surface> v;
    want_auto = false;
    for (const auto& m : names) {
        if (m == "auto") want_auto = true;  // resolved by the pilot run
        else v.push_back(rh::surface_from_name(m, true));
    }
    if (v.empty() && !want_auto) throw std::invalid_argument("--models: expected at least one of dp, mc, mn, auto");
    return v;
}

RunSettings make_settings(const Inputs& in, bool have_out) {
    RunSettings s = in.settings;
    s.air_viscous_stress = !in.inviscid_air;
    try {
        s.diagnostics = axisym::DiagnosticSet::from_names(in.diagnostics);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("--diagnostics: ") + e.what());
    }
    if (!have_out) s.diagnostics.vtk = false;  // nowhere to write fields: do not compute them
    validate(s);
    return s;
}

}  // namespace granvisc::collapse
