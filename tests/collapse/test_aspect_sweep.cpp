// granvisc collapse: the aspect-ratio sweep (lib/collapse/aspect_sweep.hpp) on coarse grids.
//   - the cases: h0/r0 = a, the volume (or r0) of the base case held, the reference length
//     resolved by the given cells, whole cells in the domain, t_end = t_factor sqrt(h0/g);
//   - the threshold's log-linear interpolation and the log-log slope on exact data;
//   - a coarse sweep (a = 0.5, 1, 2, 3 at 8 cells per the shorter of h0, r0; DP and MN): the
//     runout grows with a for both; (r_inf - r0)/r0 within 30% of Lube et al.'s law at every a
//     (the band measured at this cell, see lib/axisym/README.md); sand volume conserved;
//   - 2 collapses at a time give bitwise the runs of 1 at a time.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "granvisc/collapse/aspect_sweep.hpp"
#include "granvisc/collapse/aspect_sweep_report.hpp"

namespace co = granvisc::collapse;
using granvisc::rheology::Surface;

TEST_CASE("aspect sweep: the case of each a holds the volume or r0 and resolves its length", "[collapse][sweep]") {
    const co::CollapseCase base = co::preset("cylinder-low");
    co::AspectSweepParams p;
    p.cells = 10;
    for (double a : {0.25, 0.5, 2.0, 4.0}) {
        INFO("a = " << a);
        const co::CollapseCase c = co::aspect_case(base, a, p);
        const auto& g = c.geometry;
        CHECK(g.h0 / g.r0 == Approx(a).epsilon(1e-12));
        CHECK(g.sand_volume() == Approx(base.geometry.sand_volume()).epsilon(1e-12));
        CHECK(c.numerics.cell == Approx(std::fmin(g.h0, g.r0) / 10).epsilon(1e-12));
        CHECK(g.domain_r >= 1.4 * co::lube_runout(g.h0, g.r0) * (1 - 1e-12));
        CHECK(g.domain_z >= 1.5 * g.h0 * (1 - 1e-12));
        CHECK(c.numerics.t_end == Approx(5 * std::sqrt(g.h0 / 9.81)).epsilon(1e-12));
        CHECK(c.runout_threshold == Approx(0.01 * co::lube_final_height(g.h0, g.r0)).epsilon(1e-12));
    }
    // a = 1/2 with the volume held is the paper's low cylinder itself
    const co::CollapseCase low = co::aspect_case(base, 0.5, p);
    CHECK(low.geometry.r0 == Approx(0.2).epsilon(1e-12));
    CHECK(low.geometry.h0 == Approx(0.1).epsilon(1e-12));
    p.held = co::HeldFixed::r0;
    p.along = co::CellsAlong::h0;
    const co::CollapseCase tall = co::aspect_case(base, 3, p);
    CHECK(tall.geometry.r0 == 0.2);
    CHECK(tall.geometry.h0 == Approx(0.6).epsilon(1e-12));
    CHECK(tall.numerics.cell == Approx(0.06).epsilon(1e-12));
    // a ring, a <= 0 and a decreasing list are refused
    CHECK_THROWS_AS(co::aspect_case(co::preset("ring"), 1, p), std::invalid_argument);
    CHECK_THROWS_AS(co::aspect_case(base, 0, p), std::invalid_argument);
    p.aspects = {1, 0.5};
    CHECK_THROWS_AS(co::validate(p), std::invalid_argument);
    p.aspects = {};
    CHECK_THROWS_AS(co::validate(p), std::invalid_argument);
    // Lube et al.'s final height: h0 where the top stays, 0.88 a^(1/6) r0 above
    CHECK(co::lube_final_height(0.1, 0.2) == Approx(0.1));
    CHECK(co::lube_final_height(0.2, 0.1) == Approx(0.088 * std::pow(2.0, 1.0 / 6)));
}

TEST_CASE("aspect sweep: the threshold and the slopes on exact data", "[collapse][sweep]") {
    const std::vector<double> a = {0.25, 0.5, 1, 2};
    // d = 0.004 a: exceeds 1% at a = 2.5, beyond the sweep
    CHECK(std::isnan(co::aspect_threshold(a, {0.001, 0.002, 0.004, 0.008}, 0.01)));
    // d = 0.01 (a/0.7)^2: the log-linear interpolation between a = 0.5 and 1 is exact
    std::vector<double> d;
    for (double x : a) d.push_back(0.01 * (x / 0.7) * (x / 0.7));
    CHECK(co::aspect_threshold(a, d, 0.01) == Approx(0.7).epsilon(1e-12));
    // exceeded already at the first a
    CHECK(co::aspect_threshold(a, {0.02, 0.03, 0.04, 0.05}, 0.01) == 0.25);
    // a failed a (NaN) is skipped
    CHECK(co::aspect_threshold(a, {std::nan(""), 0.001, 0.02, 0.05}, 0.01) > 0.5);
    CHECK(co::log_log_slope({1, 2, 4}, {1.24, 2.48, 4.96}) == Approx(1.0).epsilon(1e-12));
    CHECK(co::log_log_slope({2, 3, 4}, {1.6 * std::sqrt(2.0), 1.6 * std::sqrt(3.0), 3.2}) ==
          Approx(0.5).epsilon(1e-12));
    CHECK(std::isnan(co::log_log_slope({2}, {1})));
}

TEST_CASE("aspect sweep: a coarse sweep follows Lube et al.'s runout within 30%", "[collapse][sweep]") {
    co::AspectSweepParams p;
    p.aspects = {0.5, 1, 2, 3};
    p.models = {Surface::drucker_prager, Surface::matsuoka_nakai};
    p.cells = 8;
    p.workers = 2;
    granvisc::collapse::RunSettings s;
    const co::AspectSweepResult r = co::run_aspect_sweep(co::preset("cylinder-low"), p, s);
    REQUIRE(r.completed());
    REQUIRE(r.runs.size() == 8);
    for (std::size_t im = 0; im < 2; ++im) {
        double previous = 0;
        for (std::size_t ia = 0; ia < 4; ++ia) {
            const co::AspectRun& run = r.runs[ia * 2 + im];
            const co::AspectPoint& pt = r.points[ia];
            INFO("a = " << pt.a << ", " << run.run.model);
            const double r0 = pt.case_.geometry.r0;
            const double rel = (run.run.runout - r0) / r0, lube = (pt.lube_runout - r0) / r0;
            CHECK(rel > previous);  // the normalised runout grows with a
            previous = rel;
            CHECK(std::fabs(rel / lube - 1) < 0.30);
            CHECK(run.run.volume_error < 1e-9);
            CHECK(run.run.final_height <= pt.case_.geometry.h0 * (1 + 1e-9));
            CHECK(run.has_difference == (im == 1));
            REQUIRE(run.contours.size() == 3);
            // the body lies inside the front, the higher contour further in
            CHECK(run.run.runout >= run.contours[0]);
            CHECK(run.contours[0] >= run.contours[1]);
            CHECK(run.contours[1] >= run.contours[2]);
        }
    }
    for (const auto& pt : r.points) CHECK(pt.shape_difference >= 0);
    // the JSON has the fixed keys
    const nlohmann::json j = co::aspect_sweep_json(r, p, co::preset("cylinder-low"));
    for (const char* k : {"points", "a_threshold", "regime", "models", "held_fixed", "cells", "tol"})
        CHECK(j.contains(k));
    CHECK(j["points"].size() == 4);
    CHECK(j["points"][0]["runs"][1]["deposit_difference"]["reference"] == "dp");
    const std::string svg = co::aspect_sweep_svg(r, p);
    CHECK(svg.find("Lube: runout") != std::string::npos);
    CHECK(svg.find("mn: runout") != std::string::npos);
}

TEST_CASE("aspect sweep: collapses at a time do not change the runs", "[collapse][sweep]") {
    co::AspectSweepParams p;
    p.aspects = {0.5, 2};
    p.models = {Surface::drucker_prager, Surface::mohr_coulomb};
    p.cells = 5;
    granvisc::collapse::RunSettings s;
    p.workers = 1;
    const co::AspectSweepResult one = co::run_aspect_sweep(co::preset("cylinder-low"), p, s);
    p.workers = 2;
    const co::AspectSweepResult two = co::run_aspect_sweep(co::preset("cylinder-low"), p, s);
    REQUIRE(one.runs.size() == two.runs.size());
    for (std::size_t k = 0; k < one.runs.size(); ++k) {
        CHECK(one.runs[k].run.h_final == two.runs[k].run.h_final);
        CHECK(one.runs[k].run.steps == two.runs[k].run.steps);
    }
    CHECK(two.workers == 2);
}
