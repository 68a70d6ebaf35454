// lib/collapse/aspect_sweep_report.hpp: the sweep's text table of a hand-built result (one a,
// DP and MN) gives each column's value as the result holds it, the threshold's sentence for
// each case (none, from an a, already at the first a), the regime slopes and auto's check.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "granvisc/collapse/aspect_sweep_report.hpp"

namespace co = granvisc::collapse;
using granvisc::rheology::Surface;

namespace {

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
}

std::vector<std::string> words_of(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

/// a = 0.5 on the low cylinder (r0 = 0.2 m, h0 = 0.1 m; Lube: runout 0.324 m, h_inf 0.1 m):
/// DP runs out to 0.33 m, MN 2% further with its largest contour change -3%.
co::AspectSweepResult one_point() {
    co::AspectSweepResult r;
    co::AspectPoint pt;
    pt.a = 0.5;
    pt.case_ = co::preset("cylinder-low");
    pt.lube_runout = 0.324;
    pt.lube_final_height = 0.1;
    pt.auto_choice = "dp";
    pt.auto_lode_bound_deg = 4.2;
    pt.auto_agrees = true;
    r.points.push_back(pt);
    for (const char* m : {"dp", "mn"}) {
        co::AspectRun ar;
        ar.a = 0.5;
        ar.run.model = m;
        ar.run.runout = 0.33;
        ar.run.final_height = 0.09;
        ar.run.dissipation_fraction_lode_5deg = 0.5;
        ar.run.wall_s = 1.0;
        ar.runout_at_settle = 0.33;
        if (std::string(m) == "mn") {
            ar.run.runout = 0.3366;
            ar.runout_at_settle = 0.33;
            ar.run.wall_s = 2.0;
            ar.has_difference = true;
            ar.difference.runout = 0.02;
            ar.difference.levels = {0.005, 0.01, 0.02};
            ar.difference.contours = {0.01, -0.03, std::nan("")};
        }
        r.runs.push_back(ar);
    }
    r.a_threshold = r.a_threshold_runout = r.a_threshold_body = std::nan("");
    r.slope_below = {1.0, 0.98};
    r.slope_above = {std::nan(""), std::nan("")};
    r.wall_s = 3.0;
    r.workers = 2;
    r.threads_per_run = 1;
    return r;
}

}  // namespace

TEST_CASE("aspect sweep text: each column shows the run's value, the threshold and slopes their sentences",
          "[collapse][sweep]") {
    co::AspectSweepParams p;
    p.models = {Surface::drucker_prager, Surface::matsuoka_nakai};
    co::AspectSweepResult r = one_point();
    const std::vector<std::string> l = lines_of(co::aspect_sweep_text(r, p));
    REQUIRE(l.size() == 11);
    CHECK(l[0] ==
          "collapse aspect sweep: volume held fixed, 20 cells per shorter of h0, r0, t_end = 5 sqrt(h0/g); "
          "Lube et al. (2004): (r_inf - r0)/r0 = 1.24 a (a < 1.7), 1.6 a^(1/2) above");
    CHECK(words_of(l[1]) == std::vector<std::string>{"a", "model", "runout_m", "(r-r0)/r0", "vs_Lube", "h_inf/r0",
                                                     "vs_Lube", "E|th|<5", "settle", "dr_vs_dp", "dbody_dp", "wall_s",
                                                     "status"});
    // DP: (0.33 - 0.2)/0.2 = 0.65, against Lube's 0.62: +4.84%; h_inf/r0 = 0.45, 10% below Lube's
    CHECK(words_of(l[2]) == std::vector<std::string>{"0.5", "dp", "0.3300", "0.650", "+4.84%", "0.450", "-10.00%",
                                                     "0.50", "+0.00%", "1.0", "completed"});
    // MN: no a (the point's first row has it), the front still moving 2% after settle_fraction t_end,
    // the differences against DP: runout +2%, the largest contour change -3% (the NaN one skipped)
    CHECK(words_of(l[3]) == std::vector<std::string>{"mn", "0.3366", "0.683", "+10.16%", "0.450", "-10.00%", "0.50",
                                                     "+2.00%", "+2.00%", "-3.00%", "2.0", "completed"});
    CHECK(l[4].find("the last 20% of t_end") != std::string::npos);
    CHECK(l[5] ==
          "the yield surfaces change the deposit by at most 1% over the sweep (or a run failed): DP is "
          "enough here");
    CHECK(l[6] == "  by the runout alone: -; by the body (the contours at 5-20% of Lube's h_inf) alone: -");
    CHECK(l[7] ==
          "  dp: ln((r_inf - r0)/r0) against ln a, slope 1.000 below a = 1.7, - above (Lube et al.: 1 and 0.5)");
    CHECK(l[8] ==
          "  mn: ln((r_inf - r0)/r0) against ln a, slope 0.980 below a = 1.7, - above (Lube et al.: 1 and 0.5)");
    CHECK(l[9] == "  auto at a = 0.5 (the DP run as pilot, |theta| <= 4.2 deg): dp, agrees with the sweep");
    CHECK(l[10] == "total 3.0 s, 2 collapses at a time on 1 thread(s) each");

    // a threshold inside the sweep, one at its first a
    r.a_threshold = 0.7;
    r.a_threshold_runout = 0.8;
    r.a_threshold_body = 0.75;
    const std::vector<std::string> from = lines_of(co::aspect_sweep_text(r, p));
    CHECK(from[5] == "the yield surfaces change the deposit by more than 1% from a = 0.7: below it DP is enough");
    CHECK(from[6] ==
          "  by the runout alone: from a = 0.8; by the body (the contours at 5-20% of Lube's h_inf) alone: from a = "
          "0.75");
    r.a_threshold = 0.5;
    CHECK(lines_of(co::aspect_sweep_text(r, p))[5] ==
          "the yield surfaces change the deposit by more than 1% already at the smallest a of the sweep, 0.5");

    // a failed run: its numbers are "-", its status shown; auto's disagreement said
    r.runs[1].run.status = granvisc::collapse::RunStatus::blow_up;
    r.runs[1].run.status_message = "blow-up: dt below 1e-12 s";
    r.points[0].auto_agrees = false;
    const std::vector<std::string> failed = lines_of(co::aspect_sweep_text(r, p));
    const std::vector<std::string> w = words_of(failed[3]);
    REQUIRE(w.size() >= 8);
    CHECK(std::vector<std::string>(w.begin(), w.begin() + 8) ==
          std::vector<std::string>{"mn", "-", "-", "-", "-", "-", "-", "-"});
    CHECK(failed[3].find("blow-up: dt below 1e-12 s") != std::string::npos);
    CHECK(failed[9].find("dp, does not agree with the sweep") != std::string::npos);
}
