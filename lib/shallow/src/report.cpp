#include "granvisc/shallow/report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "granvisc/io/number.hpp"
#include "granvisc/scene/choice_record.hpp"

namespace granvisc::shallow {

namespace rh = granvisc::rheology;
using nlohmann::json;

namespace {

constexpr double deg = rh::pi / 180.0;

/// JSON number, or null for a non-finite value (JSON has no inf or NaN).
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string fmt(double x, int digits = 6) { return io::significant(x, digits); }

/// |eq. 45| [deg] where |theta| is largest.
double lode_eq45_deg(const solver1d::MarchResult& m) { return std::fabs(m.lode_eq45_at_max) / deg; }

}  // namespace

json stats_json(const solver1d::IdaStats& st) {
    return {{"steps", st.steps},
            {"residual_evals", st.residual_evals},
            {"jacobian_evals", st.jacobian_evals},
            {"linear_iters", st.linear_iters},
            {"nonlinear_iters", st.nonlinear_iters},
            {"nonlinear_conv_fails", st.nonlinear_conv_fails},
            {"error_test_fails", st.error_test_fails},
            {"last_order", st.last_order}};
}

json params_json(const solver1d::LayerParams& layer, const solver1d::SpreadingParams& spread) {
    const auto& v = layer.viscosity;
    const auto& f = v.friction;
    return {{"slope_deg", layer.slope / deg},
            {"depth", layer.depth},
            {"gravity", layer.gravity},
            {"rho", v.rho},
            {"rho_s", f.rho_s},
            {"grain_diameter", f.grain_diameter},
            {"mu_s", f.mu_s},
            {"mu_2", f.mu_2},
            {"i_0", f.i_0},
            {"nu_min", v.nu_min},
            {"nu_max", v.nu_max},
            {"mn_calibration", rh::to_string(v.mn_calibration)},
            {"width_shape", rh::name_of(spread.width_shape)},
            {"width_ratio", spread.width_ratio},
            {"length_factor", spread.length_factor},
            {"shallow_eps_max", spread.shallow_eps_max},
            {"norm", "||A|| = sqrt(tr(A^2)/2) (paper eq. 8)"}};
}

json layer1d_run_json(rh::Surface m, const solver1d::Layer1dResult& r, const solver1d::LayerParams& layer,
                      const solver1d::Layer1dOptions& opt) {
    return {{"model", rh::short_name(m)},
            {"nz", opt.nz},
            {"error_max_rel", number_or_null(r.error_max)},
            {"surface_velocity", r.surface_velocity},
            {"surface_velocity_exact", number_or_null(bagnold_velocity(layer, layer.depth, layer.depth))},
            {"basal_shear_stress", r.basal_shear_stress},
            {"lode_max_deg", r.lode_max / deg},
            {"capped_faces", r.capped_faces},
            {"steady", r.steady},
            {"t_steady", r.t_steady},
            {"steps", r.stats.steps},
            {"stats", stats_json(r.stats)},
            {"wall_s", r.wall_s}};
}

json layer1d_json(const json& runs, const solver1d::LayerParams& layer, const solver1d::SpreadingParams& spread,
                  const solver1d::Layer1dOptions& opt) {
    return {{"mode", "1d"},
            {"bagnold_inertial_number", number_or_null(bagnold_inertial_number(layer))},
            {"runs", runs},
            {"options",
             {{"nz", opt.nz},
              {"rtol", opt.ida.rtol},
              {"atol", opt.ida.atol},
              {"steady_tol", opt.steady_tol},
              {"max_steps", opt.ida.max_steps}}},
            {"params", params_json(layer, spread)}};
}

std::string layer1d_text_header(const solver1d::LayerParams& layer, const solver1d::Layer1dOptions& opt) {
    const auto& f = layer.viscosity.friction;
    std::ostringstream o;
    o << "granvisc shallow --mode 1d: uniform layer from rest to steady state (SUNDIALS IDA)\n"
      << "  slope " << fmt(layer.slope / deg) << " deg, depth " << fmt(layer.depth) << " m, mu(I) (mu_s " << fmt(f.mu_s)
      << ", mu_2 " << fmt(f.mu_2) << ", I_0 " << fmt(f.i_0) << "), N_z " << opt.nz << ", rtol " << fmt(opt.ida.rtol)
      << ", atol " << fmt(opt.ida.atol) << "\n"
      << "  Bagnold: I = " << fmt(bagnold_inertial_number(layer))
      << ", u_s = " << fmt(bagnold_velocity(layer, layer.depth, layer.depth)) << " m/s\n"
      << "  model  error_max/u_s  u_s [m/s]   max|theta| [deg]  t_steady [s]  steps  wall [s]\n";
    return o.str();
}

std::string layer1d_text_row(rh::Surface m, const solver1d::Layer1dResult& r) {
    std::ostringstream o;
    o << "  " << rh::short_name(m) << "     " << fmt(r.error_max, 4) << "      " << fmt(r.surface_velocity, 7) << "   "
      << fmt(r.lode_max / deg, 3) << "                " << fmt(r.t_steady, 4) << "        " << r.stats.steps << "   "
      << fmt(r.wall_s, 3) << "\n";
    return o.str();
}

std::string layer1d_warning(rh::Surface m, const solver1d::Layer1dResult& r) {
    if (r.steady) return "";
    return std::string(rh::short_name(m)) + ": no steady state within t_max; the error is that of the last state";
}

double lode_max_x_over_length(const SweepRun& r, const solver1d::LayerParams& layer) {
    return r.result.lode_max_x * r.eps / layer.depth;
}

std::vector<std::string> sweep_warnings(const SweepResult& res) {
    std::vector<std::string> out;
    for (const auto& r : res.runs)
        for (const auto& w : r.result.warnings)
            if (r.model == rh::Surface::drucker_prager) out.push_back(w);
            else if (w.rfind("no steady state", 0) == 0 || w.rfind("the flow turned subcritical", 0) == 0)
                out.push_back(std::string(rh::short_name(r.model)) + ": " + w);
    return out;
}

json sweep_run_json(const SweepRun& r, const solver1d::LayerParams& layer, const solver1d::SpreadingParams& spread) {
    const auto& m = r.result;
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
    return {{"eps", r.eps},
            {"model", rh::short_name(r.model)},
            {"lode_max_deg", m.lode_max / deg},
            {"lode_signed_deg", m.lode_at_max / deg},
            {"lode_max_at",
             {{"x", m.lode_max_x}, {"x_over_L", lode_max_x_over_length(r, layer)}, {"z_over_h", m.lode_max_zh}}},
            {"lode_eq45_deg", lode_eq45_deg(m)},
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
            {"shallow", r.eps <= spread.shallow_eps_max},
            {"warnings", m.warnings},
            {"steps", m.stats.steps},
            {"stats", stats_json(m.stats)},
            {"wall_s", m.wall_s}};
}

json auto_json(const std::vector<EpsChoice>& choices) {
    json out = json::array();
    for (const auto& [eps, ch] : choices) {
        json record = scene::choice_record(ch);
        record["eps"] = eps;
        out.push_back(record);
    }
    return out;
}

json sweep_json(const AutoSweep& s, const solver1d::LayerParams& layer, const solver1d::SpreadingParams& spread,
                const solver1d::MarchOptions& march, const SweepParams& sweep,
                const std::vector<std::string>& model_names) {
    const SweepResult& res = s.result;
    json runs = json::array();
    for (const auto& r : res.runs) runs.push_back(sweep_run_json(r, layer, spread));
    return {
        {"mode", "quasi2d"},
        {"runs", runs},
        {"lode_exponent", number_or_null(res.lode_exponent)},
        {"lode_exponent_all_eps", number_or_null(res.lode_exponent_all)},
        {"eps_threshold", number_or_null(res.eps_threshold)},
        {"tol", sweep.tol},
        {"fit_eps_max", sweep.fit_eps_max},
        {"wall_s", res.wall_s},
        {"threads", sweep.threads},
        {"options",
         {{"formulation", rh::name_of(march.formulation)},
          {"nz", march.nz},
          {"nx", march.nx},
          {"x_stretch", march.x_stretch},
          {"transient_steady_tol", march.steady_tol},
          {"linear_solver", rh::name_of(march.linear_solver)},
          {"rtol", march.ida.rtol},
          {"atol", march.ida.atol},
          {"max_steps", march.ida.max_steps},
          {"stations", march.stations},
          {"flow_floor", march.flow_floor},
          {"lode_bin_deg", march.lode_bin_deg}}},
        {"params", params_json(layer, spread)},
        {"auto", auto_json(s.choices)},
        {"effects",
         {{"yield_surfaces", model_names},
          {"friction_law", rh::to_string(layer.viscosity.friction.law)},
          {"viscosity_cap", {layer.viscosity.nu_min, layer.viscosity.nu_max}},
          {"pressure", "lithostatic"},
          {"lode_angle_in_viscosity", "MC and MN runs only (DP does not use it)"}}},
    };
}

std::string sweep_text(const AutoSweep& s, const solver1d::LayerParams& layer, const solver1d::SpreadingParams& spread,
                       const solver1d::MarchOptions& march, const SweepParams& sweep) {
    const SweepResult& res = s.result;
    std::ostringstream o;
    const bool transient = march.formulation == solver1d::Formulation::transient;
    o << "granvisc shallow: quasi-2D laterally spreading layer, "
      << (transient ? "time-dependent on N_x stations to steady state (full tensor, hydrostatic gradient)"
                    : "marched downslope (reduced: viscosity without D_xx, no hydrostatic gradient)")
      << ", SUNDIALS IDA\n"
      << "  slope " << fmt(layer.slope / deg) << " deg, inlet depth " << fmt(layer.depth) << " m, width "
      << rh::name_of(spread.width_shape) << " x" << fmt(spread.width_ratio) << " over " << fmt(spread.length_factor)
      << " L, N_z " << march.nz << ", rtol " << fmt(march.ida.rtol) << ", atol " << fmt(march.ida.atol) << ", ";
    if (transient)
        o << "N_x " << march.nx << " (x-stretch " << fmt(march.x_stretch) << "), steady tol " << fmt(march.steady_tol)
          << ", " << rh::name_of(march.linear_solver) << "\n";
    else o << march.stations << " stations\n";
    o << "  eps      model  max|theta|  (z/h, x/L)      eq.45   dissip.|theta|<5  du_mean vs dp  dtau_b vs dp  "
         "steps  wall [s]\n";
    for (const auto& r : res.runs) {
        const auto& m = r.result;
        o << "  " << fmt(r.eps, 3) << std::string(9 - std::min<std::size_t>(8, fmt(r.eps, 3).size()), ' ')
          << rh::short_name(r.model) << "     " << fmt(m.lode_max / deg, 4) << " deg  (" << fmt(m.lode_max_zh, 3)
          << ", " << fmt(lode_max_x_over_length(r, layer), 3) << ")   " << fmt(lode_eq45_deg(m), 4) << "   "
          << fmt(m.power_fraction_5deg, 4) << "            " << fmt(r.flux_rel_diff_vs_dp, 3) << "       "
          << fmt(r.basal_shear_rel_diff_vs_dp, 3) << "     " << m.stats.steps << "  " << fmt(m.wall_s, 3) << "\n";
    }
    o << "  max|theta| ~ eps^s: s = " << fmt(res.lode_exponent, 3) << " (DP, eps <= " << fmt(sweep.fit_eps_max) << "), "
      << fmt(res.lode_exponent_all, 3) << " over all eps\n";
    if (std::isfinite(res.eps_threshold))
        o << "  MC or MN differ from DP by more than " << fmt(100 * sweep.tol)
          << "% above eps = " << fmt(res.eps_threshold, 3) << ": below it the deformation type does not matter\n";
    else
        o << "  MC and MN stay within " << fmt(100 * sweep.tol)
          << "% of DP over the sweep: the deformation type does not matter here\n";
    for (const auto& [eps, ch] : s.choices)
        o << "  auto, eps = " << fmt(eps, 3) << ": " << rh::short_name(ch.surface) << ": " << ch.reason << "\n";
    o << "  total " << fmt(res.wall_s, 3) << " s on " << sweep.threads << " threads\n";
    return o.str();
}

}  // namespace granvisc::shallow
