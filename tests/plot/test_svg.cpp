// granvisc::plot: the SVG it writes is well-formed, and what a reader of the figure relies on is
// there: every line style and marker shape distinct, bars side by side in their bins, rules
// across the plot, spans clipped to it, legends in order and inside the canvas, colour-bar ticks
// at their values, every marker inside the plot, classed cells in their colours, maps without
// seams, maps in bands of their colour bar's colours.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

#include "granvisc/plot/svg.hpp"
#include "svg_lite.hpp"

namespace plot = granvisc::plot;
using namespace granvisc::test;

namespace {
const double not_a_number = std::numeric_limits<double>::quiet_NaN();

plot::Series series(const std::string& label, std::vector<double> x, std::vector<double> y) {
    plot::Series s;
    s.label = label;
    s.x = std::move(x);
    s.y = std::move(y);
    return s;
}
plot::LegendEntry entry(const std::string& text, const std::string& colour, plot::Dash dash = plot::Dash::solid) {
    plot::LegendEntry e;
    e.text = text;
    e.color = colour;
    e.dash = dash;
    return e;
}

/// A map's cell run in pixels, and its colour.
struct Cell {
    double x, y, w, h;
    std::string fill;
};
/// The runs of a map's cells: the rects of its "cells" group, through the group's
/// translate(tx ty) scale(sx sy) from cell units to pixels.
std::vector<Cell> map_cells(const Svg& s) {
    const auto g = of_class(s.root(), "cells");
    REQUIRE(g.size() == 1);
    double tx = 0, ty = 0, sx = 0, sy = 0;
    REQUIRE(std::sscanf(attr_or(*g[0], "transform").c_str(), "translate(%lf %lf) scale(%lf %lf)", &tx, &ty, &sx, &sy) ==
            4);
    std::vector<Cell> v;
    for (const XmlElement* r : g[0]->all("rect"))
        v.push_back({tx + sx * num_attr(*r, "x"), ty + sy * num_attr(*r, "y"), sx * num_attr(*r, "width"),
                     sy * num_attr(*r, "height"), attr_or(*r, "fill")});
    return v;
}

/// A map's plot area in pixels: its frame, the first unfilled rect drawn.
Box map_box(const Svg& s) {
    for (const XmlElement* r : s.all("rect"))
        if (attr_or(*r, "fill") == "none")
            return {num_attr(*r, "x"), num_attr(*r, "y"), num_attr(*r, "width"), num_attr(*r, "height")};
    FAIL("no frame");
    return {};
}

/// The elements named `name` whose stroke is `colour`.
std::vector<const XmlElement*> stroked(const Svg& s, const std::string& name, const std::string& colour) {
    std::vector<const XmlElement*> v;
    for (const XmlElement* e : s.all(name))
        if (attr_or(*e, "stroke") == colour) v.push_back(e);
    return v;
}
}  // namespace

TEST_CASE("Figure: well-formed SVG with its title, notes and axis labels, special characters escaped", "[plot]") {
    plot::Figure f;
    f.title = "a < b & c > \"d\"";
    f.notes = {"note one", "note <two>"};
    f.x.label = "x [m]";
    f.y.label = "y [m]";
    f.series.push_back(series("s & t", {0, 1, 2}, {0, 1, 4}));
    const Svg s = parse_svg(plot::to_svg(f));
    CHECK(s.width == 720);
    CHECK(s.height == 480);
    const auto t = texts(s.root());
    CHECK(count_text(t, "a < b & c > \"d\"") == 1);
    CHECK(count_text(t, "note <two>") == 1);
    CHECK(count_text(t, "x [m]") == 1);
    CHECK(count_text(t, "y [m]") == 1);
    CHECK(legend_texts(s) == std::vector<std::string>{"s & t"});
}

TEST_CASE("Figure: every line style has its own dash pattern, the same in the plot and the legend", "[plot]") {
    plot::Figure f;
    const plot::Dash styles[] = {plot::Dash::solid, plot::Dash::dashed, plot::Dash::dotted, plot::Dash::dash_dot,
                                 plot::Dash::long_dash};
    for (int k = 0; k < 5; ++k) {
        plot::Series s;
        s.label = "style " + std::to_string(k);
        s.x = {0, 1};
        s.y = {double(k), double(k) + 1};
        s.color = "#00000" + std::to_string(k);
        s.dash = styles[k];
        f.series.push_back(s);
    }
    const Svg s = parse_svg(plot::to_svg(f));
    std::set<std::string> patterns;
    for (int k = 0; k < 5; ++k) {
        const std::string col = "#00000" + std::to_string(k);
        const auto lines = stroked(s, "polyline", col);
        REQUIRE(lines.size() == 1);
        const std::string dash = attr_or(*lines[0], "stroke-dasharray");
        CHECK(dash == plot::dasharray(styles[k]));
        patterns.insert(dash);
        const auto legend = stroked(s, "line", col);  // the legend's sample
        REQUIRE(legend.size() == 1);
        CHECK(attr_or(*legend[0], "stroke-dasharray") == dash);
    }
    CHECK(patterns.size() == 5);
    CHECK(plot::dasharray(plot::Dash::solid).empty());
}

TEST_CASE("Figure: every marker shape is its own hollow element, at every finite point", "[plot]") {
    plot::Figure f;
    const plot::Marker shapes[] = {plot::Marker::circle, plot::Marker::square, plot::Marker::triangle,
                                   plot::Marker::diamond, plot::Marker::cross};
    for (int k = 0; k < 5; ++k) {
        plot::Series s;
        s.label = "m" + std::to_string(k);
        s.x = {1, 2, not_a_number, 3};
        s.y = {1, 2, 3, 1};  // all series coincide: only the shapes tell them apart
        s.color = "#10000" + std::to_string(k);
        s.line = false;
        s.marker = shapes[k];
        f.series.push_back(s);
    }
    const Svg s = parse_svg(plot::to_svg(f));
    const char* element[] = {"circle", "rect", "polygon", "polygon", "path"};
    std::set<std::string> seen;
    for (int k = 0; k < 5; ++k) {
        const std::string col = "#10000" + std::to_string(k);
        std::vector<const XmlElement*> m;
        for (const XmlElement* e : stroked(s, element[k], col))
            if (attr_or(*e, "clip-path") == "url(#plot)") m.push_back(e);
        CHECK(m.size() == 3);  // three finite points; the NaN one skipped
        for (const XmlElement* e : m) CHECK(attr_or(*e, "fill") == "none");
        // the diamond and the triangle differ in their corner count
        if (element[k] == std::string("polygon")) {
            std::istringstream in(attr_or(*m[0], "points"));
            int corners = 0;
            for (std::string tok; in >> tok;) ++corners;
            CHECK(corners == (shapes[k] == plot::Marker::triangle ? 3 : 4));
        }
        seen.insert(element[k]);
        CHECK(stroked(s, "polyline", col).empty());  // line = false
    }
    CHECK(seen.size() == 4);
}

TEST_CASE("Figure: bars of several series stand side by side in each bin, from zero, heights to scale", "[plot]") {
    plot::Figure f;
    f.y.min = 0.0;
    const std::vector<double> centres = {-25, -15, -5, 5, 15, 25};
    plot::Series a, b;
    a.label = "a";
    b.label = "b";
    a.bars = b.bars = true;
    a.color = "#aa0000";
    b.color = "#0000bb";
    a.x = b.x = centres;
    a.y = {0.1, 0.2, 0.4, 0.2, 0.1, 0.0};
    b.y = {0.0, 0.1, 0.6, 0.2, 0.1, 0.0};
    f.series = {a, b};
    const Svg s = parse_svg(plot::to_svg(f));
    const auto bars = of_class(s.root(), "bar");
    REQUIRE(bars.size() == 12);
    const double y0 = y_tick_px(s, "0"), y_04 = y_tick_px(s, "0.4");
    const double px_per_unit = (y0 - y_04) / 0.4;
    // the x scale from two bars' edges is not needed: a bin is the interval between the centres'
    // midpoints; its pixel width is the spacing of the first bars of successive bins
    const double bin_px = num_attr(*bars[1], "x") - num_attr(*bars[0], "x");
    for (std::size_t i = 0; i < centres.size(); ++i) {
        const XmlElement& ra = *bars[i];
        const XmlElement& rb = *bars[centres.size() + i];
        CHECK(attr_or(ra, "fill") == "#aa0000");
        CHECK(attr_or(rb, "fill") == "#0000bb");
        const double a0 = num_attr(ra, "x"), a1 = a0 + num_attr(ra, "width");
        const double b0 = num_attr(rb, "x"), b1 = b0 + num_attr(rb, "width");
        CHECK(a1 <= b0 + 0.011);                  // side by side, a left of b
        CHECK(b1 - a0 < bin_px);                  // both within one bin
        CHECK(b1 - a0 > 0.8 * bin_px);            // and filling most of it
        for (const XmlElement* r : {&ra, &rb}) {  // from zero
            CHECK(num_attr(*r, "y") + num_attr(*r, "height") == Approx(y0).margin(0.02));
        }
        CHECK(num_attr(ra, "height") == Approx(a.y[i] * px_per_unit).margin(0.03));
        CHECK(num_attr(rb, "height") == Approx(b.y[i] * px_per_unit).margin(0.03));
    }
    // the legend shows filled patches, not lines
    CHECK(legend_texts(s) == std::vector<std::string>{"a", "b"});
    CHECK(stroked(s, "line", "#aa0000").empty());
}

TEST_CASE("Figure: a rule crosses the whole plot, a span is clipped to the axis range", "[plot]") {
    plot::Figure f;
    f.x.log = true;
    f.series.push_back(series("data", {0.005, 0.05, 0.5}, {1, 2, 3}));
    plot::Rule v, h;
    v.at = 0.3;
    v.label = "vertical";
    h.vertical = false;
    h.at = 2.5;
    h.label = "horizontal";
    f.rules = {v, h};
    plot::Span sp;
    sp.x0 = 0.2;
    sp.x1 = 1e300;
    sp.label = "beyond 0.2";
    f.spans = {sp};
    const Svg s = parse_svg(plot::to_svg(f));
    const Box b = plot_box(s);
    const auto rules = of_class(s.root(), "rule");
    REQUIRE(rules.size() == 2);
    CHECK(num_attr(*rules[0], "y1") == Approx(b.y));
    CHECK(num_attr(*rules[0], "y2") == Approx(b.y + b.h));
    CHECK(num_attr(*rules[1], "x1") == Approx(b.x));
    CHECK(num_attr(*rules[1], "x2") == Approx(b.x + b.w));
    // decades of the log axis: 0.001 ... 1, the rule at log10 position of 0.3
    const double d1 = x_tick_px(s, "0.1"), d2 = x_tick_px(s, "1");
    CHECK(num_attr(*rules[0], "x1") == Approx(d1 + std::log10(3.0) * (d2 - d1)).margin(0.02));
    const auto spans = of_class(s.root(), "span");
    REQUIRE(spans.size() == 1);
    CHECK(num_attr(*spans[0], "x") == Approx(d1 + std::log10(2.0) * (d2 - d1)).margin(0.02));
    CHECK(num_attr(*spans[0], "x") + num_attr(*spans[0], "width") == Approx(b.x + b.w).margin(0.02));
    CHECK(num_attr(*spans[0], "height") == Approx(b.h));
    CHECK(legend_texts(s) == std::vector<std::string>{"data", "vertical", "horizontal", "beyond 0.2"});
    for (const char* label : {"0.001", "0.01", "0.1", "1"}) CHECK_NOTHROW(x_tick_px(s, label));
}

TEST_CASE("Figure: an explicit legend keeps its order and headings, and an inside legend stays inside the plot",
          "[plot]") {
    plot::Figure f;
    f.series.push_back(series("", {0, 1}, {0, 1}));
    f.legend = {entry("models", ""), entry("first", "#123456"), entry("times", ""),
                entry("t = 0.1 s", "#333333", plot::Dash::dotted)};
    for (auto place : {plot::LegendPlace::inside_top_left, plot::LegendPlace::inside_top_right,
                       plot::LegendPlace::inside_bottom_left, plot::LegendPlace::inside_bottom_right}) {
        f.legend_place = place;
        const Svg s = parse_svg(plot::to_svg(f));
        CHECK(legend_texts(s) == std::vector<std::string>{"models", "first", "times", "t = 0.1 s"});
        const Box b = plot_box(s);
        int headings = 0;
        for (const XmlElement* t : of_class(s.root(), "legend").at(0)->all("text")) {
            headings += attr_or(*t, "font-weight") == "bold";
            const double x = num_attr(*t, "x"), y = num_attr(*t, "y");
            CHECK(x > b.x);
            CHECK(x < b.x + b.w);
            CHECK(y > b.y);
            CHECK(y < b.y + b.h);
        }
        CHECK(headings == 2);
    }
    // on the right the plot narrows to leave the legend its text's width inside the canvas
    f.legend_place = plot::LegendPlace::right;
    f.legend[1].text = std::string(60, 'w');
    const Svg s = parse_svg(plot::to_svg(f));
    const Box b = plot_box(s);
    CHECK(b.x + b.w + 14 + 32 + 60 * 0.6 * 12 <= s.width);
}

TEST_CASE("FieldMap: colour-bar ticks sit at their values with their texts, and NaN cells are not drawn", "[plot]") {
    plot::FieldMap m;
    m.title = "theta";
    m.nx = 4;
    m.ny = 2;
    m.value = {-30, -10, 10, 30, not_a_number, 0, not_a_number, 5};
    m.vmin = -30;
    m.vmax = 30;
    m.diverging = true;
    m.colorbar_ticks = {{-30, "-30 TXC"}, {0, "0 shear"}, {30, "+30 TXE"}};
    const Svg s = parse_svg(plot::to_svg(m));
    const auto g = of_class(s.root(), "colorbar-ticks");
    REQUIRE(g.size() == 1);
    const auto t = texts(*g[0]);
    CHECK(t == std::vector<std::string>{"-30 TXC", "0 shear", "+30 TXE"});
    const auto labels = g[0]->all("text");
    const double lo = num_attr(*labels[0], "y"), mid = num_attr(*labels[1], "y"), hi = num_attr(*labels[2], "y");
    CHECK(lo > hi);                                      // -30 at the bottom, +30 at the top
    CHECK(mid == Approx(0.5 * (lo + hi)).margin(0.02));  // 0 half-way
    CHECK(map_cells(s).size() == 6);                     // the finite values only
    // without ticks given: vmin and vmax, as numbers
    m.colorbar_ticks.clear();
    CHECK(texts(*of_class(parse_svg(plot::to_svg(m)).root(), "colorbar-ticks").at(0)) ==
          std::vector<std::string>{"-30", "30"});
}

TEST_CASE("FieldMap: in bands, each cell has its band's colour on the bar, and a band is one run", "[plot]") {
    plot::FieldMap m;
    m.nx = 6;
    m.ny = 1;
    // bands of width 6 on [-30, 30]: -29 and -25 share the first, 0.5 and 5.5 the sixth;
    // -1e-9 is in the fifth, 31 beyond the bar is in the last
    m.value = {-29, -25, -1e-9, 0.5, 5.5, 31};
    m.vmin = -30;
    m.vmax = 30;
    m.diverging = true;
    m.bands = 10;
    const Svg s = parse_svg(plot::to_svg(m));
    std::vector<std::string> fills;
    for (const Cell& c : map_cells(s)) fills.push_back(c.fill);
    auto band = [](int k) { return plot::diverging_colour((k + 0.5) / 10); };
    CHECK(fills == std::vector<std::string>{band(0), band(4), band(5), band(9)});
    // the bar: the ten bands, from the bottom (vmin) up, so every map colour is on it
    std::vector<std::pair<double, std::string>> bar;
    for (const XmlElement* r : s.all("rect"))
        if (attr_or(*r, "width") == "18" && attr_or(*r, "fill") != "none")
            bar.emplace_back(-num_attr(*r, "y"), attr_or(*r, "fill"));
    std::sort(bar.begin(), bar.end());
    REQUIRE(bar.size() == 10);
    for (int k = 0; k < 10; ++k) CHECK(bar[static_cast<std::size_t>(k)].second == band(k));
    // without bands: each value its own colour, the bar in 50 bands
    m.bands = 0;
    const Svg smooth = parse_svg(plot::to_svg(m));
    CHECK(map_cells(smooth).size() == 6);
    CHECK(map_cells(smooth)[0].fill == plot::diverging_colour(1.0 / 60));
    int bar_rects = 0;
    for (const XmlElement* r : smooth.all("rect"))
        bar_rects += attr_or(*r, "width") == "18" && attr_or(*r, "fill") != "none";
    CHECK(bar_rects == 50);
}

TEST_CASE("Figure: axes from the data keep every marker inside the plot, on a decade's edge too", "[plot]") {
    for (bool log : {true, false}) {
        plot::Figure f;
        f.x.log = f.y.log = log;
        plot::Series s = series("edges", {0.01, 0.1, 1}, {1, 10, 100});  // the points on decades
        s.marker = plot::Marker::circle;
        s.color = "#123456";
        f.series.push_back(s);
        const Svg svg = parse_svg(plot::to_svg(f));
        const Box b = plot_box(svg);
        std::vector<const XmlElement*> circles;  // the plotted markers (the legend has its own)
        for (const XmlElement* c : stroked(svg, "circle", "#123456"))
            if (attr_or(*c, "clip-path") == "url(#plot)") circles.push_back(c);
        REQUIRE(circles.size() == 3);
        for (const XmlElement* c : circles) {
            INFO((log ? "log" : "linear") << ": marker at " << num_attr(*c, "cx") << ", " << num_attr(*c, "cy"));
            const double r = num_attr(*c, "r");
            CHECK(num_attr(*c, "cx") - r > b.x);
            CHECK(num_attr(*c, "cx") + r < b.x + b.w);
            CHECK(num_attr(*c, "cy") - r > b.y);
            CHECK(num_attr(*c, "cy") + r < b.y + b.h);
        }
    }
}

TEST_CASE("Figure: a colour bar reads back the value each series is coloured by, beside the legend", "[plot]") {
    plot::Figure f;
    plot::Colorbar bar;
    bar.label = "t [s]";
    bar.vmin = 0;
    bar.vmax = 2;
    bar.span = 0.85;
    bar.ticks = {{0, "0"}, {1, "1"}, {2, "2"}};
    for (double t : {0.0, 0.5, 1.0, 1.5, 2.0}) {
        plot::Series s = series("", {0, 1}, {t, t + 1});
        s.color = bar.colour(t);
        f.series.push_back(s);
    }
    f.colorbar = bar;
    f.legend = {entry("a model", "#333333")};
    f.legend_place = plot::LegendPlace::inside_top_right;
    const Svg s = parse_svg(plot::to_svg(f));
    // five distinct colours, in the palette's order: the bar's ends are the palette at 0 and 0.85
    std::set<std::string> colours;
    for (double t : {0.0, 0.5, 1.0, 1.5, 2.0}) colours.insert(bar.colour(t));
    CHECK(colours.size() == 5);
    CHECK(bar.colour(0) == plot::sequential_colour(0));
    CHECK(bar.colour(2) == plot::sequential_colour(0.85));
    CHECK(bar.colour(5) == bar.colour(2));  // clamped
    const auto g = of_class(s.root(), "colorbar-ticks");
    REQUIRE(g.size() == 1);
    CHECK(texts(*g[0]) == std::vector<std::string>{"0", "1", "2"});
    // the bar right of the plot, inside the canvas; its ticks from bottom (0) to top (2)
    const Box b = plot_box(s);
    const auto labels = g[0]->all("text");
    CHECK(num_attr(*labels[0], "x") > b.x + b.w);
    CHECK(num_attr(*labels[0], "x") + 10 < s.width);
    CHECK(num_attr(*labels[0], "y") > num_attr(*labels[2], "y"));
    CHECK(legend_texts(s) == std::vector<std::string>{"a model"});
}

TEST_CASE("FieldMap: classed cells in their flat colours and named under the map, rows drawn seamless", "[plot]") {
    plot::FieldMap m;
    m.nx = 4;
    m.ny = 3;
    m.value = {0, 0, 0, 10, not_a_number, not_a_number, 0, 0, not_a_number, not_a_number, not_a_number, 20};
    m.cell_class = {0, 0, 0, 0, 1, 1, 0, 0, 1, 2, 0, 0};
    m.classes = {{"air", "#c8c8c8"}, {"at rest", "#6e6e6e"}};
    m.vmin = -30;
    m.vmax = 30;
    m.diverging = true;
    const Svg s = parse_svg(plot::to_svg(m));
    const std::vector<Cell> cells = map_cells(s);
    // row 0: one run of 0 (three cells) and one of 10; row 1: air (two), 0 (two); row 2: air,
    // at rest, 20 (the unclassed NaN not drawn)
    std::vector<std::string> fills;
    for (const Cell& c : cells) fills.push_back(c.fill);
    const std::string white = plot::diverging_colour(0.5);
    CHECK(fills == std::vector<std::string>{white, plot::diverging_colour(40.0 / 60), "#c8c8c8", white, "#c8c8c8",
                                            "#6e6e6e", plot::diverging_colour(50.0 / 60)});
    // the runs tile the plot: row 0 at its bottom, three of four cells wide, from its left edge
    const Box b = map_box(s);
    CHECK(cells[0].x == Approx(b.x).margin(0.005));
    CHECK(cells[0].y + cells[0].h == Approx(b.y + b.h).margin(0.005));
    CHECK(cells[1].x == Approx(b.x + 0.75 * b.w).margin(0.005));
    CHECK(cells[6].y == Approx(b.y).margin(0.005));  // row 2 at the top
    // each run reaches half a pixel into its right neighbour and into the row below: no gap for a
    // seam (a run before an undrawn cell or at a row's end has no neighbour to reach)
    int adjacent = 0;
    for (std::size_t k = 0; k + 1 < cells.size(); ++k) {
        const double end = cells[k].x + cells[k].w;
        const double gap = cells[k + 1].x - end;  // -0.5 where the next run adjoins
        if (cells[k + 1].y != cells[k].y || gap > 0) continue;
        CHECK(gap == Approx(-0.5).margin(0.011));
        ++adjacent;
    }
    CHECK(adjacent == 3);  // 0 | 10; air | 0; air | at rest
    const double row_h = cells[0].h;
    CHECK(cells[2].h == Approx(row_h + 0.5).margin(0.011));  // row 1 overlaps row 0
    CHECK(cells[2].y + cells[2].h > cells[0].y);
    CHECK_THAT(plot::to_svg(m), Catch::Contains("shape-rendering=\"crispEdges\""));
    const auto legend = of_class(s.root(), "cell-classes");
    REQUIRE(legend.size() == 1);
    CHECK(texts(*legend[0]) == std::vector<std::string>{"air", "at rest"});
}
