#include "provenance.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

#include "granvisc/io/number.hpp"

#ifndef GRANVISC_COMMIT
#define GRANVISC_COMMIT "unknown (not a git checkout)"
#endif

namespace granvisc::app {

using nlohmann::json;

namespace {

using Units = std::vector<std::pair<const char*, const char*>>;

// One element-test report (element --tensor; each row of --table1).
const Units element_report = {{"p", "Pa"},
                              {"phi_deg", "deg"},
                              {"tensor.D[][]", "1/s"},
                              {"tensor.norm", "1/s"},
                              {"tensor.I1", "1/s"},
                              {"tensor.I2", "1/s^2"},
                              {"tensor.I3", "1/s^3"},
                              {"tensor.lode_angle_deg", "deg"},
                              {"tensor.trace_removed", "1/s"},
                              {"tensor.skew_norm_removed", "1/s"},
                              {"results[].eta", "Pa s"},
                              {"results[].eta_normD_over_p", "1"},
                              {"results[].tdev_norm_over_p", "1"},
                              {"results[].tdev_relative_to_dp", "1"},
                              {"results[].t_norm_over_p", "1"},
                              {"results[].t_table1_over_p", "1"},
                              {"results[].t_table1_relative_to_dp", "1"},
                              {"results[].T[][]", "Pa"},
                              {"results[].yield_residual", "1"},
                              {"results[].nu", "m^2/s"},
                              {"results[].mu", "1"},
                              {"results[].mn_yield_residual", "1"},
                              {"results[].non_alignment_deg", "deg"},
                              {"results[].flow_rule_angle_deg", "deg"},
                              {"auto.lode_bound_deg", "deg"},
                              {"auto.stress_error_mc_vs_dp", "1"},
                              {"auto.stress_error_mn_vs_dp", "1"},
                              {"auto.tolerance", "1"}};

const Units element_other = {{"lode_sweep[].theta_deg", "deg"},
                             {"lode_sweep[].vm", "1"},
                             {"lode_sweep[].dp", "1"},
                             {"lode_sweep[].mc", "1"},
                             {"lode_sweep[].mn", "1"},
                             {"lode_sweep[].barodesy", "1"},
                             {"effects.viscosity_cap[]", "m^2/s"},
                             {"effects.i_1n", "1"}};

const Units element_batch = {
    {"rows", "count"}, {"rows_with_trace", "count"}, {"bad_rows[].row", "count"}, {"bad_rows[].line", "count"}};

const Units shallow_common = {{"params.slope_deg", "deg"},
                              {"params.depth", "m"},
                              {"params.gravity", "m/s^2"},
                              {"params.rho", "kg/m^3"},
                              {"params.rho_s", "kg/m^3"},
                              {"params.grain_diameter", "m"},
                              {"params.mu_s", "1"},
                              {"params.mu_2", "1"},
                              {"params.i_0", "1"},
                              {"params.nu_min", "m^2/s"},
                              {"params.nu_max", "m^2/s"},
                              {"params.width_ratio", "1"},
                              {"params.length_factor", "1"},
                              {"params.shallow_eps_max", "1"},
                              {"options.nz", "count"},
                              {"options.nx", "count"},
                              {"options.rtol", "1"},
                              {"options.atol", "1"},
                              {"options.steady_tol", "1"},
                              {"options.max_steps", "count"},
                              {"options.x_stretch", "1"},
                              {"options.transient_steady_tol", "1"},
                              {"options.stations", "count"},
                              {"options.flow_floor", "1"},
                              {"options.lode_bin_deg", "deg"},
                              {"effects.viscosity_cap[]", "m^2/s"},
                              {"runs[].stats.steps", "count"},
                              {"runs[].stats.residual_evals", "count"},
                              {"runs[].stats.jacobian_evals", "count"},
                              {"runs[].stats.nonlinear_iters", "count"},
                              {"runs[].stats.linear_iters", "count"},
                              {"runs[].stats.nonlinear_conv_fails", "count"},
                              {"runs[].stats.error_test_fails", "count"},
                              {"runs[].stats.last_order", "count"},
                              {"runs[].steps", "count"},
                              {"runs[].wall_s", "s"},
                              {"runs[].capped_faces", "count"},
                              {"runs[].lode_max_deg", "deg"},
                              {"runs[].t_steady", "s"}};

const Units shallow_1d = {{"bagnold_inertial_number", "1"},
                          {"runs[].nz", "count"},
                          {"runs[].error_max_rel", "1"},
                          {"runs[].surface_velocity", "m/s"},
                          {"runs[].surface_velocity_exact", "m/s"},
                          {"runs[].basal_shear_stress", "Pa"}};

const Units shallow_q2d = {{"lode_exponent", "1"},
                           {"lode_exponent_all_eps", "1"},
                           {"eps_threshold", "1"},
                           {"tol", "1"},
                           {"fit_eps_max", "1"},
                           {"wall_s", "s"},
                           {"threads", "count"},
                           {"runs[].eps", "1"},
                           {"runs[].lode_signed_deg", "deg"},
                           {"runs[].lode_eq45_deg", "deg"},
                           {"runs[].lode_eq45_printed_deg", "deg"},
                           {"runs[].lode_max_at.x", "m"},
                           {"runs[].lode_max_at.x_over_L", "1"},
                           {"runs[].lode_max_at.z_over_h", "1"},
                           {"runs[].dissipation_fraction_lode_5deg", "1"},
                           {"runs[].dissipation_histogram[].theta_lo_deg", "deg"},
                           {"runs[].dissipation_histogram[].theta_hi_deg", "deg"},
                           {"runs[].dissipation_histogram[].power_W", "W"},
                           {"runs[].froude_inlet", "1"},
                           {"runs[].froude_outlet", "1"},
                           {"runs[].depth_out", "m"},
                           {"runs[].mean_velocity_out", "m/s"},
                           {"runs[].basal_shear_stress_out", "Pa"},
                           {"runs[].flux_rel_diff_vs_dp", "1"},
                           {"runs[].basal_shear_rel_diff_vs_dp", "1"},
                           {"runs[].steady_rate", "1/s"},
                           {"runs[].stations[].x", "m"},
                           {"runs[].stations[].width_ratio", "1"},
                           {"runs[].stations[].depth", "m"},
                           {"runs[].stations[].mean_velocity", "m/s"},
                           {"runs[].stations[].surface_velocity", "m/s"},
                           {"runs[].stations[].basal_shear_stress", "Pa"},
                           {"runs[].stations[].lode_max_deg", "deg"},
                           {"auto[].lode_bound_deg", "deg"},
                           {"auto[].stress_error_mc_vs_dp", "1"},
                           {"auto[].stress_error_mn_vs_dp", "1"},
                           {"auto[].tolerance", "1"},
                           {"auto[].eps", "1"},
                           {"auto[].dissipation_lode_q95_deg", "deg"}};

// The case (collapse without --run, and case_parameters of a run).
const Units collapse_case = {{"aspect_ratio", "1"},
                             {"cell", "m"},
                             {"cells_r", "count"},
                             {"cells_z", "count"},
                             {"domain_r", "m"},
                             {"domain_z", "m"},
                             {"friction.mu", "1"},
                             {"friction.mu_s", "1"},
                             {"friction.mu_2", "1"},
                             {"friction.i_0", "1"},
                             {"friction.mu_d", "1"},
                             {"friction.mu_inf", "1"},
                             {"friction.alpha_reg", "1"},
                             {"friction.i_1n", "1"},
                             {"friction.grain_diameter", "m"},
                             {"friction.rho_s", "kg/m^3"},
                             {"gravity", "m/s^2"},
                             {"h0", "m"},
                             {"lube_runout", "m"},
                             {"max_courant", "1"},
                             {"max_dt", "s"},
                             {"nu_air", "m^2/s"},
                             {"nu_max", "m^2/s"},
                             {"nu_min", "m^2/s"},
                             {"phi_deg", "deg"},
                             {"r0", "m"},
                             {"r_inner", "m"},
                             {"rho_air", "kg/m^3"},
                             {"rho_sand", "kg/m^3"},
                             {"runout_threshold", "m"},
                             {"sand_volume", "m^3"},
                             {"t_end", "s"},
                             {"write_times[]", "s"},
                             {"p_min", "Pa"},
                             {"strain_rate_floor", "1/s"}};

const Units collapse_run = {{"cell", "m"},
                            {"lube_runout", "m"},
                            {"threads", "count"},
                            {"viscosity_corrections", "count"},
                            {"auto.lode_bound_deg", "deg"},
                            {"auto.pilot.cell", "m"},
                            {"auto.pilot.dissipation_fraction_lode_5deg", "1"},
                            {"auto.pilot.steps", "count"},
                            {"auto.pilot.wall_s", "s"},
                            {"auto.stress_error_mc_vs_dp", "1"},
                            {"auto.stress_error_mn_vs_dp", "1"},
                            {"auto.tolerance", "1"},
                            {"runs[].contours[].h", "m"},
                            {"runs[].contours[].r", "m"},
                            {"runs[].deposit_difference.contours[].h", "m"},
                            {"runs[].deposit_difference.contours[].change", "1"},
                            {"runs[].deposit_difference.height", "1"},
                            {"runs[].deposit_difference.runout", "1"},
                            {"runs[].deposit_difference.volume", "1"},
                            {"runs[].dissipation.edges_deg[]", "deg"},
                            {"runs[].dissipation.energy_J[]", "J"},
                            {"runs[].dissipation_fraction_lode_5deg", "1"},
                            {"runs[].dt_max", "s"},
                            {"runs[].dt_mean", "s"},
                            {"runs[].dt_min", "s"},
                            {"runs[].final_height", "m"},
                            {"runs[].max_alpha_excess", "1"},
                            {"runs[].max_courant", "1"},
                            {"runs[].momentum_iterations_per_step", "count"},
                            {"runs[].pressure_iterations_per_step", "count"},
                            {"runs[].rejected_steps", "count"},
                            {"runs[].relative_runout", "1"},
                            {"runs[].runout", "m"},
                            {"runs[].snapshots[].fast_area", "m^2"},
                            {"runs[].snapshots[].isochoric_area", "m^2"},
                            {"runs[].snapshots[].final_height", "m"},
                            {"runs[].snapshots[].runout", "m"},
                            {"runs[].snapshots[].shear_band_area", "m^2"},
                            {"runs[].snapshots[].stress_ratios.cells", "count"},
                            {"runs[].snapshots[].stress_ratios.mc_dp.max", "1"},
                            {"runs[].snapshots[].stress_ratios.mc_dp.min", "1"},
                            {"runs[].snapshots[].stress_ratios.mc_dp.p99", "1"},
                            {"runs[].snapshots[].stress_ratios.mn_dp.max", "1"},
                            {"runs[].snapshots[].stress_ratios.mn_dp.min", "1"},
                            {"runs[].snapshots[].stress_ratios.mn_dp.p99", "1"},
                            {"runs[].snapshots[].t", "s"},
                            {"runs[].stage_wall_s.diagnostics", "s"},
                            {"runs[].stage_wall_s.interface", "s"},
                            {"runs[].stage_wall_s.momentum", "s"},
                            {"runs[].stage_wall_s.projection", "s"},
                            {"runs[].stage_wall_s.properties", "s"},
                            {"runs[].stage_wall_s.advection", "s"},
                            {"runs[].steps", "count"},
                            {"runs[].t_reached", "s"},
                            {"runs[].transport_limited", "count"},
                            {"runs[].sand_beyond_deposit", "1"},
                            {"runs[].volume_error", "1"},
                            {"runs[].wall_s", "s"},
                            {"vtk.nonfinite[].t", "s"},
                            {"vtk.nonfinite[].cells", "count"}};

// collapse --sweep-aspect (lib/collapse/aspect_sweep_report.hpp).
const Units collapse_sweep = {{"base_volume", "m^3"},
                              {"base_r0", "m"},
                              {"cells", "1"},
                              {"tol", "1"},
                              {"t_factor", "1"},
                              {"settle_fraction", "1"},
                              {"contour_levels[]", "1"},
                              {"a_threshold", "1"},
                              {"a_threshold_runout", "1"},
                              {"a_threshold_body", "1"},
                              {"regime.lube_break", "1"},
                              {"regime.lube_slope_below", "1"},
                              {"regime.lube_slope_above", "1"},
                              {"regime.slopes[].below", "1"},
                              {"regime.slopes[].above", "1"},
                              {"wall_s", "s"},
                              {"workers", "count"},
                              {"threads_per_run", "count"},
                              {"points[].a", "1"},
                              {"points[].h0", "m"},
                              {"points[].r0", "m"},
                              {"points[].cell", "m"},
                              {"points[].cells_r", "count"},
                              {"points[].cells_z", "count"},
                              {"points[].domain_r", "m"},
                              {"points[].domain_z", "m"},
                              {"points[].t_end", "s"},
                              {"points[].lube_runout", "m"},
                              {"points[].lube_relative_runout", "1"},
                              {"points[].lube_final_height", "m"},
                              {"points[].shape_difference", "1"},
                              {"points[].runout_difference", "1"},
                              {"points[].body_difference", "1"},
                              {"points[].auto.lode_bound_deg", "deg"},
                              {"points[].runs[].runout", "m"},
                              {"points[].runs[].relative_runout", "1"},
                              {"points[].runs[].runout_vs_lube", "1"},
                              {"points[].runs[].final_height", "m"},
                              {"points[].runs[].final_height_over_r0", "1"},
                              {"points[].runs[].final_height_vs_lube", "1"},
                              {"points[].runs[].contours[].h", "m"},
                              {"points[].runs[].contours[].r", "m"},
                              {"points[].runs[].front_moved_after_settle", "1"},
                              {"points[].runs[].dissipation_fraction_lode_5deg", "1"},
                              {"points[].runs[].volume_error", "1"},
                              {"points[].runs[].steps", "count"},
                              {"points[].runs[].wall_s", "s"},
                              {"points[].runs[].deposit_difference.runout", "1"},
                              {"points[].runs[].deposit_difference.volume", "1"},
                              {"points[].runs[].deposit_difference.height", "1"},
                              {"points[].runs[].deposit_difference.contours[].h", "m"},
                              {"points[].runs[].deposit_difference.contours[].change", "1"}};
const Units collapse_openfoam = {{"cell", "m"},
                                 {"cells_r", "count"},
                                 {"cells_z", "count"},
                                 {"max_delta_t", "s"},
                                 {"procs", "count"},
                                 {"cells", "count"},
                                 {"sand_volume_wedge", "m^3"},
                                 {"sand_volume", "m^3"},
                                 {"wedge_deg", "deg"},
                                 {"write_interval", "s"},
                                 {"cells_xyz[]", "count"},
                                 {"slope.slope_deg", "deg"},
                                 {"slope.column_width", "m"},
                                 {"slope.column_x", "m"},
                                 {"slope.domain_x", "m"},
                                 {"slope.domain_y", "m"}};

void add(json& u, const Units& list, const std::string& prefix = "") {
    for (const auto& [path, unit] : list) u[prefix + path] = unit;
}

void denoise_all(json& j) {
    if (j.is_number_float()) j = io::denoise(j.get<double>());
    else if (j.is_structured())
        for (auto& x : j) denoise_all(x);
}

}  // namespace

json provenance() { return {{"version", GRANVISC_VERSION}, {"commit", GRANVISC_COMMIT}}; }

json units(const std::string& d) {
    json u = json::object();
    if (d == "element") {
        add(u, element_report);
        add(u, element_report, "rows[].");
        add(u, element_other);
    } else if (d == "element-batch") {
        add(u, element_batch);
    } else if (d == "shallow-1d") {
        add(u, shallow_common);
        add(u, shallow_1d);
    } else if (d == "shallow-quasi2d") {
        add(u, shallow_common);
        add(u, shallow_q2d);
    } else if (d == "collapse") {
        add(u, collapse_run);
        add(u, collapse_case, "case_parameters.");
    } else if (d == "collapse-sweep") {
        add(u, collapse_sweep);
    } else if (d == "collapse-case") {
        add(u, collapse_case);
    } else if (d == "collapse-openfoam") {
        add(u, collapse_openfoam);
    } else {
        throw std::logic_error("units: unknown document " + d);
    }
    return u;
}

json described(json doc, const std::string& document, const json& scene) {
    denoise_all(doc);
    doc["granvisc"] = provenance();
    doc["document"] = document;
    doc["units"] = units(document);
    if (!scene.is_null()) doc["scene"] = scene;
    return doc;
}

}  // namespace granvisc::app
