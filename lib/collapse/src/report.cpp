#include "granvisc/rheology/constants.hpp"
#include "granvisc/collapse/report.hpp"

#include <cmath>
#include <cstdio>

#include "granvisc/axisym/threads.hpp"
#include "granvisc/io/number.hpp"
#include "granvisc/io/quote.hpp"

namespace granvisc::collapse {

namespace rh = granvisc::rheology;

namespace {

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

io::Record friction_json(const rh::FrictionParams& f) {
    io::Record j;
    j.put("law", rh::to_string(f.law));
    if (f.law == rh::FrictionLaw::constant) {
        j.put("mu", std::sin(f.phi), "1");
        return j;
    }
    j.put("mu_s", f.mu_s, "1").put("i_0", f.i_0, "1").put("grain_diameter", f.grain_diameter, "m");
    j.put("rho_s", f.rho_s, "kg/m^3");
    if (f.law == rh::FrictionLaw::mu_i) j.put("mu_2", f.mu_2, "1");
    else
        j.put("mu_d", f.mu_d, "1")
            .put("mu_inf", f.mu_inf, "1")
            .put("alpha_reg", f.alpha_reg, "1")
            .put("i_1n", f.i_1n, "1");
    return j;
}

double lube_runout_or_nan(const CollapseCase& c) {
    return c.geometry.shape == Shape::cylinder ? lube_runout(c.geometry.h0, c.geometry.r0) : NAN;
}

io::Record case_json(const CollapseCase& c) {
    const auto& g = c.geometry;
    io::Record j;
    j.put("name", c.name).put("shape", g.shape == Shape::ring ? "ring" : "cylinder");
    j.put("h0", g.h0, "m").put("r0", g.r0, "m").put("r_inner", g.r_inner, "m");
    j.put("domain_r", g.domain_r, "m").put("domain_z", g.domain_z, "m");
    j.put("aspect_ratio", g.aspect_ratio(), "1").put("sand_volume", g.sand_volume(), "m^3");
    j.put("phi_deg", c.sand.friction.phi * 180.0 / rheology::pi, "deg").put("friction", friction_json(c.sand.friction));
    j.put("rho_sand", c.sand.rho, "kg/m^3").put("nu_min", c.sand.nu_min, "m^2/s").put("nu_max", c.sand.nu_max, "m^2/s");
    j.put("rho_air", c.air.rho, "kg/m^3").put("nu_air", c.air.nu, "m^2/s");
    j.put("cell", c.numerics.cell, "m").count("cells_r", c.numerics.cells_r(g)).count("cells_z", c.numerics.cells_z(g));
    j.put("t_end", c.numerics.t_end, "s").put("max_courant", c.numerics.max_courant, "1");
    j.put("max_dt", c.numerics.max_dt, "s").put("write_times", c.numerics.write_times, "s");
    j.put("gravity", c.gravity, "m/s^2").put("runout_threshold", c.runout_threshold, "m");
    j.put("lube_runout", lube_runout_or_nan(c), "m");
    return j;
}

std::vector<double> deposit_levels(const CollapseCase& c, const std::vector<double>& fractions) {
    std::vector<double> levels;
    for (double f : fractions) levels.push_back(f * c.geometry.h0);
    return levels;
}

io::Record run_json(const RunResult& r, const CollapseCase& c, const axisym::Grid& g,
                    const std::vector<double>& levels) {
    const double r0 = c.geometry.r0;
    // where the final deposit falls below each level (the body; the runout is the front)
    std::vector<io::Record> contours;
    if (!r.h_final.empty())
        for (double level : levels)
            contours.push_back(
                io::Record().put("h", level, "m").put("r", runout_radius(g, r.h_final, level, r.r_start), "m"));
    io::Record j;
    j.put("model", r.model).put("status", status_text(r));
    j.put("runout", r.runout, "m").put("final_height", r.final_height, "m");
    j.put("volume_error", r.volume_error, "1").put("sand_beyond_deposit", r.sand_beyond_deposit, "1");
    j.count("steps", r.steps).count("rejected_steps", r.rejected_steps).count("transport_limited", r.transport_limited);
    j.put("dt_mean", r.dt_mean, "s").put("wall_s", r.wall_s, "s");
    j.put("dissipation_fraction_lode_5deg", r.dissipation.energy.empty() ? NAN : r.dissipation_fraction_lode_5deg, "1");
    j.put("relative_runout", (r.runout - r0) / r0, "1").put("contours", contours);
    j.put("dt_min", r.dt_min, "s").put("dt_max", r.dt_max, "s").put("dt_limited_by", r.dt_limit_mostly);
    j.put("max_courant", r.max_courant, "1").put("max_alpha_excess", r.max_alpha_excess, "1");
    j.put("t_reached", r.t_end_reached, "s");
    j.put("momentum_iterations_per_step", r.steps ? double(r.momentum_iterations) / double(r.steps) : 0.0, "count");
    j.put("pressure_iterations_per_step", r.steps ? double(r.pressure_iterations) / double(r.steps) : 0.0, "count");
    io::Record stages;
    stages.put("interface", r.stage_times.interface, "s").put("properties", r.stage_times.properties, "s");
    stages.put("momentum", r.stage_times.momentum, "s").put("projection", r.stage_times.projection, "s");
    stages.put("diagnostics", r.stage_times.diagnostics, "s");
    j.put("stage_wall_s", stages);
    std::vector<io::Record> snaps;
    for (const auto& s : r.snapshots) {
        io::Record sj;
        sj.put("label", s.label)
            .put("t", s.t, "s")
            .put("runout", s.runout, "m")
            .put("final_height", s.final_height, "m");
        if (s.ratios.mc_dp.cells > 0) {
            const auto stats = [](const axisym::RatioStats& x) {
                return io::Record().put("max", x.max, "1").put("p99", x.p99, "1").put("min", x.min, "1");
            };
            sj.put("stress_ratios", io::Record()
                                        .put("mc_dp", stats(s.ratios.mc_dp))
                                        .put("mn_dp", stats(s.ratios.mn_dp))
                                        .count("cells", static_cast<long long>(s.ratios.mc_dp.cells)));
        }
        sj.put("shear_band_area", s.bands.isochoric_area, "m^2").put("fast_area", s.bands.fast_area, "m^2");
        if (s.well_posed) {
            const axisym::WellPosedShares& w = *s.well_posed;
            sj.put("well_posedness", io::Record()
                                         .count("sand_cells", static_cast<long long>(w.sand_cells))
                                         .put("at_rest", w.at_rest, "1")
                                         .put("well_posed", w.well_posed, "1")
                                         .put("ill_posed", w.ill_posed, "1")
                                         .put("ill_posed_low", w.ill_posed_low, "1")
                                         .put("ill_posed_high", w.ill_posed_high, "1")
                                         .put("below_i1n", w.below_i1n, "1")
                                         .put("i_1n", w.i_1n, "1")
                                         .put("i_2n", w.i_2n, "1")
                                         .put("i_median", w.i_median, "1")
                                         .put("i_p99", w.i_p99, "1"));
        }
        snaps.push_back(sj);
    }
    j.put("snapshots", snaps);
    if (!r.dissipation.energy.empty())
        j.put("dissipation",
              io::Record().put("edges_deg", r.dissipation.edges_deg, "deg").put("energy_J", r.dissipation.energy, "J"));
    return j;
}

std::vector<std::optional<axisym::DepositDifference>> deposit_differences(const std::vector<RunResult>& runs,
                                                                          const axisym::Grid& g, const CollapseCase& c,
                                                                          const std::vector<double>& levels) {
    std::vector<std::optional<axisym::DepositDifference>> d(runs.size());
    for (std::size_t k = 1; k < runs.size(); ++k)
        if (runs[0].completed() && runs[k].completed())
            d[k] = deposit_difference(g, runs[0].h_final, runs[k].h_final, c.runout_threshold, runs[0].r_start, levels);
    return d;
}

std::optional<io::Record> deposit_json(const std::optional<axisym::DepositDifference>& diff,
                                       const std::string& reference) {
    if (!diff) return std::nullopt;  // a run that did not complete
    const axisym::DepositDifference& d = *diff;
    std::vector<io::Record> contours;
    for (std::size_t k = 0; k < d.levels.size(); ++k)
        contours.push_back(io::Record().put("h", d.levels[k], "m").put("change", d.contours[k], "1"));
    io::Record j;
    j.put("reference", reference).put("runout", d.runout, "1").put("volume", d.volume, "1");
    j.put("height", d.height, "1").put("contours", contours);
    return j;
}

io::Record summary_json(const CollapseCase& c, const std::vector<RunResult>& runs, const RunSettings& s,
                        const axisym::Grid& g, const std::vector<double>& levels,
                        const std::vector<std::optional<axisym::DepositDifference>>& diffs) {
    io::Record summary;
    summary.put("case", c.name).put("cell", c.numerics.cell, "m");
    std::vector<io::Record> rs;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        io::Record r = run_json(runs[k], c, g, levels);
        if (k > 0) {
            const std::optional<io::Record> d = deposit_json(diffs[k], runs[0].model);
            if (d) r.put("deposit_difference", *d);
            else r.put("deposit_difference", nlohmann::json(nullptr));
        }
        rs.push_back(r);
    }
    summary.put("runs", rs);
    summary.put("lube_runout", lube_runout_or_nan(c), "m");
    summary.put("case_parameters", case_json(c));
    summary.put("effects", nlohmann::json{{"implicit_viscous_term", true},
                                          {"hoop_term", true},
                                          {"cross_terms", true},
                                          {"air_viscous_stress", s.air_viscous_stress},
                                          {"momentum_advection", true},
                                          {"momentum_advection_scheme", rh::name_of(s.solver.advection)},
                                          {"momentum_transport", rh::name_of(s.solver.momentum_transport)},
                                          {"wall_viscosity", rh::name_of(s.solver.wall_viscosity)},
                                          {"friction_law", rh::to_string(c.sand.friction.law)}});
    summary.put("diagnostics", nlohmann::json(s.diagnostics.names()));
    summary.put("linear_solver", rh::name_of(s.solver.momentum_solver.preconditioner));
    summary.put("time_scheme", rh::name_of(s.solver.time_scheme));
    summary.count("viscosity_corrections", s.solver.viscosity_corrections);
    summary.count("threads", axisym::threads());
    return summary;
}

std::string summary_text(const CollapseCase& c, const std::vector<RunResult>& runs, const RunSettings& s,
                         const std::string& out, const std::vector<std::optional<axisym::DepositDifference>>& diffs) {
    const double lube = lube_runout_or_nan(c);
    std::string t = "collapse " + c.name + ": h0 = " + fmt(c.geometry.h0) + " m, r0 = " + fmt(c.geometry.r0) +
                    " m, a = " + fmt(c.geometry.aspect_ratio(), 4) + ", cell " + fmt(c.numerics.cell * 1e3, 4) +
                    " mm (" + std::to_string(c.numerics.cells_r(c.geometry)) + " x " +
                    std::to_string(c.numerics.cells_z(c.geometry)) + "), t_end " + fmt(c.numerics.t_end) + " s\n";
    if (std::isfinite(lube)) t += "Lube et al. (2004) runout: " + fmt(lube, 4) + " m\n";
    else t += "Lube et al. (2004): a law for cylinders, not compared for a ring (runout = outer front)\n";
    t += std::string("effects: implicit viscous term (complete, hoop term), air viscous stress ") +
         (s.air_viscous_stress ? "on" : "off (inviscid air)") + ", momentum advection on (" +
         rh::name_of(s.solver.advection) + ", " + rh::name_of(s.solver.momentum_transport) + " form), wall viscosity " +
         rh::name_of(s.solver.wall_viscosity) + "\n";
    t += "time steps: " + std::string(rh::name_of(s.solver.time_scheme)) + ", " +
         std::to_string(s.solver.viscosity_corrections) + " viscosity correction" +
         (s.solver.viscosity_corrections == 1 ? "" : "s") + " per step\n";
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
                    status_text(r).c_str());
    }
    for (const auto& r : runs)
        t += format("%s: %.3g%% of the sand lies beyond the runout\n", r.model.c_str(), 100 * r.sand_beyond_deposit);
    for (const auto& r : runs) {
        if (r.snapshots.empty() || !r.snapshots.back().well_posed) continue;
        const axisym::WellPosedShares& w = *r.snapshots.back().well_posed;
        t += format(
            "%s at %s: of the sand, %s at rest, %s flowing where mu(I) is ill-posed (C(I) > 0; I < I_1^N "
            "%s, I > I_2^N %s; I_1^N %s, I_2^N %s), median I %s\n",
            r.model.c_str(), r.snapshots.back().label.c_str(), percent(w.at_rest, false).c_str(),
            percent(w.ill_posed, false).c_str(), percent(w.ill_posed_low, false).c_str(),
            percent(w.ill_posed_high, false).c_str(), number_or_dash(w.i_1n, "%.3g").c_str(),
            number_or_dash(w.i_2n, "%.3g").c_str(), number_or_dash(w.i_median, "%.3g").c_str());
    }
    for (std::size_t k = 1; k < runs.size(); ++k) {
        if (!diffs[k]) continue;
        const axisym::DepositDifference& d = *diffs[k];
        t += format("%s against %s: runout %s; deposit: %s of the volume moved, height changed by up to %s",
                    runs[k].model.c_str(), runs[0].model.c_str(), percent(d.runout).c_str(),
                    percent(d.volume, false).c_str(), percent(d.height, false).c_str());
        for (std::size_t l = 0; l < d.levels.size(); ++l)
            t +=
                format("%s %.3g mm %s", l ? "," : "; h falls below", 1e3 * d.levels[l], percent(d.contours[l]).c_str());
        t += "\n";
    }
    if (!out.empty()) t += "\noutput: " + io::shell_quote(out) + '\n';
    return t;
}

void add_outputs_json(io::Record& summary, const std::string& folder, const std::string& vtk_format,
                      const CollapseFieldFiles* fields, const std::optional<io::Record>& auto_record) {
    summary.put("output", folder.empty() ? nlohmann::json(nullptr) : nlohmann::json(folder));
    io::Record vtk;
    vtk.put("format", vtk_format);
    vtk.put("nonfinite", fields ? fields->nonfinite() : std::vector<io::Record>{});
    if (fields && vtk_format == "xml") {
        nlohmann::json collections = nlohmann::json::object();
        for (const auto& [m, file] : fields->collections()) collections[m] = file;
        vtk.put("collections", collections);
    }
    summary.put("vtk", vtk);
    if (auto_record) summary.put("auto", *auto_record);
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

}  // namespace granvisc::collapse
