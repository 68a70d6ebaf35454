// granvisc collapse --sweep-aspect: the aspect-ratio sweep's command. No physics here: the
// sweep, its report and its figure are granvisc::collapse (aspect_sweep*.hpp).
#include <algorithm>
#include <iostream>
#include <memory>

#include "cli_common.hpp"
#include "collapse_command.hpp"
#include "granvisc/axisym/threads.hpp"
#include "granvisc/collapse/aspect_sweep_report.hpp"
#include "granvisc/collapse/restart.hpp"
#include "granvisc/collapse/study.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/document.hpp"
#include "granvisc/io/quote.hpp"
#include "scene_cli.hpp"

namespace granvisc::app {

namespace co = granvisc::collapse;
namespace rh = granvisc::rheology;
using nlohmann::json;
namespace fs = std::filesystem;

void run_collapse_sweep(const co::CollapseCase& base, const co::RunSettings& settings, const CollapseCommand& cmd,
                        const co::StudyResume* resume) {
    const scene::Resolution& r = cmd.scene;
    const co::Inputs& in = cmd.study;
    // keys the sweep sets per a itself, or that belong to another way of running
    for (const char* path :
         {"numerics.cell", "numerics.t_end", "numerics.write_times", "geometry.domain_r", "geometry.domain_z",
          "output.openfoam", "effects.diagnostics", "output.vtk_format", "output.lode_field_time"})
        if (r.set(path) && r.changed(path))
            throw UsageError(flag_and_value(r, path) +
                             ": not used by --sweep-aspect (it sets the cell, domain and times per a: see "
                             "--sweep-cells, --sweep-t-factor)");
    co::AspectSweepParams p = cmd.sweep.params;
    if (p.aspects.empty()) throw UsageError("--sweep-aspect: expected at least one aspect ratio a = h0/r0 > 0");
    p.contour_levels = in.contour_levels;
    p.models.clear();
    for (const auto& m : in.models) {
        if (m == "auto")
            throw UsageError(
                "--models auto: the sweep runs every model it is given, and checks auto's rule on each "
                "a (\"auto\" in its report): expected dp, mc, mn");
        const rh::Surface s = rh::surface_from_name(m, true);
        if (std::find(p.models.begin(), p.models.end(), s) == p.models.end()) p.models.push_back(s);
    }
    p.models.erase(std::remove(p.models.begin(), p.models.end(), rh::Surface::drucker_prager), p.models.end());
    p.models.insert(p.models.begin(), rh::Surface::drucker_prager);  // the reference
    try {
        co::validate(p);
        for (double a : p.aspects) co::aspect_case(base, a, p);  // every case checked before any run
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();  // a message that names its own flag stands as it is
        throw UsageError(what.rfind("--", 0) == 0 ? what : "--sweep-aspect: " + what);
    }
    std::string out = in.out;
    if (!out.empty() && !resume) out = io::check_output_target("--out", out, io::TargetKind::folder, in.force).string();
    if (dry_run_stop(cmd.dry_run)) return;
    const std::size_t runs = p.aspects.size() * p.models.size();
    p.threads_per_run = std::max(1, in.threads);
    p.workers = cmd.sweep.workers > 0 ? cmd.sweep.workers : std::max(1, axisym::set_threads(0) / p.threads_per_run);
    p.workers = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(p.workers), runs));
    // with a folder, the runs' restart states in it (a resumed sweep: its finished runs kept)
    std::unique_ptr<io::StagedFolder> folder;
    if (resume) {
        folder = std::make_unique<io::StagedFolder>(out, resume->folder);
        co::keep_only(folder->staging(), {});  // a sweep writes its files at the end only
    } else if (!out.empty()) {
        folder = std::make_unique<io::StagedFolder>(out, in.force);
        co::StudyState top;  // the scene, for --resume
        top.scene = r.scene;
        co::write_state(co::state_folder(folder->staging()), top);
    }
    const co::AspectSweepResult res =
        co::run_aspect_sweep(base, p, settings, {}, folder ? co::state_folder(folder->staging()) : fs::path());
    io::Record record = co::aspect_sweep_json(res, p, base);
    record.put("output", out.empty() ? json(nullptr) : json(out));
    const json doc = io::described(record, "collapse-sweep", r.scene);
    if (folder) {
        io::write_file_atomic(folder->file("sweep.json"), doc.dump(2) + "\n");
        io::write_file_atomic(folder->file("sweep.svg"), co::aspect_sweep_svg(res, p));
        io::write_file_atomic(folder->file("sweep.txt"), co::aspect_sweep_text(res, p));
        folder->commit();
        // every run finished (completed or blown up): no state; else a larger budget goes on
        if (std::all_of(res.runs.begin(), res.runs.end(), [](const co::AspectRun& ar) {
                return ar.run.completed() || ar.run.status == co::RunStatus::blow_up;
            }))
            co::remove_state(folder->target());
    }
    if (in.json) print_json(doc);
    else std::cout << co::aspect_sweep_text(res, p) << (out.empty() ? "" : "output: " + io::shell_quote(out) + "\n");
    for (const auto& ar : res.runs)
        if (!ar.run.completed())
            throw ComputationError("--sweep-aspect: a = " + fmt(ar.a) + ", " + ar.run.model + ": " +
                                   co::status_text(ar.run));
}

}  // namespace granvisc::app
