// The figures the commands write, read back as a reader of a paper would: well-formed SVG
// (parsed by xml_lite.hpp), and what each figure must show at the place it must show it.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "run_cli.hpp"
#include "svg_lite.hpp"

using namespace granvisc::test;
using nlohmann::json;

namespace {

std::filesystem::path fresh_dir(const std::string& name) { return granvisc::test::fresh_dir("fig", name); }

std::vector<const XmlElement*> stroked(const Svg& s, const std::string& name, const std::string& colour) {
    std::vector<const XmlElement*> v;
    for (const XmlElement* e : s.all(name))
        if (attr_or(*e, "stroke") == colour && attr_or(*e, "clip-path") == "url(#plot)") v.push_back(e);
    return v;
}

}  // namespace

TEST_CASE(
    "figures: Fig. 3 labels all six shear directions, draws MC at its radii on the radial scale, fills its canvas",
    "[cli][figures]") {
    const auto dir = fresh_dir("fig3");
    const auto svg = dir / "fig3.svg";
    const auto r = run_cli("element --lode-sweep 3 --models dp,mc,mn,barodesy --json --svg '" + svg.string() + "'");
    REQUIRE(r.code == 0);
    const json sweep = json::parse(r.out)["lode_sweep"];  // theta = -30 (TXC), 0, +30 (TXE)
    const Svg s = parse_svg(slurp(svg));
    const auto t = texts(s.root());
    CHECK(count_text(t, "SHR") == 6);
    CHECK(count_text(t, "TXC") == 3);
    CHECK(count_text(t, "TXE") == 3);
    for (const char* a : {"-T1", "-T2", "-T3"}) CHECK(count_text(t, a) == 1);
    for (const char* m : {"Drucker-Prager", "Mohr-Coulomb", "Matsuoka-Nakai", "Barodesy"})
        CHECK(contains_text(legend_texts(s), m));
    // the radial scale: rings about one centre, labelled with their ||T_dev||/p
    std::vector<double> ring_px, ring_value;
    double cx = 0, cy = 0;
    for (const XmlElement* p : s.all("polyline"))
        if (attr_or(*p, "stroke") == "#c8c8c8") {
            const auto pts = points(*p);
            double x0 = 1e9, x1 = -1e9;
            for (const auto& [x, y] : pts) {
                x0 = std::min(x0, x);
                x1 = std::max(x1, x);
            }
            ring_px.push_back(0.5 * (x1 - x0));
            cx = 0.5 * (x0 + x1);
            cy = pts.front().second;  // the ring starts at angle 0, level with the centre
        }
    for (const XmlElement* e : s.all("text"))
        if (attr_or(*e, "font-size") == "10") ring_value.push_back(std::stod(e->all_text()));
    REQUIRE(ring_px.size() >= 3);
    REQUIRE(ring_value.size() == ring_px.size());
    const double px_per_unit = ring_px[0] / ring_value[0];
    for (std::size_t k = 0; k < ring_px.size(); ++k)
        CHECK(ring_px[k] / ring_value[k] == Approx(px_per_unit).epsilon(2e-3));
    // Mohr-Coulomb on that scale: its TXC radius straight up the -T1 axis, its TXE radius straight
    // down, as element --lode-sweep computes them
    double up = 0, down = 0;
    for (const auto& [x, y] : points(*stroked(s, "polyline", "#D55E00").at(0)))
        if (std::fabs(x - cx) < 0.02) (y < cy ? up : down) = std::fabs(y - cy) / px_per_unit;
    CHECK(up == Approx(sweep[0]["mc"].get<double>()).epsilon(2e-3));
    CHECK(down == Approx(sweep[2]["mc"].get<double>()).epsilon(2e-3));
    // the surfaces' bounding box covers at least a third of the canvas (37%)
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const char* col : {"#0072B2", "#D55E00", "#009E73", "#CC79A7"})
        for (const auto& [x, y] : points(*stroked(s, "polyline", col).at(0))) {
            x0 = std::min(x0, x);
            x1 = std::max(x1, x);
            y0 = std::min(y0, y);
            y1 = std::max(y1, y);
        }
    CHECK((x1 - x0) * (y1 - y0) > s.width * s.height / 3);
    std::filesystem::remove_all(dir);
}

TEST_CASE("figures: shallow marks the 30 deg bound and where shallowness fails, coinciding surfaces told apart",
          "[cli][figures]") {
    const auto dir = fresh_dir("shallow");
    const auto svg = dir / "lode.svg";
    const auto r = run_cli(
        "shallow --eps 0.005,0.3 --models dp,mc,mn --nz 16 --stations 10 --threads 1 --tol 0.001 "
        "--json --svg '" +
        svg.string() + "'");
    REQUIRE(r.code == 0);
    const double eps_star = json::parse(r.out)["eps_threshold"].get<double>();
    const Svg s = parse_svg(slurp(svg));
    const auto legend = legend_texts(s);
    CHECK(contains_text(legend, "|theta| <= 30 deg"));
    CHECK(contains_text(legend, "eps > 0.2: shallowness assumption violated"));
    CHECK(contains_text(legend, "from here MC or MN differ from DP by > 0.1%"));
    // the bound at 30 deg and the threshold eps*, on the log axes
    const double y10 = y_tick_px(s, "10"), y100 = y_tick_px(s, "100");
    const double x01 = x_tick_px(s, "0.1"), x1 = x_tick_px(s, "1"), x001 = x_tick_px(s, "0.01");
    int bounds = 0, thresholds = 0;
    for (const XmlElement* l : of_class(s.root(), "rule")) {
        if (num_attr(*l, "y1") == num_attr(*l, "y2")) {
            CHECK(num_attr(*l, "y1") == Approx(y10 - std::log10(3.0) * (y10 - y100)).margin(0.05));
            ++bounds;
        } else {
            CHECK(num_attr(*l, "x1") == Approx(x001 + std::log10(eps_star / 0.01) * (x01 - x001)).margin(0.05));
            ++thresholds;
        }
    }
    CHECK(bounds == 1);
    CHECK(thresholds == 1);
    // the region eps > 0.2 shaded, to the plot's right edge
    const auto spans = of_class(s.root(), "span");
    REQUIRE(spans.size() == 1);
    CHECK(num_attr(*spans[0], "x") == Approx(x01 + std::log10(2.0) * (x1 - x01)).margin(0.05));
    CHECK(num_attr(*spans[0], "x") + num_attr(*spans[0], "width") ==
          Approx(plot_box(s).x + plot_box(s).w).margin(0.05));
    // DP, MC and MN nearly coincide here; each has its own marker shape and line style
    const std::map<std::string, std::string> marker_of = {
        {"#0072B2", "circle"}, {"#D55E00", "rect"}, {"#009E73", "polygon"}};
    std::set<std::string> dashes;
    for (const auto& [col, shape] : marker_of) {
        CHECK(stroked(s, shape, col).size() == 2);  // one hollow marker per eps
        for (const XmlElement* m : stroked(s, shape, col)) CHECK(attr_or(*m, "fill") == "none");
        const auto lines = stroked(s, "polyline", col);
        REQUIRE(lines.size() == 1);
        dashes.insert(attr_or(*lines[0], "stroke-dasharray"));
    }
    CHECK(dashes.size() == 3);
    std::filesystem::remove_all(dir);
}

namespace {
/// One coarse collapse with seven output times (0 and five that are not the defaults, then the
/// end), shared by the collapse figure tests.
const std::filesystem::path& collapse_run() {
    static const std::filesystem::path out = [] {
        const auto d = fresh_dir("collapse") / "run";
        const auto r = run_cli(
            "collapse --run --cell 0.02 --t-end 0.06 --write-times 0,0.01,0.02,0.03,0.04,0.05 --models dp,mn "
            "--threads 1 --diagnostics profiles,lode_field,dissipation --out '" +
            d.string() + "'");
        REQUIRE(r.code == 0);
        return d;
    }();
    return out;
}
}  // namespace

TEST_CASE("figures: collapse profiles colour each output time on a time bar, a line style per model, the legend inside",
          "[cli][figures]") {
    const Svg s = parse_svg(slurp(collapse_run() / "profiles.svg"));
    const auto legend = legend_texts(s);
    CHECK(contains_text(legend, "Drucker-Prager (dp)"));
    CHECK(contains_text(legend, "Matsuoka-Nakai (mn)"));
    CHECK(contains_text(legend, "Lube et al. 2004 runout"));
    CHECK_FALSE(contains_text(texts(s.root()), "0.1 s"));  // no default write time claimed
    CHECK(of_class(s.root(), "rule").size() == 2);         // Lube's runout, the initial radius
    // the time bar: from 0 to the end, ticks at the output times (at most six: else in fifths)
    const auto bar = of_class(s.root(), "colorbar-ticks");
    REQUIRE(bar.size() == 1);
    const auto ticks = texts(*bar[0]);
    CHECK(ticks.front() == "0");
    CHECK(ticks.back() == "0.06");
    CHECK(ticks.size() == 6);
    // per model seven profiles (t = 0 ... 0.05 and the end), one line style per model, one colour
    // per time: the same for both models, distinct between times
    std::map<std::string, std::vector<std::string>> colours;  // dash -> the colours of its profiles
    for (const XmlElement* p : s.all("polyline"))
        if (attr_or(*p, "clip-path") == "url(#plot)")
            colours[attr_or(*p, "stroke-dasharray")].push_back(attr_or(*p, "stroke"));
    REQUIRE(colours.size() == 2);
    const auto& first = colours.begin()->second;
    CHECK(first.size() == 7);
    CHECK(colours.rbegin()->second == first);
    CHECK(std::set<std::string>(first.begin(), first.end()).size() == 7);
    // the legend inside the plot, its rows not one per time: readable at any number of times
    const Box b = plot_box(s);
    for (const XmlElement* t : of_class(s.root(), "legend").at(0)->all("text")) {
        CHECK(num_attr(*t, "x") > b.x);
        CHECK(num_attr(*t, "y") < b.y + b.h);
    }
    CHECK(legend.size() == 5);  // heading, two models, two rules
    CHECK(s.width >= b.x + b.w);
}

TEST_CASE("figures: the dissipation histogram has a bar per bin and model, shares summing to 1, its time window said",
          "[cli][figures]") {
    const Svg s = parse_svg(slurp(collapse_run() / "dissipation.svg"));
    CHECK(contains_text(texts(s.root()), "from t = 0 ... 0.06 s"));
    // the CSV: one row per bin, the energy of each model
    std::ifstream csv(collapse_run() / "dissipation.csv");
    std::string line;
    std::getline(csv, line);
    std::vector<std::vector<double>> energy(2);
    while (std::getline(csv, line)) {
        std::istringstream in(line);
        std::string cell;
        std::vector<double> v;
        while (std::getline(in, cell, ',')) v.push_back(std::stod(cell));
        REQUIRE(v.size() == 4);
        energy[0].push_back(v[2]);
        energy[1].push_back(v[3]);
    }
    const std::size_t bins = energy[0].size();
    REQUIRE(bins == 12);
    const auto bars = of_class(s.root(), "bar");
    REQUIRE(bars.size() == 2 * bins);
    const double y0 = y_tick_px(s, "0");
    double px_per_unit = 0;
    for (const char* label : {"0.2", "0.4", "0.5", "0.6", "0.8", "1"}) try {
            px_per_unit = (y0 - y_tick_px(s, label)) / std::stod(label);
            break;
        } catch (const std::runtime_error&) {
        }
    REQUIRE(px_per_unit > 0);
    for (std::size_t m = 0; m < 2; ++m) {
        double total = 0, drawn = 0;
        for (double e : energy[m]) total += e;
        REQUIRE(total > 0);
        for (std::size_t b = 0; b < bins; ++b) {
            const double h = num_attr(*bars[m * bins + b], "height") / px_per_unit;
            CHECK(h == Approx(energy[m][b] / total).margin(0.03 / px_per_unit));
            drawn += h;
        }
        CHECK(drawn == Approx(1.0).margin(0.02 * static_cast<double>(bins) / px_per_unit));
    }
    for (std::size_t b = 0; b < bins; ++b)  // the two models side by side, not on each other
        CHECK(num_attr(*bars[b], "x") + num_attr(*bars[b], "width") <= num_attr(*bars[bins + b], "x") + 0.011);
}

TEST_CASE("figures: the Lode-angle map labels -30 TXC, 0 and +30 TXE on its colour bar, at their values",
          "[cli][figures]") {
    const Svg s = parse_svg(slurp(collapse_run() / "lode_dp.svg"));
    CHECK(contains_text(texts(s.root()), "t = 0.06 s"));
    const auto g = of_class(s.root(), "colorbar-ticks");
    REQUIRE(g.size() == 1);
    std::map<std::string, double> y;
    for (const XmlElement* t : g[0]->all("text")) y[t->all_text()] = num_attr(*t, "y");
    REQUIRE(y.count("-30 TXC"));
    REQUIRE(y.count("0 shear"));
    REQUIRE(y.count("+30 TXE"));
    CHECK(y["-30 TXC"] > y["+30 TXE"]);
    CHECK(y["0 shear"] == Approx(0.5 * (y["-30 TXC"] + y["+30 TXE"])).margin(0.02));
    // the air in its own grey, said under the map, not the white of 0 deg (shear)
    const auto classes = of_class(s.root(), "cell-classes");
    REQUIRE(classes.size() == 1);
    CHECK(contains_text(texts(*classes[0]), "air (no sand)"));
    std::map<std::string, int> fills;
    const auto cells = of_class(s.root(), "cells");
    REQUIRE(cells.size() == 1);
    for (const XmlElement* c : cells[0]->all("rect")) ++fills[attr_or(*c, "fill")];
    const std::string air = attr_or(*classes[0]->all("rect").at(0), "fill");
    CHECK(air != "#ffffff");
    CHECK(fills[air] > 0);
    CHECK(fills.size() > 3);  // the sand in palette colours besides the greys
}
