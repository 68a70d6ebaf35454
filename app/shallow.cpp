// granvisc shallow: the inclined-layer flow on SUNDIALS IDA (issue 3) - the 1D mode against
// Bagnold, and the quasi-2D epsilon sweep: does the yield surface matter for this flow?
//
// Parses options into the solver1d parameter structs, calls granvisc::solver1d, prints text
// (default) or one JSON document (--json), draws max|theta| against epsilon with --svg. No
// physics here. Angles in degrees at the command line only (_deg), radians inside.
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/quote.hpp"
#include "granvisc/rheology/params.hpp"
#include "granvisc/solver1d/layer1d.hpp"
#include "granvisc/shallow/auto_choice.hpp"
#include "granvisc/shallow/report.hpp"
#include "granvisc/shallow/sweep.hpp"
#include "provenance.hpp"
#include "scene_binder.hpp"
#include "scene_cli.hpp"
#include "shallow_figure.hpp"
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
    shallow::SweepParams sweep;
    std::string svg;
    bool json = false, force = false;
    bool dry_run = false;  // --dry-run: stop after every check
    nlohmann::json scene;  // the resolved scene, recorded in the JSON output
};

/// The surfaces named by --models; want_auto tells whether "auto" is among them.
std::vector<rh::Surface> named_surfaces(const std::vector<std::string>& names, bool& want_auto) {
    std::vector<rh::Surface> out;
    for (const auto& m : names) {
        if (m == "auto") want_auto = true;
        else out.push_back(parse_flag("--models", [&] { return rh::surface_from_name(m, true); }));
    }
    return out;
}

void run_1d(ShallowOptions& o) {
    bool want_auto = false;
    const std::vector<rh::Surface> named = named_surfaces(o.models, want_auto);
    const std::vector<rh::Surface> models = shallow::layer1d_models(named, want_auto);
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
    json runs = json::array();
    if (!o.json) std::cout << shallow::layer1d_text_header(o.layer, o.one_d);
    for (auto m : models) {
        s1::LayerParams p = o.layer;
        p.viscosity.surface = m;
        s1::Layer1dResult r;
        try {
            r = s1::solve_layer1d(p, o.one_d);
        } catch (const s1::IdaError& e) {
            throw ComputationError(std::string(rh::short_name(m)) + ": " + e.what());
        }
        if (!r.steady) warn(shallow::layer1d_warning(m, r));
        runs.push_back(shallow::layer1d_run_json(m, r, o.layer, o.one_d));
        if (!o.json) std::cout << shallow::layer1d_text_row(m, r);
    }
    if (o.json) print_json(described(shallow::layer1d_json(runs, o.layer, o.spread, o.one_d), "shallow-1d", o.scene));
}

void run_quasi2d(ShallowOptions& o) {
    o.sweep.eps = o.eps;
    bool want_auto = false;
    o.sweep.models =
        shallow::sweep_models(named_surfaces(o.models, want_auto));  // DP: the reference (and auto's pilot)
    s1::validate(o.layer);
    s1::validate(o.spread);
    s1::validate(o.march);
    shallow::validate(o.sweep);
    if (!std::isfinite(s1::bagnold_inertial_number(o.layer)))
        throw UsageError("--slope-deg " + fmt(o.slope_deg) +
                         ": the quasi-2D inlet is the Bagnold profile, which needs mu_s < tan(slope) < mu_2");
    if (SceneBinder::is_set(o.scene, "output.svg"))
        o.svg = io::check_output_target("--svg", o.svg, io::TargetKind::file, o.force).string();
    if (dry_run_stop(o.dry_run)) return;

    const shallow::AutoSweep s = shallow::run_sweep_with_auto(o.layer, o.spread, o.march, o.sweep, want_auto);
    o.sweep.models = s.models;
    for (const auto& r : s.result.runs)
        if (!r.error.empty())
            throw ComputationError("eps " + fmt(r.eps) + ", " + rh::short_name(r.model) + ": " + r.error);
    for (const auto& w : shallow::sweep_warnings(s.result)) warn(w);
    if (!o.svg.empty()) io::write_file_atomic(o.svg, lode_svg(s.result, o.sweep, o.spread.shallow_eps_max));
    if (o.json) {
        print_json(described(shallow::sweep_json(s, o.layer, o.spread, o.march, o.sweep, o.models), "shallow-quasi2d",
                             o.scene));
        return;
    }
    std::cout << shallow::sweep_text(s, o.layer, o.spread, o.march, o.sweep);
    if (!o.svg.empty()) std::cout << "Wrote " << o.svg << "\n";
}

void run_shallow(ShallowOptions& o) {
    o.layer.slope = o.slope_deg * deg;
    o.spread.width_shape = s1::width_shape_from_string(o.width_shape);
    o.march.formulation = s1::formulation_from_string(o.formulation);
    o.march.linear_solver = s1::transient_solver_from_string(o.linear_solver);
    o.layer.viscosity.mn_calibration =
        parse_flag("--mn-calibration", [&] { return rh::mn_calibration_from_name(o.mn_calibration); });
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
    SceneBinder& b = *binder;
    b.bind(string_key("geometry.mode", {},
                      "1d: uniform layer, error against Bagnold; quasi2d: laterally spreading layer, epsilon sweep",
                      "--mode", {"1d", "quasi2d"}),
           &o->mode);
    b.bind(numbers_key("geometry.eps", {}, "", "aspect ratios eps = H/L of the sweep", "--eps", 1e-6, 10), &o->eps);
    // slope, depth and gravity (solver1d::LayerParam), their ranges checked by solver1d::validate_ranges
    const auto layer_key = [](const char* name) { return scene::param_key(*s1::find_layer_param(name), {}); };
    b.bind(layer_key("slope"), &o->slope_deg);  // in degrees: run_shallow converts
    b.bind(layer_key("depth"), &o->layer.depth);
    b.bind(layer_key("gravity"), &o->layer.gravity);
    b.add_check([](const nlohmann::json& resolved) {
        s1::LayerParams l;  // the declared defaults, each in its range, under the scene's values
        for (const s1::LayerParam* p = s1::layer_params_begin(); p != s1::layer_params_end(); ++p)
            if (const nlohmann::json* x = scene::value_at(resolved, p->key))
                s1::set_typed_value(*p, l, x->get<double>());
        s1::validate_ranges(l);
    });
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
                      rh::mn_calibration_names()),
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
