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

std::string fmt(double x, int digits = 6) { return io::significant(x, digits); }

/// |eq. 45| [deg] where |theta| is largest.
double lode_eq45_deg(const solver1d::MarchResult& m) { return std::fabs(m.lode_eq45_at_max) / deg; }

}  // namespace

io::Record stats_json(const solver1d::IdaStats& st) {
    io::Record j;
    j.count("steps", st.steps).count("residual_evals", st.residual_evals).count("jacobian_evals", st.jacobian_evals);
    j.count("linear_iters", st.linear_iters).count("nonlinear_iters", st.nonlinear_iters);
    j.count("nonlinear_conv_fails", st.nonlinear_conv_fails).count("error_test_fails", st.error_test_fails);
    j.count("last_order", st.last_order);
    return j;
}

io::Record params_json(const solver1d::LayerParams& layer, const solver1d::SpreadingParams& spread) {
    const auto& v = layer.viscosity;
    const auto& f = v.friction;
    io::Record j;
    j.put("slope_deg", layer.slope / deg, "deg").put("depth", layer.depth, "m").put("gravity", layer.gravity, "m/s^2");
    j.put("rho", v.rho, "kg/m^3").put("rho_s", f.rho_s, "kg/m^3").put("grain_diameter", f.grain_diameter, "m");
    j.put("mu_s", f.mu_s, "1").put("mu_2", f.mu_2, "1").put("i_0", f.i_0, "1");
    j.put("nu_min", v.nu_min, "m^2/s").put("nu_max", v.nu_max, "m^2/s");
    j.put("mn_calibration", rh::to_string(v.mn_calibration)).put("width_shape", rh::name_of(spread.width_shape));
    j.put("width_ratio", spread.width_ratio, "1").put("length_factor", spread.length_factor, "1");
    j.put("shallow_eps_max", spread.shallow_eps_max, "1").put("norm", "||A|| = sqrt(tr(A^2)/2) (paper eq. 8)");
    return j;
}

io::Record layer1d_run_json(rh::Surface m, const solver1d::Layer1dResult& r, const solver1d::LayerParams& layer,
                            const solver1d::Layer1dOptions& opt) {
    io::Record j;
    j.put("model", rh::short_name(m)).count("nz", opt.nz).put("error_max_rel", r.error_max, "1");
    j.put("surface_velocity", r.surface_velocity, "m/s");
    j.put("surface_velocity_exact", bagnold_velocity(layer, layer.depth, layer.depth), "m/s");
    j.put("basal_shear_stress", r.basal_shear_stress, "Pa").put("lode_max_deg", r.lode_max / deg, "deg");
    j.count("capped_faces", r.capped_faces).put("steady", r.steady).put("t_steady", r.t_steady, "s");
    j.count("steps", r.stats.steps).put("stats", stats_json(r.stats)).put("wall_s", r.wall_s, "s");
    return j;
}

io::Record layer1d_json(const std::vector<io::Record>& runs, const solver1d::LayerParams& layer,
                        const solver1d::SpreadingParams& spread, const solver1d::Layer1dOptions& opt) {
    io::Record j;
    j.put("mode", "1d").put("bagnold_inertial_number", bagnold_inertial_number(layer), "1").put("runs", runs);
    j.put("options", io::Record()
                         .count("nz", opt.nz)
                         .put("rtol", opt.ida.rtol, "1")
                         .put("atol", opt.ida.atol, "1")
                         .put("steady_tol", opt.steady_tol, "1")
                         .count("max_steps", opt.ida.max_steps));
    j.put("params", params_json(layer, spread));
    return j;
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

io::Record sweep_run_json(const SweepRun& r, const solver1d::LayerParams& layer,
                          const solver1d::SpreadingParams& spread) {
    const auto& m = r.result;
    std::vector<io::Record> hist;
    for (std::size_t b = 0; b < m.power.size(); ++b)
        hist.push_back(io::Record()
                           .put("theta_lo_deg", m.lode_bin_edges[b] / deg, "deg")
                           .put("theta_hi_deg", m.lode_bin_edges[b + 1] / deg, "deg")
                           .put("power_W", m.power[b], "W"));
    const auto& out = m.stations.back();
    std::vector<io::Record> stations;
    for (const auto& st : m.stations)
        stations.push_back(io::Record()
                               .put("x", st.x, "m")
                               .put("depth", st.depth, "m")
                               .put("width_ratio", st.width_ratio, "1")
                               .put("mean_velocity", st.mean_velocity, "m/s")
                               .put("surface_velocity", st.surface_velocity, "m/s")
                               .put("basal_shear_stress", st.basal_shear_stress, "Pa")
                               .put("lode_max_deg", st.lode_max / deg, "deg"));
    io::Record j;
    j.put("eps", r.eps, "1").put("model", rh::short_name(r.model)).put("lode_max_deg", m.lode_max / deg, "deg");
    j.put("lode_signed_deg", m.lode_at_max / deg, "deg");
    j.put("lode_max_at", io::Record()
                             .put("x", m.lode_max_x, "m")
                             .put("x_over_L", lode_max_x_over_length(r, layer), "1")
                             .put("z_over_h", m.lode_max_zh, "1"));
    j.put("lode_eq45_deg", lode_eq45_deg(m), "deg");
    j.put("lode_eq45_printed_deg", 3.0 * std::fabs(m.lode_eq45_at_max) / deg, "deg");
    j.put("flux_rel_diff_vs_dp", r.flux_rel_diff_vs_dp, "1");
    j.put("basal_shear_rel_diff_vs_dp", r.basal_shear_rel_diff_vs_dp, "1");
    j.put("dissipation_fraction_lode_5deg", m.power_fraction_5deg, "1").put("dissipation_histogram", hist);
    j.put("depth_out", out.depth, "m").put("stations", stations).put("mean_velocity_out", out.mean_velocity, "m/s");
    j.put("basal_shear_stress_out", out.basal_shear_stress, "Pa");
    j.put("froude_inlet", m.froude_inlet, "1").put("froude_outlet", m.froude_outlet, "1");
    j.put("steady", m.steady).put("t_steady", m.t_steady, "s").put("steady_rate", m.steady_rate, "1/s");
    j.count("capped_faces", m.capped_faces).put("shallow", r.eps <= spread.shallow_eps_max);
    j.put("warnings", json(m.warnings)).count("steps", m.stats.steps).put("stats", stats_json(m.stats));
    j.put("wall_s", m.wall_s, "s");
    return j;
}

std::vector<io::Record> auto_json(const std::vector<EpsChoice>& choices) {
    std::vector<io::Record> out;
    for (const auto& [eps, ch] : choices) out.push_back(scene::choice_record(ch).put("eps", eps, "1"));
    return out;
}

io::Record sweep_json(const AutoSweep& s, const solver1d::LayerParams& layer, const solver1d::SpreadingParams& spread,
                      const solver1d::MarchOptions& march, const SweepParams& sweep,
                      const std::vector<std::string>& model_names) {
    const SweepResult& res = s.result;
    std::vector<io::Record> runs;
    for (const auto& r : res.runs) runs.push_back(sweep_run_json(r, layer, spread));
    io::Record j;
    j.put("mode", "quasi2d").put("runs", runs).put("lode_exponent", res.lode_exponent, "1");
    j.put("lode_exponent_all_eps", res.lode_exponent_all, "1").put("eps_threshold", res.eps_threshold, "1");
    j.put("tol", sweep.tol, "1").put("fit_eps_max", sweep.fit_eps_max, "1").put("wall_s", res.wall_s, "s");
    j.count("threads", sweep.threads);
    j.put("options", io::Record()
                         .put("formulation", rh::name_of(march.formulation))
                         .count("nz", march.nz)
                         .count("nx", march.nx)
                         .put("x_stretch", march.x_stretch, "1")
                         .put("transient_steady_tol", march.steady_tol, "1")
                         .put("linear_solver", rh::name_of(march.linear_solver))
                         .put("rtol", march.ida.rtol, "1")
                         .put("atol", march.ida.atol, "1")
                         .count("max_steps", march.ida.max_steps)
                         .count("stations", march.stations)
                         .put("flow_floor", march.flow_floor, "1")
                         .put("lode_bin_deg", march.lode_bin_deg, "deg"));
    j.put("params", params_json(layer, spread)).put("auto", auto_json(s.choices));
    j.put("effects", io::Record()
                         .put("yield_surfaces", json(model_names))
                         .put("friction_law", rh::to_string(layer.viscosity.friction.law))
                         .put("viscosity_cap", json{layer.viscosity.nu_min, layer.viscosity.nu_max}, "m^2/s")
                         .put("pressure", "lithostatic")
                         .put("lode_angle_in_viscosity", "MC and MN runs only (DP does not use it)"));
    return j;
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
