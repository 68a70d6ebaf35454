// granvisc C interface: the shallow runs of granvisc_run ("shallow": `shallow --json`), through
// the library study the command line runs (shallow/study.hpp); the fields from its results.
#include <cstddef>
#include <string>
#include <tuple>
#include <vector>

#include "granvisc/rheology/constants.hpp"
#include "granvisc/shallow/report.hpp"
#include "granvisc/shallow/study.hpp"
#include "run.hpp"

namespace sc = granvisc::scene;
namespace sh = granvisc::shallow;
using nlohmann::json;

namespace granvisc::capi {

namespace {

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

}  // namespace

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

}  // namespace granvisc::capi
