// granvisc shallow: the inclined-layer flow on SUNDIALS IDA (issue 3) - the 1D mode against
// Bagnold, and the quasi-2D epsilon sweep: does the yield surface matter for this flow?
//
// Parses options into the solver1d parameter structs, calls granvisc::solver1d, prints text
// (default) or one JSON document (--json), draws max|theta| against epsilon with --svg. No
// physics here. Angles in degrees at the command line only (_deg), radians inside.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/plot/svg.hpp"
#include "granvisc/solver1d/layer1d.hpp"
#include "granvisc/solver1d/sweep.hpp"
#include "subcommands.hpp"

namespace granvisc::app {

namespace {

namespace rh = granvisc::rheology;
namespace s1 = granvisc::solver1d;
using nlohmann::json;
constexpr double deg = rh::pi / 180.0;

struct ShallowOptions {
    std::string mode = "quasi2d";
    std::string eps = "0.005,0.01,0.02,0.05,0.1,0.2,0.5";
    std::string models = "dp,mc,mn";
    std::string width_shape = "exponential";
    std::string mn_calibration = "isochoric";
    double slope_deg = 25.0;
    s1::LayerParams layer;
    s1::SpreadingParams spread;
    s1::MarchOptions march;
    s1::Layer1dOptions one_d;
    s1::SweepParams sweep;
    std::string svg;
    bool json = false, force = false;
};

rh::Surface surface_from(const std::string& s) {
    if (s == "dp") return rh::Surface::drucker_prager;
    if (s == "mc") return rh::Surface::mohr_coulomb;
    if (s == "mn") return rh::Surface::matsuoka_nakai;
    throw UsageError("--models: '" + s + "' is not a model; expected a list of dp, mc, mn");
}

json stats_json(const s1::IdaStats& st) {
    return {{"steps", st.steps},
            {"residual_evals", st.residual_evals},
            {"jacobian_evals", st.jacobian_evals},
            {"nonlinear_iters", st.nonlinear_iters},
            {"nonlinear_conv_fails", st.nonlinear_conv_fails},
            {"error_test_fails", st.error_test_fails},
            {"last_order", st.last_order}};
}

json params_json(const ShallowOptions& o) {
    const auto& v = o.layer.viscosity;
    const auto& f = v.friction;
    return {{"slope_deg", o.layer.slope / deg},
            {"depth", o.layer.depth},
            {"gravity", o.layer.gravity},
            {"rho", v.rho},
            {"rho_s", f.rho_s},
            {"grain_diameter", f.grain_diameter},
            {"mu_s", f.mu_s},
            {"mu_2", f.mu_2},
            {"i_0", f.i_0},
            {"nu_min", v.nu_min},
            {"nu_max", v.nu_max},
            {"mn_calibration", v.mn_calibration == rh::MnCalibration::isochoric ? "isochoric" : "meridian"},
            {"width_shape", s1::to_string(o.spread.width_shape)},
            {"width_ratio", o.spread.width_ratio},
            {"length_factor", o.spread.length_factor},
            {"shallow_eps_max", o.spread.shallow_eps_max},
            {"norm", "||A|| = sqrt(tr(A^2)/2) (paper eq. 8)"}};
}

void run_1d(ShallowOptions& o) {
    std::vector<rh::Surface> models;
    for (const auto& m : split_list(o.models)) models.push_back(surface_from(m));
    if (models.empty()) throw UsageError("--models: expected at least one of dp, mc, mn");
    for (auto m : models) {  // every parameter checked before any computation
        s1::LayerParams p = o.layer;
        p.viscosity.surface = m;
        s1::validate(p);
    }
    s1::validate(o.one_d);
    const double us_exact = s1::bagnold_velocity(o.layer, o.layer.depth, o.layer.depth);
    json runs = json::array();
    if (!o.json) {
        std::cout << "granvisc shallow --mode 1d: uniform layer from rest to steady state (SUNDIALS IDA)\n"
                  << "  slope " << fmt(o.slope_deg) << " deg, depth " << fmt(o.layer.depth)
                  << " m, mu(I) (mu_s " << fmt(o.layer.viscosity.friction.mu_s) << ", mu_2 "
                  << fmt(o.layer.viscosity.friction.mu_2) << ", I_0 " << fmt(o.layer.viscosity.friction.i_0)
                  << "), N_z " << o.one_d.nz << ", rtol " << fmt(o.one_d.ida.rtol) << ", atol "
                  << fmt(o.one_d.ida.atol) << "\n"
                  << "  Bagnold: I = " << fmt(s1::bagnold_inertial_number(o.layer)) << ", u_s = "
                  << fmt(us_exact) << " m/s\n"
                  << "  model  error_max/u_s  u_s [m/s]   max|theta| [deg]  t_steady [s]  steps  wall [s]\n";
    }
    for (auto m : models) {
        s1::LayerParams p = o.layer;
        p.viscosity.surface = m;
        s1::Layer1dResult r;
        try {
            r = s1::solve_layer1d(p, o.one_d);
        } catch (const s1::IdaError& e) {
            throw ComputationError(std::string(rh::short_name(m)) + ": " + e.what());
        }
        if (!r.steady)
            warn(std::string(rh::short_name(m)) + ": no steady state within t_max; the error is that of the last state");
        runs.push_back({{"model", rh::short_name(m)},
                        {"nz", o.one_d.nz},
                        {"error_max_rel", number_or_null(r.error_max)},
                        {"surface_velocity", r.surface_velocity},
                        {"surface_velocity_exact", number_or_null(us_exact)},
                        {"basal_shear_stress", r.basal_shear_stress},
                        {"lode_max_deg", r.lode_max / deg},
                        {"capped_faces", r.capped_faces},
                        {"steady", r.steady},
                        {"t_steady", r.t_steady},
                        {"steps", r.stats.steps},
                        {"stats", stats_json(r.stats)},
                        {"wall_s", r.wall_s}});
        if (!o.json)
            std::cout << "  " << rh::short_name(m) << "     " << fmt(r.error_max, 4) << "      "
                      << fmt(r.surface_velocity, 7) << "   " << fmt(r.lode_max / deg, 3) << "                "
                      << fmt(r.t_steady, 4) << "        " << r.stats.steps << "   " << fmt(r.wall_s, 3) << "\n";
    }
    if (o.json) {
        print_json({{"mode", "1d"},
                    {"bagnold_inertial_number", number_or_null(s1::bagnold_inertial_number(o.layer))},
                    {"runs", runs},
                    {"options", {{"nz", o.one_d.nz}, {"rtol", o.one_d.ida.rtol}, {"atol", o.one_d.ida.atol},
                                 {"steady_tol", o.one_d.steady_tol}, {"max_steps", o.one_d.ida.max_steps}}},
                    {"params", params_json(o)}});
    }
}

std::string lode_svg(const s1::SweepResult& res, const std::vector<rh::Surface>& models) {
    plot::Figure fig;
    fig.title = "Lode angle against shallowness: max|theta| ~ eps^s";
    fig.x = plot::Axis{"epsilon = H / L", true, {}, {}};
    fig.y = plot::Axis{"max |theta| over the flowing region [deg]", true, {}, {}};
    std::ostringstream note;
    note << "fitted s = " << fmt(res.lode_exponent, 3) << " (DP, small eps); eq. 45 (small-angle form of eq. 44) dashed";
    fig.notes.push_back(note.str());
    for (auto m : models) {
        plot::Series s;
        s.label = rh::long_name(m);
        s.markers = true;
        for (const auto& r : res.runs)
            if (r.model == m && r.error.empty() && r.result.lode_max > 0) {
                s.x.push_back(r.eps);
                s.y.push_back(r.result.lode_max / deg);
            }
        fig.series.push_back(s);
    }
    plot::Series e45;
    e45.label = "eq. 45 estimate (DP)";
    e45.dashed = true;
    for (const auto& r : res.runs)
        if (r.model == rh::Surface::drucker_prager && r.error.empty() && std::fabs(r.result.lode_eq45_at_max) > 0) {
            e45.x.push_back(r.eps);
            e45.y.push_back(std::fabs(r.result.lode_eq45_at_max) / deg);
        }
    fig.series.push_back(e45);
    return plot::to_svg(fig);
}

void run_quasi2d(ShallowOptions& o) {
    o.sweep.eps.clear();
    for (const auto& e : split_list(o.eps)) o.sweep.eps.push_back(parse_finite(e, "--eps"));
    o.sweep.models.clear();
    for (const auto& m : split_list(o.models)) o.sweep.models.push_back(surface_from(m));
    s1::validate(o.layer);
    s1::validate(o.spread);
    s1::validate(o.march);
    s1::validate(o.sweep);
    if (!std::isfinite(s1::bagnold_inertial_number(o.layer)))
        throw UsageError("--slope-deg " + fmt(o.slope_deg) +
                         ": the quasi-2D inlet is the Bagnold profile, which needs mu_s < tan(slope) < mu_2");
    if (!o.svg.empty()) io::check_output_target(o.svg, o.force);

    const s1::SweepResult res = s1::run_sweep(o.layer, o.spread, o.march, o.sweep);
    for (const auto& r : res.runs)
        if (!r.error.empty())
            throw ComputationError("eps " + fmt(r.eps) + ", " + rh::short_name(r.model) + ": " + r.error);
    std::vector<double> warned;
    json runs = json::array();
    for (const auto& r : res.runs) {
        const auto& m = r.result;
        for (const auto& w : m.warnings)
            if (r.model == rh::Surface::drucker_prager) warn(w);
        json hist = json::array();
        for (std::size_t b = 0; b < m.power.size(); ++b)
            hist.push_back({{"theta_lo_deg", m.lode_bin_edges[b] / deg},
                            {"theta_hi_deg", m.lode_bin_edges[b + 1] / deg},
                            {"power_W", m.power[b]}});
        const auto& out = m.stations.back();
        runs.push_back({{"eps", r.eps},
                        {"model", rh::short_name(r.model)},
                        {"lode_max_deg", m.lode_max / deg},
                        {"lode_signed_deg", m.lode_at_max / deg},
                        {"lode_max_at", {{"x", m.lode_max_x}, {"x_over_L", m.lode_max_x * r.eps / o.layer.depth},
                                         {"z_over_h", m.lode_max_eta}}},
                        {"lode_eq45_deg", std::fabs(m.lode_eq45_at_max) / deg},
                        {"lode_eq45_printed_deg", 3.0 * std::fabs(m.lode_eq45_at_max) / deg},
                        {"flux_rel_diff_vs_dp", number_or_null(r.flux_rel_diff_vs_dp)},
                        {"basal_shear_rel_diff_vs_dp", number_or_null(r.basal_shear_rel_diff_vs_dp)},
                        {"dissipation_fraction_lode_5deg", m.power_fraction_5deg},
                        {"dissipation_histogram", hist},
                        {"depth_out", out.depth},
                        {"mean_velocity_out", out.mean_velocity},
                        {"basal_shear_stress_out", out.basal_shear_stress},
                        {"froude_inlet", m.froude_inlet},
                        {"capped_faces", m.capped_faces},
                        {"shallow", r.eps <= o.spread.shallow_eps_max},
                        {"warnings", m.warnings},
                        {"steps", m.stats.steps},
                        {"stats", stats_json(m.stats)},
                        {"wall_s", m.wall_s}});
    }
    if (!o.svg.empty()) io::write_file_atomic(o.svg, lode_svg(res, o.sweep.models));
    if (o.json) {
        print_json({{"mode", "quasi2d"},
                    {"runs", runs},
                    {"lode_exponent", number_or_null(res.lode_exponent)},
                    {"lode_exponent_all_eps", number_or_null(res.lode_exponent_all)},
                    {"eps_threshold", number_or_null(res.eps_threshold)},
                    {"tol", o.sweep.tol},
                    {"fit_eps_max", o.sweep.fit_eps_max},
                    {"wall_s", res.wall_s},
                    {"threads", o.sweep.threads},
                    {"options", {{"nz", o.march.nz}, {"rtol", o.march.ida.rtol}, {"atol", o.march.ida.atol},
                                 {"max_steps", o.march.ida.max_steps}, {"stations", o.march.stations},
                                 {"flow_floor", o.march.flow_floor}, {"lode_bin_deg", o.march.lode_bin_deg}}},
                    {"params", params_json(o)}});
        return;
    }
    std::cout << "granvisc shallow: quasi-2D laterally spreading layer, marched downslope with SUNDIALS IDA\n"
              << "  slope " << fmt(o.slope_deg) << " deg, inlet depth " << fmt(o.layer.depth) << " m, width "
              << s1::to_string(o.spread.width_shape) << " x" << fmt(o.spread.width_ratio) << " over "
              << fmt(o.spread.length_factor) << " L, N_z " << o.march.nz << ", rtol " << fmt(o.march.ida.rtol)
              << ", atol " << fmt(o.march.ida.atol) << ", " << o.march.stations << " stations\n"
              << "  eps      model  max|theta|  (z/h, x/L)      eq.45   dissip.|theta|<5  du_mean vs dp  dtau_b vs dp  steps  wall [s]\n";
    for (const auto& j : runs) {
        std::cout << "  " << fmt(j["eps"].get<double>(), 3) << std::string(9 - std::min<std::size_t>(8, fmt(j["eps"].get<double>(), 3).size()), ' ')
                  << j["model"].get<std::string>() << "     " << fmt(j["lode_max_deg"].get<double>(), 4) << " deg  ("
                  << fmt(j["lode_max_at"]["z_over_h"].get<double>(), 3) << ", " << fmt(j["lode_max_at"]["x_over_L"].get<double>(), 3)
                  << ")   " << fmt(j["lode_eq45_deg"].get<double>(), 4) << "   " << fmt(j["dissipation_fraction_lode_5deg"].get<double>(), 4)
                  << "            " << fmt(j["flux_rel_diff_vs_dp"].get<double>(), 3) << "       "
                  << fmt(j["basal_shear_rel_diff_vs_dp"].get<double>(), 3) << "     " << j["steps"].get<long>() << "  "
                  << fmt(j["wall_s"].get<double>(), 3) << "\n";
    }
    std::cout << "  max|theta| ~ eps^s: s = " << fmt(res.lode_exponent, 3) << " (DP, eps <= " << fmt(o.sweep.fit_eps_max)
              << "), " << fmt(res.lode_exponent_all, 3) << " over all eps\n";
    if (std::isfinite(res.eps_threshold))
        std::cout << "  MC or MN differ from DP by more than " << fmt(100 * o.sweep.tol) << "% above eps = "
                  << fmt(res.eps_threshold, 3) << ": below it the deformation type does not matter\n";
    else
        std::cout << "  MC and MN stay within " << fmt(100 * o.sweep.tol)
                  << "% of DP over the sweep: the deformation type does not matter here\n";
    std::cout << "  total " << fmt(res.wall_s, 3) << " s on " << o.sweep.threads << " threads\n";
    if (!o.svg.empty()) std::cout << "Wrote " << o.svg << "\n";
}

void run_shallow(ShallowOptions& o) {
    o.layer.slope = o.slope_deg * deg;
    o.spread.width_shape = s1::width_shape_from_string(o.width_shape);
    if (o.mn_calibration == "isochoric") o.layer.viscosity.mn_calibration = rh::MnCalibration::isochoric;
    else if (o.mn_calibration == "meridian") o.layer.viscosity.mn_calibration = rh::MnCalibration::meridian;
    else throw UsageError("--mn-calibration '" + o.mn_calibration + "': expected isochoric or meridian");
    o.one_d.nz = o.march.nz;
    o.one_d.ida = o.march.ida;
    if (o.mode == "1d") return run_1d(o);
    if (o.mode == "quasi2d") return run_quasi2d(o);
    throw UsageError("--mode '" + o.mode + "': expected 1d or quasi2d");
}

}  // namespace

void setup_shallow(CLI::App& app) {
    auto o = std::make_shared<ShallowOptions>();
    CLI::App* sub = app.add_subcommand(
        "shallow",
        "Inclined granular layer on SUNDIALS IDA: the 1D mode against the exact Bagnold profile, and the "
        "quasi-2D epsilon sweep of the Lode angle (paper section 5, eqs. 38-45): does the yield surface matter?");
    auto& v = o->layer.viscosity;
    auto& f = v.friction;
    sub->add_option("--mode", o->mode, "1d (uniform layer, error against Bagnold) or quasi2d (epsilon sweep)")->capture_default_str();
    sub->add_option("--eps", o->eps, "epsilons H/L of the sweep (list)")->capture_default_str();
    sub->add_option("--models", o->models, "yield surfaces (list of dp, mc, mn; dp is the reference)")->capture_default_str();
    sub->add_option("--nz", o->march.nz, "cells across the depth N_z")->capture_default_str();
    sub->add_option("--rtol", o->march.ida.rtol, "IDA relative tolerance")->capture_default_str();
    sub->add_option("--atol", o->march.ida.atol, "IDA absolute tolerance (scaled unknowns)")->capture_default_str();
    sub->add_option("--max-steps", o->march.ida.max_steps, "IDA step limit")->capture_default_str();
    sub->add_option("--stations", o->march.stations, "quasi2d: output stations along x")->capture_default_str();
    sub->add_option("--flow-floor", o->march.flow_floor, "quasi2d: flowing region ||D|| >= this x max ||D|| at the station")->capture_default_str();
    sub->add_option("--lode-bin-deg", o->march.lode_bin_deg, "quasi2d: Lode-angle bin of the dissipation histogram [deg]")->capture_default_str();
    sub->add_option("--tol", o->sweep.tol, "relative difference vs DP that matters")->capture_default_str();
    sub->add_option("--fit-eps-max", o->sweep.fit_eps_max, "largest eps in the exponent fit")->capture_default_str();
    sub->add_option("--threads", o->sweep.threads, "worker threads (results do not depend on it)")->capture_default_str();
    sub->add_option("--steady-tol", o->one_d.steady_tol, "1d: steady when max|du/dt| sqrt(H/g)/sqrt(gH) < this")->capture_default_str();
    sub->add_option("--slope-deg", o->slope_deg, "bed inclination zeta [deg]")->capture_default_str();
    sub->add_option("--depth", o->layer.depth, "layer (inlet) depth H [m]")->capture_default_str();
    sub->add_option("--gravity", o->layer.gravity, "g [m/s^2]")->capture_default_str();
    sub->add_option("--rho", v.rho, "bulk density rho [kg/m^3]")->capture_default_str();
    sub->add_option("--rho-s", f.rho_s, "grain density rho_s [kg/m^3] (solid fraction rho/rho_s)")->capture_default_str();
    sub->add_option("--grain-diameter", f.grain_diameter, "grain diameter d [m]")->capture_default_str();
    sub->add_option("--mu-s", f.mu_s, "mu(I): static friction coefficient mu_s")->capture_default_str();
    sub->add_option("--mu-2", f.mu_2, "mu(I): limiting friction coefficient mu_2")->capture_default_str();
    sub->add_option("--i0", f.i_0, "mu(I): inertial-number scale I_0")->capture_default_str();
    sub->add_option("--nu-min", v.nu_min, "viscosity cap, lower [m^2/s]")->capture_default_str();
    sub->add_option("--nu-max", v.nu_max, "viscosity cap, upper [m^2/s]")->capture_default_str();
    sub->add_option("--mn-calibration", o->mn_calibration, "k_MN: isochoric (eq. 34) or meridian")->capture_default_str();
    sub->add_option("--width-shape", o->width_shape, "quasi2d: b(x)/b(0), exponential or linear")->capture_default_str();
    sub->add_option("--width-ratio", o->spread.width_ratio, "quasi2d: b(x_end)/b(0)")->capture_default_str();
    sub->add_option("--length-factor", o->spread.length_factor, "quasi2d: x_end / L")->capture_default_str();
    sub->add_option("--shallow-eps-max", o->spread.shallow_eps_max, "quasi2d: warn above this eps")->capture_default_str();
    sub->add_option("--svg", o->svg, "quasi2d: write max|theta| against eps (log-log, with eq. 45) to FILE");
    sub->add_flag("--json", o->json, "print one JSON document on stdout");
    sub->add_flag("--force", o->force, "overwrite an existing --svg file");
    sub->footer(
        "Examples:\n"
        "  granvisc shallow                                  the 7-eps sweep, DP/MC/MN, N_z = 64\n"
        "  granvisc shallow --eps 0.01,0.1 --svg lode.svg --json\n"
        "  granvisc shallow --mode 1d --nz 256               error against the Bagnold profile\n"
        "Norm ||A|| = sqrt(tr(A^2)/2) (eq. 8); simple shear has ||D|| = |du/dz|/2. Lode angle < 0 in\n"
        "compression (one negative, two positive principal rates).");
    sub->callback([o] { run_shallow(*o); });
}

}  // namespace granvisc::app
