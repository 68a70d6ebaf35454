// granvisc shallow: the inclined-layer flow on SUNDIALS IDA (issue 3) - the 1D mode against
// Bagnold, and the quasi-2D epsilon sweep: does the yield surface matter for this flow?
//
// Parses options into the solver1d parameter structs, calls granvisc::solver1d, prints text
// (default) or one JSON document (--json), draws max|theta| against epsilon with --svg. No
// physics here. Angles in degrees at the command line only (_deg), radians inside.
#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/quote.hpp"
#include "granvisc/plot/svg.hpp"
#include "granvisc/rheology/params.hpp"
#include "granvisc/solver1d/layer1d.hpp"
#include "granvisc/solver1d/sweep.hpp"
#include "granvisc/scene/auto_surface.hpp"
#include "provenance.hpp"
#include "scene_binder.hpp"
#include "scene_cli.hpp"
#include "subcommands.hpp"

namespace granvisc::app {

namespace {

namespace rh = granvisc::rheology;
namespace s1 = granvisc::solver1d;
using nlohmann::json;
constexpr double deg = rh::pi / 180.0;

struct ShallowOptions {
    std::string mode = "quasi2d";
    std::vector<double> eps = {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5};
    std::vector<std::string> models = {"dp", "mc", "mn"};  // "auto": the simplest accurate enough
    std::string width_shape = "exponential";
    std::string formulation = "transient";
    std::string linear_solver = "spgmr";
    std::string mn_calibration = "isochoric";
    double slope_deg = 25.0;
    s1::LayerParams layer;
    s1::SpreadingParams spread;
    s1::MarchOptions march;
    s1::Layer1dOptions one_d;
    s1::SweepParams sweep;
    std::string svg;
    bool json = false, force = false;
    bool dry_run = false;  // --dry-run: stop after every check
    nlohmann::json scene;  // the resolved scene, recorded in the JSON output
};

rh::Surface surface_from(const std::string& s) {
    try {
        return rh::surface_from_name(s, true);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--models: ") + e.what());
    }
}

json stats_json(const s1::IdaStats& st) {
    return {{"steps", st.steps},
            {"residual_evals", st.residual_evals},
            {"jacobian_evals", st.jacobian_evals},
            {"linear_iters", st.linear_iters},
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
    bool want_auto = false;
    for (const auto& m : o.models) {
        if (m == "auto") want_auto = true;
        else models.push_back(surface_from(m));
    }
    // auto in plane shear: theta = 0 exactly, so all surfaces coincide and DP is the simplest.
    if (want_auto && std::find(models.begin(), models.end(), rh::Surface::drucker_prager) == models.end())
        models.push_back(rh::Surface::drucker_prager);
    if (models.empty()) throw UsageError("--models: expected at least one of dp, mc, mn, auto");
    for (auto m : models) {  // every parameter checked before any computation
        s1::LayerParams p = o.layer;
        p.viscosity.surface = m;
        s1::validate(p);
    }
    s1::validate(o.one_d);
    if (SceneBinder::is_set(o.scene, "output.svg"))
        throw UsageError("--svg " + io::quote(o.svg) + ": the figure is of the quasi2d sweep: expected --mode quasi2d");
    if (dry_run_stop(o.dry_run)) return;
    const double us_exact = s1::bagnold_velocity(o.layer, o.layer.depth, o.layer.depth);
    json runs = json::array();
    if (!o.json) {
        std::cout << "granvisc shallow --mode 1d: uniform layer from rest to steady state (SUNDIALS IDA)\n"
                  << "  slope " << fmt(o.slope_deg) << " deg, depth " << fmt(o.layer.depth) << " m, mu(I) (mu_s "
                  << fmt(o.layer.viscosity.friction.mu_s) << ", mu_2 " << fmt(o.layer.viscosity.friction.mu_2)
                  << ", I_0 " << fmt(o.layer.viscosity.friction.i_0) << "), N_z " << o.one_d.nz << ", rtol "
                  << fmt(o.one_d.ida.rtol) << ", atol " << fmt(o.one_d.ida.atol) << "\n"
                  << "  Bagnold: I = " << fmt(s1::bagnold_inertial_number(o.layer)) << ", u_s = " << fmt(us_exact)
                  << " m/s\n"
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
            warn(std::string(rh::short_name(m)) +
                 ": no steady state within t_max; the error is that of the last state");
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
        print_json(described({{"mode", "1d"},
                              {"bagnold_inertial_number", number_or_null(s1::bagnold_inertial_number(o.layer))},
                              {"runs", runs},
                              {"options",
                               {{"nz", o.one_d.nz},
                                {"rtol", o.one_d.ida.rtol},
                                {"atol", o.one_d.ida.atol},
                                {"steady_tol", o.one_d.steady_tol},
                                {"max_steps", o.one_d.ida.max_steps}}},
                              {"params", params_json(o)}},
                             "shallow-1d", o.scene));
    }
}

std::string lode_svg(const s1::SweepResult& res, const s1::SweepParams& sweep, double shallow_eps_max) {
    const double tol = sweep.tol;
    plot::Figure fig;
    fig.title = "Lode angle against shallowness: max|theta| ~ eps^s";
    fig.x = plot::Axis{"epsilon = H / L", true, {}, {}};
    fig.y = plot::Axis{"max |theta| over the flowing region [deg]", true, {}, {}};
    fig.legend_place = plot::LegendPlace::inside_top_left;
    fig.notes.push_back((std::isfinite(res.lode_exponent)
                             ? "fitted s = " + fmt(res.lode_exponent, 3) + " (Drucker-Prager, eps <= "
                             : "s not fitted (fewer than two Drucker-Prager runs with eps <= ") +
                        fmt(sweep.fit_eps_max, 3) + "); eq. 45: the small-angle form of eq. 44, theta ~ eps");
    // Each surface its own colour, marker shape and line style: where the surfaces agree (small
    // eps) the hollow markers lie on each other and all stay visible.
    struct Look {
        const char* colour;
        plot::Marker marker;
        plot::Dash dash;
        double width;
    };
    auto look = [](rh::Surface m) -> Look {
        switch (m) {
            case rh::Surface::drucker_prager: return {"#0072B2", plot::Marker::circle, plot::Dash::solid, 2.4};
            case rh::Surface::mohr_coulomb: return {"#D55E00", plot::Marker::square, plot::Dash::dashed, 1.8};
            case rh::Surface::matsuoka_nakai: return {"#009E73", plot::Marker::triangle, plot::Dash::dotted, 1.8};
            default: return {"#555555", plot::Marker::diamond, plot::Dash::dash_dot, 1.5};
        }
    };
    double eps_hi = 0;
    for (const auto& r : res.runs) eps_hi = std::max(eps_hi, r.eps);
    if (eps_hi > shallow_eps_max) {
        plot::Span not_shallow;
        not_shallow.x0 = shallow_eps_max;
        not_shallow.x1 = 1e300;
        not_shallow.label = "eps > " + fmt(shallow_eps_max, 3) + ": shallowness assumption violated";
        fig.spans.push_back(not_shallow);
    } else {
        fig.notes.push_back(
            "every eps of the sweep within the shallowness assumption (eps <= " + fmt(shallow_eps_max, 3) + ")");
    }
    if (std::isfinite(res.eps_threshold)) {
        plot::Rule matters;
        matters.at = res.eps_threshold;
        matters.label = "eps = " + fmt(res.eps_threshold, 3) + ": from here MC or MN differ from DP by > " +
                        fmt(100 * tol, 3) + "%";
        matters.color = "#CC79A7";
        matters.dash = plot::Dash::dash_dot;
        fig.rules.push_back(matters);
    } else {
        fig.notes.push_back("MC and MN within " + fmt(100 * tol, 3) + "% of DP at every eps of the sweep (up to " +
                            fmt(eps_hi, 3) + ")");
    }
    for (auto m : sweep.models) {
        plot::Series s;
        s.label = rh::long_name(m);
        s.color = look(m).colour;
        s.marker = look(m).marker;
        s.dash = look(m).dash;
        s.width = look(m).width;
        for (const auto& r : res.runs)
            if (r.model == m && r.error.empty() && r.result.lode_max > 0) {
                s.x.push_back(r.eps);
                s.y.push_back(r.result.lode_max / deg);
            }
        fig.series.push_back(s);
    }
    plot::Series e45;
    e45.label = "eq. 45 estimate (DP)";
    e45.color = "#000000";
    e45.dash = plot::Dash::long_dash;
    e45.width = 1.2;
    for (const auto& r : res.runs)
        if (r.model == rh::Surface::drucker_prager && r.error.empty() && std::fabs(r.result.lode_eq45_at_max) > 0) {
            e45.x.push_back(r.eps);
            e45.y.push_back(std::fabs(r.result.lode_eq45_at_max) / deg);
        }
    fig.series.push_back(e45);
    plot::Rule bound;
    bound.vertical = false;
    bound.at = 30;
    bound.label = "|theta| <= 30 deg, the bound (TXC, TXE)";
    bound.color = "#444444";
    bound.dash = plot::Dash::dashed;
    bound.width = 1.2;
    fig.rules.push_back(bound);
    return plot::to_svg(fig);
}

double v_cap_min(const ShallowOptions& o) { return o.layer.viscosity.nu_min; }
double v_cap_max(const ShallowOptions& o) { return o.layer.viscosity.nu_max; }

void run_quasi2d(ShallowOptions& o) {
    o.sweep.eps = o.eps;
    o.sweep.models.clear();
    bool want_auto = false;
    for (const auto& m : o.models) {
        if (m == "auto") want_auto = true;
        else o.sweep.models.push_back(surface_from(m));
    }
    if (std::find(o.sweep.models.begin(), o.sweep.models.end(), rh::Surface::drucker_prager) == o.sweep.models.end())
        o.sweep.models.insert(o.sweep.models.begin(), rh::Surface::drucker_prager);  // the reference (and auto's pilot)
    s1::validate(o.layer);
    s1::validate(o.spread);
    s1::validate(o.march);
    s1::validate(o.sweep);
    if (!std::isfinite(s1::bagnold_inertial_number(o.layer)))
        throw UsageError("--slope-deg " + fmt(o.slope_deg) +
                         ": the quasi-2D inlet is the Bagnold profile, which needs mu_s < tan(slope) < mu_2");
    if (SceneBinder::is_set(o.scene, "output.svg"))
        o.svg = io::check_output_target("--svg", o.svg, io::TargetKind::file, o.force).string();
    if (dry_run_stop(o.dry_run)) return;

    s1::SweepResult res = s1::run_sweep(o.layer, o.spread, o.march, o.sweep);
    // auto: per epsilon, the Lode angle below which 95% of the DP run's power is dissipated
    // bounds the stress error DP makes where the work is done (granvisc::scene::choose_surface).
    json auto_choices = json::array();
    if (want_auto) {
        bool need_mn = false;
        const double mu = std::tan(o.layer.slope);  // Bagnold: mu = tan(zeta) throughout the depth
        for (const auto& r : res.runs) {
            if (r.model != rh::Surface::drucker_prager || !r.error.empty()) continue;
            const double q95 = scene::dissipation_quantile(r.result.lode_bin_edges, r.result.power, 0.95);
            const scene::SurfaceChoice ch = scene::choose_surface(
                q95, mu, o.sweep.tol, "95% of the dissipation of a DP pilot run, eps = " + fmt(r.eps, 3),
                o.layer.viscosity.mn_calibration);
            need_mn |= ch.surface != rh::Surface::drucker_prager;
            auto_choices.push_back({{"eps", r.eps},
                                    {"chosen", rh::short_name(ch.surface)},
                                    {"reason", ch.reason},
                                    {"lode_bound_deg", ch.theta_max / deg},
                                    {"stress_error_mc_vs_dp", ch.stress_error_mc},
                                    {"stress_error_mn_vs_dp", ch.stress_error_mn},
                                    {"tolerance", ch.tolerance}});
        }
        if (need_mn && std::find(o.sweep.models.begin(), o.sweep.models.end(), rh::Surface::matsuoka_nakai) ==
                           o.sweep.models.end()) {
            o.sweep.models.push_back(rh::Surface::matsuoka_nakai);
            res = s1::run_sweep(o.layer, o.spread, o.march, o.sweep);
        }
    }
    for (const auto& r : res.runs)
        if (!r.error.empty())
            throw ComputationError("eps " + fmt(r.eps) + ", " + rh::short_name(r.model) + ": " + r.error);
    std::vector<double> warned;
    json runs = json::array();
    for (const auto& r : res.runs) {
        const auto& m = r.result;
        for (const auto& w : m.warnings)
            if (r.model == rh::Surface::drucker_prager) warn(w);
            else if (w.rfind("no steady state", 0) == 0 || w.rfind("the flow turned subcritical", 0) == 0)
                warn(std::string(rh::short_name(r.model)) + ": " + w);
        json hist = json::array();
        for (std::size_t b = 0; b < m.power.size(); ++b)
            hist.push_back({{"theta_lo_deg", m.lode_bin_edges[b] / deg},
                            {"theta_hi_deg", m.lode_bin_edges[b + 1] / deg},
                            {"power_W", m.power[b]}});
        const auto& out = m.stations.back();
        json stations = json::array();
        for (const auto& st : m.stations)
            stations.push_back({{"x", st.x},
                                {"depth", st.depth},
                                {"width_ratio", st.width_ratio},
                                {"mean_velocity", st.mean_velocity},
                                {"surface_velocity", st.surface_velocity},
                                {"basal_shear_stress", st.basal_shear_stress},
                                {"lode_max_deg", st.lode_max / deg}});
        runs.push_back(
            {{"eps", r.eps},
             {"model", rh::short_name(r.model)},
             {"lode_max_deg", m.lode_max / deg},
             {"lode_signed_deg", m.lode_at_max / deg},
             {"lode_max_at",
              {{"x", m.lode_max_x}, {"x_over_L", m.lode_max_x * r.eps / o.layer.depth}, {"z_over_h", m.lode_max_zh}}},
             {"lode_eq45_deg", std::fabs(m.lode_eq45_at_max) / deg},
             {"lode_eq45_printed_deg", 3.0 * std::fabs(m.lode_eq45_at_max) / deg},
             {"flux_rel_diff_vs_dp", number_or_null(r.flux_rel_diff_vs_dp)},
             {"basal_shear_rel_diff_vs_dp", number_or_null(r.basal_shear_rel_diff_vs_dp)},
             {"dissipation_fraction_lode_5deg", m.power_fraction_5deg},
             {"dissipation_histogram", hist},
             {"depth_out", out.depth},
             {"stations", stations},
             {"mean_velocity_out", out.mean_velocity},
             {"basal_shear_stress_out", out.basal_shear_stress},
             {"froude_inlet", m.froude_inlet},
             {"froude_outlet", m.froude_outlet},
             {"steady", m.steady},
             {"t_steady", m.t_steady},
             {"steady_rate", m.steady_rate},
             {"capped_faces", m.capped_faces},
             {"shallow", r.eps <= o.spread.shallow_eps_max},
             {"warnings", m.warnings},
             {"steps", m.stats.steps},
             {"stats", stats_json(m.stats)},
             {"wall_s", m.wall_s}});
    }
    if (!o.svg.empty()) io::write_file_atomic(o.svg, lode_svg(res, o.sweep, o.spread.shallow_eps_max));
    if (o.json) {
        print_json(described(
            {
                {"mode", "quasi2d"},
                {"runs", runs},
                {"lode_exponent", number_or_null(res.lode_exponent)},
                {"lode_exponent_all_eps", number_or_null(res.lode_exponent_all)},
                {"eps_threshold", number_or_null(res.eps_threshold)},
                {"tol", o.sweep.tol},
                {"fit_eps_max", o.sweep.fit_eps_max},
                {"wall_s", res.wall_s},
                {"threads", o.sweep.threads},
                {"options",
                 {{"formulation", s1::to_string(o.march.formulation)},
                  {"nz", o.march.nz},
                  {"nx", o.march.nx},
                  {"x_stretch", o.march.x_stretch},
                  {"transient_steady_tol", o.march.steady_tol},
                  {"linear_solver", s1::to_string(o.march.linear_solver)},
                  {"rtol", o.march.ida.rtol},
                  {"atol", o.march.ida.atol},
                  {"max_steps", o.march.ida.max_steps},
                  {"stations", o.march.stations},
                  {"flow_floor", o.march.flow_floor},
                  {"lode_bin_deg", o.march.lode_bin_deg}}},
                {"params", params_json(o)},
                {"auto", auto_choices},
                {"effects",
                 {{"yield_surfaces", o.models},
                  {"friction_law", rh::to_string(o.layer.viscosity.friction.law)},
                  {"viscosity_cap", {v_cap_min(o), v_cap_max(o)}},
                  {"pressure", "lithostatic"},
                  {"lode_angle_in_viscosity", "MC and MN runs only (DP does not use it)"}}},
            },
            "shallow-quasi2d", o.scene));
        return;
    }
    const bool transient = o.march.formulation == s1::Formulation::transient;
    std::cout << "granvisc shallow: quasi-2D laterally spreading layer, "
              << (transient ? "time-dependent on N_x stations to steady state (full tensor, hydrostatic gradient)"
                            : "marched downslope (reduced: viscosity without D_xx, no hydrostatic gradient)")
              << ", SUNDIALS IDA\n"
              << "  slope " << fmt(o.slope_deg) << " deg, inlet depth " << fmt(o.layer.depth) << " m, width "
              << s1::to_string(o.spread.width_shape) << " x" << fmt(o.spread.width_ratio) << " over "
              << fmt(o.spread.length_factor) << " L, N_z " << o.march.nz << ", rtol " << fmt(o.march.ida.rtol)
              << ", atol " << fmt(o.march.ida.atol) << ", ";
    if (transient)
        std::cout << "N_x " << o.march.nx << " (x-stretch " << fmt(o.march.x_stretch) << "), steady tol "
                  << fmt(o.march.steady_tol) << ", " << s1::to_string(o.march.linear_solver) << "\n";
    else std::cout << o.march.stations << " stations\n";
    std::cout << "  eps      model  max|theta|  (z/h, x/L)      eq.45   dissip.|theta|<5  du_mean vs dp  dtau_b vs dp  "
                 "steps  wall [s]\n";
    for (const auto& j : runs) {
        std::cout << "  " << fmt(j["eps"].get<double>(), 3)
                  << std::string(9 - std::min<std::size_t>(8, fmt(j["eps"].get<double>(), 3).size()), ' ')
                  << j["model"].get<std::string>() << "     " << fmt(j["lode_max_deg"].get<double>(), 4) << " deg  ("
                  << fmt(j["lode_max_at"]["z_over_h"].get<double>(), 3) << ", "
                  << fmt(j["lode_max_at"]["x_over_L"].get<double>(), 3) << ")   "
                  << fmt(j["lode_eq45_deg"].get<double>(), 4) << "   "
                  << fmt(j["dissipation_fraction_lode_5deg"].get<double>(), 4) << "            "
                  << fmt(j["flux_rel_diff_vs_dp"].get<double>(), 3) << "       "
                  << fmt(j["basal_shear_rel_diff_vs_dp"].get<double>(), 3) << "     " << j["steps"].get<long>() << "  "
                  << fmt(j["wall_s"].get<double>(), 3) << "\n";
    }
    std::cout << "  max|theta| ~ eps^s: s = " << fmt(res.lode_exponent, 3)
              << " (DP, eps <= " << fmt(o.sweep.fit_eps_max) << "), " << fmt(res.lode_exponent_all, 3)
              << " over all eps\n";
    if (std::isfinite(res.eps_threshold))
        std::cout << "  MC or MN differ from DP by more than " << fmt(100 * o.sweep.tol)
                  << "% above eps = " << fmt(res.eps_threshold, 3)
                  << ": below it the deformation type does not matter\n";
    else
        std::cout << "  MC and MN stay within " << fmt(100 * o.sweep.tol)
                  << "% of DP over the sweep: the deformation type does not matter here\n";
    for (const auto& a : auto_choices)
        std::cout << "  auto, eps = " << fmt(a["eps"].get<double>(), 3) << ": " << a["chosen"].get<std::string>()
                  << ": " << a["reason"].get<std::string>() << "\n";
    std::cout << "  total " << fmt(res.wall_s, 3) << " s on " << o.sweep.threads << " threads\n";
    if (!o.svg.empty()) std::cout << "Wrote " << o.svg << "\n";
}

void run_shallow(ShallowOptions& o) {
    o.layer.slope = o.slope_deg * deg;
    o.spread.width_shape = s1::width_shape_from_string(o.width_shape);
    o.march.formulation = s1::formulation_from_string(o.formulation);
    o.march.linear_solver = s1::transient_solver_from_string(o.linear_solver);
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
    auto binder = std::make_shared<SceneBinder>("shallow");
    auto cli = std::make_shared<SceneCli>();
    using scene::number_key, scene::integer_key, scene::string_key, scene::numbers_key, scene::names_key,
        scene::boolean_key;
    const double inf = std::numeric_limits<double>::infinity();
    namespace ph = rheology::physical;
    SceneBinder& b = *binder;
    b.bind(string_key("geometry.mode", {},
                      "1d: uniform layer, error against Bagnold; quasi2d: laterally spreading layer, epsilon sweep",
                      "--mode", {"1d", "quasi2d"}),
           &o->mode);
    b.bind(numbers_key("geometry.eps", {}, "", "aspect ratios eps = H/L of the sweep", "--eps", 1e-6, 10), &o->eps);
    b.bind(number_key("geometry.slope_deg", {}, "deg", "bed inclination zeta", "--slope-deg", 0, 90, true, true),
           &o->slope_deg);
    b.bind(number_key("geometry.depth", {}, "m", "layer (inlet) depth H", "--depth", 0, inf, true), &o->layer.depth);
    b.bind(number_key("geometry.gravity", {}, "m/s^2", "gravitational acceleration g", "--gravity", 0, ph::gravity_max,
                      true),
           &o->layer.gravity);
    b.bind(string_key("geometry.width_shape", {}, "quasi2d: shape of the channel width b(x)/b(0)", "--width-shape",
                      {"exponential", "linear"}),
           &o->width_shape);
    b.bind(number_key("geometry.width_ratio", {}, "", "quasi2d: b(x_end)/b(0)", "--width-ratio", 0, inf, true),
           &o->spread.width_ratio);
    b.bind(number_key("geometry.length_factor", {}, "", "quasi2d: x_end / L", "--length-factor", 0, inf, true),
           &o->spread.length_factor);
    b.bind_material(v, {"rho", "rho_s", "grain_diameter", "mu_s", "mu_2", "i_0", "nu_min", "nu_max"});
    b.bind(names_key("effects.yield_surface", {},
                     "yield surfaces (dp is the reference); auto: the simplest accurate enough", "--models",
                     rh::surface_names(true, {"auto"})),
           &o->models);
    b.bind(string_key("effects.mn_calibration", {}, "k_MN: isochoric (eq. 34) or meridian", "--mn-calibration",
                      {"isochoric", "meridian"}),
           &o->mn_calibration);
    b.bind(number_key("effects.tol", {}, "", "relative difference vs DP that matters (threshold, and auto's tolerance)",
                      "--tol", 0, 1, true, true),
           &o->sweep.tol);
    b.bind(integer_key("numerics.nz", {}, "cells across the depth N_z", "--nz", 2, 100000), &o->march.nz);
    b.bind(number_key("numerics.rtol", {}, "", "IDA relative tolerance", "--rtol", 0, 1, true, true),
           &o->march.ida.rtol);
    b.bind(number_key("numerics.atol", {}, "", "IDA absolute tolerance (scaled unknowns)", "--atol", 0, 1, true, true),
           &o->march.ida.atol);
    b.bind(integer_key("numerics.max_steps", {}, "IDA step limit", "--max-steps", 1, 1e9), &o->march.ida.max_steps);
    b.bind(string_key("numerics.formulation", {},
                      "quasi2d: transient (time-dependent on N_x stations, full tensor, hydrostatic gradient) "
                      "or march (fast reduced model: viscosity without D_xx, no hydrostatic gradient)",
                      "--formulation", {"transient", "march"}),
           &o->formulation);
    b.bind(integer_key("numerics.nx", {}, "quasi2d transient: stations N_x downstream of the inlet", "--nx", 2, 4096),
           &o->march.nx);
    b.bind(
        number_key("numerics.x_stretch", {}, "",
                   "quasi2d transient: last / first station spacing (geometric; 1 = uniform)", "--x-stretch", 1, 1000),
        &o->march.x_stretch);
    b.bind(number_key("numerics.transient_steady_tol", {}, "",
                      "quasi2d transient: steady when max|dU/dt|, |dh/dt| (scaled by U0, H per L/U0) < this",
                      "--transient-steady-tol", 0, 1, true, true),
           &o->march.steady_tol);
    b.bind(string_key("numerics.linear_solver", {},
                      "quasi2d transient: spgmr (Krylov, exact block lower-triangular preconditioner) or band (direct)",
                      "--linear-solver", {"spgmr", "band"}),
           &o->linear_solver);
    b.bind(integer_key("numerics.stations", {}, "quasi2d march: output stations along x", "--stations", 2, 1e6),
           &o->march.stations);
    b.bind(number_key("numerics.flow_floor", {}, "", "quasi2d: flowing region ||D|| >= this x max ||D|| at the station",
                      "--flow-floor", 0, 1, false, true),
           &o->march.flow_floor);
    b.bind(number_key("numerics.lode_bin_deg", {}, "deg", "quasi2d: Lode-angle bin of the dissipation histogram",
                      "--lode-bin-deg", 0, 60, true),
           &o->march.lode_bin_deg);
    b.bind(number_key("numerics.fit_eps_max", {}, "", "largest eps in the exponent fit", "--fit-eps-max", 0, inf, true),
           &o->sweep.fit_eps_max);
    b.bind(integer_key("numerics.threads", {}, "worker threads (results do not depend on it)", "--threads", 1, 256),
           &o->sweep.threads);
    b.bind(number_key("numerics.steady_tol", {}, "", "1d: steady when max|du/dt| sqrt(H/g)/sqrt(gH) < this",
                      "--steady-tol", 0, 1, true),
           &o->one_d.steady_tol);
    b.bind(number_key("numerics.shallow_eps_max", {}, "", "quasi2d: warn above this eps (shallowness violated)",
                      "--shallow-eps-max", 0, inf, true),
           &o->spread.shallow_eps_max);
    b.bind(string_key("output.svg", nullptr,
                      "quasi2d: write max|theta| against eps (log-log, with eq. 45) to this file", "--svg"),
           &o->svg, true);
    b.bind(boolean_key("output.json", false, "print one JSON document on stdout", "--json"), &o->json);
    b.bind(boolean_key("output.force", false, "overwrite an existing --svg file", "--force"), &o->force);
    add_scene_options(sub, b.schema(), *cli);
    sub->footer(
        "Examples:\n"
        "  granvisc shallow                                  the 7-eps sweep, DP/MC/MN, N_z = 64\n"
        "  granvisc shallow --eps 0.01,0.1 --svg lode.svg --json\n"
        "  granvisc shallow --mode 1d --nz 256               error against the Bagnold profile\n"
        "Norm ||A|| = sqrt(tr(A^2)/2) (eq. 8); simple shear has ||D|| = |du/dz|/2. Lode angle < 0 in\n"
        "compression (one negative, two positive principal rates).");
    sub->callback([o, binder, cli] {
        if (!resolve_into(*binder, *cli, o->scene)) return;
        o->dry_run = cli->dry_run;
        run_shallow(*o);
    });
}

}  // namespace granvisc::app
