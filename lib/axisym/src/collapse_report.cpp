#include "granvisc/rheology/constants.hpp"
#include "granvisc/axisym/collapse_report.hpp"

#include <cmath>
#include <cstdio>

#include "granvisc/axisym/threads.hpp"
#include "granvisc/io/number.hpp"

namespace granvisc::axisym {

namespace co = granvisc::collapse;
namespace rh = granvisc::rheology;
using nlohmann::json;

namespace {

/// JSON number, or null for a non-finite value (JSON has no inf or NaN).
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

std::string fmt(double x, int digits = 6) { return io::significant(x, digits); }

/// x in the printf format `format`, or "-" where x is not finite (nothing to compare with).
std::string number_or_dash(double x, const char* format) {
    if (!std::isfinite(x)) return "-";
    char b[32];
    std::snprintf(b, sizeof b, format, x);
    return b;
}

/// "+1.23%" (signed) or "1.23%", or "-" for NaN.
std::string percent(double x, bool sign = true) { return number_or_dash(100 * x, sign ? "%+.2f%%" : "%.2f%%"); }

/// printf into a string.
template <class... Args>
std::string format(const char* f, Args... args) {
    std::string b(256, '\0');
    const auto n = static_cast<std::size_t>(std::snprintf(b.data(), b.size(), f, args...));
    if (n >= b.size()) {
        b.resize(n + 1);
        std::snprintf(b.data(), b.size(), f, args...);
    }
    b.resize(n);
    return b;
}

}  // namespace

json friction_json(const rh::FrictionParams& f) {
    json j = {{"law", rh::to_string(f.law)}};
    if (f.law == rh::FrictionLaw::constant) {
        j["mu"] = std::sin(f.phi);
        return j;
    }
    j.update({{"mu_s", f.mu_s}, {"i_0", f.i_0}, {"grain_diameter", f.grain_diameter}, {"rho_s", f.rho_s}});
    if (f.law == rh::FrictionLaw::mu_i) j["mu_2"] = f.mu_2;
    else j.update({{"mu_d", f.mu_d}, {"mu_inf", f.mu_inf}, {"alpha_reg", f.alpha_reg}, {"i_1n", f.i_1n}});
    return j;
}

double lube_runout_or_nan(const co::CollapseCase& c) {
    return c.geometry.shape == co::Shape::cylinder ? co::lube_runout(c.geometry.h0, c.geometry.r0) : NAN;
}

json case_json(const co::CollapseCase& c) {
    const auto& g = c.geometry;
    return {{"name", c.name},
            {"shape", g.shape == co::Shape::ring ? "ring" : "cylinder"},
            {"h0", g.h0},
            {"r0", g.r0},
            {"r_inner", g.r_inner},
            {"domain_r", g.domain_r},
            {"domain_z", g.domain_z},
            {"aspect_ratio", g.aspect_ratio()},
            {"sand_volume", g.sand_volume()},
            {"phi_deg", c.sand.friction.phi * 180.0 / rheology::pi},
            {"friction", friction_json(c.sand.friction)},
            {"rho_sand", c.sand.rho},
            {"nu_min", c.sand.nu_min},
            {"nu_max", c.sand.nu_max},
            {"rho_air", c.air.rho},
            {"nu_air", c.air.nu},
            {"cell", c.numerics.cell},
            {"cells_r", c.numerics.cells_r(g)},
            {"cells_z", c.numerics.cells_z(g)},
            {"t_end", c.numerics.t_end},
            {"max_courant", c.numerics.max_courant},
            {"max_dt", c.numerics.max_dt},
            {"write_times", c.numerics.write_times},
            {"gravity", c.gravity},
            {"runout_threshold", c.runout_threshold},
            {"lube_runout", number_or_null(lube_runout_or_nan(c))}};
}

std::vector<double> deposit_levels(const co::CollapseCase& c, const std::vector<double>& fractions) {
    std::vector<double> levels;
    for (double f : fractions) levels.push_back(f * c.geometry.h0);
    return levels;
}

json run_json(const RunResult& r, const co::CollapseCase& c, const Grid& g, const std::vector<double>& levels) {
    const double r0 = c.geometry.r0;
    // where the final deposit falls below each level (the body; the runout is the front)
    json contours = json::array();
    if (!r.h_final.empty())
        for (double level : levels)
            contours.push_back({{"h", level}, {"r", runout_radius(g, r.h_final, level, r.r_start)}});
    json j = {{"model", r.model},
              {"status", r.status},
              {"runout", r.runout},
              {"final_height", r.final_height},
              {"volume_error", r.volume_error},
              {"sand_beyond_deposit", r.sand_beyond_deposit},
              {"steps", r.steps},
              {"rejected_steps", r.rejected_steps},
              {"transport_limited", r.transport_limited},
              {"dt_mean", r.dt_mean},
              {"wall_s", r.wall_s},
              {"dissipation_fraction_lode_5deg",
               number_or_null(r.dissipation.energy.empty() ? NAN : r.dissipation_fraction_lode_5deg)},
              {"relative_runout", (r.runout - r0) / r0},
              {"contours", contours},
              {"dt_min", r.dt_min},
              {"dt_max", r.dt_max},
              {"dt_limited_by", r.dt_limit_mostly},
              {"max_courant", r.max_courant},
              {"max_alpha_excess", r.max_alpha_excess},
              {"t_reached", r.t_end_reached},
              {"momentum_iterations_per_step", r.steps ? double(r.momentum_iterations) / double(r.steps) : 0.0},
              {"pressure_iterations_per_step", r.steps ? double(r.pressure_iterations) / double(r.steps) : 0.0},
              {"stage_wall_s",
               {{"interface", r.stage_times.interface},
                {"properties", r.stage_times.properties},
                {"momentum", r.stage_times.momentum},
                {"projection", r.stage_times.projection},
                {"diagnostics", r.stage_times.diagnostics}}}};
    json snaps = json::array();
    for (const auto& s : r.snapshots) {
        json sj = {{"label", s.label}, {"t", s.t}, {"runout", s.runout}, {"final_height", s.final_height}};
        if (s.ratios.mc_dp.cells > 0)
            sj["stress_ratios"] = {
                {"mc_dp", {{"max", s.ratios.mc_dp.max}, {"p99", s.ratios.mc_dp.p99}, {"min", s.ratios.mc_dp.min}}},
                {"mn_dp", {{"max", s.ratios.mn_dp.max}, {"p99", s.ratios.mn_dp.p99}, {"min", s.ratios.mn_dp.min}}},
                {"cells", s.ratios.mc_dp.cells}};
        sj["shear_band_area"] = s.bands.isochoric_area;
        sj["fast_area"] = s.bands.fast_area;
        snaps.push_back(sj);
    }
    j["snapshots"] = snaps;
    if (!r.dissipation.energy.empty())
        j["dissipation"] = {{"edges_deg", r.dissipation.edges_deg}, {"energy_J", r.dissipation.energy}};
    return j;
}

std::vector<std::optional<DepositDifference>> deposit_differences(const std::vector<RunResult>& runs, const Grid& g,
                                                                  const co::CollapseCase& c,
                                                                  const std::vector<double>& levels) {
    std::vector<std::optional<DepositDifference>> d(runs.size());
    for (std::size_t k = 1; k < runs.size(); ++k)
        if (runs[0].status == "completed" && runs[k].status == "completed")
            d[k] = deposit_difference(g, runs[0].h_final, runs[k].h_final, c.runout_threshold, runs[0].r_start, levels);
    return d;
}

json deposit_json(const std::optional<DepositDifference>& diff, const std::string& reference) {
    if (!diff) return nullptr;  // a run that did not complete
    const DepositDifference& d = *diff;
    json contours = json::array();
    for (std::size_t k = 0; k < d.levels.size(); ++k)
        contours.push_back({{"h", d.levels[k]}, {"change", number_or_null(d.contours[k])}});
    return {{"reference", reference},
            {"runout", number_or_null(d.runout)},
            {"volume", number_or_null(d.volume)},
            {"height", number_or_null(d.height)},
            {"contours", contours}};
}

json summary_json(const co::CollapseCase& c, const std::vector<RunResult>& runs, const RunSettings& s, const Grid& g,
                  const std::vector<double>& levels, const std::vector<std::optional<DepositDifference>>& diffs) {
    json summary = {{"case", c.name}, {"cell", c.numerics.cell}, {"runs", json::array()}};
    for (const auto& r : runs) summary["runs"].push_back(run_json(r, c, g, levels));
    for (std::size_t k = 1; k < runs.size(); ++k)
        summary["runs"][k]["deposit_difference"] = deposit_json(diffs[k], runs[0].model);
    summary["lube_runout"] = number_or_null(lube_runout_or_nan(c));
    summary["case_parameters"] = case_json(c);
    summary["effects"] = {{"implicit_viscous_term", true},
                          {"hoop_term", true},
                          {"cross_terms", true},
                          {"air_viscous_stress", s.air_viscous_stress},
                          {"momentum_advection", true},
                          {"momentum_advection_scheme", to_string(s.solver.advection)},
                          {"momentum_transport", to_string(s.solver.momentum_transport)},
                          {"wall_viscosity", to_string(s.solver.wall_viscosity)},
                          {"friction_law", rh::to_string(c.sand.friction.law)}};
    summary["diagnostics"] = s.diagnostics.names();
    summary["linear_solver"] = to_string(s.solver.momentum_solver.preconditioner);
    summary["time_scheme"] = to_string(s.solver.time_scheme);
    summary["viscosity_corrections"] = s.solver.viscosity_corrections;
    summary["threads"] = threads();
    return summary;
}

std::string summary_text(const co::CollapseCase& c, const std::vector<RunResult>& runs, const RunSettings& s,
                         const std::string& out, const std::vector<std::optional<DepositDifference>>& diffs) {
    const double lube = lube_runout_or_nan(c);
    std::string t = "collapse " + c.name + ": h0 = " + fmt(c.geometry.h0) + " m, r0 = " + fmt(c.geometry.r0) +
                    " m, a = " + fmt(c.geometry.aspect_ratio(), 4) + ", cell " + fmt(c.numerics.cell * 1e3, 4) +
                    " mm (" + std::to_string(c.numerics.cells_r(c.geometry)) + " x " +
                    std::to_string(c.numerics.cells_z(c.geometry)) + "), t_end " + fmt(c.numerics.t_end) + " s\n";
    if (std::isfinite(lube)) t += "Lube et al. (2004) runout: " + fmt(lube, 4) + " m\n";
    else t += "Lube et al. (2004): a law for cylinders, not compared for a ring (runout = outer front)\n";
    t += std::string("effects: implicit viscous term (complete, hoop term), air viscous stress ") +
         (s.air_viscous_stress ? "on" : "off (inviscid air)") + ", momentum advection on (" +
         to_string(s.solver.advection) + ", " + to_string(s.solver.momentum_transport) + " form), wall viscosity " +
         to_string(s.solver.wall_viscosity) + "\n";
    t += "time steps: " + to_string(s.solver.time_scheme) + ", " + std::to_string(s.solver.viscosity_corrections) +
         " viscosity correction" + (s.solver.viscosity_corrections == 1 ? "" : "s") + " per step\n";
    std::string dn;
    for (const auto& n : s.diagnostics.names()) dn += (dn.empty() ? "" : ", ") + n;
    t += "diagnostics: " + (dn.empty() ? std::string("none") : dn) + "\n\n";
    t += format("%-5s %-10s %-10s %-9s %-10s %-7s %-10s %-8s %-9s %s\n", "model", "runout_m", "vs_Lube", "h_inf_m",
                "vol_err", "steps", "dt_mean_s", "wall_s", "E|th|<5", "status");
    for (const auto& r : runs) {
        const std::string vs_lube = number_or_dash((r.runout - lube) / lube, "%+.3f");  // a ring has no Lube runout
        t += format("%-5s %-10.4f %-10s %-9.4f %-10.2e %-7ld %-10.3g %-8.2f %-9s %s\n", r.model.c_str(), r.runout,
                    vs_lube.c_str(), r.final_height, r.volume_error, r.steps, r.dt_mean, r.wall_s,
                    r.dissipation.energy.empty() ? "-" : fmt(r.dissipation_fraction_lode_5deg, 3).c_str(),
                    r.status.c_str());
    }
    for (const auto& r : runs)
        t += format("%s: %.3g%% of the sand lies beyond the runout\n", r.model.c_str(), 100 * r.sand_beyond_deposit);
    for (std::size_t k = 1; k < runs.size(); ++k) {
        if (!diffs[k]) continue;
        const DepositDifference& d = *diffs[k];
        t += format("%s against %s: runout %s; deposit: %s of the volume moved, height changed by up to %s",
                    runs[k].model.c_str(), runs[0].model.c_str(), percent(d.runout).c_str(),
                    percent(d.volume, false).c_str(), percent(d.height, false).c_str());
        for (std::size_t l = 0; l < d.levels.size(); ++l)
            t +=
                format("%s %.3g mm %s", l ? "," : "; h falls below", 1e3 * d.levels[l], percent(d.contours[l]).c_str());
        t += "\n";
    }
    if (!out.empty()) t += "\noutput: " + out + '\n';
    return t;
}

void add_outputs_json(nlohmann::json& summary, const std::string& folder, const std::string& vtk_format,
                      const CollapseFieldFiles* fields, const nlohmann::json& auto_record) {
    using nlohmann::json;
    summary["output"] = folder.empty() ? json(nullptr) : json(folder);
    summary["vtk"] = {{"format", vtk_format}, {"nonfinite", fields ? fields->nonfinite() : json::array()}};
    if (fields && vtk_format == "xml")
        for (const auto& [m, file] : fields->collections()) summary["vtk"]["collections"][m] = file;
    if (!auto_record.is_null()) summary["auto"] = auto_record;
}

std::string progress_text(const std::string& model, std::size_t k, std::size_t n, const Progress& p) {
    const double after = static_cast<double>(n - k - 1);  // runs still to come after this one
    const double all = p.eta_s + after * (p.wall_s + p.eta_s);
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s (%zu/%zu): step %ld  t = %.4f s  dt = %.2e s  wall %.1f s  ETA %.0f s, all models %.0f s   ",
                  model.c_str(), k + 1, n, p.step, p.t, p.dt, p.wall_s, p.eta_s, all);
    return line;
}

}  // namespace granvisc::axisym
