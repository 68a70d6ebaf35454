// tests/shallow: stopping the epsilon sweep (sweep.hpp) - the stop hook is asked from the
// calling thread while the workers run, and once it asks, no worker takes more than the step it
// is in. Counted in IDA steps, not in seconds.
#include <catch2/catch.hpp>

#include <cmath>
#include <thread>

#include "granvisc/shallow/sweep.hpp"

using namespace granvisc;
using namespace granvisc::shallow;

namespace {

solver1d::MarchOptions small(int nz, int nx) {
    solver1d::MarchOptions o;
    o.nz = nz;
    o.nx = nx;
    return o;
}

}  // namespace

TEST_CASE("sweep: a stop request ends every run within the step it is in, from the calling thread", "[shallow]") {
    solver1d::LayerParams prm;
    solver1d::SpreadingParams sp;
    const solver1d::MarchOptions opt = small(16, 6);
    SweepParams sweep;
    sweep.eps = {0.01, 0.05};
    sweep.threads = 2;
    const std::thread::id caller = std::this_thread::get_id();
    bool always_caller = true;
    long asked_at = -1;
    const SweepResult r = run_sweep(prm, sp, opt, sweep, [&](const SweepProgress& p) {
        always_caller &= std::this_thread::get_id() == caller;
        if (p.steps < 60) return false;
        asked_at = p.steps;
        return true;
    });
    CHECK(always_caller);
    REQUIRE(r.stopped);
    CHECK(asked_at >= 60);
    CHECK(r.steps_at_stop >= asked_at);
    long taken = 0;
    std::size_t stopped = 0;
    for (const auto& run : r.runs) {
        taken += run.result.stats.steps;
        stopped += run.stopped;
        if (run.stopped) CHECK(run.result.stations.empty());
    }
    // each of the two workers takes at most the step it was in when the request took effect
    CHECK(taken <= r.steps_at_stop + sweep.threads);
    CHECK(stopped + r.runs_done == r.runs.size());
    CHECK(r.runs_done < r.runs.size());
}

TEST_CASE("sweep: with a stop hook that never asks, the sweep is the one without it", "[shallow]") {
    solver1d::LayerParams prm;
    solver1d::SpreadingParams sp;
    const solver1d::MarchOptions opt = small(8, 4);
    SweepParams sweep;
    sweep.eps = {0.01, 0.1};
    sweep.models = {rheology::Surface::drucker_prager, rheology::Surface::matsuoka_nakai};
    long last = 0;
    const SweepResult watched = run_sweep(prm, sp, opt, sweep, [&](const SweepProgress& p) {
        last = p.steps;
        return false;
    });
    const SweepResult plain = run_sweep(prm, sp, opt, sweep);
    REQUIRE_FALSE(watched.stopped);
    CHECK(watched.runs_done == watched.runs.size());
    long total = 0;
    for (std::size_t k = 0; k < plain.runs.size(); ++k) {
        total += watched.runs[k].result.stats.steps;
        CHECK(watched.runs[k].result.lode_max == plain.runs[k].result.lode_max);
        CHECK(watched.runs[k].result.stations.back().depth == plain.runs[k].result.stations.back().depth);
    }
    const bool same_threshold = watched.eps_threshold == plain.eps_threshold ||
                                (std::isnan(watched.eps_threshold) && std::isnan(plain.eps_threshold));
    CHECK(same_threshold);
    CHECK(last <= total);  // the hook saw the steps as they were taken
}
