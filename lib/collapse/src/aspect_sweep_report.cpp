// granvisc collapse: the aspect-ratio sweep's report (see aspect_sweep_report.hpp).
#include "granvisc/collapse/aspect_sweep_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "granvisc/plot/svg.hpp"

namespace granvisc::collapse {
namespace rh = granvisc::rheology;

namespace {

/// A marker shape per model, so that coinciding models' points stay apart.
plot::Marker marker_of(std::size_t model) {
    constexpr plot::Marker shapes[] = {plot::Marker::circle, plot::Marker::square, plot::Marker::triangle,
                                       plot::Marker::diamond, plot::Marker::cross};
    return shapes[model % (sizeof shapes / sizeof shapes[0])];
}

using nlohmann::json;
constexpr double lube_break = 1.7;

/// "+1.23%" or "-" for NaN.
std::string percent(double x) {
    if (!std::isfinite(x)) return "-";
    char b[32];
    std::snprintf(b, sizeof b, "%+.2f%%", 100 * x);
    return b;
}

std::string fixed(double x, const char* format) {
    if (!std::isfinite(x)) return "-";
    char b[32];
    std::snprintf(b, sizeof b, format, x);
    return b;
}

/// Lube et al.'s normalised runout (r_inf - r0)/r0 and final height h_inf/r0 at a.
double lube_relative_runout(double a) { return lube_runout(a, 1.0) - 1.0; }
double lube_relative_height(double a) { return lube_final_height(a, 1.0); }

/// The contour change of largest magnitude (signed), NaN if none.
double largest_contour_change(const axisym::DepositDifference& d) {
    double best = std::nan("");
    for (double x : d.contours)
        if (std::isfinite(x) && !(std::fabs(x) <= std::fabs(best))) best = x;
    return best;
}
}  // namespace

io::Record aspect_sweep_json(const AspectSweepResult& r, const AspectSweepParams& p, const CollapseCase& base) {
    const std::size_t nm = p.models.size();
    json models = json::array();
    for (auto m : p.models) models.push_back(rheology::short_name(m));
    std::vector<io::Record> points;
    bool all_agree = !r.points.empty();
    const double nan = std::nan("");
    for (std::size_t ia = 0; ia < r.points.size(); ++ia) {
        const AspectPoint& pt = r.points[ia];
        const Geometry& g = pt.case_.geometry;
        std::vector<io::Record> runs;
        for (std::size_t im = 0; im < nm; ++im) {
            const AspectRun& ar = r.runs[ia * nm + im];
            const RunResult& run = ar.run;
            const bool ok = run.completed();
            std::vector<io::Record> contours;
            for (std::size_t l = 0; l < ar.contours.size(); ++l)
                contours.push_back(io::Record()
                                       .put("h", p.contour_levels[l] * pt.lube_final_height, "m")
                                       .put("r", ar.contours[l], "m"));
            io::Record j;
            j.put("model", run.model).put("status", status_text(run));
            j.put("runout", ok ? run.runout : nan, "m");
            j.put("relative_runout", ok ? (run.runout - g.r0) / g.r0 : nan, "1");
            j.put("runout_vs_lube", ok ? (run.runout - g.r0) / (pt.lube_runout - g.r0) - 1 : nan, "1");
            j.put("final_height", ok ? run.final_height : nan, "m");
            j.put("final_height_over_r0", ok ? run.final_height / g.r0 : nan, "1");
            j.put("final_height_vs_lube", ok ? run.final_height / pt.lube_final_height - 1 : nan, "1");
            j.put("contours", contours);
            j.put("front_moved_after_settle", ok ? run.runout / ar.runout_at_settle - 1 : nan, "1");
            j.put("dissipation_fraction_lode_5deg", ok ? run.dissipation_fraction_lode_5deg : nan, "1");
            j.put("volume_error", ok ? run.volume_error : nan, "1");
            j.count("steps", run.steps).put("wall_s", run.wall_s, "s");
            if (ar.has_difference) {
                std::vector<io::Record> dc;
                for (std::size_t l = 0; l < ar.difference.levels.size(); ++l)
                    dc.push_back(io::Record()
                                     .put("h", ar.difference.levels[l], "m")
                                     .put("change", ar.difference.contours[l], "1"));
                j.put("deposit_difference", io::Record()
                                                .put("reference", rheology::short_name(p.models.front()))
                                                .put("runout", ar.difference.runout, "1")
                                                .put("volume", ar.difference.volume, "1")
                                                .put("height", ar.difference.height, "1")
                                                .put("contours", dc));
            } else {
                j.put("deposit_difference", json(nullptr));
            }
            runs.push_back(j);
        }
        all_agree = all_agree && pt.auto_agrees;
        io::Record q;
        q.put("a", pt.a, "1").put("h0", g.h0, "m").put("r0", g.r0, "m").put("cell", pt.case_.numerics.cell, "m");
        q.count("cells_r", pt.case_.numerics.cells_r(g)).count("cells_z", pt.case_.numerics.cells_z(g));
        q.put("domain_r", g.domain_r, "m").put("domain_z", g.domain_z, "m").put("t_end", pt.case_.numerics.t_end, "s");
        q.put("lube_runout", pt.lube_runout, "m").put("lube_relative_runout", (pt.lube_runout - g.r0) / g.r0, "1");
        q.put("lube_final_height", pt.lube_final_height, "m");
        q.put("shape_difference", pt.shape_difference, "1").put("runout_difference", pt.runout_difference, "1");
        q.put("body_difference", pt.body_difference, "1");
        q.put("shape_difference_model",
              pt.shape_difference_model.empty() ? json(nullptr) : json(pt.shape_difference_model));
        q.put("exceeds_tol", std::isfinite(pt.shape_difference) ? json(pt.shape_difference > p.tol) : json(nullptr));
        q.put("auto", io::Record()
                          .put("chosen", pt.auto_choice.empty() ? json(nullptr) : json(pt.auto_choice))
                          .put("lode_bound_deg", pt.auto_choice.empty() ? nan : pt.auto_lode_bound_deg, "deg")
                          .put("agrees", pt.auto_agrees));
        q.put("runs", runs);
        points.push_back(q);
    }
    std::vector<io::Record> slopes;
    for (std::size_t im = 0; im < nm; ++im)
        slopes.push_back(io::Record()
                             .put("model", rheology::short_name(p.models[im]))
                             .put("below", r.slope_below[im], "1")
                             .put("above", r.slope_above[im], "1"));
    io::Record d;
    d.put("mode", "aspect_sweep").put("base_case", base.name).put("held_fixed", rh::name_of(p.held));
    d.put("base_volume", base.geometry.sand_volume(), "m^3").put("base_r0", base.geometry.r0, "m");
    d.put("cells", p.cells, "1").put("cells_along", rh::name_of(p.along)).put("tol", p.tol, "1");
    d.put("t_factor", p.t_factor, "1").put("settle_fraction", p.settle_fraction, "1");
    d.put("contour_levels", p.contour_levels, "1").put("models", models).put("points", points);
    d.put("a_threshold", r.a_threshold, "1").put("a_threshold_runout", r.a_threshold_runout, "1");
    d.put("a_threshold_body", r.a_threshold_body, "1");
    d.put("regime", io::Record()
                        .put("lube_break", lube_break, "1")
                        .put("lube_slope_below", 1.0, "1")
                        .put("lube_slope_above", 0.5, "1")
                        .put("slopes", slopes));
    d.put("auto_agrees", all_agree).put("completed", r.completed()).put("wall_s", r.wall_s, "s");
    d.count("workers", r.workers).count("threads_per_run", r.threads_per_run);
    return d;
}

std::string aspect_sweep_text(const AspectSweepResult& r, const AspectSweepParams& p) {
    std::ostringstream o;
    const std::size_t nm = p.models.size();
    char line[512];
    o << "collapse aspect sweep: " << rh::name_of(p.held) << " held fixed, " << fixed(p.cells, "%.4g") << " cells per "
      << rh::name_of(p.along) << (p.along == CellsAlong::shorter ? " of h0, r0" : "")
      << ", t_end = " << fixed(p.t_factor, "%.3g")
      << " sqrt(h0/g); Lube et al. (2004): (r_inf - r0)/r0 = 1.24 a (a < 1.7), 1.6 a^(1/2) "
      << "above\n";
    std::snprintf(line, sizeof line, "%-6s %-5s %-9s %-9s %-9s %-8s %-9s %-8s %-8s %-9s %-9s %-7s %s\n", "a", "model",
                  "runout_m", "(r-r0)/r0", "vs_Lube", "h_inf/r0", "vs_Lube", "E|th|<5", "settle", "dr_vs_dp",
                  "dbody_dp", "wall_s", "status");
    o << line;
    for (std::size_t ia = 0; ia < r.points.size(); ++ia) {
        const AspectPoint& pt = r.points[ia];
        const double r0 = pt.case_.geometry.r0;
        for (std::size_t im = 0; im < nm; ++im) {
            const AspectRun& ar = r.runs[ia * nm + im];
            const RunResult& run = ar.run;
            const bool ok = run.completed();
            const double nan = std::nan("");
            std::snprintf(line, sizeof line, "%-6s %-5s %-9s %-9s %-9s %-8s %-9s %-8s %-8s %-9s %-9s %-7.1f %s\n",
                          im == 0 ? fixed(pt.a, "%.4g").c_str() : "", run.model.c_str(),
                          fixed(ok ? run.runout : nan, "%.4f").c_str(),
                          fixed(ok ? (run.runout - r0) / r0 : nan, "%.3f").c_str(),
                          percent(ok ? (run.runout - r0) / (pt.lube_runout - r0) - 1 : nan).c_str(),
                          fixed(ok ? run.final_height / r0 : nan, "%.3f").c_str(),
                          percent(ok ? run.final_height / pt.lube_final_height - 1 : nan).c_str(),
                          fixed(ok ? run.dissipation_fraction_lode_5deg : nan, "%.2f").c_str(),
                          percent(ok ? run.runout / ar.runout_at_settle - 1 : nan).c_str(),
                          ar.has_difference ? percent(ar.difference.runout).c_str() : "",
                          ar.has_difference ? percent(largest_contour_change(ar.difference)).c_str() : "", run.wall_s,
                          status_text(run).c_str());
            o << line;
        }
    }
    o << "(vs_Lube: of (r_inf - r0)/r0 and of h_inf; settle: the front's move over the last "
      << fixed(100 * (1 - p.settle_fraction), "%.0f") << "% of t_end; dr_vs_dp, dbody_dp: runout and largest contour "
      << "change against DP)\n";
    if (std::isfinite(r.a_threshold) && !r.points.empty() && r.a_threshold == r.points.front().a)
        o << "the yield surfaces change the deposit by more than " << fixed(100 * p.tol, "%.3g")
          << "% already at the smallest a of the sweep, " << fixed(r.a_threshold, "%.3g") << "\n";
    else if (std::isfinite(r.a_threshold))
        o << "the yield surfaces change the deposit by more than " << fixed(100 * p.tol, "%.3g")
          << "% from a = " << fixed(r.a_threshold, "%.3g") << ": below it DP is enough\n";
    else
        o << "the yield surfaces change the deposit by at most " << fixed(100 * p.tol, "%.3g")
          << "% over the sweep (or a run failed): DP is enough here\n";
    o << "  by the runout alone: " << (std::isfinite(r.a_threshold_runout) ? "from a = " : "")
      << fixed(r.a_threshold_runout, "%.3g") << "; by the body (the contours at "
      << fixed(100 * p.contour_levels.front(), "%.3g") << "-" << fixed(100 * p.contour_levels.back(), "%.3g")
      << "% of Lube's h_inf) alone: " << (std::isfinite(r.a_threshold_body) ? "from a = " : "")
      << fixed(r.a_threshold_body, "%.3g") << "\n";
    for (std::size_t im = 0; im < nm; ++im)
        o << "  " << rheology::short_name(p.models[im]) << ": ln((r_inf - r0)/r0) against ln a, slope "
          << fixed(r.slope_below[im], "%.3f") << " below a = 1.7, " << fixed(r.slope_above[im], "%.3f")
          << " above (Lube et al.: 1 and 0.5)\n";
    for (const AspectPoint& pt : r.points)
        if (!pt.auto_choice.empty())
            o << "  auto at a = " << fixed(pt.a, "%.4g")
              << " (the DP run as pilot, |theta| <= " << fixed(pt.auto_lode_bound_deg, "%.3g")
              << " deg): " << pt.auto_choice
              << (pt.auto_agrees ? ", agrees with the sweep\n" : ", does not agree with the sweep\n");
    o << "total " << fixed(r.wall_s, "%.1f") << " s, " << r.workers << " collapses at a time on " << r.threads_per_run
      << " thread(s) each\n";
    return o.str();
}

std::string aspect_sweep_svg(const AspectSweepResult& r, const AspectSweepParams& p) {
    const std::size_t nm = p.models.size();
    const auto& pal = plot::palette();
    double amin = r.points.empty() ? 0.25 : r.points.front().a, amax = r.points.empty() ? 4 : r.points.back().a;
    amin = std::fmin(amin, 0.5 * amax);
    // panel 1: the laws
    plot::Figure f;
    f.title = "Collapse across the aspect ratio a = h0/r0: runout and final height against Lube et al. (2004)";
    f.notes = {std::string(rh::name_of(p.held)) + " held fixed, " + fixed(p.cells, "%.4g") + " cells per " +
               rh::name_of(p.along) + "; points: granvisc, lines: Lube et al.'s laws"};
    f.x = {"a = h0 / r0", true, {}, {}};
    f.y = {"(r_inf - r0) / r0 (solid), h_inf / r0 (dashed)", true, {}, {}};
    f.height = 460;
    plot::Series lr{"Lube: runout", {}, {}, "#000000", true, plot::Dash::solid, plot::Marker::none, false, 1.5};
    plot::Series lh{"Lube: height", {}, {}, "#000000", true, plot::Dash::dashed, plot::Marker::none, false, 1.5};
    for (int k = 0; k <= 60; ++k) {
        const double a = amin * std::pow(amax / amin, k / 60.0);
        lr.x.push_back(a);
        lr.y.push_back(lube_relative_runout(a));
        lh.x.push_back(a);
        lh.y.push_back(lube_relative_height(a));
    }
    f.series.push_back(lr);
    f.series.push_back(lh);
    for (std::size_t im = 0; im < nm; ++im) {
        const std::string col = pal[im % pal.size()];
        const std::string name = rheology::short_name(p.models[im]);
        plot::Series sr{name + ": runout", {}, {}, col, true, plot::Dash::solid, marker_of(im), false, 1.2};
        plot::Series sh{name + ": height", {}, {}, col, true, plot::Dash::dashed, marker_of(im), false, 1.2};
        for (std::size_t ia = 0; ia < r.points.size(); ++ia) {
            const AspectRun& ar = r.runs[ia * nm + im];
            if (!ar.run.completed()) continue;
            const double r0 = r.points[ia].case_.geometry.r0;
            sr.x.push_back(ar.a);
            sr.y.push_back((ar.run.runout - r0) / r0);
            sh.x.push_back(ar.a);
            sh.y.push_back(ar.run.final_height / r0);
        }
        f.series.push_back(sr);
        f.series.push_back(sh);
    }
    f.labels.push_back({lube_break, lube_relative_runout(lube_break) * 1.25, "a = 1.7", "middle"});
    // panel 2: the surfaces against DP
    plot::Figure d;
    d.title = "MC and MN against DP";
    d.notes = {"solid: runout change; dashed: the largest change of the body's contours (" +
               fixed(100 * p.contour_levels.front(), "%.3g") + "-" + fixed(100 * p.contour_levels.back(), "%.3g") +
               "% of Lube's h_inf); grey: +-tol"};
    d.x = {"a = h0 / r0", true, {}, {}};
    d.y = {"change against DP [%]", false, {}, {}};
    d.height = 420;
    for (double s : {1.0, -1.0})
        d.series.push_back({s > 0 ? "tol" : "",
                            {amin, amax},
                            {s * 100 * p.tol, s * 100 * p.tol},
                            "#999999",
                            true,
                            plot::Dash::dashed,
                            plot::Marker::none,
                            false,
                            1.0});
    for (std::size_t im = 1; im < nm; ++im) {
        const std::string col = pal[im % pal.size()];
        const std::string name = rheology::short_name(p.models[im]);
        plot::Series sr{name + ": runout", {}, {}, col, true, plot::Dash::solid, marker_of(im), false, 1.5};
        plot::Series sb{name + ": body", {}, {}, col, true, plot::Dash::dashed, marker_of(im), false, 1.5};
        for (std::size_t ia = 0; ia < r.points.size(); ++ia) {
            const AspectRun& ar = r.runs[ia * nm + im];
            if (!ar.has_difference) continue;
            sr.x.push_back(ar.a);
            sr.y.push_back(100 * ar.difference.runout);
            sb.x.push_back(ar.a);
            sb.y.push_back(100 * largest_contour_change(ar.difference));
        }
        d.series.push_back(sr);
        d.series.push_back(sb);
    }
    if (std::isfinite(r.a_threshold)) {
        d.series.push_back({"a_threshold",
                            {r.a_threshold, r.a_threshold},
                            {-100 * p.tol, 100 * p.tol},
                            "#d62728",
                            true,
                            plot::Dash::solid,
                            plot::Marker::none,
                            false,
                            2.5});
    }
    // the two panels, one above the other, in one picture (the second's clip path renamed)
    std::string top = plot::to_svg(f), bottom = plot::to_svg(d);
    auto replace_all = [](std::string& s, const std::string& from, const std::string& to) {
        for (std::size_t k = s.find(from); k != std::string::npos; k = s.find(from, k + to.size()))
            s.replace(k, from.size(), to);
    };
    replace_all(bottom, "id=\"plot\"", "id=\"plot2\"");
    replace_all(bottom, "url(#plot)", "url(#plot2)");
    top.replace(top.find("<svg "), 5, "<svg x=\"0\" y=\"0\" ");
    bottom.replace(bottom.find("<svg "), 5, "<svg x=\"0\" y=\"" + fixed(f.height, "%.0f") + "\" ");
    const double W = std::fmax(f.width, d.width), H = f.height + d.height;
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
      << ' ' << H << "\">\n"
      << top << bottom << "</svg>\n";
    return o.str();
}

}  // namespace granvisc::collapse
