// granvisc collapse: the paper's axisymmetric granular collapses (section 4).
//
// Binds the scene keys and flags to a collapse::CollapseCase (every geometric, material and
// numerical parameter over the --case preset), collapse::RunSettings and foam::OpenfoamOptions
// (collapse_keys.cpp), then
//   --run            runs the collapse study (collapse/study.hpp: granvisc's own axisymmetric
//                    solver for each model) and writes the outputs into --out DIR (created
//                    fresh; --force replaces it);
//   --openfoam DIR   writes an OpenFOAM case of the same description for one
//                    --openfoam-model (collapse_openfoam.cpp, granvisc::foam);
//   --sweep-aspect   runs the aspect-ratio sweep (collapse_sweep.cpp);
//   --resume DIR     goes on with the run or sweep whose folder is DIR (or, killed, its staging
//                    folder): its scene from its restart state (collapse/restart.hpp), only
//                    run-control flags allowed, refused (exit 2) without a state;
//   none of these    prints the case (text or --json).
// Text by default, one JSON document with --json (the reports: collapse/report.hpp);
// progress on stderr only when it is a terminal. Ctrl-C (SIGINT), a scheduler's SIGTERM or a
// closed terminal's SIGHUP ends the run (the auto pilot run included) after the current step,
// writes the current state and ends by that signal (exit status 130, 143, 129). A blow-up, or
// the step or wall-time limit, writes the last good state and exits with code 1. No physics here.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "collapse_command.hpp"
#include "granvisc/collapse/report.hpp"
#include "granvisc/collapse/study.hpp"
#include "granvisc/axisym/threads.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/quote.hpp"
#include "granvisc/io/document.hpp"
#include "scene_cli.hpp"
#include "stop_signals.hpp"
#include "subcommands.hpp"

namespace granvisc::app {

namespace {

namespace ax = granvisc::axisym;
namespace co = granvisc::collapse;
namespace rh = granvisc::rheology;
using nlohmann::json;

/// --run with its folder checked (or a resumed run's): the study, its report, its exit.
void run_and_report(CollapseCommand& cmd, const co::CollapseCase& c, const co::RunSettings& settings, bool have_out,
                    const co::StudyResume* resume) {
    collapse::Inputs& in = cmd.study;
    const scene::Resolution& res = cmd.scene;
    ax::set_threads(in.threads);
    const StopSignals stop_signals;  // before the staged folder, so a signal never leaves it behind
    const bool progress = stderr_is_terminal();
    co::StudyHooks hooks;
    hooks.stop = [] { return stop_signal() != 0; };
    if (progress) {
        hooks.progress = [](const std::string& model, std::size_t k, std::size_t n, const co::Progress& p) {
            std::fprintf(stderr, "\r%s", co::progress_text(model, k, n, p).c_str());
        };
        hooks.run_done = [](const co::RunResult&) { std::fprintf(stderr, "\n"); };
    }
    hooks.warn = warn;
    if (!in.json) hooks.note = [](const std::string& n) { std::cerr << "granvisc: " << n << '\n'; };
    const co::StudyOutput study = co::run_study(c, in, res, settings, have_out ? in.out : "", hooks, resume);
    if (study.pilot_stopped) die_of_signal(stop_signal(), "during the auto pilot run, before any output was written");
    const std::vector<co::RunResult>& runs = study.runs;
    if (in.json) print_json(study.summary);
    else std::cout << co::summary_text(c, runs, settings, have_out ? in.out : "", study.diffs) << std::flush;
    if (const int sig = stop_signal(); sig != 0 && study.interrupted())
        die_of_signal(sig, "the state at t = " + fmt(runs.back().t_end_reached) + " s was written" +
                               (have_out ? " to " + io::quote(in.out, 4096) : std::string(" (no --out given)")));
    if (!study.failure.empty()) throw ComputationError(study.failure);
}

/// --resume DIR: the run's folder and state found and read, its scene resolved with the
/// run-control flags given, then on as --run.
void resume_collapse_command(CollapseCommand& cmd, SceneCli& cli) {
    const std::string& dir = cmd.resume;
    const std::string named = "--resume " + io::quote(dir) + ": ";
    if (cli.scene_option && cli.scene_option->count() > 0)
        throw UsageError(named + "--scene cannot be given: the scene comes from the run's restart state");
    std::string other_build;
    co::StudyResume r = co::open_resume(dir, other_build);
    if (!other_build.empty()) warn(other_build);
    if (!resolve_into(cmd.schema, cli, cmd.scene, &r.state.scene)) return;
    const auto& allowed = co::resume_keys();
    for (const std::string& path : cmd.scene.flagged)
        if (std::find(allowed.begin(), allowed.end(), path) == allowed.end())
            throw UsageError(named + scene::flag(*cmd.schema.find(path)) +
                             " cannot be given: the scene comes from the run's restart state (expected only "
                             "--max-steps, --max-wall, --checkpoint-every, --threads, --json)");
    collapse::Inputs& in = cmd.study;
    in.out = dir;
    while (in.out.size() > 1 && in.out.back() == '/') in.out.pop_back();
    in.force = false;
    cmd.dry_run = cli.dry_run;
    const co::CollapseCase c = co::make_case(in, cmd.scene);
    const co::RunSettings settings = co::make_settings(in, true);
    if (cmd.scene.set("geometry.sweep_aspect")) return run_collapse_sweep(c, settings, cmd, &r);
    if (dry_run_stop(cmd.dry_run)) return;
    run_and_report(cmd, c, settings, true, &r);
}

void run_collapse_command(CollapseCommand& cmd) {
    // everything is checked before any computation
    collapse::Inputs& in = cmd.study;
    const scene::Resolution& res = cmd.scene;
    refuse_ignored_keys(cmd);
    const co::CollapseCase c = co::make_case(in, res);
    warn_if_low_branch_ill_posed(c.sand.friction);
    bool want_auto = false;
    co::named_surfaces(in.models, want_auto);  // an unknown name refused before anything else
    const bool have_out = res.set("output.folder");
    const co::RunSettings settings = co::make_settings(in, have_out);
    if (res.set("geometry.sweep_aspect")) return run_collapse_sweep(c, settings, cmd);

    if (res.set("output.openfoam")) {
        if (in.run) throw UsageError("--openfoam and --run: choose one (the OpenFOAM case runs with its ./Allrun)");
        cmd.foam.folder =
            io::check_output_target("--openfoam", cmd.foam.folder, io::TargetKind::folder, in.force).string();
        write_openfoam_case(c, cmd);
        return;
    }
    if (!in.run) {
        if (have_out) throw UsageError("--out " + io::quote(in.out) + ": the output of a run: expected --run as well");
        if (dry_run_stop(cmd.dry_run)) return;
        if (in.json) print_json(io::described(co::case_json(c), "collapse-case", res.scene));
        else std::cout << co::case_json(c).json().dump(2) << "\n(add --run to simulate it)\n";
        return;
    }
    if (have_out) {
        in.out = io::check_output_target("--out", in.out, io::TargetKind::folder, in.force).string();
        io::handle_stale_staging_folders(in.out, in.clean_staging, warn,
                                         ", or go on with it: granvisc collapse --resume " + io::shell_quote(in.out));
    }
    if (dry_run_stop(cmd.dry_run)) return;
    run_and_report(cmd, c, settings, have_out, nullptr);
}

}  // namespace

void setup_collapse(CLI::App& app) {
    CLI::App* sub = app.add_subcommand(
        "collapse",
        "Axisymmetric granular collapses (paper section 4): cylinder-low (h0/r0 = 1/2), cylinder-tall (2), ring (1, "
        "r_inner = 2.5 h0), run with granvisc's two-phase finite-volume solver (--run).");
    sub->footer(
        "Examples:\n"
        "  granvisc collapse --case cylinder-low --run --cell 5e-3 --out low5mm\n"
        "  granvisc collapse --case cylinder-tall --run --models dp,mn --cell 2.5e-3 --json\n"
        "  granvisc collapse --case ring --run --out ring --diagnostics profiles,dissipation\n"
        "  granvisc collapse --case ring --openfoam-model mn --openfoam ring-mn --procs 2   (then ring-mn/Allrun)\n"
        "  granvisc collapse --resume low5mm --max-steps 2000000   (a run stopped, or killed, before its end)\n"
        "Outputs in DIR: summary.json, profiles.csv/json/svg, dissipation.csv/svg, lode_<model>.svg, vtk/<model>.pvd\n"
        "(open it in ParaView: the time slider in seconds) with vtk/<model>_NNN_<time>.vti (--vtk-format legacy: "
        "vtk/*.vtk).");
    auto cmd = std::make_shared<CollapseCommand>();
    auto cli = std::make_shared<SceneCli>();
    add_scene_options(sub, cmd->schema, *cli);
    sub->add_option("--resume", cmd->resume,
                    "go on with the run whose --out folder is DIR (stopped by a signal, --max-steps or --max-wall, "
                    "or killed: then its staging folder .DIR.tmp-PID-N), an aspect sweep's too (its finished "
                    "collapses kept); its scene comes from its restart state, only --max-steps, --max-wall, "
                    "--checkpoint-every, --threads and --json may be given")
        ->type_name("DIR")
        ->group("Output");
    sub->callback([cmd, cli] {
        if (!cmd->resume.empty()) {
            resume_collapse_command(*cmd, *cli);
            return;
        }
        if (!resolve_into(cmd->schema, *cli, cmd->scene)) return;
        cmd->dry_run = cli->dry_run;
        run_collapse_command(*cmd);
    });
}

CollapseCommand::CollapseCommand() {
    schema.command = "collapse";
    schema.add(collapse::parameters(study));
    schema.add(foam::parameters(foam));
    schema.add(collapse::sweep_parameters(sweep));
}

}  // namespace granvisc::app
