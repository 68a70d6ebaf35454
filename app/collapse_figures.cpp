// granvisc collapse: figures and tables of a run (see collapse_figures.hpp).
#include "collapse_figures.hpp"

#include <cmath>
#include <sstream>

#include "cli_common.hpp"
#include "granvisc/plot/svg.hpp"

namespace granvisc::app {

namespace {
const char* model_colour(const std::string& m) {
    if (m == "dp") return "#0072B2";
    if (m == "mc") return "#D55E00";
    if (m == "mn") return "#009E73";
    return "#555555";
}
}  // namespace

std::string profiles_svg(const std::vector<axisym::RunResult>& runs, const std::string& case_name, double lube_runout,
                         double r0) {
    plot::Figure f;
    f.title = "Deposit profiles h(r), " + case_name;
    f.x.label = "r [m]";
    f.y.label = "h [m]";
    f.x.min = 0.0;
    f.y.min = 0.0;
    f.notes.push_back(
        "solid: end; dashed: earlier output times (t = 0.1, 0.2 s ...); " +
        (std::isfinite(lube_runout) ? "grey: Lube et al. 2004 runout " + fmt(lube_runout, 4) + " m; " : std::string()) +
        "dotted: initial outer radius " + fmt(r0, 4) + " m");
    double hmax = 0;
    for (const auto& run : runs)
        for (std::size_t s = 0; s < run.snapshots.size(); ++s) {
            const auto& snap = run.snapshots[s];
            plot::Series se;
            se.label = run.model + " " + snap.label;
            se.x = run.r;
            se.y = snap.h;
            se.color = model_colour(run.model);
            se.dashed = snap.label != "end";
            se.width = snap.label == "end" ? 2.0 : 1.2;
            for (double h : snap.h) hmax = std::max(hmax, h);
            f.series.push_back(std::move(se));
        }
    plot::Series lube;
    lube.label = "Lube et al. runout";
    lube.x = {lube_runout, lube_runout};
    lube.y = {0.0, 1.05 * hmax};
    lube.color = "#888888";
    lube.width = 2.5;
    if (std::isfinite(lube_runout)) f.series.push_back(lube);
    plot::Series init;
    init.label = "";
    init.x = {r0, r0};
    init.y = {0.0, 1.05 * hmax};
    init.color = "#bbbbbb";
    init.dashed = true;
    init.width = 1.0;
    f.series.push_back(init);
    return plot::to_svg(f);
}

std::string lode_svg(const axisym::RunResult& run, const axisym::Grid& g, const std::string& case_name) {
    plot::FieldMap m;
    m.title = "Lode angle of D, " + case_name + ", " + run.model + ", t = " + fmt(run.lode.t, 3) + " s";
    m.colorbar_label = "theta [deg]";
    m.nx = g.nr;
    m.ny = g.nz;
    m.x0 = 0;
    m.x1 = g.nr * g.h;
    m.y0 = 0;
    m.y1 = g.nz * g.h;
    m.value = run.lode.theta_deg;
    m.vmin = -30;
    m.vmax = 30;
    m.diverging = true;
    plot::Series surface;
    surface.label = "free surface";
    surface.x = run.r;
    surface.y = run.lode.h;
    surface.color = "#000000";
    surface.width = 1.0;
    m.overlays.push_back(surface);
    return plot::to_svg(m);
}

std::string dissipation_svg(const std::vector<axisym::RunResult>& runs, const std::string& case_name) {
    plot::Figure f;
    f.title = "Dissipated energy over the Lode angle, " + case_name;
    f.x.label = "theta [deg]";
    f.y.label = "dissipated energy per bin / total [-]";
    f.x.min = -30.0;
    f.x.max = 30.0;
    f.y.min = 0.0;
    f.notes.push_back("5 deg bins; legend: share of the energy dissipated at |theta| < 5 deg");
    for (const auto& run : runs) {
        const auto& d = run.dissipation;
        if (d.energy.empty()) continue;
        const double tot = d.total();
        plot::Series s;
        s.label = run.model + " " + fmt(100 * run.dissipation_fraction_lode_5deg, 3) + "%";
        for (std::size_t b = 0; b < d.energy.size(); ++b) {
            s.x.push_back(0.5 * (d.edges_deg[b] + d.edges_deg[b + 1]));
            s.y.push_back(tot > 0 ? d.energy[b] / tot : 0.0);
        }
        s.color = model_colour(run.model);
        s.markers = true;
        f.series.push_back(std::move(s));
    }
    return plot::to_svg(f);
}

std::string profiles_csv(const std::vector<axisym::RunResult>& runs) {
    std::ostringstream o;
    o << "r_m";
    for (const auto& run : runs)
        for (const auto& s : run.snapshots) o << ",h_m_" << run.model << "_" << s.label;
    o << '\n';
    if (runs.empty()) return o.str();
    for (std::size_t i = 0; i < runs.front().r.size(); ++i) {
        o << fmt(runs.front().r[i], 8);
        for (const auto& run : runs)
            for (const auto& s : run.snapshots) o << ',' << fmt(s.h[i], 8);
        o << '\n';
    }
    return o.str();
}

nlohmann::json profiles_json(const std::vector<axisym::RunResult>& runs) {
    nlohmann::json j;
    j["r"] = runs.empty() ? std::vector<double>{} : runs.front().r;
    j["runs"] = nlohmann::json::array();
    for (const auto& run : runs) {
        nlohmann::json r;
        r["model"] = run.model;
        r["profiles"] = nlohmann::json::array();
        for (const auto& s : run.snapshots)
            r["profiles"].push_back(
                {{"label", s.label}, {"t", s.t}, {"runout", s.runout}, {"final_height", s.final_height}, {"h", s.h}});
        j["runs"].push_back(r);
    }
    return j;
}

std::string dissipation_csv(const std::vector<axisym::RunResult>& runs) {
    std::ostringstream o;
    o << "theta_low_deg,theta_high_deg";
    for (const auto& run : runs) o << ",energy_J_" << run.model;
    o << '\n';
    if (runs.empty() || runs.front().dissipation.energy.empty()) return o.str();
    const auto& e = runs.front().dissipation.edges_deg;
    for (std::size_t b = 0; b + 1 < e.size(); ++b) {
        o << fmt(e[b]) << ',' << fmt(e[b + 1]);
        for (const auto& run : runs)
            o << ',' << fmt(run.dissipation.energy.empty() ? 0.0 : run.dissipation.energy[b], 8);
        o << '\n';
    }
    return o.str();
}

}  // namespace granvisc::app
