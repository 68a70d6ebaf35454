// granvisc plots: small, dependency-free SVG figures a person can read.
//
// Two kinds: a Figure of x-y series (linear or logarithmic axes, optional equal aspect for
// deviatoric-plane pictures, histograms as bars) and a FieldMap of a scalar on a structured
// (x, y) grid with a colour bar and optional contour-like overlays. Both return the SVG text;
// writing it is the caller's business (granvisc::io::write_file_atomic).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace granvisc::plot {

struct Series {
    std::string label;  ///< legend text; empty: not in the legend
    std::vector<double> x, y;
    std::string color;  ///< CSS colour; empty: the palette's next colour
    bool line = true;   ///< polyline through the points
    bool dashed = false;
    bool markers = false;  ///< a circle at each point
    bool bars = false;     ///< histogram bars: x are bin centres, width from spacing
    double width = 2.0;    ///< stroke width [px]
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
};

struct Figure {
    std::string title;
    std::vector<Label> labels;
    Axis x, y;
    std::vector<Series> series;
    std::vector<std::string> notes;  ///< lines of small text under the title
    double width = 720, height = 480;
    bool equal_aspect = false;  ///< same scale on both axes (deviatoric plane)
    bool grid = true;
    bool hide_axes = false;  ///< no ticks/frame (for a polar picture with its own axes)
};

/// A scalar field on cell centres of a uniform grid, value[j * nx + i], i along x.
struct FieldMap {
    std::string title, colorbar_label;
    int nx = 0, ny = 0;
    double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  ///< extent [m]
    std::vector<double> value;              ///< NaN: not drawn (e.g. outside the material)
    double vmin = 0, vmax = 1;
    bool diverging = false;  ///< blue-white-red palette centred between vmin, vmax
    std::string x_label = "r [m]", y_label = "z [m]";
    std::vector<Series> overlays;  ///< lines drawn on top (e.g. the free surface)
    double width = 900;
};

std::string to_svg(const Figure& fig);
std::string to_svg(const FieldMap& map);

/// The palette used for series without a colour (colour-blind safe).
const std::vector<std::string>& palette();

}  // namespace granvisc::plot
