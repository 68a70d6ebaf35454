// granvisc shallow: the inclined-layer study run (see study.hpp).
#include "granvisc/shallow/study.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "granvisc/io/document.hpp"
#include "granvisc/io/files.hpp"
#include "granvisc/io/number.hpp"
#include "granvisc/io/quote.hpp"
#include "granvisc/rheology/registry.hpp"
#include "granvisc/shallow/outputs.hpp"
#include "granvisc/shallow/report.hpp"

namespace granvisc::shallow {

namespace rh = granvisc::rheology;
namespace s1 = granvisc::solver1d;

std::vector<rh::Surface> named_surfaces(const std::vector<std::string>& names, bool& want_auto) {
    std::vector<rh::Surface> out;
    for (const auto& m : names) {
        if (m == "auto") {
            want_auto = true;
            continue;
        }
        try {
            out.push_back(rh::surface_from_name(m, true));
        } catch (const std::invalid_argument& e) {
            throw std::invalid_argument(std::string("--models: ") + e.what());
        }
    }
    return out;
}

std::vector<rh::Surface> check_1d(const Inputs& in, const scene::Resolution& r) {
    bool want_auto = false;
    const std::vector<rh::Surface> named = named_surfaces(in.models, want_auto);
    const std::vector<rh::Surface> models = layer1d_models(named, want_auto);
    if (models.empty()) throw std::invalid_argument("--models: expected at least one of dp, mc, mn, auto");
    for (auto m : models) {
        s1::LayerParams p = in.layer;
        p.viscosity.surface = m;
        s1::validate(p);
    }
    s1::validate(in.one_d);
    if (r.set("output.svg"))
        throw std::invalid_argument("--svg " + io::quote(in.svg) +
                                    ": the figure is of the quasi2d sweep: expected --mode quasi2d");
    return models;
}

std::vector<Layer1dRun> run_1d(const Inputs& in, const std::vector<rh::Surface>& models,
                               const std::function<void(const Layer1dRun&)>& each, const std::function<bool()>& stop) {
    std::vector<Layer1dRun> runs;
    for (auto m : models) {
        if (stop && stop()) break;
        s1::LayerParams p = in.layer;
        p.viscosity.surface = m;
        Layer1dRun run{m, {}};
        try {
            run.result = s1::solve_layer1d(p, in.one_d, stop);
        } catch (const s1::IdaError& e) {
            throw std::runtime_error(std::string(rh::short_name(m)) + ": " + e.what());
        }
        if (run.result.stopped) break;
        runs.push_back(std::move(run));
        if (each) each(runs.back());
    }
    return runs;
}

nlohmann::json layer1d_document(const std::vector<Layer1dRun>& runs, const Inputs& in, const scene::Resolution& r) {
    std::vector<io::Record> records;
    for (const auto& run : runs) records.push_back(layer1d_run_json(run.model, run.result, in.layer, in.one_d));
    return io::described(layer1d_json(records, in.layer, in.spread, in.one_d), "shallow-1d", r.scene);
}

bool check_quasi2d(Inputs& in, const scene::Resolution& r) {
    in.sweep.eps = in.eps;
    bool want_auto = false;
    in.sweep.models = sweep_models(named_surfaces(in.models, want_auto));  // DP: the reference (and auto's pilot)
    s1::validate(in.layer);
    s1::validate(in.spread);
    s1::validate(in.march);
    validate(in.sweep);
    if (!std::isfinite(s1::bagnold_inertial_number(in.layer)))
        throw std::invalid_argument(
            "--slope-deg " + io::significant(r.number("geometry.slope_deg")) +
            ": the quasi-2D inlet is the Bagnold profile, which needs mu_s < tan(slope) < mu_2");
    return want_auto;
}

AutoSweep run_quasi2d(Inputs& in, bool want_auto, const SweepStop& stop) {
    AutoSweep s = run_sweep_with_auto(in.layer, in.spread, in.march, in.sweep, want_auto, stop);
    in.sweep.models = s.models;
    if (s.result.stopped) return s;
    for (const auto& run : s.result.runs)
        if (!run.error.empty())
            throw std::runtime_error("eps " + io::significant(run.eps) + ", " + rh::short_name(run.model) + ": " +
                                     run.error);
    return s;
}

std::vector<ProfileRun> profile_runs(const std::vector<Layer1dRun>& runs) {
    std::vector<ProfileRun> out;
    for (const auto& run : runs)
        out.push_back({run.model, std::numeric_limits<double>::quiet_NaN(), {run.result.profile}});
    return out;
}

std::vector<ProfileRun> profile_runs(const SweepResult& res) {
    std::vector<ProfileRun> out;
    for (const auto& run : res.runs) out.push_back({run.model, run.eps, run.result.stations});
    return out;
}

bool check_out(Inputs& in, const scene::Resolution& r) {
    if (!r.set("output.folder")) return false;
    in.out = io::check_output_target("--out", in.out, io::TargetKind::folder, in.force).string();
    return true;
}

void write_out(const Inputs& in, const std::vector<Layer1dRun>& runs, nlohmann::json& doc, const scene::Resolution& r) {
    OutputContext ctx;
    ctx.layer = &in.layer;
    for (const auto& run : runs) ctx.error_max.push_back(run.result.error_max);
    const std::vector<ProfileRun> profiles = profile_runs(runs);
    add_output(doc, in.out, profiles);
    write_output_folder(in.out, in.force, doc, profiles, ctx, r);
}

void write_out(const Inputs& in, const AutoSweep& s, nlohmann::json& doc, const scene::Resolution& r) {
    OutputContext ctx;
    ctx.layer = &in.layer;
    ctx.flow_floor = in.march.flow_floor;
    const std::vector<ProfileRun> profiles = profile_runs(s.result);
    add_output(doc, in.out, profiles);
    write_output_folder(in.out, in.force, doc, profiles, ctx, r);
}

std::string stopped_sweep_text(const AutoSweep& s) {
    return "after " + std::to_string(s.result.runs_done) + " of " + std::to_string(s.result.runs.size()) +
           " runs of the sweep (" + std::to_string(s.result.steps_at_stop) + " IDA steps)";
}

nlohmann::json quasi2d_document(const AutoSweep& s, const Inputs& in, const scene::Resolution& r) {
    return io::described(sweep_json(s, in.layer, in.spread, in.march, in.sweep, in.models), "shallow-quasi2d", r.scene);
}

}  // namespace granvisc::shallow
