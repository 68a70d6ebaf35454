// granvisc C interface: granvisc_run - a solver run on a scene, as the command line runs it.
//
// The scene (a file read as --scene reads it, a JSON object over it) is resolved against the
// command's schema - the same parameters as the command line's (app/collapse_command.hpp,
// app/shallow.cpp), so a key or value is refused in its words - and run through the library
// study the command line runs (collapse/study.hpp, shallow/study.hpp), which gives the document.
// The fields are taken from the states the runs hand over (collapse) or from the results
// (shallow). Every exception ends here: a refusal (std::invalid_argument) is
// GRANVISC_REFUSED, any other GRANVISC_FAILED.
#include <algorithm>
#include <cstddef>
#include <exception>
#include <functional>
#include <map>
#include <new>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "capi_state.hpp"
#include "granvisc/axisym/cell_fields.hpp"
#include "granvisc/axisym/diagnostics.hpp"
#include "granvisc/axisym/threads.hpp"
#include "granvisc/collapse/inputs.hpp"
#include "granvisc/collapse/study.hpp"
#include "granvisc/foam/inputs.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/number.hpp"
#include "granvisc/io/quote.hpp"
#include "granvisc/rheology/constants.hpp"
#include "granvisc/rheology/well_posedness.hpp"
#include "granvisc/shallow/report.hpp"
#include "granvisc/shallow/study.hpp"

namespace co = granvisc::collapse;
namespace sc = granvisc::scene;
namespace sh = granvisc::shallow;
using nlohmann::json;

struct granvisc_result {
    struct Array {
        std::string name, unit;
        std::vector<std::size_t> shape;
        std::vector<double> values;
    };
    int status = GRANVISC_COMPLETED;
    std::string message, document, warnings;
    std::vector<Array> arrays;

    void warn(const std::string& w) { warnings += w + "\n"; }
    void add(std::string name, std::string unit, std::vector<std::size_t> shape, std::vector<double> values) {
        arrays.push_back({std::move(name), std::move(unit), std::move(shape), std::move(values)});
    }
};

namespace {

/// The user's progress callback, and whether it asked to stop.
struct UserProgress {
    granvisc_progress callback = nullptr;
    void* user = nullptr;
    double fraction = 0, time = 0;
    bool stop_requested = false;
    /// Report the progress; true when the callback asks to stop (then for good).
    bool stop() {
        if (!stop_requested && callback) stop_requested = callback(fraction, time, user) != 0;
        return stop_requested;
    }
};

/// The scene file (may be null) with `overrides` (JSON text of a scene object, may be null) over
/// it, section by section.
json scene_of(const char* scene_file, const char* overrides) {
    json file = scene_file ? sc::read_scene_file(scene_file) : json(nullptr);
    if (!overrides) return file;
    const json over = sc::parse_scene_text(overrides, "scene");
    if (!over.is_object() || file.is_null()) return over.is_null() ? file : over;
    if (!file.is_object()) return file;  // resolve refuses it
    for (auto it = over.begin(); it != over.end(); ++it) {
        json& sec = file[it.key()];
        if (sec.is_object() && it.value().is_object()) {
            for (auto jt = it.value().begin(); jt != it.value().end(); ++jt) sec[jt.key()] = jt.value();
        } else {
            sec = it.value();
        }
    }
    return file;
}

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

/// The switches of the command line this entry point stands for (`collapse --run --json`,
/// `shallow --json`), so that the recorded scene says what was done.
std::map<std::string, sc::FlagText> as_run_with_json(const sc::Schema& schema) {
    std::map<std::string, sc::FlagText> flags;
    for (const char* path : {"output.run", "output.json"})
        if (schema.find(path)) flags[path] = sc::FlagText("true");
    return flags;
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

/// The collapse command's schema (app/collapse_command.hpp's), its parameters bound to `study`,
/// `foam` and `sweep`; the OpenFOAM keys in `foam_keys`.
sc::Schema collapse_schema(co::Inputs& study, granvisc::foam::Inputs& foam, co::SweepInputs& sweep,
                           std::vector<sc::Parameter>& foam_keys) {
    sc::Schema schema;
    schema.command = "collapse";
    schema.add(co::parameters(study));
    foam_keys = granvisc::foam::parameters(foam);
    schema.add(foam_keys);
    schema.add(co::sweep_parameters(sweep));
    return schema;
}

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

void run_collapse(granvisc_result& res, const json& file, UserProgress& progress) {
    co::Inputs study;
    granvisc::foam::Inputs foam;
    co::SweepInputs sweep;
    std::vector<sc::Parameter> foam_keys;
    const sc::Schema schema = collapse_schema(study, foam, sweep, foam_keys);
    const sc::Resolution r = sc::resolve(schema, file, as_run_with_json(schema));
    refuse_other_ways(r, foam_keys);
    std::string out;
    if (r.set("output.folder")) {
        out = granvisc::io::check_output_target("--out", study.out, granvisc::io::TargetKind::folder, study.force)
                  .string();
        granvisc::io::handle_stale_staging_folders(out, study.clean_staging,
                                                   [&res](const std::string& w) { res.warn(w); });
    }
    run_collapse_study(res, study, r, out, nullptr, progress);
}

/// granvisc_resume: the study in `dir` opened (collapse::open_resume), its scene resolved from its
/// state with the run-control keys of `overrides` (any other refused), and run on in `dir`.
void resume_collapse(granvisc_result& res, const std::string& dir, const json& overrides, UserProgress& progress) {
    if (dir.empty()) throw std::invalid_argument("folder '': expected the output folder of a stopped collapse run");
    const std::string named = "--resume " + granvisc::io::quote(dir) + ": ";  // the command line's words
    const std::vector<std::string>& allowed = co::resume_keys();
    if (!overrides.is_null() && !overrides.is_object())
        throw std::invalid_argument(named + "the scene keys must be a JSON object of sections");
    if (overrides.is_object())
        for (auto sec = overrides.begin(); sec != overrides.end(); ++sec) {
            if (!sec.value().is_object())
                throw std::invalid_argument(named + sec.key() + ": expected an object of keys");
            for (auto k = sec.value().begin(); k != sec.value().end(); ++k) {
                const std::string path = sec.key() + "." + k.key();
                if (std::find(allowed.begin(), allowed.end(), path) == allowed.end())
                    throw std::invalid_argument(named + path +
                                                " cannot be given: the scene comes from the run's restart state "
                                                "(expected only numerics.max_steps, numerics.max_wall_s, "
                                                "numerics.checkpoint_every_s, numerics.threads)");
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
    if (overrides.is_object())
        for (auto sec = overrides.begin(); sec != overrides.end(); ++sec)
            for (auto k = sec.value().begin(); k != sec.value().end(); ++k) file[sec.key()][k.key()] = k.value();
    co::Inputs study;
    granvisc::foam::Inputs foam;
    co::SweepInputs sweep;
    std::vector<sc::Parameter> foam_keys;
    const sc::Schema schema = collapse_schema(study, foam, sweep, foam_keys);
    const sc::Resolution r = sc::resolve(schema, file, as_run_with_json(schema));
    std::string out = dir;
    while (out.size() > 1 && out.back() == '/') out.pop_back();
    study.out = out;
    study.force = false;
    run_collapse_study(res, study, r, out, &resume, progress);
}

/// The quasi-2D runs' depth profiles (layer.hpp, Station), stacked over the runs (the
/// document's order) and their stations: "x", "depth" (runs, stations) [m], "sigma" (faces) [1]
/// the faces' z / h, and (runs, stations, faces) "z" [m], "u" [m/s] (face_velocities: from the
/// solver's cell centres), "theta_deg" [deg], "normD" [1/s], "tau_xx", "tau_yy", "tau_zz",
/// "tau_xz" [Pa] (2 rho nu D), "p" [Pa]. None when the runs differ in their stations or faces.
void add_station_profiles(granvisc_result& res, const sh::SweepResult& sweep) {
    const auto& runs = sweep.runs;
    if (runs.empty() || runs.front().result.stations.empty()) return;
    const std::size_t nst = runs.front().result.stations.size();
    const std::size_t nf = runs.front().result.stations.front().theta.size();
    for (const auto& run : runs) {
        if (run.result.stations.size() != nst) return;
        for (const auto& st : run.result.stations)
            if (st.theta.size() != nf) return;
    }
    std::vector<double> eps, x, depth, sigma(nf), z, theta;
    for (std::size_t f = 0; f < nf; ++f) sigma[f] = static_cast<double>(f) / static_cast<double>(nf - 1);
    using Field = std::vector<double> granvisc::solver1d::Station::*;
    const std::vector<std::tuple<const char*, const char*, Field>> fields = {
        {"u", "m/s", &granvisc::solver1d::Station::u},
        {"normD", "1/s", &granvisc::solver1d::Station::norm_d},
        {"tau_xx", "Pa", &granvisc::solver1d::Station::tau_xx},
        {"tau_yy", "Pa", &granvisc::solver1d::Station::tau_yy},
        {"tau_zz", "Pa", &granvisc::solver1d::Station::tau_zz},
        {"tau_xz", "Pa", &granvisc::solver1d::Station::tau_xz},
        {"p", "Pa", &granvisc::solver1d::Station::p}};
    std::vector<std::vector<double>> values(fields.size());
    for (const auto& run : runs) {
        eps.push_back(run.eps);
        for (const auto& st : run.result.stations) {
            x.push_back(st.x);
            depth.push_back(st.depth);
            for (double s : sigma) z.push_back(s * st.depth);
            for (double t : st.theta) theta.push_back(t * 180.0 / granvisc::rheology::pi);
            for (std::size_t k = 0; k < fields.size(); ++k) {
                const std::vector<double>& v = st.*std::get<2>(fields[k]);
                values[k].insert(values[k].end(), v.begin(), v.end());
            }
        }
    }
    const std::size_t n = runs.size();
    res.add("eps", "1", {n}, eps);
    res.add("x", "m", {n, nst}, x);
    res.add("depth", "m", {n, nst}, depth);
    res.add("sigma", "1", {nf}, sigma);
    res.add("z", "m", {n, nst, nf}, z);
    res.add("theta_deg", "deg", {n, nst, nf}, theta);
    for (std::size_t k = 0; k < fields.size(); ++k)
        res.add(std::get<0>(fields[k]), std::get<1>(fields[k]), {n, nst, nf}, std::move(values[k]));
}

void run_shallow(granvisc_result& res, const json& file, UserProgress& progress) {
    sh::Inputs in;
    sc::Schema schema;  // the command line's (app/shallow.cpp)
    schema.command = "shallow";
    schema.add(sh::parameters(in));
    const sc::Resolution r = sc::resolve(schema, file, as_run_with_json(schema));
    sh::finish(in);
    if (in.mode == "1d") {
        const std::vector<granvisc::rheology::Surface> models = sh::check_1d(in, r);
        const bool have_out = sh::check_out(in, r);
        std::size_t done = 0;
        const auto runs = sh::run_1d(
            in, models,
            [&](const sh::Layer1dRun& run) {
                progress.fraction = static_cast<double>(++done) / static_cast<double>(models.size());
                if (const std::string w = sh::layer1d_warning(run.model, run.result); !w.empty()) res.warn(w);
            },
            [&] { return progress.stop(); });
        json doc = sh::layer1d_document(runs, in, r);
        if (have_out && runs.size() == models.size()) sh::write_out(in, runs, doc, r);
        res.document = doc.dump(2);
        for (const auto& run : runs) {
            const std::string m = granvisc::rheology::short_name(run.model);
            const std::size_t n = run.result.z.size();
            res.add(m + "/z", "m", {n}, run.result.z);
            res.add(m + "/u", "m/s", {n}, run.result.u);
            res.add(m + "/u_exact", "m/s", {n}, run.result.u_exact);
        }
        if (runs.size() < models.size()) {
            res.status = GRANVISC_STOPPED;
            res.message =
                "stopped after " + std::to_string(runs.size()) + " of " + std::to_string(models.size()) + " runs";
        }
        return;
    }
    const bool want_auto = sh::check_quasi2d(in, r);
    const bool have_out = sh::check_out(in, r);
    if (progress.stop()) {
        res.status = GRANVISC_STOPPED;
        res.message = "stopped before the sweep";
        return;
    }
    const sh::AutoSweep s = sh::run_quasi2d(in, want_auto, [&](const sh::SweepProgress& p) {
        progress.fraction = static_cast<double>(p.runs_done) / static_cast<double>(p.runs);
        return progress.stop();
    });
    if (s.result.stopped) {
        res.status = GRANVISC_STOPPED;
        res.message = "stopped " + sh::stopped_sweep_text(s) + ", before any document";
        return;
    }
    for (const auto& w : sh::sweep_warnings(s.result)) res.warn(w);
    json doc = sh::quasi2d_document(s, in, r);
    if (have_out) sh::write_out(in, s, doc, r);
    res.document = doc.dump(2);
    add_station_profiles(res, s.result);
    progress.fraction = 1;
    progress.stop();
}

/// A new result filled by `run`, every exception caught: a refusal (std::invalid_argument) is
/// GRANVISC_REFUSED, with neither document nor arrays, any other GRANVISC_FAILED. NULL only when
/// the result itself cannot be allocated.
template <class Run>
granvisc_result* guarded(const Run& run) {
    granvisc_result* res = nullptr;
    try {
        res = new granvisc_result();
    } catch (...) {
        return nullptr;
    }
    try {
        run(*res);
    } catch (const std::invalid_argument& e) {
        res->status = GRANVISC_REFUSED;
        res->message = e.what();
    } catch (const std::bad_alloc&) {
        res->status = GRANVISC_FAILED;
        res->message = "out of memory";
    } catch (const std::exception& e) {
        res->status = GRANVISC_FAILED;
        res->message = e.what();
    } catch (...) {
        res->status = GRANVISC_FAILED;
        res->message = "unknown error";
    }
    if (res->status == GRANVISC_REFUSED) {
        res->document.clear();
        res->arrays.clear();
    }
    return res;
}

}  // namespace

extern "C" {

granvisc_result* granvisc_run(const char* command, const char* scene_file, const char* scene_json,
                              granvisc_progress progress, void* user) {
    return guarded([&](granvisc_result& res) {
        UserProgress p{progress, user};
        const std::string cmd = command ? command : "";
        if (cmd != "collapse" && cmd != "shallow")
            throw std::invalid_argument("command '" + cmd + "': expected collapse or shallow");
        const json file = scene_of(scene_file, scene_json);
        if (cmd == "collapse") run_collapse(res, file, p);
        else run_shallow(res, file, p);
    });
}

granvisc_result* granvisc_resume(const char* folder, const char* scene_json, granvisc_progress progress, void* user) {
    return guarded([&](granvisc_result& res) {
        UserProgress p{progress, user};
        const json over = scene_json ? sc::parse_scene_text(scene_json, "scene") : json(nullptr);
        resume_collapse(res, folder ? folder : "", over, p);
    });
}

int granvisc_result_status(const granvisc_result* r) { return r ? r->status : GRANVISC_REFUSED; }
const char* granvisc_result_message(const granvisc_result* r) { return r ? r->message.c_str() : ""; }
const char* granvisc_result_document(const granvisc_result* r) { return r ? r->document.c_str() : ""; }
const char* granvisc_result_warnings(const granvisc_result* r) { return r ? r->warnings.c_str() : ""; }
size_t granvisc_result_arrays(const granvisc_result* r) { return r ? r->arrays.size() : 0; }

const char* granvisc_result_array_name(const granvisc_result* r, size_t i) {
    return r && i < r->arrays.size() ? r->arrays[i].name.c_str() : nullptr;
}

const char* granvisc_result_array_unit(const granvisc_result* r, size_t i) {
    return r && i < r->arrays.size() ? r->arrays[i].unit.c_str() : nullptr;
}

const double* granvisc_result_array(const granvisc_result* r, size_t i, size_t* ndim, const size_t** shape) {
    if (!r || i >= r->arrays.size()) return nullptr;
    const granvisc_result::Array& a = r->arrays[i];
    if (ndim) *ndim = a.shape.size();
    if (shape) *shape = a.shape.data();
    return a.values.data();
}

void granvisc_result_free(granvisc_result* r) { delete r; }

}  // extern "C"
