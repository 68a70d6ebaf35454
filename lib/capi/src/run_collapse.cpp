// granvisc C interface: the collapse runs of granvisc_run ("collapse": `collapse --run --json`)
// and granvisc_resume (`collapse --resume DIR`), through the library study the command line runs
// (collapse/study.hpp); the fields are taken from the states the runs hand over.
#include <algorithm>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "granvisc/axisym/cell_fields.hpp"
#include "granvisc/axisym/diagnostics.hpp"
#include "granvisc/axisym/threads.hpp"
#include "granvisc/collapse/inputs.hpp"
#include "granvisc/collapse/study.hpp"
#include "granvisc/foam/inputs.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/number.hpp"
#include "granvisc/io/quote.hpp"
#include "granvisc/rheology/well_posedness.hpp"
#include "run.hpp"

namespace co = granvisc::collapse;
namespace sc = granvisc::scene;
using nlohmann::json;

namespace granvisc::capi {

namespace {

/// The collapse fields of one model's states, in the order handed over.
struct ModelFields {
    std::vector<double> time;
    std::vector<std::vector<double>> h;
    std::map<std::string, std::vector<std::vector<double>>> fields;  ///< name -> per state, cells
};

/// The names, units and order of the collapse arrays on the grid.
const std::vector<std::pair<std::string, std::string>>& grid_arrays() {
    static const std::vector<std::pair<std::string, std::string>> a = {
        {"alpha", "1"},   {"u", "m/s"},         {"w", "m/s"},   {"p", "Pa"},
        {"normD", "1/s"}, {"theta_deg", "deg"}, {"eta", "Pa s"}};
    return a;
}

void keep_state(ModelFields& m, const granvisc::axisym::Simulation& sim, double sand_fraction) {
    const granvisc::axisym::Grid& g = sim.grid();
    m.time.push_back(sim.time());
    m.h.push_back(granvisc::axisym::deposit_profile(g, sim.alpha()));
    for (granvisc::axisym::CellField& f : granvisc::axisym::cell_fields(sim, sand_fraction)) {
        if (f.components == 1) {
            m.fields[f.name].push_back(std::move(f.values));
            continue;
        }
        std::vector<double> u(g.cells()), w(g.cells());  // velocity: (u_r, u_z, 0) per cell
        for (std::size_t k = 0; k < g.cells(); ++k) {
            u[k] = f.values[3 * k];
            w[k] = f.values[3 * k + 1];
        }
        m.fields["u"].push_back(std::move(u));
        m.fields["w"].push_back(std::move(w));
    }
}

std::vector<double> stacked(const std::vector<std::vector<double>>& rows) {
    std::vector<double> out;
    for (const auto& r : rows) out.insert(out.end(), r.begin(), r.end());
    return out;
}

/// The keys `collapse --run` does not use: the sweep, the OpenFOAM case and its settings.
void refuse_other_ways(const sc::Resolution& r, const std::vector<sc::Parameter>& foam_keys) {
    if (r.set("geometry.sweep_aspect"))
        throw sc::SceneError("geometry.sweep_aspect " + r.shown("geometry.sweep_aspect") +
                             ": the aspect sweep runs from the command line (granvisc collapse --sweep-aspect); "
                             "expected null here");
    if (r.set("output.openfoam"))
        throw sc::SceneError("output.openfoam " + r.shown("output.openfoam") +
                             ": an OpenFOAM case is written by the command line (granvisc collapse --openfoam DIR); "
                             "expected null here");
    for (const sc::Parameter& k : foam_keys) {
        const std::string path = sc::key_path(k);
        if (r.changed(path))
            throw sc::SceneError(sc::flag(k) + " " + r.shown(path) +
                                 ": an OpenFOAM setting, used only with --openfoam DIR");
    }
}

/// The collapse command's schema (app/collapse_command.hpp's), its parameters bound to the
/// fields here, and the scene `file` resolved against it.
struct CollapseScene {
    co::Inputs study;
    granvisc::foam::Inputs foam;
    co::SweepInputs sweep;
    std::vector<sc::Parameter> foam_keys = granvisc::foam::parameters(foam);
    sc::Schema schema;
    sc::Resolution r;
    explicit CollapseScene(const json& file) {
        schema.command = "collapse";
        schema.add(co::parameters(study));
        schema.add(foam_keys);
        schema.add(co::sweep_parameters(sweep));
        r = sc::resolve(schema, file, as_run_with_json(schema));
    }
    CollapseScene(const CollapseScene&) = delete;
    CollapseScene& operator=(const CollapseScene&) = delete;
};

/// The study of the resolved scene `r` (its fields in `study`), in the folder `out` ("": none),
/// going on from `resume` when given; its document, its arrays and its status into `res`.
void run_collapse_study(granvisc_result& res, co::Inputs& study, const sc::Resolution& r, const std::string& out,
                        const co::StudyResume* resume, UserProgress& progress) {
    const co::CollapseCase c = co::make_case(study, r);
    if (const std::string w = granvisc::rheology::low_branch_warning(c.sand.friction); !w.empty()) res.warn(w);
    bool want_auto = false;
    const std::size_t n_models = co::named_surfaces(study.models, want_auto).size();
    if (resume && !want_auto && n_models > 0) {  // the first report: where the study goes on
        const double t = resume->state.current ? resume->state.current->solver.t : 0.0;
        progress.time = t;
        progress.fraction =
            (static_cast<double>(resume->state.finished.size()) + t / c.numerics.t_end) / static_cast<double>(n_models);
    }
    const co::RunSettings settings = co::make_settings(study, !out.empty());
    granvisc::axisym::set_threads(study.threads);

    std::map<std::string, ModelFields> states;
    std::vector<std::string> order;
    co::StudyHooks hooks;
    hooks.stop = [&] { return progress.stop(); };
    hooks.progress = [&](const std::string&, std::size_t k, std::size_t n, const co::Progress& p) {
        progress.fraction = (static_cast<double>(k) + (p.t_end > 0 ? p.t / p.t_end : 1.0)) / static_cast<double>(n);
        progress.time = p.t;
    };
    hooks.on_state = [&](const std::string& model, const granvisc::axisym::Simulation& sim, const std::string&) {
        if (!states.count(model)) order.push_back(model);
        keep_state(states[model], sim, settings.diagnostic_params.sand_fraction);
    };
    hooks.warn = [&res](const std::string& w) { res.warn(w); };
    hooks.note = hooks.warn;
    const co::StudyOutput s = co::run_study(c, study, r, settings, out, hooks, resume);
    if (s.pilot_stopped) {
        res.status = GRANVISC_STOPPED;
        res.message = "stopped during the auto pilot run, before any output";
        return;
    }
    res.document = s.summary.dump(2);
    const granvisc::axisym::Grid g = co::case_grid(c);
    const auto nr = static_cast<std::size_t>(g.nr), nz = static_cast<std::size_t>(g.nz);
    std::vector<double> rr(nr), zz(nz);
    for (std::size_t i = 0; i < nr; ++i) rr[i] = g.r_centre(static_cast<int>(i));
    for (std::size_t j = 0; j < nz; ++j) zz[j] = g.z_centre(static_cast<int>(j));
    res.add("r", "m", {nr}, rr);
    res.add("z", "m", {nz}, zz);
    for (const std::string& m : order) {
        const ModelFields& f = states.at(m);
        const std::size_t nt = f.time.size();
        res.add(m + "/time", "s", {nt}, f.time);
        res.add(m + "/h", "m", {nt, nr}, stacked(f.h));
        for (const auto& [name, unit] : grid_arrays()) {
            const auto it = f.fields.find(name);
            res.add(m + "/" + name, unit, {nt, nz, nr},
                    it == f.fields.end() ? std::vector<double>{} : stacked(it->second));
        }
    }
    if (s.interrupted()) {
        res.status = GRANVISC_STOPPED;
        res.message = "stopped at t = " + granvisc::io::significant(s.runs.back().t_end_reached) + " s";
    } else if (!s.failure.empty()) {
        res.status = GRANVISC_FAILED;
        res.message = s.failure;
    }
}

}  // namespace

void run_collapse(granvisc_result& res, const json& file, UserProgress& progress) {
    CollapseScene cs(file);
    refuse_other_ways(cs.r, cs.foam_keys);
    std::string out;
    if (cs.r.set("output.folder")) {
        out = granvisc::io::check_output_target("--out", cs.study.out, granvisc::io::TargetKind::folder, cs.study.force)
                  .string();
        granvisc::io::handle_stale_staging_folders(out, cs.study.clean_staging,
                                                   [&res](const std::string& w) { res.warn(w); });
    }
    run_collapse_study(res, cs.study, cs.r, out, nullptr, progress);
}

/// granvisc_resume: the study in `dir` opened (collapse::open_resume), its scene resolved from its
/// state with the run-control keys of `overrides` (any other refused), and run on in `dir`.
void resume_collapse(granvisc_result& res, const std::string& dir, const json& overrides, UserProgress& progress) {
    if (dir.empty()) throw std::invalid_argument("folder '': expected the output folder of a stopped collapse run");
    const std::string named = "--resume " + granvisc::io::quote(dir) + ": ";  // the command line's words
    if (!overrides.is_null() && !overrides.is_object())
        throw std::invalid_argument(named + "the scene keys must be a JSON object of sections");
    const std::vector<std::string>& allowed = co::resume_keys();
    std::string expected;  // the run-control keys (output.run and output.json this call sets)
    for (const std::string& k : allowed)
        if (k.rfind("numerics.", 0) == 0) expected += (expected.empty() ? "" : ", ") + k;
    for (auto sec = overrides.begin(); overrides.is_object() && sec != overrides.end(); ++sec) {
        if (!sec.value().is_object()) throw std::invalid_argument(named + sec.key() + ": expected an object of keys");
        for (auto k = sec.value().begin(); k != sec.value().end(); ++k) {
            const std::string path = sec.key() + "." + k.key();
            if (std::find(allowed.begin(), allowed.end(), path) == allowed.end())
                throw std::invalid_argument(named + path +
                                            " cannot be given: the scene comes from the run's restart state "
                                            "(expected only " +
                                            expected + ")");
        }
    }
    std::string other_build;
    co::StudyResume resume = co::open_resume(dir, other_build);
    if (!other_build.empty()) res.warn(other_build);
    if (!sc::at(resume.state.scene, "geometry.sweep_aspect").is_null())
        throw std::invalid_argument(named +
                                    "the folder of an aspect sweep: go on with it from the command line "
                                    "(granvisc collapse --resume DIR)");
    json file = resume.state.scene;
    if (overrides.is_object()) merge_scene(file, overrides);
    CollapseScene cs(file);
    std::string out = dir;
    while (out.size() > 1 && out.back() == '/') out.pop_back();
    cs.study.out = out;
    cs.study.force = false;
    run_collapse_study(res, cs.study, cs.r, out, &resume, progress);
}

}  // namespace granvisc::capi
