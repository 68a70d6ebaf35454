// granvisc collapse: the paper's axisymmetric granular collapses (section 4).
//
// Parses the flags into a collapse::CollapseCase (every geometric, material and numerical
// parameter is a flag over the --case preset) plus axisym::RunSettings, then
//   --run            runs granvisc's own axisymmetric solver (granvisc::axisym) for each model
//                    and writes the outputs into --out DIR (created fresh; --force replaces it);
//   --openfoam DIR   writes an OpenFOAM case of the same description for one --model
//                    (granvisc::foam: wedge mesh, dictionaries, Allrun, the viscosity plug-in);
//   neither          prints the case (text or --json).
// Text by default, one JSON document with --json; progress on stderr only when it is a
// terminal. Ctrl-C (SIGINT), a scheduler's SIGTERM or a closed terminal's SIGHUP ends the run
// (the auto pilot run included) after the current step, writes the current state and ends by
// that signal (exit status 130, 143, 129). A blow-up, or the step or wall-time limit, writes the
// last good state and exits with code 1. No physics here.
#include <algorithm>
#include <atomic>
#include <limits>
#include <csignal>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "collapse_figures.hpp"
#include "collapse_sweep.hpp"
#include "granvisc/axisym/collapse_run.hpp"
#include "granvisc/axisym/threads.hpp"
#include "granvisc/axisym/vti.hpp"
#include "granvisc/axisym/vtk.hpp"
#include "granvisc/collapse/case.hpp"
#include "granvisc/foam/case_writer.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/quote.hpp"
#include "granvisc/scene/auto_surface.hpp"
#include "provenance.hpp"
#include "scene_binder.hpp"
#include "scene_cli.hpp"
#include "subcommands.hpp"

namespace granvisc::app {

namespace {

namespace ax = granvisc::axisym;
namespace co = granvisc::collapse;
namespace rh = granvisc::rheology;
using nlohmann::json;

/// The signal (SIGINT, SIGTERM or SIGHUP) that asked the run to stop, 0 if none; the run polls it after
/// every step (a signal handler can do nothing else).
std::atomic<int> g_stop_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the stop flag is set in a signal handler");
extern "C" void on_stop_signal(int sig) { g_stop_signal.store(sig); }

/// SIGINT, SIGTERM and SIGHUP ask the run to stop (g_stop_signal) from construction, before the
/// output folder is staged, until destruction, after it is committed; then the previous handlers.
class StopSignals {
public:
    StopSignals() {
        g_stop_signal.store(0);
        old_int_ = std::signal(SIGINT, on_stop_signal);
        old_term_ = std::signal(SIGTERM, on_stop_signal);
        old_hup_ = std::signal(SIGHUP, on_stop_signal);
    }
    ~StopSignals() {
        std::signal(SIGINT, old_int_);
        std::signal(SIGTERM, old_term_);
        std::signal(SIGHUP, old_hup_);
    }
    StopSignals(const StopSignals&) = delete;
    StopSignals& operator=(const StopSignals&) = delete;

private:
    void (*old_int_)(int) = SIG_DFL;
    void (*old_term_)(int) = SIG_DFL;
    void (*old_hup_)(int) = SIG_DFL;
};

const char* signal_name(int sig) { return sig == SIGTERM ? "SIGTERM" : sig == SIGHUP ? "SIGHUP" : "SIGINT"; }

/// Say what was kept, then die of the signal itself (the shell sees 128 + sig, and a script's
/// loop stops too).
[[noreturn]] void die_of_signal(int sig, const std::string& kept) {
    std::cerr << "granvisc: interrupted (" << signal_name(sig) << "): " << kept << '\n';
    std::cout.flush();
    std::fflush(stdout);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    std::exit(128 + sig);  // not reached
}

struct CollapseOptions {
    std::string case_name = "cylinder-low";
    bool run = false;
    std::vector<std::string> models = {"dp", "mc", "mn"};  // "auto": chosen from a coarse DP pilot run
    std::string out;
    bool force = false, json = false, clean_staging = false;
    bool dry_run = false;  // --dry-run: stop after every check
    std::vector<std::string> diagnostics = {"all"};
    double auto_tolerance = 0.01;
    // geometry / material / numerics: applied over the preset only when given
    std::string shape;
    double h0 = 0, r0 = 0, r_inner = 0, domain_r = 0, domain_z = 0;
    double phi_deg = 36.5, rho_sand = 1430, nu_min = 1e-5, nu_max = 1.0, p_min = 0, strain_rate_floor = 0;
    std::string friction = "constant", mn_calibration = "isochoric";
    double grain_diameter = 0.5e-3, rho_grain = 2500, mu_s = 0.382, mu_2 = 0.643, i_0 = 0.279;
    double mu_d = 0.557, mu_inf = 0.05, alpha_reg = 1.9, i_1n = 0;  // mu_i_regularised; i_1n 0: the root of C(I)
    double rho_air = 1.0, nu_air = 1.48e-5;
    bool inviscid_air = false;
    double cell = 1.0 / 600.0;
    double t_end = 0.5, max_courant = 1.0, max_dt = 5e-3, gravity = 9.81;
    std::vector<double> write_times = {0.1, 0.2, 0.5};
    double runout_threshold = 1e-3;
    std::vector<double> contour_levels = {0.05, 0.1, 0.2};  // fractions of h0
    std::string linear_solver = "multigrid";
    std::string advection = "tvd";
    std::string momentum_transport = "advective";
    std::string wall_viscosity = "wall";
    double rel_tol_momentum = 1e-8, rel_tol_pressure = 1e-8;
    int threads = 0;
    double lode_field_time = 0.2;
    std::string vtk_format = "xml";  // xml: .vti + .pvd per model; legacy: ASCII .vtk
    long max_steps = 1000000;        // per model run; exit 1 naming the time reached
    double max_wall_s = 0;           // per model run [s]; 0: no limit
    // --openfoam DIR: the OpenFOAM case of the same description (granvisc::foam)
    std::string openfoam, model = "dp", solver = "interFoam", openfoam_time_step = "viscous-limit";
    double wedge_deg = 5.0;
    int procs = 1;
    // 3D domains (granvisc::foam::Domain); the slope scene's lengths 0: their defaults
    std::string domain = "wedge", decomposition = "simple", column = "cylinder";
    double slope_deg = 15.0, column_width = 0, column_x = 0, domain_x = 0, domain_y = 0;
    nlohmann::json scene;  // the resolved scene, recorded in every output
    // --sweep-aspect (collapse_sweep.hpp)
    CollapseSweepOptions sweep;
};

/// The case: the preset, then every geometry key the scene (or a flag) set. Throws
/// UsageError / invalid_argument.
co::CollapseCase make_case(const CollapseOptions& o) {
    auto given = [&](const char* path) { return SceneBinder::is_set(o.scene, path); };
    co::CollapseCase c = co::preset(o.case_name);
    auto& g = c.geometry;
    if (given("geometry.shape")) {
        if (o.shape == "cylinder") g.shape = co::Shape::cylinder;
        else if (o.shape == "ring") g.shape = co::Shape::ring;
        else throw UsageError("--shape '" + o.shape + "': expected cylinder or ring");
        if (g.shape == co::Shape::cylinder) g.r_inner = 0.0;  // a ring preset's r_inner is a ring's
    }
    if (given("geometry.h0")) g.h0 = o.h0;
    if (given("geometry.r0")) g.r0 = o.r0;
    if (given("geometry.r_inner")) g.r_inner = o.r_inner;
    if (given("geometry.domain_r")) g.domain_r = o.domain_r;
    if (given("geometry.domain_z")) g.domain_z = o.domain_z;
    if (!(std::isfinite(o.phi_deg) && o.phi_deg > 0 && o.phi_deg < 90))
        throw UsageError("material.phi_deg: " + fmt(o.phi_deg) + " deg is out of range: expected (0, 90)");
    c.sand.friction.phi = o.phi_deg * M_PI / 180.0;
    c.sand.rho = o.rho_sand;
    c.sand.nu_min = o.nu_min;
    c.sand.nu_max = o.nu_max;
    c.sand.p_min = o.p_min;
    c.sand.strain_rate_floor = o.strain_rate_floor;
    try {
        c.sand.friction.law = rh::friction_law_from_name(o.friction);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--friction: ") + e.what());
    }
    c.sand.friction.grain_diameter = o.grain_diameter;
    c.sand.friction.rho_s = o.rho_grain;
    c.sand.friction.mu_s = o.mu_s;
    c.sand.friction.mu_2 = o.mu_2;
    c.sand.friction.i_0 = o.i_0;
    c.sand.friction.mu_d = o.mu_d;
    c.sand.friction.mu_inf = o.mu_inf;
    c.sand.friction.alpha_reg = o.alpha_reg;
    c.sand.friction.i_1n = o.i_1n;
    // mu_d <= mu_s is left to co::validate below (rheology::validate names both values)
    if (c.sand.friction.law == rh::FrictionLaw::mu_i_regularised && !given("material.i_1n") &&
        c.sand.friction.mu_d > c.sand.friction.mu_s) {
        try {
            c.sand.friction.i_1n = rh::well_posed_i1n(c.sand.friction);  // the lower root of C(I)
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("material.i_1n: not given, and ") + e.what());
        }
    }
    if (o.mn_calibration == "isochoric") c.sand.mn_calibration = rh::MnCalibration::isochoric;
    else if (o.mn_calibration == "meridian") c.sand.mn_calibration = rh::MnCalibration::meridian;
    else throw UsageError("--mn-calibration '" + o.mn_calibration + "': expected isochoric or meridian");
    c.air.rho = o.rho_air;
    c.air.nu = o.nu_air;
    c.numerics.cell = o.cell;  // the flag takes a fraction such as 1/600 (the paper's 1.67 mm: 300 x 120 cells)
    c.numerics.t_end = o.t_end;
    c.numerics.max_courant = o.max_courant;
    c.numerics.max_dt = o.max_dt;
    c.numerics.write_times = o.write_times;
    c.gravity = o.gravity;
    c.runout_threshold = o.runout_threshold;
    co::validate(c);  // std::invalid_argument naming the field -> exit 2
    return c;
}

std::vector<rh::Surface> parse_models(const std::vector<std::string>& names) {
    std::vector<rh::Surface> v;
    for (const auto& m : names) {
        if (m == "auto") continue;  // resolved by the pilot run
        try {
            v.push_back(rh::surface_from_name(m, true));
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("--models: ") + e.what());
        }
    }
    return v;
}

/// parse(), with its std::invalid_argument turned into a UsageError that names the flag.
template <class Parse>
auto parse_flag(const char* flag, Parse&& parse) {
    try {
        return parse();
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string(flag) + ": " + e.what());
    }
}

ax::RunSettings make_settings(const CollapseOptions& o, bool have_out) {
    ax::RunSettings s;
    s.air_viscous_stress = !o.inviscid_air;
    s.diagnostics = parse_flag("--diagnostics", [&] { return ax::DiagnosticSet::from_names(o.diagnostics); });
    if (!have_out) s.diagnostics.vtk = false;  // nowhere to write fields: do not compute them
    s.solver.momentum_solver.preconditioner =
        parse_flag("--linear-solver", [&] { return ax::preconditioner_from_string(o.linear_solver); });
    s.solver.pressure_solver.preconditioner = s.solver.momentum_solver.preconditioner;
    s.solver.advection = parse_flag("--advection", [&] { return ax::advection_scheme_from_string(o.advection); });
    s.solver.momentum_transport =
        parse_flag("--momentum-transport", [&] { return ax::momentum_transport_from_string(o.momentum_transport); });
    s.solver.wall_viscosity =
        parse_flag("--wall-viscosity", [&] { return ax::wall_viscosity_from_string(o.wall_viscosity); });
    s.solver.momentum_solver.rel_tol = o.rel_tol_momentum;
    s.solver.pressure_solver.rel_tol = o.rel_tol_pressure;
    s.lode_field_time = o.lode_field_time;
    s.max_steps = o.max_steps;
    s.max_wall_s = o.max_wall_s;
    ax::validate(s.solver.momentum_solver);
    ax::validate(s.solver.pressure_solver);
    ax::validate(s);
    if (o.threads < 0) throw UsageError("--threads " + std::to_string(o.threads) + ": expected >= 0 (0: automatic)");
    return s;
}

/// The friction law and the coefficients it uses (the regularised law's I_1^N as given or computed).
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
            {"phi_deg", c.sand.friction.phi * 180.0 / M_PI},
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
            {"lube_runout", number_or_null(g.shape == co::Shape::cylinder ? co::lube_runout(g.h0, g.r0) : NAN)}};
}

/// The deposit's contour levels [m]: --contour-levels (fractions of h0; by default 5, 10 and 20%,
/// i.e. 5, 10, 20 mm for the low cylinder).
std::vector<double> deposit_levels(const co::CollapseCase& c, const std::vector<double>& fractions) {
    std::vector<double> levels;
    for (double f : fractions) levels.push_back(f * c.geometry.h0);
    return levels;
}

json run_json(const ax::RunResult& r, const co::CollapseCase& c, const ax::Grid& g, const std::vector<double>& levels) {
    const double r0 = c.geometry.r0;
    // where the final deposit falls below each level (the body; the runout is the front)
    json contours = json::array();
    if (!r.h_final.empty())
        for (double level : levels)
            contours.push_back({{"h", level}, {"r", ax::runout_radius(g, r.h_final, level, r.r_start)}});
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

/// Each run's final deposit against the first run's (none for element 0, and none where either
/// run did not complete: nothing to compare).
std::vector<std::optional<ax::DepositDifference>> deposit_differences(const std::vector<ax::RunResult>& runs,
                                                                      const ax::Grid& g, const co::CollapseCase& c,
                                                                      const std::vector<double>& levels) {
    std::vector<std::optional<ax::DepositDifference>> d(runs.size());
    for (std::size_t k = 1; k < runs.size(); ++k)
        if (runs[0].status == "completed" && runs[k].status == "completed")
            d[k] = ax::deposit_difference(g, runs[0].h_final, runs[k].h_final, c.runout_threshold, runs[0].r_start,
                                          levels);
    return d;
}

json deposit_json(const std::optional<ax::DepositDifference>& diff, const std::string& reference) {
    if (!diff) return nullptr;  // a run that did not complete
    const ax::DepositDifference& d = *diff;
    json contours = json::array();
    for (std::size_t k = 0; k < d.levels.size(); ++k)
        contours.push_back({{"h", d.levels[k]}, {"change", number_or_null(d.contours[k])}});
    return {{"reference", reference},
            {"runout", number_or_null(d.runout)},
            {"volume", number_or_null(d.volume)},
            {"height", number_or_null(d.height)},
            {"contours", contours}};
}

/// x in the printf format `format`, or "-" where x is not finite (nothing to compare with).
std::string number_or_dash(double x, const char* format) {
    if (!std::isfinite(x)) return "-";
    char b[32];
    std::snprintf(b, sizeof b, format, x);
    return b;
}

/// "+1.23%" (signed) or "1.23%", or "-" for NaN.
std::string percent(double x, bool sign = true) { return number_or_dash(100 * x, sign ? "%+.2f%%" : "%.2f%%"); }

void print_text(const co::CollapseCase& c, const std::vector<ax::RunResult>& runs, const ax::RunSettings& s,
                const std::string& out, const std::vector<std::optional<ax::DepositDifference>>& diffs) {
    const double lube = c.geometry.shape == co::Shape::cylinder ? co::lube_runout(c.geometry.h0, c.geometry.r0) : NAN;
    std::cout << "collapse " << c.name << ": h0 = " << fmt(c.geometry.h0) << " m, r0 = " << fmt(c.geometry.r0)
              << " m, a = " << fmt(c.geometry.aspect_ratio(), 4) << ", cell " << fmt(c.numerics.cell * 1e3, 4)
              << " mm (" << c.numerics.cells_r(c.geometry) << " x " << c.numerics.cells_z(c.geometry) << "), t_end "
              << fmt(c.numerics.t_end) << " s\n";
    if (std::isfinite(lube)) std::cout << "Lube et al. (2004) runout: " << fmt(lube, 4) << " m\n";
    else std::cout << "Lube et al. (2004): a law for cylinders, not compared for a ring (runout = outer front)\n";
    std::cout << "effects: implicit viscous term (complete, hoop term), air viscous stress "
              << (s.air_viscous_stress ? "on" : "off (inviscid air)") << ", momentum advection on ("
              << ax::to_string(s.solver.advection) << ", " << ax::to_string(s.solver.momentum_transport)
              << " form), wall viscosity " << ax::to_string(s.solver.wall_viscosity) << "\n";
    std::string dn;
    for (const auto& n : s.diagnostics.names()) dn += (dn.empty() ? "" : ", ") + n;
    std::cout << "diagnostics: " << (dn.empty() ? "none" : dn) << "\n\n";
    std::printf("%-5s %-10s %-10s %-9s %-10s %-7s %-10s %-8s %-9s %s\n", "model", "runout_m", "vs_Lube", "h_inf_m",
                "vol_err", "steps", "dt_mean_s", "wall_s", "E|th|<5", "status");
    for (const auto& r : runs) {
        const std::string vs_lube = number_or_dash((r.runout - lube) / lube, "%+.3f");  // a ring has no Lube runout
        std::printf("%-5s %-10.4f %-10s %-9.4f %-10.2e %-7ld %-10.3g %-8.2f %-9s %s\n", r.model.c_str(), r.runout,
                    vs_lube.c_str(), r.final_height, r.volume_error, r.steps, r.dt_mean, r.wall_s,
                    r.dissipation.energy.empty() ? "-" : fmt(r.dissipation_fraction_lode_5deg, 3).c_str(),
                    r.status.c_str());
    }
    for (const auto& r : runs)
        std::printf("%s: %.3g%% of the sand lies beyond the runout\n", r.model.c_str(), 100 * r.sand_beyond_deposit);
    for (std::size_t k = 1; k < runs.size(); ++k) {
        if (!diffs[k]) continue;
        const ax::DepositDifference& d = *diffs[k];
        std::printf("%s against %s: runout %s; deposit: %s of the volume moved, height changed by up to %s",
                    runs[k].model.c_str(), runs[0].model.c_str(), percent(d.runout).c_str(),
                    percent(d.volume, false).c_str(), percent(d.height, false).c_str());
        for (std::size_t l = 0; l < d.levels.size(); ++l)
            std::printf("%s %.3g mm %s", l ? "," : "; h falls below", 1e3 * d.levels[l],
                        percent(d.contours[l]).c_str());
        std::printf("\n");
    }
    std::cout << std::flush;
    if (!out.empty()) std::cout << "\noutput: " << out << '\n';
}

/// The OpenFOAM domain and its keys; refuses keys that the chosen domain does not use.
granvisc::foam::OpenfoamOptions domain_options(const CollapseOptions& o) {
    namespace gf = granvisc::foam;
    auto given = [&](const char* path) { return SceneBinder::is_set(o.scene, path); };
    gf::OpenfoamOptions fo;
    fo.domain = parse_flag("--openfoam-domain", [&] { return gf::parse_domain(o.domain); });
    if (given("output.wedge_deg") && fo.domain != gf::Domain::wedge)
        throw UsageError("--wedge-deg " + fmt(o.wedge_deg) + ": the " + gf::domain_name(fo.domain) +
                         " domain is 3D, it has no wedge (expected --openfoam-domain wedge)");
    for (const char* key : {"geometry.slope_deg", "geometry.column", "geometry.column_width", "geometry.column_x",
                            "geometry.domain_x", "geometry.domain_y"})
        if (given(key) && fo.domain != gf::Domain::slope)
            throw UsageError(std::string(key) + ": a key of the slope domain, expected --openfoam-domain slope (not " +
                             gf::domain_name(fo.domain) + ")");
    fo.slope.column = parse_flag("--column", [&] { return gf::parse_column_shape(o.column); });
    if (given("geometry.column_width") && fo.slope.column != gf::ColumnShape::box)
        throw UsageError("--column-width " + fmt(o.column_width) +
                         " m: the width of a box column, expected --column box");
    if (given("geometry.slope_deg")) fo.slope.slope = o.slope_deg * M_PI / 180.0;
    if (given("geometry.column_width")) fo.slope.column_width = o.column_width;
    if (given("geometry.column_x")) fo.slope.column_x = o.column_x;
    if (given("geometry.domain_x")) fo.slope.length = o.domain_x;
    if (given("geometry.domain_y")) fo.slope.half_width = o.domain_y;
    fo.decomposition = parse_flag("--decomposition", [&] { return gf::parse_decomposition(o.decomposition); });
    return fo;
}

/// --openfoam DIR: one model's OpenFOAM case; every check happens before anything is written.
void write_openfoam_case(co::CollapseCase c, const CollapseOptions& o) {
    if (o.run) throw UsageError("--openfoam and --run: choose one (the OpenFOAM case runs with its ./Allrun)");
    std::vector<rh::Surface> model;
    try {
        model = parse_models({o.model});
    } catch (const UsageError&) {
    }
    if (model.size() != 1) throw UsageError("--model '" + o.model + "': expected one of dp, mc, mn");
    c.sand.surface = model.front();
    granvisc::foam::OpenfoamOptions fo = domain_options(o);
    if (SceneBinder::is_set(o.scene, "output.wedge_deg")) fo.wedge_angle = o.wedge_deg * M_PI / 180.0;
    fo.procs = o.procs;
    fo.solver = granvisc::foam::parse_solver(o.solver);
    fo.time_stepping = granvisc::foam::parse_time_stepping(o.openfoam_time_step);
    if (o.dry_run) {
        granvisc::foam::validate_for_openfoam(c, fo);
        dry_run_stop(true);
        return;
    }
    const granvisc::foam::WrittenCase w = granvisc::foam::write_case(
        c, fo, o.openfoam, o.force,
        {{"granvisc-scene.json", o.scene.dump(2) + "\n"},
         {"granvisc.json", described({{"case", c.name}}, "collapse-openfoam", o.scene).dump(2) + "\n"}});
    fo = granvisc::foam::with_defaults(fo, c);
    const bool wedge = fo.domain == granvisc::foam::Domain::wedge;
    const double max_delta_t = granvisc::foam::max_delta_t(c.numerics.cell, c.sand.nu_max, c.numerics.max_dt, fo);
    const std::string friction = granvisc::rheology::to_string(c.sand.friction.law);
    const json j = {{"case", c.name},
                    {"dir", w.dir.string()},
                    {"model", w.model},
                    {"friction", friction},
                    {"solver", w.solver},
                    {"procs", fo.procs},
                    {"decomposition", granvisc::foam::decomposition_name(fo.decomposition)},
                    {"domain", w.domain},
                    {"cells", w.cells},
                    {"wedge_deg", wedge ? json(fo.wedge_angle * 180.0 / M_PI) : json(nullptr)},
                    {"time_stepping", granvisc::foam::time_stepping_name(fo.time_stepping)},
                    {"cells_r", w.cells_r},
                    {"cells_z", w.cells_z},
                    {"cell", c.numerics.cell},
                    {"write_interval", w.write_interval},
                    {"max_delta_t", max_delta_t},
                    {"sand_volume_wedge", w.sand_volume_wedge},
                    {"sand_volume", w.sand_volume},
                    {"files", w.files},
                    {"run", "cd " + w.dir.string() + " && ./Allrun"}};
    json jj = j;
    if (fo.domain == granvisc::foam::Domain::slope)
        jj["slope"] = {{"slope_deg", fo.slope.slope * 180.0 / M_PI},
                       {"column", granvisc::foam::column_shape_name(fo.slope.column)},
                       {"column_width", fo.slope.column_width},
                       {"column_x", fo.slope.column_x},
                       {"domain_x", fo.slope.length},
                       {"domain_y", fo.slope.half_width}};
    if (!wedge) jj["cells_xyz"] = {w.cells_x, w.cells_y, w.cells_z};
    if (o.json) {
        print_json(described(jj, "collapse-openfoam", o.scene));
        return;
    }
    const std::string mesh = wedge ? "wedge " + fmt(fo.wedge_angle * 180.0 / M_PI) + " deg, " +
                                         std::to_string(w.cells_r) + " x " + std::to_string(w.cells_z) + " cells"
                                   : w.domain + " domain, " + std::to_string(w.cells_x) + " x " +
                                         std::to_string(w.cells_y) + " x " + std::to_string(w.cells_z) + " cells";
    std::cout << "OpenFOAM case " << w.dir.string() << ": " << c.name << ", " << w.model << " (friction " << friction
              << "), " << w.solver << " on " << fo.procs << " process(es), " << mesh << ", time step "
              << granvisc::foam::time_stepping_name(fo.time_stepping) << " (maxDeltaT " << fmt(max_delta_t) << " s), "
              << w.files.size() << " files\nrun it: cd " << w.dir.string() << " && ./Allrun\n";
}

/// auto: a coarse DP pilot run of the same case (cells of 10 mm where they divide the domain),
/// and the Lode angle below which 95% of its energy is dissipated bounds the stress error DP
/// makes where the work is done (granvisc::scene::choose_surface).
/// Interruptible like every run (SIGINT, SIGTERM, SIGHUP): nullopt when it was interrupted.
std::optional<scene::SurfaceChoice> choose_by_pilot(const co::CollapseCase& c, const ax::RunSettings& settings,
                                                    double tolerance, json& record) {
    co::CollapseCase pilot = c;
    pilot.numerics.cell = std::fmax(c.numerics.cell, 0.01);
    try {
        co::validate(pilot);
    } catch (const std::invalid_argument&) {
        pilot.numerics.cell = c.numerics.cell;
    }
    ax::RunSettings ps = settings;
    ps.diagnostics = ax::DiagnosticSet::from_names({"dissipation"});
    ax::RunCallbacks cb;
    cb.stop = [] { return g_stop_signal.load() != 0; };
    const ax::RunResult r = ax::run_collapse(pilot, rh::Surface::drucker_prager, ps, cb);
    if (r.status == "interrupted") return std::nullopt;
    if (r.status != "completed" || r.dissipation.energy.empty())
        throw ComputationError("yield_surface auto: the DP pilot run did not complete (" + r.status + ")");
    std::vector<double> edges;
    for (double e : r.dissipation.edges_deg) edges.push_back(e * M_PI / 180.0);
    const double q95 = scene::dissipation_quantile(edges, r.dissipation.energy, 0.95);
    const scene::SurfaceChoice ch = scene::choose_surface(
        q95, std::sin(c.sand.friction.phi), tolerance,
        "95% of the energy dissipated in a DP pilot run at " + fmt(pilot.numerics.cell * 1e3, 3) + " mm cells",
        c.sand.mn_calibration);
    record = {{"chosen", rh::short_name(ch.surface)},
              {"reason", ch.reason},
              {"lode_bound_deg", ch.theta_max * 180 / M_PI},
              {"stress_error_mc_vs_dp", ch.stress_error_mc},
              {"stress_error_mn_vs_dp", ch.stress_error_mn},
              {"tolerance", ch.tolerance},
              {"pilot",
               {{"cell", pilot.numerics.cell},
                {"steps", r.steps},
                {"wall_s", r.wall_s},
                {"dissipation_fraction_lode_5deg", r.dissipation_fraction_lode_5deg}}}};
    return ch;
}

/// Keys that only one way of running uses, refused where they would be ignored.
void refuse_ignored_keys(const CollapseOptions& o, const SceneBinder& b) {
    const bool foam = SceneBinder::is_set(o.scene, "output.openfoam");
    if (foam) {
        for (const char* path : {"effects.yield_surface", "output.folder", "output.clean_staging"})
            if (SceneBinder::is_set(o.scene, path) && b.changed(o.scene, path))
                throw UsageError(
                    std::string(b.schema().find(path)->flag) + " " + io::shown(scene::at(o.scene, path).dump()) +
                    ": not used by --openfoam (it writes one case: its surface is --model, its folder --openfoam)");
        return;
    }
    if (b.changed(o.scene, "output.openfoam_domain") && o.domain != "wedge")
        throw UsageError(
            "--openfoam-domain " + o.domain + (o.run ? " with --run" : "") +
            ": granvisc's own solver is axisymmetric; write the 3D case with --openfoam DIR and run its Allrun");
    for (const char* path :
         {"output.openfoam_model", "output.wedge_deg", "output.procs", "output.solver", "output.openfoam_time_step",
          "output.openfoam_domain", "output.decomposition", "geometry.slope_deg", "geometry.column",
          "geometry.column_width", "geometry.column_x", "geometry.domain_x", "geometry.domain_y"})
        if (b.changed(o.scene, path))
            throw UsageError(std::string(b.schema().find(path)->flag) + " " +
                             io::shown(scene::at(o.scene, path).dump()) +
                             ": an OpenFOAM setting, used only with --openfoam DIR");
}

void run_collapse_command(CollapseOptions& o, const SceneBinder& binder) {
    // everything is checked before any computation
    refuse_ignored_keys(o, binder);
    const co::CollapseCase c = make_case(o);
    warn_if_low_branch_ill_posed(c.sand.friction);
    std::vector<rh::Surface> models = parse_models(o.models);
    const bool want_auto = std::find(o.models.begin(), o.models.end(), "auto") != o.models.end();
    if (models.empty() && !want_auto) throw UsageError("--models: expected at least one of dp, mc, mn, auto");
    const bool have_out = SceneBinder::is_set(o.scene, "output.folder");
    const ax::RunSettings settings = make_settings(o, have_out);
    if (sweep_requested(o.scene))
        return run_collapse_sweep(
            c, settings, o.sweep,
            {binder, o.scene, o.models, o.contour_levels, o.out, o.force, o.json, o.dry_run, o.threads});

    if (SceneBinder::is_set(o.scene, "output.openfoam")) {
        if (o.run) throw UsageError("--openfoam and --run: choose one (the OpenFOAM case runs with its ./Allrun)");
        o.openfoam = io::check_output_target("--openfoam", o.openfoam, io::TargetKind::folder, o.force).string();
        write_openfoam_case(c, o);
        return;
    }

    if (!o.run) {
        if (have_out) throw UsageError("--out " + io::quote(o.out) + ": the output of a run: expected --run as well");
        if (dry_run_stop(o.dry_run)) return;
        if (o.json) print_json(described(case_json(c), "collapse-case", o.scene));
        else std::cout << case_json(c).dump(2) << "\n(add --run to simulate it)\n";
        return;
    }
    if (have_out) {
        o.out = io::check_output_target("--out", o.out, io::TargetKind::folder, o.force).string();
        for (const auto& stale : io::stale_staging_folders(o.out)) {
            if (!o.clean_staging) {
                warn("a staging folder of a run that was killed is left: " + io::quote(stale.string(), 4096) +
                     " (its partial output; remove it, or add --clean-staging)");
                continue;
            }
            std::error_code ec;
            std::filesystem::remove_all(stale, ec);
            if (ec)
                throw ComputationError("--clean-staging: cannot remove " + io::quote(stale.string(), 4096) + ": " +
                                       ec.message());
            warn("removed the staging folder of a run that was killed: " + io::quote(stale.string(), 4096));
        }
    }
    if (dry_run_stop(o.dry_run)) return;
    ax::set_threads(o.threads);
    const StopSignals stop_signals;  // before the staged folder, so a signal never leaves it behind
    std::unique_ptr<io::StagedFolder> folder;
    if (have_out) folder = std::make_unique<io::StagedFolder>(o.out, o.force);
    const ax::Grid grid = ax::case_grid(c);
    json auto_record;
    if (want_auto) {
        const std::optional<scene::SurfaceChoice> ch = choose_by_pilot(c, settings, o.auto_tolerance, auto_record);
        if (!ch) {
            folder.reset();  // nothing was computed but the pilot: no output
            die_of_signal(g_stop_signal.load(), "during the auto pilot run, before any output was written");
        }
        if (std::find(models.begin(), models.end(), ch->surface) == models.end()) models.push_back(ch->surface);
        if (!o.json) std::cerr << "granvisc: auto: " << rh::short_name(ch->surface) << ": " << ch->reason << '\n';
    }

    const bool progress = stderr_is_terminal();
    std::vector<ax::RunResult> runs;
    std::string failure;
    std::map<std::string, std::vector<ax::PvdEntry>> pvd;  // per model: the .vti files written
    json nonfinite = json::array();                        // fields with non-finite values, per file
    for (const auto model : models) {
        ax::RunCallbacks cb;
        cb.stop = [] { return g_stop_signal.load() != 0; };
        const std::string mname = rh::short_name(model);
        if (progress)
            cb.progress = [&](const ax::Progress& p) {
                // the whole run: this model's ETA, and each model still to come as long as this one in all
                const double after = static_cast<double>(models.size() - runs.size() - 1);
                const double all = p.eta_s + after * (p.wall_s + p.eta_s);
                std::fprintf(
                    stderr,
                    "\r%s (%zu/%zu): step %ld  t = %.4f s  dt = %.2e s  wall %.1f s  ETA %.0f s, all models %.0f s   ",
                    mname.c_str(), runs.size() + 1, models.size(), p.step, p.t, p.dt, p.wall_s, p.eta_s, all);
            };
        if (folder)
            cb.on_state = [&](const ax::Simulation& sim, const std::string& label, const std::vector<double>* mc,
                              const std::vector<double>* mn) {
                if (!settings.diagnostics.vtk && label != "last_good" && label != "interrupted") return;
                std::string name = label;
                for (char& ch : name)
                    if (ch == '=') ch = '_';
                if (o.vtk_format == "legacy") {
                    io::write_file_atomic(
                        folder->file("vtk/" + mname + "_" + name + ".vtk"),
                        ax::vtk_legacy(sim, "granvisc collapse " + c.name + " " + mname + " " + label, mc, mn));
                    return;
                }
                // numbered so that the files sort in time order; the .pvd (rewritten with each
                // file, so that a stopped run has one) gives ParaView each file's time in seconds
                auto& series = pvd[mname];
                char seq[16];
                std::snprintf(seq, sizeof seq, "%03zu", series.size());
                const std::string file = mname + "_" + seq + "_" + name + ".vti";
                std::map<std::string, std::size_t> bad;
                io::write_file_atomic(folder->file("vtk/" + file), ax::vtk_image_xml(sim, sim.time(), mc, mn, &bad));
                series.push_back({sim.time(), file});
                io::write_file_atomic(folder->file("vtk/" + mname + ".pvd"), ax::pvd_collection(series));
                for (const auto& [field, count] : bad) {
                    warn(mname + " at t = " + fmt(sim.time()) + " s: field " + field + " holds " +
                         std::to_string(count) + " non-finite values (written as they are, in vtk/" + file + ")");
                    nonfinite.push_back({{"model", mname},
                                         {"t", sim.time()},
                                         {"field", field},
                                         {"cells", count},
                                         {"file", "vtk/" + file}});
                }
            };
        runs.push_back(ax::run_collapse(c, model, settings, cb));
        if (progress) std::fprintf(stderr, "\n");
        if (runs.back().status != "completed") {
            failure = mname + ": " + runs.back().status;
            break;
        }
    }

    // Lube et al.'s law is for cylinders: NaN (null in JSON, not drawn) for a ring
    const double lube = c.geometry.shape == co::Shape::cylinder ? co::lube_runout(c.geometry.h0, c.geometry.r0) : NAN;
    json summary = {{"case", c.name}, {"cell", c.numerics.cell}, {"runs", json::array()}};
    const std::vector<double> levels = deposit_levels(c, o.contour_levels);
    for (const auto& r : runs) summary["runs"].push_back(run_json(r, c, grid, levels));
    const auto diffs = deposit_differences(runs, grid, c, levels);
    for (std::size_t k = 1; k < runs.size(); ++k)
        summary["runs"][k]["deposit_difference"] = deposit_json(diffs[k], runs[0].model);
    summary["lube_runout"] = number_or_null(lube);
    summary["case_parameters"] = case_json(c);
    summary["effects"] = {{"implicit_viscous_term", true},
                          {"hoop_term", true},
                          {"cross_terms", true},
                          {"air_viscous_stress", settings.air_viscous_stress},
                          {"momentum_advection", true},
                          {"momentum_advection_scheme", ax::to_string(settings.solver.advection)},
                          {"momentum_transport", ax::to_string(settings.solver.momentum_transport)},
                          {"wall_viscosity", ax::to_string(settings.solver.wall_viscosity)},
                          {"friction_law", rh::to_string(c.sand.friction.law)}};
    summary["diagnostics"] = settings.diagnostics.names();
    summary["linear_solver"] = ax::to_string(settings.solver.momentum_solver.preconditioner);
    summary["threads"] = ax::threads();
    summary["output"] = have_out ? json(o.out) : json(nullptr);
    summary["vtk"] = {{"format", o.vtk_format}, {"nonfinite", nonfinite}};
    if (o.vtk_format == "xml")
        for (const auto& [m, series] : pvd) summary["vtk"]["collections"][m] = "vtk/" + m + ".pvd";
    if (want_auto) summary["auto"] = auto_record;
    summary = described(summary, "collapse", o.scene);

    if (folder) {
        const auto& d = settings.diagnostics;
        io::write_file_atomic(folder->file("summary.json"), summary.dump(2) + "\n");
        if (d.profiles) {
            io::write_file_atomic(folder->file("profiles.csv"), profiles_csv(runs));
            io::write_file_atomic(folder->file("profiles.json"), profiles_json(runs).dump(1) + "\n");
            io::write_file_atomic(folder->file("profiles.svg"),
                                  profiles_svg(runs, c.name, lube, c.geometry.outer_radius()));
        }
        if (d.dissipation) {
            io::write_file_atomic(folder->file("dissipation.csv"), dissipation_csv(runs));
            io::write_file_atomic(folder->file("dissipation.svg"), dissipation_svg(runs, c.name));
        }
        if (d.lode_field)
            for (const auto& r : runs)
                if (r.lode.t >= 0)
                    io::write_file_atomic(folder->file("lode_" + r.model + ".svg"), lode_svg(r, grid, c.name));
        folder->commit();
    }
    if (o.json) print_json(summary);
    else print_text(c, runs, settings, have_out ? o.out : "", diffs);
    const bool interrupted = !runs.empty() && runs.back().status == "interrupted";
    if (const int sig = g_stop_signal.load(); sig != 0 && interrupted)
        die_of_signal(sig, "the state at t = " + fmt(runs.back().t_end_reached) + " s was written" +
                               (have_out ? " to " + io::quote(o.out, 4096) : std::string(" (no --out given)")));
    if (!failure.empty())
        throw ComputationError(
            failure + (have_out ? "; the last good state is in " + io::quote(o.out + "/vtk", 4096) : std::string()));
}

}  // namespace

void setup_collapse(CLI::App& app) {
    auto opt = std::make_shared<CollapseOptions>();
    CLI::App* sub = app.add_subcommand(
        "collapse",
        "Axisymmetric granular collapses (paper section 4): cylinder-low (h0/r0 = 1/2), cylinder-tall (2), ring (1, "
        "r_inner = 2.5 h0), run with granvisc's two-phase finite-volume solver (--run).");
    sub->footer(
        "Examples:\n"
        "  granvisc collapse --case cylinder-low --run --cell 5e-3 --out low5mm\n"
        "  granvisc collapse --case cylinder-tall --run --models dp,mn --cell 2.5e-3 --json\n"
        "  granvisc collapse --case ring --run --out ring --diagnostics profiles,dissipation\n"
        "  granvisc collapse --case ring --model mn --openfoam ring-mn --procs 2   (then ring-mn/Allrun)\n"
        "Outputs in DIR: summary.json, profiles.csv/json/svg, dissipation.csv/svg, lode_<model>.svg, vtk/<model>.pvd\n"
        "(open it in ParaView: the time slider in seconds) with vtk/<model>_NNN_<time>.vti (--vtk-format legacy: "
        "vtk/*.vtk).");
    auto binder = std::make_shared<SceneBinder>("collapse");
    auto cli = std::make_shared<SceneCli>();
    using scene::number_key, scene::integer_key, scene::string_key, scene::numbers_key, scene::names_key,
        scene::boolean_key;
    const double inf = std::numeric_limits<double>::infinity();
    namespace ph = rheology::physical;
    SceneBinder& b = *binder;
    CollapseOptions& o = *opt;
    b.bind(string_key("geometry.case", {}, "preset: the paper's low cylinder, tall cylinder or ring", "--case",
                      {"cylinder-low", "cylinder-tall", "ring"}),
           &o.case_name);
    b.bind(string_key("geometry.shape", {}, "cylinder or ring (null: the preset's)", "--shape", {"cylinder", "ring"}),
           &o.shape, true);
    b.bind(number_key("geometry.h0", {}, "m", "initial height h0 (null: the preset's)", "--h0", 0, inf, true), &o.h0,
           true);
    b.bind(number_key("geometry.r0", {}, "m", "cylinder radius, or ring width, r0 (null: the preset's)", "--r0", 0, inf,
                      true),
           &o.r0, true);
    b.bind(number_key("geometry.r_inner", {}, "m", "inner radius of a ring (null: the preset's)", "--r-inner", 0, inf),
           &o.r_inner, true);
    b.bind(number_key("geometry.domain_r", {}, "m", "domain radius (null: the preset's)", "--domain-r", 0, inf, true),
           &o.domain_r, true);
    b.bind(number_key("geometry.domain_z", {}, "m", "domain height (null: the preset's)", "--domain-z", 0, inf, true),
           &o.domain_z, true);
    b.bind(number_key("geometry.gravity", {}, "m/s^2", "|g|, acting in -z", "--gravity", 0, ph::gravity_max, true),
           &o.gravity);
    b.bind(number_key("material.phi_deg", {}, "deg", "friction angle phi (mu = sin phi)", "--phi", 0, 90, true, true),
           &o.phi_deg);
    b.bind(
        number_key("material.rho", {}, "kg/m^3", "bulk density of the sand", "--rho", ph::density_min, ph::density_max),
        &o.rho_sand);
    b.bind(
        number_key("material.nu_min", {}, "m^2/s", "lower cap of the sand's kinematic viscosity", "--nu-min", 0, inf),
        &o.nu_min);
    b.bind(number_key("material.nu_max", {}, "m^2/s", "upper cap (static zones sit at it)", "--nu-max", 0, inf, true),
           &o.nu_max);
    b.bind(number_key("material.p_min", {}, "Pa", "pressure floor before the rheology", "--p-min", 0, inf), &o.p_min);
    b.bind(number_key("material.strain_rate_floor", {}, "1/s", "||D|| at or below which the sand is at rest",
                      "--strain-rate-floor", 0, inf),
           &o.strain_rate_floor);
    b.bind(number_key("material.grain_diameter", {}, "m", "grain diameter d (mu_i)", "--grain-diameter", 0, inf, true),
           &o.grain_diameter);
    b.bind(number_key("material.rho_s", {}, "kg/m^3", "grain density rho_s in I (mu_i)", "--rho-s", ph::density_min,
                      ph::density_max),
           &o.rho_grain);
    b.bind(number_key("material.mu_s", {}, "", "mu_s of mu(I)", "--mu-s", 0, 1, true, true), &o.mu_s);
    b.bind(number_key("material.mu_2", {}, "", "mu_2 of mu(I)", "--mu-2", 0, 1, true, true), &o.mu_2);
    b.bind(number_key("material.i_0", {}, "", "I_0 of mu(I)", "--i0", 0, inf, true), &o.i_0);
    b.bind(number_key("material.mu_d", {}, "", "mu_d of the regularised mu(I) (Barker & Gray 2017)", "--mu-d", 0, 1,
                      true, true),
           &o.mu_d);
    b.bind(number_key("material.mu_inf", {}, "", "mu_inf of the regularised mu(I)", "--mu-inf", 0, inf), &o.mu_inf);
    b.bind(number_key("material.alpha_reg", {}, "", "alpha of the regularised mu(I)'s low-I branch", "--alpha-reg", 0,
                      inf, true),
           &o.alpha_reg);
    b.bind(number_key("material.i_1n", {}, "",
                      "I_1^N of the regularised mu(I) (null: the lower root of its well-posedness condition C(I))",
                      "--i1n", 0, inf, true),
           &o.i_1n, true);
    b.bind(number_key("material.air_rho", {}, "kg/m^3", "air density", "--rho-air", ph::density_min, ph::density_max),
           &o.rho_air);
    b.bind(number_key("material.air_nu", {}, "m^2/s", "air kinematic viscosity", "--nu-air", 0, inf, true), &o.nu_air);
    b.bind(names_key("effects.yield_surface", {}, "yield surfaces to run; auto: chosen from a coarse DP pilot run",
                     "--models", rh::surface_names(true, {"auto"})),
           &o.models);
    b.bind(number_key("effects.auto_tolerance", {}, "", "relative ||T_dev|| error that auto accepts from DP",
                      "--auto-tol", 0, 1, true, true),
           &o.auto_tolerance);
    b.bind(string_key(
               "effects.friction", {},
               "friction law: constant (mu = sin phi), mu_i (Jop et al. 2006) or mu_i_regularised (Barker & Gray 2017)",
               "--friction", rh::friction_law_names()),
           &o.friction);
    b.bind(string_key("effects.mn_calibration", {}, "k_MN: isochoric (eq. 34) or meridian (MN = MC at +-30 deg)",
                      "--mn-calibration", {"isochoric", "meridian"}),
           &o.mn_calibration);
    b.bind(
        boolean_key("effects.inviscid_air", false, "neglect the air's viscous stress (eta_air = 0)", "--inviscid-air"),
        &o.inviscid_air);
    b.bind(names_key("effects.diagnostics", {}, "diagnostics to compute (the others are not)", "--diagnostics",
                     {"all", "none", "profiles", "vtk", "lode_field", "dissipation", "shear_bands", "stress_ratios"}),
           &o.diagnostics);
    b.bind(number_key("numerics.cell", {}, "m",
                      "cell size (a fraction such as 1/600 on the command line); divides the domain", "--cell", 0, inf,
                      true),
           &o.cell);
    b.bind(number_key("numerics.t_end", {}, "s", "end time", "--t-end", 0, inf, true), &o.t_end);
    b.bind(
        number_key("numerics.max_courant", {}, "", "advective Courant number limiting dt", "--max-courant", 0, 5, true),
        &o.max_courant);
    b.bind(number_key("numerics.max_dt", {}, "s", "largest time step", "--max-dt", 0, inf, true), &o.max_dt);
    b.bind(numbers_key("numerics.write_times", {}, "s", "profile/VTK output times (t_end is always added)",
                       "--write-times", 0, inf, true),
           &o.write_times);
    b.bind(string_key("numerics.linear_solver", {}, "CG preconditioner: multigrid, jacobi, or ldlt (direct)",
                      "--linear-solver", {"multigrid", "jacobi", "ldlt"}),
           &o.linear_solver);
    b.bind(
        string_key("numerics.advection", {}, "momentum advection: tvd (van Leer, second order) or upwind (first order)",
                   "--advection", {"tvd", "upwind"}),
        &o.advection);
    b.bind(string_key(
               "numerics.momentum_transport", {},
               "momentum transport form: advective (rho (v . grad) v from u^n) or conservative (rho v moved with the "
               "VOF's mass fluxes, in its sweeps)",
               "--momentum-transport", {"advective", "conservative"}),
           &o.momentum_transport);
    b.bind(
        string_key("numerics.wall_viscosity", {},
                   "viscosity at the corners on the no-slip walls (their friction): cell-mean (the adjacent cells') or "
                   "wall (the kernel at the wall's own shear rate and pressure: Coulomb-consistent)",
                   "--wall-viscosity", {"cell-mean", "wall"}),
        &o.wall_viscosity);
    b.bind(number_key("numerics.rel_tol_momentum", {}, "", "relative residual of the momentum solve",
                      "--rel-tol-momentum", 0, 1, true, true),
           &o.rel_tol_momentum);
    b.bind(number_key("numerics.rel_tol_pressure", {}, "", "relative residual of the pressure solve",
                      "--rel-tol-pressure", 0, 1, true, true),
           &o.rel_tol_pressure);
    b.bind(integer_key("numerics.threads", {},
                       "threads (0: the cores other processes leave idle; results do not depend on it)", "--threads", 0,
                       256),
           &o.threads);
    b.bind(
        integer_key("numerics.max_steps", {},
                    "time steps per model run at most; a run that reaches it stops (exit 1) with its last good state",
                    "--max-steps", 1, 1e9),
        &o.max_steps);
    b.bind(number_key("numerics.max_wall_s", {}, "s",
                      "wall time per model run at most (0: no limit); a run that reaches it stops (exit 1) with its "
                      "last good state",
                      "--max-wall", 0, inf),
           &o.max_wall_s);
    b.bind(number_key("output.runout_threshold", {}, "m", "h(r) below which the deposit ends", "--runout-threshold", 0,
                      inf, true),
           &o.runout_threshold);
    b.bind(numbers_key("output.contour_levels", {}, "",
                       "deposit contours reported per run and compared between models, as fractions of h0",
                       "--contour-levels", 0, 1, true),
           &o.contour_levels);
    b.bind(number_key("output.lode_field_time", {}, "s", "time of the Lode-angle map (nearest output time)",
                      "--lode-field-time", 0, inf),
           &o.lode_field_time);
    b.bind(string_key("output.vtk_format", {},
                      "fields as VTK XML image data (.vti, one .pvd time series per model) or legacy ASCII .vtk",
                      "--vtk-format", {"xml", "legacy"}),
           &o.vtk_format);
    b.bind(boolean_key("output.run", false, "simulate the case with granvisc's axisymmetric solver", "--run"), &o.run);
    b.bind(string_key("output.folder", nullptr, "output folder (created fresh; refused if it exists, unless --force)",
                      "--out"),
           &o.out, true);
    b.bind(boolean_key("output.force", false, "replace an existing output folder", "--force"), &o.force);
    b.bind(boolean_key("output.clean_staging", false,
                       "remove the staging folders (.NAME.tmp-PID-N beside --out) of runs that were killed; without it "
                       "they are named in a warning",
                       "--clean-staging"),
           &o.clean_staging);
    b.bind(boolean_key("output.json", false, "print one JSON summary on stdout instead of text", "--json"), &o.json);
    b.bind(string_key("output.openfoam", nullptr,
                      "write an OpenFOAM v1912 case of this description into DIR (run DIR/Allrun)", "--openfoam"),
           &o.openfoam, true);
    b.bind(string_key("output.openfoam_model", {}, "yield surface of the OpenFOAM case", "--model",
                      rh::openfoam_surface_names()),
           &o.model);
    b.bind(number_key("output.wedge_deg", {}, "deg", "OpenFOAM wedge opening angle (null: 5 deg; wedge domain only)",
                      "--wedge-deg", 0, 10, true),
           &o.wedge_deg, true);
    b.bind(string_key("output.openfoam_domain", {},
                      "OpenFOAM domain: wedge (axisymmetric), quarter (3D quarter of the column, two symmetry planes) "
                      "or slope (3D column on an inclined plane, half domain)",
                      "--openfoam-domain", {"wedge", "quarter", "slope"}),
           &o.domain);
    b.bind(
        string_key("output.decomposition", {}, "decomposePar method for --procs: simple (fewest cut faces) or scotch",
                   "--decomposition", {"simple", "scotch"}),
        &o.decomposition);
    b.bind(number_key("geometry.slope_deg", {}, "deg", "slope domain: inclination of the base plane (null: 15 deg)",
                      "--slope-deg", 0, 45, false, true),
           &o.slope_deg, true);
    b.bind(string_key("geometry.column", {},
                      "slope domain: the column, a cylinder of radius r0 or a box 2 r0 long "
                      "(null: cylinder)",
                      "--column", {"cylinder", "box"}),
           &o.column, true);
    b.bind(
        number_key("geometry.column_width", {}, "m",
                   "slope domain: width of a box column across the slope (null: 2 r0)", "--column-width", 0, inf, true),
        &o.column_width, true);
    b.bind(number_key("geometry.column_x", {}, "m",
                      "slope domain: the column's centre from the upslope wall (null: 1.5 r0)", "--column-x", 0, inf,
                      true),
           &o.column_x, true);
    b.bind(number_key("geometry.domain_x", {}, "m", "slope domain: length along the slope (null: column_x + 4.5 r0)",
                      "--domain-x", 0, inf, true),
           &o.domain_x, true);
    b.bind(
        number_key("geometry.domain_y", {}, "m",
                   "slope domain: half width across the slope, symmetry plane y = 0 (null: 2 r0, a box's column_width)",
                   "--domain-y", 0, inf, true),
        &o.domain_y, true);
    b.bind(integer_key("output.procs", {}, "OpenFOAM MPI processes for Allrun (decomposePar + mpirun)", "--procs", 1,
                       4096),
           &o.procs);
    b.bind(string_key("output.solver", {}, "OpenFOAM solver", "--solver", {"interFoam", "multiphaseInterFoam"}),
           &o.solver);
    b.bind(
        string_key("output.openfoam_time_step", {},
                   "OpenFOAM time stepping: viscous-limit (momentum predictor, dt <= min(max_dt, 0.5 cell^2 / nu_max): "
                   "robust, tiny steps) or courant (no momentum predictor, dt by the Courant number and max_dt: "
                   "70x fewer steps at 10 mm cells, ~1000x at 1.67 mm)",
                   "--openfoam-time-step", {"viscous-limit", "courant"}),
        &o.openfoam_time_step);
    bind_sweep_keys(b, o.sweep);
    add_scene_options(sub, b.schema(), *cli);
    sub->callback([opt, binder, cli] {
        if (!resolve_into(*binder, *cli, opt->scene)) return;
        opt->dry_run = cli->dry_run;
        run_collapse_command(*opt, *binder);
    });
}

}  // namespace granvisc::app
