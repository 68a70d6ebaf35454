// granvisc collapse: the restart state (restart.hpp) and a run resumed from it.
//   - a run stopped at its step budget, its state written to disk and read back, resumed: it ends
//     bitwise as the same run never stopped (fields at every output time, every number but the
//     wall times), from a state at a write time and from one between them, with BDF2 and with
//     the conservative momentum transport, and under mu(I) (its well-posedness shares);
//   - the state reads back bit for bit, NaN and infinity included;
//   - a state of another format version, a damaged binary, no state: refused, naming the folder.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "granvisc/axisym/threads.hpp"
#include "granvisc/collapse/restart.hpp"
#include "granvisc/collapse/run.hpp"

using namespace granvisc::axisym;
using namespace granvisc::collapse;
namespace co = granvisc::collapse;
namespace fs = std::filesystem;
using granvisc::rheology::Surface;

namespace {

co::CollapseCase coarse() {
    co::CollapseCase c = co::preset("cylinder-low");
    c.numerics.cell = 0.02;
    c.numerics.t_end = 0.06;
    c.numerics.write_times = {0.02, 0.04};
    return c;
}

RunSettings all_diagnostics() {
    RunSettings s;
    s.diagnostics = DiagnosticSet::from_names({"all"});
    s.lode_field_time = 0.04;
    return s;
}

/// The fields of every state a run hands over, by label.
struct Fields {
    std::map<std::string, std::vector<std::vector<double>>> at;
    RunCallbacks callbacks() {
        RunCallbacks cb;
        cb.on_state = [this](const Simulation& s, const std::string& label, const std::vector<double>*,
                             const std::vector<double>*) {
            at[label] = {s.alpha(), s.u(), s.w(), s.p(), {s.time()}};
        };
        return cb;
    }
};

fs::path fresh_folder(const std::string& name) {
    const fs::path p = fs::temp_directory_path() / ("granvisc_test_restart_" + name);
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
}

/// Everything of two runs but the wall times, bitwise.
void check_same(const RunResult& a, const RunResult& b) {
    CHECK(a.status == b.status);
    CHECK(a.steps == b.steps);
    CHECK(a.rejected_steps == b.rejected_steps);
    CHECK(a.runout == b.runout);
    CHECK(a.final_height == b.final_height);
    CHECK(a.volume_error == b.volume_error);
    CHECK(a.dt_mean == b.dt_mean);
    CHECK(a.dt_min == b.dt_min);
    CHECK(a.dt_max == b.dt_max);
    CHECK(a.dt_limit_mostly == b.dt_limit_mostly);
    CHECK(a.max_courant == b.max_courant);
    CHECK(a.momentum_iterations == b.momentum_iterations);
    CHECK(a.pressure_iterations == b.pressure_iterations);
    CHECK(a.t_end_reached == b.t_end_reached);
    CHECK(a.h_final == b.h_final);
    CHECK(a.dissipation.energy == b.dissipation.energy);
    CHECK(a.dissipation_fraction_lode_5deg == b.dissipation_fraction_lode_5deg);
    CHECK(a.lode.t == b.lode.t);
    CHECK(a.lode.sand == b.lode.sand);
    REQUIRE(a.lode.theta_deg.size() == b.lode.theta_deg.size());
    for (std::size_t k = 0; k < a.lode.theta_deg.size(); ++k)
        CHECK((a.lode.theta_deg[k] == b.lode.theta_deg[k] ||
               (std::isnan(a.lode.theta_deg[k]) && std::isnan(b.lode.theta_deg[k]))));
    REQUIRE(a.snapshots.size() == b.snapshots.size());
    for (std::size_t k = 0; k < a.snapshots.size(); ++k) {
        CHECK(a.snapshots[k].label == b.snapshots[k].label);
        CHECK(a.snapshots[k].h == b.snapshots[k].h);
        CHECK(a.snapshots[k].bands.fast_area == b.snapshots[k].bands.fast_area);
        CHECK(a.snapshots[k].ratios.mn_dp.p99 == b.snapshots[k].ratios.mn_dp.p99);
        REQUIRE(a.snapshots[k].well_posed.has_value() == b.snapshots[k].well_posed.has_value());
        if (a.snapshots[k].well_posed) {
            CHECK(a.snapshots[k].well_posed->sand_cells == b.snapshots[k].well_posed->sand_cells);
            CHECK(a.snapshots[k].well_posed->ill_posed == b.snapshots[k].well_posed->ill_posed);
            CHECK(a.snapshots[k].well_posed->at_rest == b.snapshots[k].well_posed->at_rest);
            CHECK(a.snapshots[k].well_posed->i_median == b.snapshots[k].well_posed->i_median);
        }
    }
}

/// Stop at `k` steps, the last checkpoint through disk, resume: as the run never stopped.
void check_resume_is_bitwise(const co::CollapseCase& c, RunSettings s, long k, const std::string& name) {
    set_threads(1);
    Fields ref_fields;
    const RunResult ref = run_collapse(c, Surface::matsuoka_nakai, s, ref_fields.callbacks());
    REQUIRE(ref.completed());
    REQUIRE(ref.steps > k);

    const fs::path dir = fresh_folder(name);
    RunSettings stopped = s;
    stopped.max_steps = k;
    Fields fields;
    RunCallbacks cb = fields.callbacks();
    cb.checkpoint = [&](const RunState& st) {
        StudyState study;
        study.scene = {{"case", "test"}};
        study.current = st;
        write_state(state_folder(dir), study);
    };
    const RunResult first = run_collapse(c, Surface::matsuoka_nakai, stopped, cb);
    REQUIRE(first.status == RunStatus::step_limit);
    const StudyState back = read_state(state_folder(dir), dir.string());
    REQUIRE(back.current);
    CHECK(back.current->solver.steps == k);
    fields.at.erase("last_good");
    const RunResult resumed = run_collapse(c, Surface::matsuoka_nakai, s, fields.callbacks(), &*back.current);
    check_same(resumed, ref);
    CHECK(fields.at == ref_fields.at);
    fs::remove_all(dir);
}

}  // namespace

TEST_CASE("a run resumed from its restart state on disk ends bitwise as the run never stopped", "[collapse][restart]") {
    const co::CollapseCase c = coarse();
    const RunSettings s = all_diagnostics();
    SECTION("stopped between write times") { check_resume_is_bitwise(c, s, 5, "between"); }
    SECTION("stopped after the second write time") {
        // the step that lands on t = 0.04, found from the uninterrupted run's snapshots
        set_threads(1);
        long landing = -1;
        RunCallbacks cb;
        cb.on_state = [&](const Simulation& sim, const std::string& label, const std::vector<double>*,
                          const std::vector<double>*) {
            if (label == "t=0.04") landing = sim.steps();
        };
        run_collapse(c, Surface::matsuoka_nakai, s, cb);
        REQUIRE(landing > 0);
        check_resume_is_bitwise(c, s, landing, "at_write_time");
    }
    SECTION("under mu(I), its well-posedness shares kept") {
        co::CollapseCase cm = c;
        cm.sand.friction.law = granvisc::rheology::FrictionLaw::mu_i;
        check_resume_is_bitwise(cm, s, 6, "mu_i");
    }
    SECTION("conservative momentum transport (backward Euler)") {
        RunSettings sc = s;
        sc.solver.momentum_transport = MomentumTransportForm::conservative;
        check_resume_is_bitwise(c, sc, 7, "conservative");
    }
}

TEST_CASE("a restart state reads back bit for bit, NaN and infinity included", "[collapse][restart]") {
    const fs::path dir = fresh_folder("roundtrip");
    StudyState s;
    s.scene = {{"numerics", {{"cell", 0.01}}}};
    RunResult r;
    r.model = "dp";
    r.status = RunStatus::step_limit;
    r.dt_min = INFINITY;
    r.runout = 0.1 + 0.2;  // not a short decimal
    r.h_final = {1.0 / 3.0, -0.0, 1e-300};
    r.lode.theta_deg = {std::nan(""), 5.5};
    r.lode.sand = {0, 1};
    r.snapshots.resize(2);
    r.snapshots[1].label = "t=0.1";
    r.snapshots[1].ratios.mc_dp.cells = 42;
    s.finished = {r};
    RunState cur;
    cur.solver.u = {0.1, 0.7};
    cur.solver.momentum_guess.increment = {2.0 / 7.0};
    cur.limits = {{"courant", 3}, {"write_time", 1}};
    cur.dt_prev = 1.0 / 9.0;
    s.current = cur;
    s.series["dp"] = {{0.1, "dp_000_t_0.1.vti"}};
    s.files = {"vtk/dp.pvd"};
    write_state(state_folder(dir), s);
    write_state(state_folder(dir), s);  // the older binary removed
    int bins = 0;
    for (const auto& e : fs::directory_iterator(dir / "restart")) bins += e.path().extension() == ".bin";
    CHECK(bins == 1);
    const StudyState b = read_state(state_folder(dir), "x");
    CHECK(b.scene == s.scene);
    REQUIRE(b.finished.size() == 1);
    const RunResult& q = b.finished[0];
    CHECK(q.status == RunStatus::step_limit);
    CHECK(std::isinf(q.dt_min));
    CHECK(q.runout == r.runout);
    CHECK(q.h_final == r.h_final);
    CHECK(std::signbit(q.h_final[1]));
    CHECK(std::isnan(q.lode.theta_deg[0]));
    CHECK(q.lode.sand == r.lode.sand);
    CHECK(q.snapshots[1].label == "t=0.1");
    CHECK(q.snapshots[1].ratios.mc_dp.cells == 42);
    REQUIRE(b.current);
    CHECK(b.current->solver.u == cur.solver.u);
    CHECK(b.current->solver.momentum_guess.increment == cur.solver.momentum_guess.increment);
    CHECK(b.current->limits == cur.limits);
    CHECK(b.current->dt_prev == cur.dt_prev);
    CHECK(b.series.at("dp")[0].file == "dp_000_t_0.1.vti");
    CHECK(b.files == s.files);
    fs::remove_all(dir);
}

TEST_CASE("a restart state of another version, a damaged one or none is refused, naming the folder",
          "[collapse][restart]") {
    const fs::path dir = fresh_folder("refused");
    CHECK_THROWS_WITH(read_state(state_folder(dir), "run1"), Catch::Contains("--resume 'run1': no restart state"));
    StudyState s;
    s.scene = nlohmann::json::object();
    RunState cur;
    cur.solver.alpha = {0.5, 0.25};
    s.current = cur;
    write_state(state_folder(dir), s);
    const fs::path head = dir / "restart" / "state.json";
    nlohmann::json j;
    std::ifstream(head) >> j;
    const nlohmann::json good = j;

    j["version"] = state_format_version + 1;
    std::ofstream(head) << j.dump();
    CHECK_THROWS_WITH(
        read_state(state_folder(dir), "run1"),
        Catch::Contains("format version " + std::to_string(state_format_version + 1) + ": expected version"));
    j = good;
    j["binary"]["fnv1a64"] = "0";
    std::ofstream(head) << j.dump();
    CHECK_THROWS_WITH(read_state(state_folder(dir), "run1"), Catch::Contains("damaged"));
    j = good;
    j["format"] = "something-else";
    std::ofstream(head) << j.dump();
    CHECK_THROWS_WITH(read_state(state_folder(dir), "run1"),
                      Catch::Contains("expected a collapse run's restart state"));
    fs::remove_all(dir);
}
