// granvisc plots: small, dependency-free SVG figures a person can read.
//
// Two kinds: a Figure of x-y series (linear or logarithmic axes, optional equal aspect for
// deviatoric-plane pictures, histograms as grouped bars) and a FieldMap of a scalar on a
// structured (x, y) grid with a colour bar, flat-coloured classes of cells (the air) and
// optional overlays. Series are told apart by colour, line style (Dash) and marker shape
// (Marker), so that series which coincide stay distinguishable in print and in grey scale; a
// Figure may colour its series by a value instead, read off its colour bar. Axes from the data
// leave a margin, so that every point and its marker lie inside the plot. Both return the SVG text; writing it is the
// caller's business (granvisc::io::write_file_atomic).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace granvisc::plot {

/// Line style of a series, a rule or a legend entry.
enum class Dash { solid, dashed, dotted, dash_dot, long_dash };
/// Marker shape; markers are drawn hollow (white inside) so that coinciding ones stay visible.
enum class Marker { none, circle, square, triangle, diamond, cross };

struct Series {
    std::string label;  ///< legend text; empty: not in the legend
    std::vector<double> x, y;
    std::string color;  ///< CSS colour; empty: the palette's next colour
    bool line = true;   ///< polyline through the points
    Dash dash = Dash::solid;
    Marker marker = Marker::none;  ///< drawn at each point
    /// histogram bars: x are bin centres of equal width (from their spacing); the bar series of
    /// a figure are drawn side by side within each bin, so overlapping histograms stay apart
    bool bars = false;
    double width = 2.0;  ///< stroke width [px]
};

/// A horizontal or vertical line across the whole plot (a bound, a reference value).
struct Rule {
    bool vertical = true;  ///< true: x = at; false: y = at
    double at = 0;
    std::string label;  ///< legend text; empty: not in the legend
    std::string color = "#777777";
    Dash dash = Dash::solid;
    double width = 1.5;
};

/// A shaded band x0 <= x <= x1 over the plot's height (a region where something holds).
struct Span {
    double x0 = 0, x1 = 0;
    std::string label;  ///< legend text; empty: not in the legend
    std::string color = "#d9d9d9";
};

struct Axis {
    std::string label;
    bool log = false;
    std::optional<double> min, max;  ///< default: from the data
};

/// A text placed at data coordinates.
struct Label {
    double x = 0, y = 0;
    std::string text;
    std::string anchor = "middle";  ///< SVG text-anchor: start, middle, end
    double size = 12;               ///< font size [px]
    std::string color = "#333333";
    bool halo = false;  ///< a white outline, readable over lines
};

/// One legend row. With an empty colour it is a heading (text only, bold).
struct LegendEntry {
    std::string text;
    std::string color;
    bool line = true;  ///< a line sample in `dash`
    Dash dash = Dash::solid;
    Marker marker = Marker::none;
    bool patch = false;  ///< a filled square (bars, spans) instead of a line
    double width = 2.0;
};

/// A labelled value on a colour bar.
struct ColorbarTick {
    double value = 0;
    std::string text;
};

/// A colour bar right of a Figure's plot, for series coloured by a value (an output time, say):
/// the sequential palette's part [0, span] over [vmin, vmax] (span < 1 leaves out its lightest
/// yellow, faint as a line on white). A series drawn in colour(v) is read off the bar at v.
struct Colorbar {
    std::string label;
    double vmin = 0, vmax = 1;
    double span = 1.0;
    std::vector<ColorbarTick> ticks;  ///< empty: vmin and vmax, as numbers
    /// The colour of the value v on this bar (clamped to [vmin, vmax]).
    std::string colour(double v) const;
};

/// Where the legend goes: right of the plot (the plot narrows to make room), or in a corner of
/// the plot on a white box (for a corner the data leave empty).
enum class LegendPlace { right, inside_top_left, inside_top_right, inside_bottom_left, inside_bottom_right };

struct Figure {
    std::string title;
    std::vector<Label> labels;
    Axis x, y;
    std::vector<Series> series;
    std::vector<Rule> rules;
    std::vector<Span> spans;
    std::vector<std::string> notes;  ///< lines of small text under the title
    /// Explicit legend rows; empty: one row per labelled series, rule and span, in that order.
    std::vector<LegendEntry> legend;
    LegendPlace legend_place = LegendPlace::right;
    double width = 720, height = 480;
    bool equal_aspect = false;  ///< same scale on both axes (deviatoric plane)
    bool grid = true;
    bool hide_axes = false;            ///< no ticks/frame (for a polar picture with its own axes)
    std::optional<Colorbar> colorbar;  ///< drawn right of the plot (and of a legend placed there)
};

/// Cells of a FieldMap drawn in one flat colour instead of their value's (the air, sand at
/// rest), each named in a legend row under the map.
struct CellClass {
    std::string label, color;
};

/// A scalar field on cell centres of a uniform grid, value[j * nx + i], i along x.
struct FieldMap {
    std::string title, colorbar_label;
    int nx = 0, ny = 0;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  ///< extent [m]
    std::vector<double> value;              ///< NaN: not drawn (e.g. outside the material), unless classed
    std::vector<CellClass> classes;         ///< flat-coloured kinds of cells, named under the map
    std::vector<int> cell_class;            ///< per cell: 0 its value's colour, k >= 1 classes[k - 1]; empty: all 0
    double vmin = 0, vmax = 1;
    bool diverging = false;                    ///< blue-white-red palette centred between vmin, vmax
    std::vector<ColorbarTick> colorbar_ticks;  ///< empty: vmin and vmax, as numbers
    /// > 0: [vmin, vmax] cut into this many equal bands, each cell drawn in its value's band's
    /// colour (the palette at the band's centre) and the colour bar drawn in the same bands, so
    /// that a colour on the map is one on the bar and runs of one colour are long (a small file);
    /// 0: each cell in its value's own colour, the bar in 50 bands
    int bands = 0;
    std::string x_label = "r [m]", y_label = "z [m]";
    std::vector<Series> overlays;  ///< lines drawn on top (e.g. the free surface)
    double width = 900;
};

std::string to_svg(const Figure& fig);
/// A map's rows are drawn as runs of cells of one colour (a rect per run, in a group of class
/// "cells" whose transform scales cell units - x the column, y the row from the top - onto the
/// plot), each run reaching half a pixel into the next, edges crisp: no seam shows between cells.
std::string to_svg(const FieldMap& map);

/// The sequential palette (viridis-like, dark purple to yellow) at t in [0, 1] (clamped).
std::string sequential_colour(double t);
/// The diverging palette (blue, white at 0.5, red) at t in [0, 1] (clamped).
std::string diverging_colour(double t);

/// The palette used for series without a colour (colour-blind safe, Okabe-Ito).
const std::vector<std::string>& palette();
/// The SVG stroke-dasharray of a dash style ("" for solid).
std::string dasharray(Dash d);

}  // namespace granvisc::plot
