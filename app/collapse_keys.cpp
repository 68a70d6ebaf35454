// granvisc collapse: its scene keys, each bound to the field it fills (a library struct's own
// field where there is one).
#include <limits>

#include "collapse_inputs.hpp"
#include "granvisc/rheology/params.hpp"

namespace granvisc::app {

void bind_collapse_keys(SceneBinder& b, CollapseInputs& in) {
    using scene::number_key, scene::integer_key, scene::string_key, scene::numbers_key, scene::names_key,
        scene::boolean_key;
    namespace rh = granvisc::rheology;
    const double inf = std::numeric_limits<double>::infinity();
    b.bind(string_key("geometry.case", {}, "preset: the paper's low cylinder, tall cylinder or ring", "--case",
                      {"cylinder-low", "cylinder-tall", "ring"}),
           &in.case_name);
    b.bind(string_key("geometry.shape", {}, "cylinder or ring (null: the preset's)", "--shape", {"cylinder", "ring"}),
           &in.shape, true);
    b.bind(number_key("geometry.h0", {}, "m", "initial height h0 (null: the preset's)", "--h0", 0, inf, true),
           &in.geometry.h0, true);
    b.bind(number_key("geometry.r0", {}, "m", "cylinder radius, or ring width, r0 (null: the preset's)", "--r0", 0, inf,
                      true),
           &in.geometry.r0, true);
    b.bind(number_key("geometry.r_inner", {}, "m", "inner radius of a ring (null: the preset's)", "--r-inner", 0, inf),
           &in.geometry.r_inner, true);
    b.bind(number_key("geometry.domain_r", {}, "m", "domain radius (null: the preset's)", "--domain-r", 0, inf, true),
           &in.geometry.domain_r, true);
    b.bind(number_key("geometry.domain_z", {}, "m", "domain height (null: the preset's)", "--domain-z", 0, inf, true),
           &in.geometry.domain_z, true);
    // gravity and the air's (collapse::CaseParam), their ranges checked by collapse::validate_ranges
    const auto bind_case_param = [&](const char* name) {
        const collapse::CaseParam& p = *collapse::find_case_param(name);
        b.bind(scene::param_key(p, {}), &collapse::field(p, in.c));
    };
    b.add_check([](const nlohmann::json& resolved) {
        collapse::CollapseCase c;  // the declared defaults, each in its range, under the scene's values
        for (const collapse::CaseParam* p = collapse::case_params_begin(); p != collapse::case_params_end(); ++p)
            if (const nlohmann::json* x = scene::value_at(resolved, p->key)) collapse::field(*p, c) = x->get<double>();
        collapse::validate_ranges(c);
    });
    bind_case_param("gravity");
    b.bind_material(in.c.sand, {"phi", "rho", "nu_min", "nu_max", "p_min", "strain_rate_floor", "grain_diameter",
                                "rho_s", "mu_s", "mu_2", "i_0", "mu_d", "mu_inf", "alpha_reg", "i_1n"});
    bind_case_param("air.rho");
    bind_case_param("air.nu");
    b.bind(names_key("effects.yield_surface", {}, "yield surfaces to run; auto: chosen from a coarse DP pilot run",
                     "--models", rh::surface_names(true, {"auto"})),
           &in.models);
    b.bind(number_key("effects.auto_tolerance", {}, "", "relative ||T_dev|| error that auto accepts from DP",
                      "--auto-tol", 0, 1, true, true),
           &in.auto_tolerance);
    b.bind(string_key(
               "effects.friction", {},
               "friction law: constant (mu = sin phi), mu_i (Jop et al. 2006) or mu_i_regularised (Barker & Gray 2017)",
               "--friction", rh::friction_law_names()),
           &in.friction);
    b.bind(string_key("effects.mn_calibration", {}, "k_MN: isochoric (eq. 34) or meridian (MN = MC at +-30 deg)",
                      "--mn-calibration", rh::mn_calibration_names()),
           &in.mn_calibration);
    b.bind(
        boolean_key("effects.inviscid_air", false, "neglect the air's viscous stress (eta_air = 0)", "--inviscid-air"),
        &in.inviscid_air);
    b.bind(names_key("effects.diagnostics", {}, "diagnostics to compute (the others are not)", "--diagnostics",
                     {"all", "none", "profiles", "vtk", "lode_field", "dissipation", "shear_bands", "stress_ratios"}),
           &in.diagnostics);
    b.bind(number_key("numerics.cell", {}, "m",
                      "cell size (a fraction such as 1/600 on the command line); divides the domain", "--cell", 0, inf,
                      true),
           &in.c.numerics.cell);
    b.bind(number_key("numerics.t_end", {}, "s", "end time", "--t-end", 0, inf, true), &in.c.numerics.t_end);
    b.bind(
        number_key("numerics.max_courant", {}, "", "advective Courant number limiting dt", "--max-courant", 0, 5, true),
        &in.c.numerics.max_courant);
    b.bind(number_key("numerics.max_dt", {}, "s", "largest time step", "--max-dt", 0, inf, true),
           &in.c.numerics.max_dt);
    b.bind(numbers_key("numerics.write_times", {}, "s", "profile/VTK output times (t_end is always added)",
                       "--write-times", 0, inf, true),
           &in.c.numerics.write_times);
    b.bind(string_key("numerics.linear_solver", {}, "CG preconditioner: multigrid, jacobi, or ldlt (direct)",
                      "--linear-solver", {"multigrid", "jacobi", "ldlt"}),
           &in.linear_solver);
    b.bind(
        string_key("numerics.advection", {}, "momentum advection: tvd (van Leer, second order) or upwind (first order)",
                   "--advection", {"tvd", "upwind"}),
        &in.advection);
    b.bind(string_key(
               "numerics.momentum_transport", {},
               "momentum transport form: advective (rho (v . grad) v from u^n) or conservative (rho v moved with the "
               "VOF's mass fluxes, in its sweeps)",
               "--momentum-transport", {"advective", "conservative"}),
           &in.momentum_transport);
    b.bind(
        string_key("numerics.wall_viscosity", {},
                   "viscosity at the corners on the no-slip walls (their friction): cell-mean (the adjacent cells') or "
                   "wall (the kernel at the wall's own shear rate and pressure: Coulomb-consistent)",
                   "--wall-viscosity", {"cell-mean", "wall"}),
        &in.wall_viscosity);
    b.bind(string_key("numerics.time_scheme", {},
                      "time discretisation: bdf2 (second order, variable step; the first step and the conservative "
                      "momentum transport's own moves are backward Euler) or euler (backward Euler)",
                      "--time-scheme", {"bdf2", "euler"}),
           &in.time_scheme);
    b.bind(integer_key("numerics.viscosity_corrections", {},
                       "Picard corrections of the lagged viscosity per step: eta re-evaluated at the step's new "
                       "velocity and the momentum system solved again",
                       "--viscosity-corrections", 0, 5),
           &in.settings.solver.viscosity_corrections);
    b.bind(number_key("numerics.rel_tol_momentum", {}, "", "relative residual of the momentum solve",
                      "--rel-tol-momentum", 0, 1, true, true),
           &in.settings.solver.momentum_solver.rel_tol);
    b.bind(number_key("numerics.rel_tol_pressure", {}, "", "relative residual of the pressure solve",
                      "--rel-tol-pressure", 0, 1, true, true),
           &in.settings.solver.pressure_solver.rel_tol);
    b.bind(integer_key("numerics.threads", {},
                       "threads (0: the cores other processes leave idle; results do not depend on it)", "--threads", 0,
                       256),
           &in.threads);
    b.bind(
        integer_key("numerics.max_steps", {},
                    "time steps per model run at most; a run that reaches it stops (exit 1) with its last good state",
                    "--max-steps", 1, 1e9),
        &in.settings.max_steps);
    b.bind(number_key("numerics.max_wall_s", {}, "s",
                      "wall time per model run at most (0: no limit); a run that reaches it stops (exit 1) with its "
                      "last good state",
                      "--max-wall", 0, inf),
           &in.settings.max_wall_s);
    b.bind(number_key("output.runout_threshold", {}, "m", "h(r) below which the deposit ends", "--runout-threshold", 0,
                      inf, true),
           &in.c.runout_threshold);
    b.bind(numbers_key("output.contour_levels", {}, "",
                       "deposit contours reported per run and compared between models, as fractions of h0",
                       "--contour-levels", 0, 1, true),
           &in.contour_levels);
    b.bind(number_key("output.lode_field_time", {}, "s", "time of the Lode-angle map (nearest output time)",
                      "--lode-field-time", 0, inf),
           &in.settings.lode_field_time);
    b.bind(string_key("output.vtk_format", {},
                      "fields as VTK XML image data (.vti, one .pvd time series per model) or legacy ASCII .vtk",
                      "--vtk-format", {"xml", "legacy"}),
           &in.vtk_format);
    b.bind(boolean_key("output.run", false, "simulate the case with granvisc's axisymmetric solver", "--run"), &in.run);
    b.bind(string_key("output.folder", nullptr, "output folder (created fresh; refused if it exists, unless --force)",
                      "--out"),
           &in.out, true);
    b.bind(boolean_key("output.force", false, "replace an existing output folder", "--force"), &in.force);
    b.bind(boolean_key("output.clean_staging", false,
                       "remove the staging folders (.NAME.tmp-PID-N beside --out) of runs that were killed; without it "
                       "they are named in a warning",
                       "--clean-staging"),
           &in.clean_staging);
    b.bind(boolean_key("output.json", false, "print one JSON summary on stdout instead of text", "--json"), &in.json);
    b.bind(string_key("output.openfoam", nullptr,
                      "write an OpenFOAM v1912 case of this description into DIR (run DIR/Allrun)", "--openfoam"),
           &in.openfoam, true);
    b.bind(string_key("output.openfoam_model", {}, "yield surface of the OpenFOAM case", "--model",
                      rh::openfoam_surface_names()),
           &in.model);
    b.bind(number_key("output.wedge_deg", {}, "deg", "OpenFOAM wedge opening angle (null: 5 deg; wedge domain only)",
                      "--wedge-deg", 0, 10, true),
           &in.wedge_deg, true);
    b.bind(string_key("output.openfoam_domain", {},
                      "OpenFOAM domain: wedge (axisymmetric), quarter (3D quarter of the column, two symmetry planes) "
                      "or slope (3D column on an inclined plane, half domain)",
                      "--openfoam-domain", {"wedge", "quarter", "slope"}),
           &in.domain);
    b.bind(
        string_key("output.decomposition", {}, "decomposePar method for --procs: simple (fewest cut faces) or scotch",
                   "--decomposition", {"simple", "scotch"}),
        &in.decomposition);
    b.bind(number_key("geometry.slope_deg", {}, "deg", "slope domain: inclination of the base plane (null: 15 deg)",
                      "--slope-deg", 0, 45, false, true),
           &in.slope_deg, true);
    b.bind(string_key("geometry.column", {},
                      "slope domain: the column, a cylinder of radius r0 or a box 2 r0 long "
                      "(null: cylinder)",
                      "--column", {"cylinder", "box"}),
           &in.column, true);
    b.bind(
        number_key("geometry.column_width", {}, "m",
                   "slope domain: width of a box column across the slope (null: 2 r0)", "--column-width", 0, inf, true),
        &in.foam.slope.column_width, true);
    b.bind(number_key("geometry.column_x", {}, "m",
                      "slope domain: the column's centre from the upslope wall (null: 1.5 r0)", "--column-x", 0, inf,
                      true),
           &in.foam.slope.column_x, true);
    b.bind(number_key("geometry.domain_x", {}, "m", "slope domain: length along the slope (null: column_x + 4.5 r0)",
                      "--domain-x", 0, inf, true),
           &in.foam.slope.length, true);
    b.bind(
        number_key("geometry.domain_y", {}, "m",
                   "slope domain: half width across the slope, symmetry plane y = 0 (null: 2 r0, a box's column_width)",
                   "--domain-y", 0, inf, true),
        &in.foam.slope.half_width, true);
    b.bind(integer_key("output.procs", {}, "OpenFOAM MPI processes for Allrun (decomposePar + mpirun)", "--procs", 1,
                       4096),
           &in.foam.procs);
    b.bind(string_key("output.solver", {}, "OpenFOAM solver", "--solver", {"interFoam", "multiphaseInterFoam"}),
           &in.solver);
    b.bind(
        string_key("output.openfoam_time_step", {},
                   "OpenFOAM time stepping: viscous-limit (momentum predictor, dt <= min(max_dt, 0.5 cell^2 / nu_max): "
                   "robust, tiny steps) or courant (no momentum predictor, dt by the Courant number and max_dt: "
                   "70x fewer steps at 10 mm cells, ~1000x at 1.67 mm)",
                   "--openfoam-time-step", {"viscous-limit", "courant"}),
        &in.openfoam_time_step);
}

}  // namespace granvisc::app
