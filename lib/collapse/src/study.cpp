// granvisc collapse: a collapse study run (see study.hpp).
#include "granvisc/collapse/study.hpp"

#include <algorithm>
#include <memory>

#include "granvisc/collapse/field_files.hpp"
#include "granvisc/collapse/figures.hpp"
#include "granvisc/collapse/pilot.hpp"
#include "granvisc/collapse/report.hpp"
#include "granvisc/collapse/restart.hpp"
#include "granvisc/collapse/tables.hpp"
#include "granvisc/io/document.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/quote.hpp"

namespace granvisc::collapse {

namespace rh = granvisc::rheology;

namespace {

/// Where a study keeps its restart state: the output folder, the scene, the field files.
struct Checkpoints {
    io::StagedFolder* folder = nullptr;  ///< null: no output folder, no state
    const nlohmann::json* scene = nullptr;
    CollapseFieldFiles* fields = nullptr;
    /// The state with the runs finished and the one in progress (null: the next not started).
    void write(const std::vector<RunResult>& finished, const RunState* current) const {
        if (!folder) return;
        StudyState st;
        st.scene = *scene;
        st.finished = finished;
        if (current) st.current = *current;
        st.series = fields->series();
        st.nonfinite = fields->nonfinite_json();
        st.files = folder_files(folder->staging());
        write_state(state_folder(folder->staging()), st);
    }
};

/// Each model run (stopping at the first that does not complete), its states into `fields`,
/// from the runs of `resume` when given: its finished runs kept, its run in progress resumed.
std::vector<RunResult> run_models(const CollapseCase& c, const std::vector<rh::Surface>& models,
                                  const RunSettings& settings, CollapseFieldFiles* fields, const StudyHooks& hooks,
                                  const Checkpoints& checkpoints, const StudyState* resume, std::string& failure) {
    std::vector<RunResult> runs;
    if (resume) runs = resume->finished;
    for (std::size_t k = runs.size(); k < models.size(); ++k) {
        const auto model = models[k];
        const std::string mname = rh::short_name(model);
        RunCallbacks cb;
        cb.stop = hooks.stop;
        if (hooks.progress)
            cb.progress = [&](const Progress& p) { hooks.progress(mname, runs.size(), models.size(), p); };
        if (fields || hooks.on_state)
            cb.on_state = [&](const axisym::Simulation& sim, const std::string& label, const std::vector<double>* mc,
                              const std::vector<double>* mn) {
                if (fields) fields->write(mname, sim, label, mc, mn);
                if (hooks.on_state) hooks.on_state(mname, sim, label);
            };
        cb.checkpoint = [&](const RunState& st) { checkpoints.write(runs, &st); };
        const RunState* from = resume && k == resume->finished.size() && resume->current ? &*resume->current : nullptr;
        runs.push_back(run_collapse(c, model, settings, cb, from));
        if (hooks.run_done) hooks.run_done(runs.back());
        if (runs.back().completed() && k + 1 < models.size()) checkpoints.write(runs, nullptr);
        if (!runs.back().completed()) {
            failure = mname + ": " + status_text(runs.back());
            break;
        }
    }
    return runs;
}

/// The files of the output folder beside the field files.
void write_folder(io::StagedFolder& folder, const StudyOutput& s, const CollapseCase& c, const RunSettings& settings,
                  const axisym::Grid& grid) {
    const auto& d = settings.diagnostics;
    io::write_file_atomic(folder.file("summary.json"), s.summary.dump(2) + "\n");
    if (d.profiles) {
        io::write_file_atomic(folder.file("profiles.csv"), profiles_csv(s.runs));
        io::write_file_atomic(folder.file("profiles.json"), profiles_json(s.runs).dump(1) + "\n");
        io::write_file_atomic(folder.file("profiles.svg"),
                              profiles_svg(s.runs, c.name, lube_runout_or_nan(c), c.geometry.outer_radius()));
    }
    if (d.dissipation) {
        io::write_file_atomic(folder.file("dissipation.csv"), dissipation_csv(s.runs));
        io::write_file_atomic(folder.file("dissipation.svg"), dissipation_svg(s.runs, c.name));
    }
    if (d.lode_field)
        for (const auto& r : s.runs)
            if (r.lode.t >= 0)
                io::write_file_atomic(folder.file("lode_" + r.model + ".svg"), lode_svg(r, grid, c.name));
}

}  // namespace

StudyResume open_resume(const std::string& dir, std::string& warning) {
    StudyResume r;
    r.folder = resumable_folder(dir);
    r.state = read_state(state_folder(r.folder), dir);
    warning.clear();
    if (r.state.written_by != io::provenance())
        warning = "--resume " + io::quote(dir) + ": the state was written by granvisc " + r.state.written_by.dump() +
                  ", this is " + io::provenance().dump() + ": the run may differ from one never interrupted";
    return r;
}

const std::vector<std::string>& resume_keys() {
    static const std::vector<std::string> k = {
        "numerics.max_steps", "numerics.max_wall_s", "numerics.checkpoint_every_s",
        "numerics.threads",   "output.json",         "output.run"};
    return k;
}

StudyOutput run_study(const CollapseCase& c, const Inputs& in, const scene::Resolution& res,
                      const RunSettings& settings, const std::string& out, const StudyHooks& hooks,
                      const StudyResume* resume) {
    StudyOutput s;
    bool want_auto = false;
    std::vector<rh::Surface> models = named_surfaces(in.models, want_auto);
    std::unique_ptr<io::StagedFolder> folder;
    std::unique_ptr<CollapseFieldFiles> fields;
    if (!out.empty()) {
        folder = resume ? std::make_unique<io::StagedFolder>(out, resume->folder)
                        : std::make_unique<io::StagedFolder>(out, in.force);
        fields = std::make_unique<CollapseFieldFiles>(*folder, in.vtk_format, "granvisc collapse " + c.name,
                                                      settings.diagnostics.vtk,
                                                      settings.diagnostic_params.sand_fraction, hooks.warn);
        if (resume) {
            keep_only(folder->staging(), resume->state.files);  // what the run wrote after its state
            fields->restore(resume->state.series, resume->state.nonfinite);
        }
    }
    Checkpoints checkpoints;
    if (folder) checkpoints = {folder.get(), &res.scene, fields.get()};
    const axisym::Grid grid = case_grid(c);
    std::optional<PilotChoice> pilot;
    if (want_auto) {
        pilot = choose_by_pilot(c, settings, in.auto_tolerance, hooks.stop);
        if (!pilot) {
            s.pilot_stopped = true;  // nothing was computed but the pilot: no output
            return s;
        }
        const rh::SurfaceChoice& ch = pilot->choice;
        if (std::find(models.begin(), models.end(), ch.surface) == models.end()) models.push_back(ch.surface);
        if (hooks.note) hooks.note(std::string("auto: ") + rh::short_name(ch.surface) + ": " + ch.reason);
    }
    s.runs =
        run_models(c, models, settings, fields.get(), hooks, checkpoints, resume ? &resume->state : nullptr, s.failure);
    if (!s.failure.empty() && !out.empty()) s.failure += "; the last good state is in " + io::quote(out + "/vtk", 4096);

    const std::vector<double> levels = deposit_levels(c, in.contour_levels);
    s.diffs = deposit_differences(s.runs, grid, c, levels);
    io::Record record = summary_json(c, s.runs, settings, grid, levels, s.diffs);
    add_outputs_json(record, out, in.vtk_format, fields.get(),
                     pilot ? std::optional<io::Record>(pilot->record) : std::nullopt);
    s.summary = io::described(record, "collapse", res.scene);
    if (folder) {
        write_folder(*folder, s, c, settings, grid);
        folder->commit();
        // a finished study (all completed, or a blow-up) keeps no state; removed only once
        // committed, so that a kill before leaves the state with the staging folder
        const RunStatus last = s.runs.empty() ? RunStatus::completed : s.runs.back().status;
        if (last == RunStatus::completed || last == RunStatus::blow_up || last == RunStatus::error)
            remove_state(folder->target());
    }
    return s;
}

}  // namespace granvisc::collapse
