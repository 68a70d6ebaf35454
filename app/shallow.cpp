// granvisc shallow: the inclined-layer flow on SUNDIALS IDA (issue 3) - the 1D mode against
// Bagnold, and the quasi-2D epsilon sweep: does the yield surface matter for this flow?
//
// Parses options into the solver1d parameter structs, runs the study (shallow/study.hpp, on
// granvisc::solver1d), prints text (default) or one JSON document (--json), draws max|theta|
// against epsilon with --svg, writes the depth profiles and their figures with --out DIR
// (shallow/outputs.hpp). Ctrl-C (SIGINT), SIGTERM or SIGHUP stop the runs within a step and end
// by that signal (exit status 130, 143, 129) before any file is written. No physics here. Angles in degrees at the
// command line only (_deg), radians inside.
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
#include "granvisc/shallow/study.hpp"
#include "granvisc/shallow/sweep.hpp"
#include "granvisc/shallow/inputs.hpp"
#include "scene_cli.hpp"
#include "shallow_figure.hpp"
#include "stop_signals.hpp"
#include "subcommands.hpp"

namespace granvisc::app {

namespace {

namespace rh = granvisc::rheology;
namespace s1 = granvisc::solver1d;
using nlohmann::json;

/// The command's inputs, bound to its schema (not moved once made).
struct ShallowCommand {
    shallow::Inputs in;
    scene::Schema schema;
    scene::Resolution scene;
    bool dry_run = false;
    ShallowCommand() {
        schema.command = "shallow";
        schema.add(shallow::parameters(in));
    }
};

void run_1d(ShallowCommand& cmd) {
    const shallow::Inputs& o = cmd.in;
    const std::vector<rh::Surface> models = shallow::check_1d(o, cmd.scene);
    const bool have_out = shallow::check_out(cmd.in, cmd.scene);
    if (dry_run_stop(cmd.dry_run)) return;
    const StopSignals stop_signals;
    if (!o.json) std::cout << shallow::layer1d_text_header(o.layer, o.one_d);
    const auto runs = shallow::run_1d(
        o, models,
        [&](const shallow::Layer1dRun& r) {
            if (const std::string w = shallow::layer1d_warning(r.model, r.result); !w.empty()) warn(w);
            if (!o.json) std::cout << shallow::layer1d_text_row(r.model, r.result);
        },
        [] { return stop_signal() != 0; });
    if (runs.size() < models.size())
        die_of_signal(stop_signal(), "after " + std::to_string(runs.size()) + " of " + std::to_string(models.size()) +
                                         " runs, before any file was written");
    json doc = shallow::layer1d_document(runs, o, cmd.scene);
    if (have_out) shallow::write_out(o, runs, doc, cmd.scene);
    if (o.json) print_json(doc);
    else if (have_out) std::cout << "Wrote " << io::shell_quote(o.out) << "\n";
}

void run_quasi2d(ShallowCommand& cmd) {
    shallow::Inputs& o = cmd.in;
    const bool want_auto = shallow::check_quasi2d(o, cmd.scene);
    if (cmd.scene.set("output.svg"))
        o.svg = io::check_output_target("--svg", o.svg, io::TargetKind::file, o.force).string();
    const bool have_out = shallow::check_out(cmd.in, cmd.scene);
    if (dry_run_stop(cmd.dry_run)) return;

    const StopSignals stop_signals;
    const shallow::AutoSweep s =
        shallow::run_quasi2d(o, want_auto, [](const shallow::SweepProgress&) { return stop_signal() != 0; });
    if (s.result.stopped)
        die_of_signal(stop_signal(), shallow::stopped_sweep_text(s) + ", before any file was written");
    for (const auto& w : shallow::sweep_warnings(s.result)) warn(w);
    if (!o.svg.empty()) io::write_file_atomic(o.svg, lode_svg(s.result, o.sweep, o.spread.shallow_eps_max));
    json doc = shallow::quasi2d_document(s, o, cmd.scene);
    if (have_out) shallow::write_out(o, s, doc, cmd.scene);
    if (o.json) {
        print_json(doc);
        return;
    }
    std::cout << shallow::sweep_text(s, o.layer, o.spread, o.march, o.sweep);
    if (!o.svg.empty()) std::cout << "Wrote " << io::shell_quote(o.svg) << "\n";
    if (have_out) std::cout << "Wrote " << io::shell_quote(o.out) << "\n";
}

void run_shallow(ShallowCommand& cmd) {
    scene::check_friction(cmd.scene, cmd.in.layer.viscosity.friction);  // mu_2 > mu_s, naming the flag or key
    shallow::finish(cmd.in);
    if (cmd.in.mode == "1d") return run_1d(cmd);
    return run_quasi2d(cmd);
}

}  // namespace

void setup_shallow(CLI::App& app) {
    auto cmd = std::make_shared<ShallowCommand>();
    CLI::App* sub = app.add_subcommand(
        "shallow",
        "Inclined granular layer on SUNDIALS IDA: the 1D mode against the exact Bagnold profile, and the "
        "quasi-2D epsilon sweep of the Lode angle (paper section 5, eqs. 38-45): does the yield surface matter?");
    auto cli = std::make_shared<SceneCli>();
    add_scene_options(sub, cmd->schema, *cli);
    sub->footer(
        "Examples:\n"
        "  granvisc shallow                                  the 7-eps sweep, DP/MC/MN, N_z = 64\n"
        "  granvisc shallow --eps 0.01,0.1 --svg lode.svg --json\n"
        "  granvisc shallow --mode 1d --nz 256               error against the Bagnold profile\n"
        "  granvisc shallow --eps 0.01,0.1 --out layer       depth profiles (CSV, JSON) and theta(x, z) maps (SVG)\n"
        "Norm ||A|| = sqrt(tr(A^2)/2) (eq. 8); simple shear has ||D|| = |du/dz|/2. Lode angle < 0 in\n"
        "compression (one negative, two positive principal rates).");
    sub->callback([cmd, cli] {
        if (!resolve_into(cmd->schema, *cli, cmd->scene)) return;
        cmd->dry_run = cli->dry_run;
        run_shallow(*cmd);
    });
}

}  // namespace granvisc::app
