#include "granvisc/collapse/figures.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "granvisc/io/number.hpp"
#include "granvisc/plot/svg.hpp"
#include "granvisc/rheology/registry.hpp"

namespace granvisc::collapse {

namespace {
/// The colour of each yield surface in the figures (a plot choice: the same surface keeps its
/// colour in every figure); a surface not in the table is grey.
struct SurfaceColour {
    rheology::Surface surface;
    const char* colour;
};
constexpr SurfaceColour surface_colours[] = {
    {rheology::Surface::drucker_prager, "#0072B2"},
    {rheology::Surface::mohr_coulomb, "#D55E00"},
    {rheology::Surface::matsuoka_nakai, "#009E73"},
};

/// The registry entry of a run's model name; nullptr for a name not registered.
const rheology::SurfaceInfo* registered(const std::string& m) {
    for (const rheology::SurfaceInfo& e : rheology::surface_registry)
        if (m == e.name) return &e;
    return nullptr;
}

const char* model_colour(const std::string& m) {
    if (const rheology::SurfaceInfo* e = registered(m))
        for (const SurfaceColour& c : surface_colours)
            if (c.surface == e->surface) return c.colour;
    return "#555555";
}

/// The model's name as the figures' legends spell it: "Drucker-Prager (dp)".
std::string model_title(const std::string& m) {
    const rheology::SurfaceInfo* e = registered(m);
    return e ? std::string(e->long_name) + " (" + m + ")" : m;
}

std::string fmt(double value, int digits = 6) { return io::significant(value, digits); }

std::string seconds(double t) { return fmt(t, 4) + " s"; }

/// The output times of the runs (labels as the snapshots have them, in time order, "end" last),
/// each with the line style of its profiles: "end" solid, earlier times in the other styles.
struct TimeStyle {
    std::string label;
    double t = 0;
    plot::Dash dash = plot::Dash::solid;
    std::string legend;
};
std::vector<TimeStyle> time_styles(const std::vector<RunResult>& runs) {
    std::vector<TimeStyle> ts;
    for (const auto& run : runs)
        for (const auto& snap : run.snapshots) {
            bool seen = false;
            for (const auto& t : ts) seen = seen || t.label == snap.label;
            if (!seen) ts.push_back({snap.label, snap.t, plot::Dash::solid, ""});
        }
    std::stable_sort(ts.begin(), ts.end(), [](const TimeStyle& a, const TimeStyle& b) {
        if ((a.label == "end") != (b.label == "end")) return b.label == "end";
        return a.t < b.t;
    });
    const plot::Dash earlier[] = {plot::Dash::dotted, plot::Dash::dashed, plot::Dash::dash_dot, plot::Dash::long_dash};
    std::size_t k = 0;
    for (auto& t : ts) {
        if (t.label == "end") {
            t.legend = "end, t = " + seconds(t.t);
        } else {
            t.dash = earlier[k++ % std::size(earlier)];
            t.legend = (t.label == "interrupted" || t.label == "last_good" ? t.label + ", " : std::string()) +
                       "t = " + seconds(t.t);
        }
    }
    return ts;
}
}  // namespace

std::string profiles_svg(const std::vector<RunResult>& runs, const std::string& case_name, double lube_runout,
                         double r0) {
    plot::Figure f;
    f.title = "Profiles h(r) of the sand, " + case_name;
    f.x.label = "r [m]";
    f.y.label = "h [m]";
    f.x.min = 0.0;
    f.y.min = 0.0;
    f.width = 820;
    f.notes.push_back(
        "colour: yield surface (drawn widest first, so that coinciding profiles stay visible); "
        "line style: output time");
    const std::vector<TimeStyle> times = time_styles(runs);
    for (std::size_t k = 0; k < runs.size(); ++k) {
        const auto& run = runs[k];
        const double widen = 1.0 + 0.8 * static_cast<double>(runs.size() - 1 - k);
        for (const auto& snap : run.snapshots) {
            plot::Series se;
            se.x = run.r;
            se.y = snap.h;
            se.color = model_colour(run.model);
            for (const auto& t : times)
                if (t.label == snap.label) se.dash = t.dash;
            se.width = (snap.label == "end" ? 1.6 : 1.2) * widen;
            f.series.push_back(std::move(se));
        }
    }
    f.legend.push_back({"yield surface", "", false});
    for (std::size_t k = 0; k < runs.size(); ++k)
        f.legend.push_back({model_title(runs[k].model), model_colour(runs[k].model), true, plot::Dash::solid,
                            plot::Marker::none, false, 1.6 * (1.0 + 0.8 * static_cast<double>(runs.size() - 1 - k))});
    f.legend.push_back({"output time", "", false});
    for (const auto& t : times) f.legend.push_back({t.legend, "#333333", true, t.dash});
    if (std::isfinite(lube_runout)) {
        plot::Rule lube;
        lube.at = lube_runout;
        lube.label = "Lube et al. 2004 runout, " + fmt(lube_runout, 4) + " m";
        lube.color = "#888888";
        lube.width = 2.5;
        f.rules.push_back(lube);
    }
    plot::Rule init;
    init.at = r0;
    init.label = "initial outer radius, " + fmt(r0, 4) + " m";
    init.color = "#bbbbbb";
    init.dash = plot::Dash::dashed;
    init.width = 1.2;
    f.rules.push_back(init);
    f.legend.push_back({"", "", false});
    for (const auto& r : f.rules)
        f.legend.push_back({r.label, r.color, true, r.dash, plot::Marker::none, false, r.width});
    return plot::to_svg(f);
}

std::string lode_svg(const RunResult& run, const axisym::Grid& g, const std::string& case_name) {
    plot::FieldMap m;
    m.title =
        "Lode angle of D in the sand, " + case_name + ", " + model_title(run.model) + ", t = " + seconds(run.lode.t);
    m.colorbar_label = "Lode angle theta [deg]";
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
    m.colorbar_ticks = {{-30, "-30 TXC"}, {-15, "-15"}, {0, "0 shear"}, {15, "15"}, {30, "+30 TXE"}};
    plot::Series surface;
    surface.label = "free surface";
    surface.x = run.r;
    surface.y = run.lode.h;
    surface.color = "#000000";
    surface.width = 1.0;
    m.overlays.push_back(surface);
    return plot::to_svg(m);
}

std::string dissipation_svg(const std::vector<RunResult>& runs, const std::string& case_name) {
    plot::Figure f;
    f.title = "Dissipated energy over the Lode angle of D (paper Fig. 17), " + case_name;
    f.x.label = "Lode angle theta [deg] (-30: triaxial compression, 0: shear, +30: triaxial extension)";
    f.y.label = "share of the dissipated energy [-]";
    f.x.min = -30.0;
    f.x.max = 30.0;
    f.y.min = 0.0;
    f.width = 820;
    std::string window;
    for (const auto& run : runs) {
        if (run.dissipation.energy.empty()) continue;
        const std::string w = "t = 0 ... " + seconds(run.t_end_reached);
        if (window.empty()) window = w;
        else if (window.find(w) == std::string::npos) window += "; " + run.model + ": " + w;
    }
    double bin = 0;
    for (const auto& run : runs)
        if (run.dissipation.edges_deg.size() > 1) bin = run.dissipation.edges_deg[1] - run.dissipation.edges_deg[0];
    f.notes.push_back("energy dissipated in the sand from " + window + ", per " + fmt(bin, 3) +
                      " deg bin, as a share of each run's total");
    f.notes.push_back("legend: the share dissipated at |theta| < 5 deg");
    for (const auto& run : runs) {
        const auto& d = run.dissipation;
        if (d.energy.empty()) continue;
        const double tot = d.total();
        plot::Series s;
        s.label = model_title(run.model) + ": " + fmt(100 * run.dissipation_fraction_lode_5deg, 3) + "% within 5 deg";
        for (std::size_t b = 0; b < d.energy.size(); ++b) {
            s.x.push_back(0.5 * (d.edges_deg[b] + d.edges_deg[b + 1]));
            s.y.push_back(tot > 0 ? d.energy[b] / tot : 0.0);
        }
        s.color = model_colour(run.model);
        s.bars = true;
        f.series.push_back(std::move(s));
    }
    return plot::to_svg(f);
}

}  // namespace granvisc::collapse
