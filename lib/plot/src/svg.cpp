#include "granvisc/plot/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <sstream>

namespace granvisc::plot {

const std::vector<std::string>& palette() {
    static const std::vector<std::string> p = {"#0072B2", "#E69F00", "#009E73", "#CC79A7",
                                               "#D55E00", "#56B4E9", "#000000", "#F0E442"};
    return p;
}

namespace {

std::string esc(const std::string& s) {
    std::string o;
    for (char c : s) {
        if (c == '<') o += "&lt;";
        else if (c == '>') o += "&gt;";
        else if (c == '&') o += "&amp;";
        else if (c == '"') o += "&quot;";
        else o += c;
    }
    return o;
}

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.2f", v);
    return b;
}

/// v in units of `px` pixels, to the decimals that keep it within 0.005 px, without trailing
/// zeros ("3", "5.164").
std::string unit_num(double v, double px) {
    const int decimals = std::clamp(static_cast<int>(std::ceil(std::log10(std::max(px, 1e-9) / 0.005))), 0, 9);
    char b[48];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    std::string s = b;
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    return s == "-0" ? "0" : s;
}

std::string tick_label(double v) {
    char b[32];
    if (v == 0) return "0";
    const double a = std::fabs(v);
    if (a >= 1e4 || a < 1e-3) std::snprintf(b, sizeof b, "%.0e", v);
    else std::snprintf(b, sizeof b, "%.4g", v);
    return b;
}

struct Scale {
    double lo, hi, p0, p1;
    bool log;
    double operator()(double v) const {
        const double t =
            log ? (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo)) : (v - lo) / (hi - lo);
        return p0 + t * (p1 - p0);
    }
};

std::vector<double> ticks(double lo, double hi, bool log) {
    std::vector<double> t;
    if (log) {
        for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi)));
             ++e) {
            const double v = std::pow(10.0, e);
            if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) t.push_back(v);
        }
        return t;
    }
    const double span = hi - lo;
    const double raw = span / 6;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = mag;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step)
        t.push_back(std::fabs(v) < 1e-12 * span ? 0.0 : v);
    return t;
}

/// 2 ... 9 times each decade inside [lo, hi] (unlabelled minor ticks of a log axis).
std::vector<double> minor_log_ticks(double lo, double hi) {
    std::vector<double> t;
    for (int e = static_cast<int>(std::floor(std::log10(lo))); e <= static_cast<int>(std::ceil(std::log10(hi))); ++e)
        for (int m = 2; m <= 9; ++m) {
            const double v = m * std::pow(10.0, e);
            if (v > lo * (1 + 1e-9) && v < hi * (1 - 1e-9)) t.push_back(v);
        }
    return t;
}

void range(const Figure& f, bool is_x, double& lo, double& hi) {
    const Axis& ax = is_x ? f.x : f.y;
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    auto take = [&](double v) {
        if (std::isfinite(v) && (!ax.log || v > 0)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    };
    bool bars = false;
    for (const auto& s : f.series) {
        for (double v : is_x ? s.x : s.y) take(v);
        bars = bars || s.bars;
        if (s.bars && is_x && s.x.size() > 1) {  // the outer bins' full width
            take(s.x.front() - 0.5 * (s.x[1] - s.x[0]));
            take(s.x.back() + 0.5 * (s.x[s.x.size() - 1] - s.x[s.x.size() - 2]));
        }
    }
    for (const auto& r : f.rules)
        if (r.vertical == is_x) take(r.at);
    if (!std::isfinite(lo)) {
        lo = ax.log ? 1 : 0;
        hi = ax.log ? 10 : 1;
    }
    if (ax.log) {  // whole decades, and a margin of 4% of the span beyond data on a decade's edge
        const double llo = std::log10(lo), lhi = std::log10(hi), pad = 0.04 * std::max(lhi - llo, 1.0);
        lo = std::min(std::pow(10.0, std::floor(llo)), std::pow(10.0, llo - pad));
        hi = std::max(std::pow(10.0, std::ceil(lhi)), std::pow(10.0, lhi + pad));
    } else {
        if (hi <= lo) {
            hi = lo + 1;
            lo -= 1;
        }
        const double pad = 0.04 * (hi - lo);
        lo -= pad;
        hi += pad;
        if (bars && !is_x) lo = std::min(lo, 0.0);
    }
    if (ax.min) lo = *ax.min;
    if (ax.max) hi = *ax.max;
}

std::string dash_attr(Dash d) {
    const std::string a = dasharray(d);
    return a.empty() ? std::string() : " stroke-dasharray=\"" + a + "\"";
}

/// A hollow marker centred at (px, py).
void marker(std::ostream& o, Marker m, double px, double py, const std::string& col, bool clip) {
    const std::string c = clip ? " clip-path=\"url(#plot)\"" : "";
    const std::string st = " fill=\"none\" stroke=\"" + col + "\" stroke-width=\"1.6\"/>\n";
    auto pt = [&](double x, double y) { return num(px + x) + ',' + num(py + y) + ' '; };
    switch (m) {
        case Marker::none: break;
        case Marker::circle:
            o << "<circle" << c << " cx=\"" << num(px) << "\" cy=\"" << num(py) << "\" r=\"4.5\"" << st;
            break;
        case Marker::square:
            o << "<rect" << c << " x=\"" << num(px - 4) << "\" y=\"" << num(py - 4) << "\" width=\"8\" height=\"8\""
              << st;
            break;
        case Marker::triangle:
            o << "<polygon" << c << " points=\"" << pt(0, -6) << pt(-5.5, 3.5) << pt(5.5, 3.5) << "\"" << st;
            break;
        case Marker::diamond:
            o << "<polygon" << c << " points=\"" << pt(0, -6.5) << pt(5, 0) << pt(0, 6.5) << pt(-5, 0) << "\"" << st;
            break;
        case Marker::cross:
            o << "<path" << c << " d=\"M" << pt(-4.5, -4.5) << 'L' << pt(4.5, 4.5) << 'M' << pt(-4.5, 4.5) << 'L'
              << pt(4.5, -4.5) << "\"" << st;
            break;
    }
}

/// Text width estimate for sans-serif at `size` px (legend and colour-bar layout).
double text_width(const std::string& s, double size = 12) {
    double n = 0;
    for (unsigned char c : s)
        if ((c & 0xC0) != 0x80) n += 1;  // count UTF-8 code points
    return 0.6 * size * n;
}

std::vector<LegendEntry> legend_entries(const Figure& f) {
    if (!f.legend.empty()) return f.legend;
    std::vector<LegendEntry> e;
    std::size_t next_colour = 0;
    for (const auto& s : f.series) {
        const std::string col = s.color.empty() ? palette()[next_colour++ % palette().size()] : s.color;
        if (s.label.empty()) continue;
        LegendEntry l;
        l.text = s.label;
        l.color = col;
        l.line = s.line && !s.bars;
        l.dash = s.dash;
        l.marker = s.marker;
        l.patch = s.bars;
        l.width = s.width;
        e.push_back(l);
    }
    for (const auto& r : f.rules)
        if (!r.label.empty()) e.push_back({r.label, r.color, true, r.dash, Marker::none, false, r.width});
    for (const auto& s : f.spans)
        if (!s.label.empty()) e.push_back({s.label, s.color, false, Dash::solid, Marker::none, true, 1.0});
    return e;
}

constexpr double legend_row = 18;

}  // namespace

namespace {
std::string rgb(double r, double g, double b) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(255 * r), static_cast<int>(255 * g),
                  static_cast<int>(255 * b));
    return buf;
}
std::string colour(double t, bool diverging) { return diverging ? diverging_colour(t) : sequential_colour(t); }

/// The ticks of a bar: those given, else vmin and vmax as numbers.
std::vector<ColorbarTick> bar_ticks_or_ends(const std::vector<ColorbarTick>& ticks, double vmin, double vmax) {
    if (!ticks.empty()) return ticks;
    return {{vmin, tick_label(vmin)}, {vmax, tick_label(vmax)}};
}

/// The width a colour bar takes right of the plot: gap, bar, ticks, their texts, the label.
double colorbar_width(const std::vector<ColorbarTick>& ticks) {
    double tick_w = 0;
    for (const auto& t : ticks) tick_w = std::max(tick_w, text_width(t.text));
    return 20 + 18 + 8 + tick_w + 34;
}

/// A vertical colour bar at x = bx, from y = top down bh pixels: `bands` equal bands from vmin
/// (bottom) to vmax (top), each in colour_at(v) at its centre, the ticks at their values, the
/// label turned beside them.
void draw_colorbar(std::ostream& o, double bx, double top, double bh, double vmin, double vmax,
                   const std::vector<ColorbarTick>& ticks, const std::string& label,
                   const std::function<std::string(double)>& colour_at, int bands = 50) {
    double tick_w = 0;
    for (const auto& t : ticks) tick_w = std::max(tick_w, text_width(t.text));
    const double n = bands;
    for (int k = 0; k < bands; ++k)
        o << "<rect x=\"" << bx << "\" y=\"" << num(top + bh * (1 - (k + 1) / n)) << "\" width=\"18\" height=\""
          << num(bh / n + 0.5) << "\" fill=\"" << colour_at(vmin + (vmax - vmin) * (k + 0.5) / n) << "\"/>\n";
    o << "<rect x=\"" << bx << "\" y=\"" << num(top) << "\" width=\"18\" height=\"" << num(bh)
      << "\" fill=\"none\" stroke=\"#333\"/>\n";
    o << "<g class=\"colorbar-ticks\">\n";
    for (const auto& t : ticks) {
        const double y = top + bh * (1 - (t.value - vmin) / (vmax - vmin));
        o << "<line x1=\"" << bx + 18 << "\" y1=\"" << num(y) << "\" x2=\"" << bx + 23 << "\" y2=\"" << num(y)
          << "\" stroke=\"#333\"/>\n"
          << "<text x=\"" << bx + 26 << "\" y=\"" << num(y + 4) << "\">" << esc(t.text) << "</text>\n";
    }
    o << "</g>\n"
      << "<text transform=\"translate(" << num(bx + 26 + tick_w + 14) << "," << num(top + bh / 2)
      << ") rotate(-90)\" text-anchor=\"middle\">" << esc(label) << "</text>\n";
}
}  // namespace

std::string dasharray(Dash d) {
    switch (d) {
        case Dash::solid: return "";
        case Dash::dashed: return "7,4";
        case Dash::dotted: return "1.5,3";
        case Dash::dash_dot: return "8,3,1.5,3";
        case Dash::long_dash: return "14,5";
    }
    return "";
}

std::string to_svg(const Figure& f) {
    std::ostringstream o;
    const std::vector<LegendEntry> legend = legend_entries(f);
    double legend_w = 0;
    for (const auto& e : legend) legend_w = std::max(legend_w, text_width(e.text) + (e.color.empty() ? 0 : 32));
    const double W = f.width, H = f.height;
    const double top = 40 + 14.0 * static_cast<double>(f.notes.size());
    const double left = f.hide_axes ? 16 : 80, bottom = f.hide_axes ? 16 : 60;
    const double legend_right = f.legend_place == LegendPlace::right && !legend.empty() ? 14 + legend_w + 12 : 24;
    const std::vector<ColorbarTick> bar_ticks =
        f.colorbar ? bar_ticks_or_ends(f.colorbar->ticks, f.colorbar->vmin, f.colorbar->vmax)
                   : std::vector<ColorbarTick>();
    const double right = legend_right + (f.colorbar ? colorbar_width(bar_ticks) : 0.0);
    double x0, x1, y0, y1;
    range(f, true, x0, x1);
    range(f, false, y0, y1);
    double pw = W - left - right, ph = H - top - bottom;
    if (f.equal_aspect && !f.x.log && !f.y.log) {
        const double sx = pw / (x1 - x0), sy = ph / (y1 - y0), s = std::min(sx, sy);
        const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
        x0 = cx - 0.5 * pw / s;
        x1 = cx + 0.5 * pw / s;
        y0 = cy - 0.5 * ph / s;
        y1 = cy + 0.5 * ph / s;
    }
    const Scale sx{x0, x1, left, left + pw, f.x.log}, sy{y0, y1, top + ph, top, f.y.log};
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
      << ' ' << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << esc(f.title) << "</text>\n";
    for (std::size_t i = 0; i < f.notes.size(); ++i)
        o << "<text x=\"" << W / 2 << "\" y=\"" << 38 + 14.0 * static_cast<double>(i)
          << "\" text-anchor=\"middle\" font-size=\"11\" fill=\"#444\">" << esc(f.notes[i]) << "</text>\n";
    o << "<defs><clipPath id=\"plot\"><rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\""
      << ph << "\"/></clipPath></defs>\n";
    for (const auto& s : f.spans) {
        double a = std::max(s.x0, x0), b = std::min(s.x1, x1);
        if (f.x.log) a = std::max(a, x0);
        if (!(b > a)) continue;
        o << "<rect class=\"span\" x=\"" << num(sx(a)) << "\" y=\"" << top << "\" width=\"" << num(sx(b) - sx(a))
          << "\" height=\"" << ph << "\" fill=\"" << s.color << "\" fill-opacity=\"0.6\"/>\n";
    }
    if (!f.hide_axes) {
        const double tick = 5;
        for (double t : ticks(x0, x1, f.x.log)) {
            const double px = sx(t);
            if (f.grid)
                o << "<line x1=\"" << num(px) << "\" y1=\"" << top << "\" x2=\"" << num(px) << "\" y2=\"" << top + ph
                  << "\" stroke=\"#e5e5e5\"/>\n";
            o << "<line x1=\"" << num(px) << "\" y1=\"" << top + ph << "\" x2=\"" << num(px) << "\" y2=\""
              << top + ph - tick << "\" stroke=\"#333\"/>\n"
              << "<text x=\"" << num(px) << "\" y=\"" << top + ph + 16 << "\" text-anchor=\"middle\">" << tick_label(t)
              << "</text>\n";
        }
        for (double t : ticks(y0, y1, f.y.log)) {
            const double py = sy(t);
            if (f.grid)
                o << "<line x1=\"" << left << "\" y1=\"" << num(py) << "\" x2=\"" << left + pw << "\" y2=\"" << num(py)
                  << "\" stroke=\"#e5e5e5\"/>\n";
            o << "<line x1=\"" << left << "\" y1=\"" << num(py) << "\" x2=\"" << left + tick << "\" y2=\"" << num(py)
              << "\" stroke=\"#333\"/>\n"
              << "<text x=\"" << left - 6 << "\" y=\"" << num(py + 4) << "\" text-anchor=\"end\">" << tick_label(t)
              << "</text>\n";
        }
        if (f.x.log)
            for (double t : minor_log_ticks(x0, x1))
                o << "<line x1=\"" << num(sx(t)) << "\" y1=\"" << top + ph << "\" x2=\"" << num(sx(t)) << "\" y2=\""
                  << top + ph - 3 << "\" stroke=\"#333\"/>\n";
        if (f.y.log)
            for (double t : minor_log_ticks(y0, y1))
                o << "<line x1=\"" << left << "\" y1=\"" << num(sy(t)) << "\" x2=\"" << left + 3 << "\" y2=\""
                  << num(sy(t)) << "\" stroke=\"#333\"/>\n";
        o << "<text x=\"" << left + pw / 2 << "\" y=\"" << H - 18 << "\" text-anchor=\"middle\">" << esc(f.x.label)
          << "</text>\n";
        o << "<text transform=\"translate(20," << top + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
          << esc(f.y.label) << "</text>\n";
    }
    std::size_t next_colour = 0, n_bars = 0, bar_index = 0;
    for (const auto& s : f.series) n_bars += s.bars ? 1 : 0;
    for (const auto& s : f.series) {
        const std::string col = s.color.empty() ? palette()[next_colour++ % palette().size()] : s.color;
        const std::size_t n = std::min(s.x.size(), s.y.size());
        auto ok = [&](std::size_t i) {
            return std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!f.x.log || s.x[i] > 0) &&
                   (!f.y.log || s.y[i] > 0);
        };
        if (s.bars) {
            const double slot = 0.84 / static_cast<double>(n_bars);
            for (std::size_t i = 0; i < n; ++i) {
                if (!ok(i)) continue;
                const double dx = n > 1 ? (i + 1 < n ? s.x[i + 1] - s.x[i] : s.x[i] - s.x[i - 1]) : 1.0;
                const double xa = s.x[i] + dx * (-0.42 + slot * static_cast<double>(bar_index));
                const double a = sx(xa), b = sx(xa + slot * dx);
                const double yb = sy(f.y.log ? y0 : std::max(0.0, y0)), yt = sy(s.y[i]);
                o << "<rect class=\"bar\" clip-path=\"url(#plot)\" x=\"" << num(std::min(a, b)) << "\" y=\""
                  << num(std::min(yt, yb)) << "\" width=\"" << num(std::fabs(b - a)) << "\" height=\""
                  << num(std::fabs(yb - yt)) << "\" fill=\"" << col << "\" fill-opacity=\"0.75\" stroke=\"" << col
                  << "\"/>\n";
            }
            ++bar_index;
        } else if (s.line) {
            o << "<polyline clip-path=\"url(#plot)\" fill=\"none\" stroke=\"" << col << "\" stroke-width=\"" << s.width
              << "\"" << dash_attr(s.dash) << " points=\"";
            for (std::size_t i = 0; i < n; ++i)
                if (ok(i)) o << num(sx(s.x[i])) << ',' << num(sy(s.y[i])) << ' ';
            o << "\"/>\n";
        }
        if (s.marker != Marker::none)
            for (std::size_t i = 0; i < n; ++i)
                if (ok(i)) marker(o, s.marker, sx(s.x[i]), sy(s.y[i]), col, true);
    }
    for (const auto& r : f.rules) {
        if (!std::isfinite(r.at)) continue;
        const double a = r.vertical ? sx(r.at) : sy(r.at);
        o << "<line class=\"rule\" clip-path=\"url(#plot)\" x1=\"" << num(r.vertical ? a : left) << "\" y1=\""
          << num(r.vertical ? top : a) << "\" x2=\"" << num(r.vertical ? a : left + pw) << "\" y2=\""
          << num(r.vertical ? top + ph : a) << "\" stroke=\"" << r.color << "\" stroke-width=\"" << r.width << "\""
          << dash_attr(r.dash) << "/>\n";
    }
    if (!f.hide_axes)
        o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
          << "\" fill=\"none\" stroke=\"#333\"/>\n";
    for (const auto& l : f.labels)
        if (std::isfinite(l.x) && std::isfinite(l.y))
            o << "<text x=\"" << num(sx(l.x)) << "\" y=\"" << num(sy(l.y)) << "\" text-anchor=\"" << esc(l.anchor)
              << "\" font-size=\"" << l.size << "\" fill=\"" << esc(l.color) << "\""
              << (l.halo ? " stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\"" : "") << ">" << esc(l.text)
              << "</text>\n";
    if (!legend.empty()) {
        double lx = left + pw + 14, ly0 = top + 10;
        if (f.legend_place != LegendPlace::right) {
            const bool at_left =
                f.legend_place == LegendPlace::inside_top_left || f.legend_place == LegendPlace::inside_bottom_left;
            const bool at_top =
                f.legend_place == LegendPlace::inside_top_left || f.legend_place == LegendPlace::inside_top_right;
            lx = at_left ? left + 12 : left + pw - legend_w - 12;
            ly0 = at_top ? top + 16 : top + ph - 8 - legend_row * static_cast<double>(legend.size());
            o << "<rect x=\"" << num(lx - 6) << "\" y=\"" << num(ly0 - 12) << "\" width=\"" << num(legend_w + 12)
              << "\" height=\"" << num(legend_row * static_cast<double>(legend.size()) + 4)
              << "\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#bbb\"/>\n";
        }
        o << "<g class=\"legend\">\n";
        for (std::size_t k = 0; k < legend.size(); ++k) {
            const auto& e = legend[k];
            const double ly = ly0 + legend_row * static_cast<double>(k);
            if (e.color.empty()) {
                o << "<text x=\"" << num(lx) << "\" y=\"" << num(ly + 4) << "\" font-weight=\"bold\">" << esc(e.text)
                  << "</text>\n";
                continue;
            }
            if (e.patch)
                o << "<rect x=\"" << num(lx + 4) << "\" y=\"" << num(ly - 6) << "\" width=\"16\" height=\"12\" fill=\""
                  << e.color << "\" fill-opacity=\"0.75\" stroke=\"" << e.color << "\"/>\n";
            else if (e.line)
                o << "<line x1=\"" << num(lx) << "\" y1=\"" << num(ly) << "\" x2=\"" << num(lx + 24) << "\" y2=\""
                  << num(ly) << "\" stroke=\"" << e.color << "\" stroke-width=\"" << std::max(1.5, e.width) << "\""
                  << dash_attr(e.dash) << "/>\n";
            marker(o, e.marker, lx + 12, ly, e.color, false);
            o << "<text x=\"" << num(lx + 32) << "\" y=\"" << num(ly + 4) << "\">" << esc(e.text) << "</text>\n";
        }
        o << "</g>\n";
    }
    if (f.colorbar) {
        const Colorbar& bar = *f.colorbar;
        draw_colorbar(o, left + pw + legend_right - 4, top, ph, bar.vmin, bar.vmax, bar_ticks, bar.label,
                      [&](double v) { return bar.colour(v); });
    }
    o << "</svg>\n";
    return o.str();
}

std::string diverging_colour(double t) {  // blue - white - red
    t = std::clamp(t, 0.0, 1.0);
    if (t < 0.5) {
        const double u = t / 0.5;
        return rgb(0.23 + 0.77 * u, 0.30 + 0.70 * u, 0.75 + 0.25 * u);
    }
    const double u = (t - 0.5) / 0.5;
    return rgb(1.0 - 0.29 * u, 1.0 - 0.98 * u, 1.0 - 0.85 * u);
}

std::string sequential_colour(double t) {  // viridis-like, 5 anchors
    t = std::clamp(t, 0.0, 1.0);
    static const double a[5][3] = {{0.267, 0.005, 0.329},
                                   {0.231, 0.322, 0.545},
                                   {0.129, 0.569, 0.549},
                                   {0.369, 0.788, 0.384},
                                   {0.993, 0.906, 0.144}};
    const double x = t * 4;
    const int i = std::min(3, static_cast<int>(x));
    const double u = x - i;
    return rgb(a[i][0] + u * (a[i + 1][0] - a[i][0]), a[i][1] + u * (a[i + 1][1] - a[i][1]),
               a[i][2] + u * (a[i + 1][2] - a[i][2]));
}

std::string Colorbar::colour(double v) const {
    const double t = vmax > vmin ? (v - vmin) / (vmax - vmin) : 1.0;
    return sequential_colour(span * std::clamp(t, 0.0, 1.0));
}

std::string to_svg(const FieldMap& m) {
    std::ostringstream o;
    const std::vector<ColorbarTick> bar_ticks = bar_ticks_or_ends(m.colorbar_ticks, m.vmin, m.vmax);
    const double left = 70, right = colorbar_width(bar_ticks), top = 40;
    const double bottom = 50 + (m.classes.empty() ? 0.0 : 24.0);  // the classes' legend row under the x label
    const double pw = m.width - left - right;
    const double ph = pw * (m.y1 - m.y0) / (m.x1 - m.x0);
    const double W = m.width, H = ph + top + bottom;
    const Scale sx{m.x0, m.x1, left, left + pw, false}, sy{m.y0, m.y1, top + ph, top, false};
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << num(H) << "\" viewBox=\"0 0 "
      << W << ' ' << num(H)
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << esc(m.title) << "</text>\n";
    // each cell's colour ("" : not drawn), each row as runs of one colour
    auto cell_colour = [&](int i, int j) -> std::string {
        const std::size_t k =
            static_cast<std::size_t>(j) * static_cast<std::size_t>(m.nx) + static_cast<std::size_t>(i);
        const int c = k < m.cell_class.size() ? m.cell_class[k] : 0;
        if (c > 0 && static_cast<std::size_t>(c) <= m.classes.size()) return m.classes[c - 1].color;
        const double v = m.value[k];
        if (!std::isfinite(v)) return std::string();
        const double t = std::clamp((v - m.vmin) / (m.vmax - m.vmin), 0.0, 1.0);
        if (m.bands <= 0) return colour(t, m.diverging);
        const int band = std::min(m.bands - 1, static_cast<int>(t * m.bands));  // the bar's band of v
        return colour((band + 0.5) / m.bands, m.diverging);
    };
    // the cells in cell units (x = i, y = rows from the top), scaled onto the plot: short numbers
    const double cw = pw / m.nx, ch = ph / m.ny, overlap = 0.5;  // [px]
    o << "<g class=\"cells\" shape-rendering=\"crispEdges\" transform=\"translate(" << left << ' ' << top << ") scale("
      << cw << ' ' << ch << ")\">\n";
    for (int j = 0; j < m.ny; ++j)
        for (int i = 0; i < m.nx;) {
            const std::string col = cell_colour(i, j);
            int end = i + 1;
            while (end < m.nx && cell_colour(end, j) == col) ++end;
            if (!col.empty())
                o << "<rect x=\"" << i << "\" y=\"" << m.ny - 1 - j << "\" width=\""
                  << unit_num((end - i) + (end < m.nx ? overlap / cw : 0.0), cw) << "\" height=\""
                  << unit_num(1 + (j > 0 ? overlap / ch : 0.0), ch) << "\" fill=\"" << col << "\"/>\n";
            i = end;
        }
    o << "</g>\n";
    for (std::size_t k = 0; k < m.overlays.size(); ++k) {
        const auto& s = m.overlays[k];
        const std::string col = s.color.empty() ? "#000" : s.color;
        o << "<polyline fill=\"none\" stroke=\"" << col << "\" stroke-width=\"" << s.width << "\"" << dash_attr(s.dash)
          << " points=\"";
        for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i)
            if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) o << num(sx(s.x[i])) << ',' << num(sy(s.y[i])) << ' ';
        o << "\"/>\n";
    }
    o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << num(ph)
      << "\" fill=\"none\" stroke=\"#333\"/>\n";
    for (double t : ticks(m.x0, m.x1, false))
        o << "<text x=\"" << num(sx(t)) << "\" y=\"" << num(top + ph + 16) << "\" text-anchor=\"middle\">"
          << tick_label(t) << "</text>\n";
    for (double t : ticks(m.y0, m.y1, false))
        o << "<text x=\"" << left - 6 << "\" y=\"" << num(sy(t) + 4) << "\" text-anchor=\"end\">" << tick_label(t)
          << "</text>\n";
    o << "<text x=\"" << left + pw / 2 << "\" y=\"" << num(top + ph + 38) << "\" text-anchor=\"middle\">"
      << esc(m.x_label) << "</text>\n"
      << "<text transform=\"translate(18," << num(top + ph / 2) << ") rotate(-90)\" text-anchor=\"middle\">"
      << esc(m.y_label) << "</text>\n";
    if (!m.classes.empty()) {  // one row under the x label: a patch and the name of each class
        o << "<g class=\"cell-classes\">\n";
        double x = left;
        const double y = top + ph + 62;
        for (const CellClass& c : m.classes) {
            o << "<rect x=\"" << num(x) << "\" y=\"" << num(y - 10) << "\" width=\"16\" height=\"12\" fill=\""
              << c.color << "\" stroke=\"#777\"/>\n"
              << "<text x=\"" << num(x + 22) << "\" y=\"" << num(y) << "\">" << esc(c.label) << "</text>\n";
            x += 22 + text_width(c.label) + 24;
        }
        o << "</g>\n";
    }
    auto bar_colour = [&](double v) { return colour((v - m.vmin) / (m.vmax - m.vmin), m.diverging); };
    draw_colorbar(o, left + pw + 20, top, ph, m.vmin, m.vmax, bar_ticks, m.colorbar_label, bar_colour,
                  m.bands > 0 ? m.bands : 50);
    o << "</svg>\n";
    return o.str();
}

}  // namespace granvisc::plot
