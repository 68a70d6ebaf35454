#include "granvisc/plot/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

void range(const Figure& f, bool is_x, double& lo, double& hi) {
    const Axis& ax = is_x ? f.x : f.y;
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (const auto& s : f.series)
        for (double v : is_x ? s.x : s.y)
            if (std::isfinite(v) && (!ax.log || v > 0)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
    if (!std::isfinite(lo)) {
        lo = ax.log ? 1 : 0;
        hi = ax.log ? 10 : 1;
    }
    if (ax.log) {
        lo = std::pow(10.0, std::floor(std::log10(lo)));
        hi = std::pow(10.0, std::ceil(std::log10(hi)));
        if (hi <= lo) hi = lo * 10;
    } else {
        if (hi <= lo) {
            hi = lo + 1;
            lo -= 1;
        }
        const double pad = 0.04 * (hi - lo);
        lo -= pad;
        hi += pad;
        for (const auto& s : f.series)
            if (s.bars) {
                lo = std::min(lo, 0.0);
            }
    }
    if (ax.min) lo = *ax.min;
    if (ax.max) hi = *ax.max;
}

}  // namespace

std::string to_svg(const Figure& f) {
    std::ostringstream o;
    const double W = f.width, H = f.height;
    const double top = 40 + 14.0 * static_cast<double>(f.notes.size()), left = 80, right = 170, bottom = 60;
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
    if (!f.hide_axes) {
        for (double t : ticks(x0, x1, f.x.log)) {
            const double px = sx(t);
            if (f.grid)
                o << "<line x1=\"" << num(px) << "\" y1=\"" << top << "\" x2=\"" << num(px) << "\" y2=\"" << top + ph
                  << "\" stroke=\"#e5e5e5\"/>\n";
            o << "<text x=\"" << num(px) << "\" y=\"" << top + ph + 16 << "\" text-anchor=\"middle\">" << tick_label(t)
              << "</text>\n";
        }
        for (double t : ticks(y0, y1, f.y.log)) {
            const double py = sy(t);
            if (f.grid)
                o << "<line x1=\"" << left << "\" y1=\"" << num(py) << "\" x2=\"" << left + pw << "\" y2=\"" << num(py)
                  << "\" stroke=\"#e5e5e5\"/>\n";
            o << "<text x=\"" << left - 6 << "\" y=\"" << num(py + 4) << "\" text-anchor=\"end\">" << tick_label(t)
              << "</text>\n";
        }
        o << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
          << "\" fill=\"none\" stroke=\"#333\"/>\n";
        o << "<text x=\"" << left + pw / 2 << "\" y=\"" << H - 18 << "\" text-anchor=\"middle\">" << esc(f.x.label)
          << "</text>\n";
        o << "<text transform=\"translate(20," << top + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
          << esc(f.y.label) << "</text>\n";
    }
    std::size_t next_colour = 0, legend_row = 0;
    for (const auto& s : f.series) {
        const std::string col = s.color.empty() ? palette()[next_colour++ % palette().size()] : s.color;
        const std::size_t n = std::min(s.x.size(), s.y.size());
        auto ok = [&](std::size_t i) {
            return std::isfinite(s.x[i]) && std::isfinite(s.y[i]) && (!f.x.log || s.x[i] > 0) &&
                   (!f.y.log || s.y[i] > 0);
        };
        if (s.bars) {
            for (std::size_t i = 0; i < n; ++i) {
                if (!ok(i)) continue;
                const double dx = n > 1 ? (i + 1 < n ? s.x[i + 1] - s.x[i] : s.x[i] - s.x[i - 1]) : 1.0;
                const double a = sx(s.x[i] - 0.45 * dx), b = sx(s.x[i] + 0.45 * dx);
                const double yb = sy(f.y.log ? y0 : std::max(0.0, y0)), yt = sy(s.y[i]);
                o << "<rect clip-path=\"url(#plot)\" x=\"" << num(std::min(a, b)) << "\" y=\"" << num(std::min(yt, yb))
                  << "\" width=\"" << num(std::fabs(b - a)) << "\" height=\"" << num(std::fabs(yb - yt)) << "\" fill=\""
                  << col << "\" fill-opacity=\"0.55\" stroke=\"" << col << "\"/>\n";
            }
        } else if (s.line) {
            o << "<polyline clip-path=\"url(#plot)\" fill=\"none\" stroke=\"" << col << "\" stroke-width=\"" << s.width
              << "\"" << (s.dashed ? " stroke-dasharray=\"7,4\"" : "") << " points=\"";
            for (std::size_t i = 0; i < n; ++i)
                if (ok(i)) o << num(sx(s.x[i])) << ',' << num(sy(s.y[i])) << ' ';
            o << "\"/>\n";
        }
        if (s.markers)
            for (std::size_t i = 0; i < n; ++i)
                if (ok(i))
                    o << "<circle clip-path=\"url(#plot)\" cx=\"" << num(sx(s.x[i])) << "\" cy=\"" << num(sy(s.y[i]))
                      << "\" r=\"3.5\" fill=\"" << col << "\"/>\n";
        if (!s.label.empty()) {
            const double ly = top + 10 + 18.0 * static_cast<double>(legend_row++), lx = left + pw + 14;
            o << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 24 << "\" y2=\"" << ly << "\" stroke=\""
              << col << "\" stroke-width=\"3\"" << (s.dashed ? " stroke-dasharray=\"7,4\"" : "") << "/>\n"
              << "<text x=\"" << lx + 30 << "\" y=\"" << ly + 4 << "\">" << esc(s.label) << "</text>\n";
        }
    }
    for (const auto& l : f.labels)
        if (std::isfinite(l.x) && std::isfinite(l.y))
            o << "<text x=\"" << num(sx(l.x)) << "\" y=\"" << num(sy(l.y)) << "\" text-anchor=\"" << esc(l.anchor)
              << "\" fill=\"#333\">" << esc(l.text) << "</text>\n";
    o << "</svg>\n";
    return o.str();
}

namespace {
std::string colour(double t, bool diverging) {
    t = std::clamp(t, 0.0, 1.0);
    double r, g, b;
    if (diverging) {  // blue - white - red
        if (t < 0.5) {
            const double u = t / 0.5;
            r = 0.23 + 0.77 * u;
            g = 0.30 + 0.70 * u;
            b = 0.75 + 0.25 * u;
        } else {
            const double u = (t - 0.5) / 0.5;
            r = 1.0 - 0.29 * u;
            g = 1.0 - 0.98 * u;
            b = 1.0 - 0.85 * u;
        }
    } else {  // viridis-like, 5 anchors
        static const double a[5][3] = {{0.267, 0.005, 0.329},
                                       {0.231, 0.322, 0.545},
                                       {0.129, 0.569, 0.549},
                                       {0.369, 0.788, 0.384},
                                       {0.993, 0.906, 0.144}};
        const double x = t * 4;
        const int i = std::min(3, static_cast<int>(x));
        const double u = x - i;
        r = a[i][0] + u * (a[i + 1][0] - a[i][0]);
        g = a[i][1] + u * (a[i + 1][1] - a[i][1]);
        b = a[i][2] + u * (a[i + 1][2] - a[i][2]);
    }
    char buf[16];
    std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(255 * r), static_cast<int>(255 * g),
                  static_cast<int>(255 * b));
    return buf;
}
}  // namespace

std::string to_svg(const FieldMap& m) {
    std::ostringstream o;
    const double left = 70, right = 110, top = 40, bottom = 50;
    const double pw = m.width - left - right;
    const double ph = pw * (m.y1 - m.y0) / (m.x1 - m.x0);
    const double W = m.width, H = ph + top + bottom;
    const Scale sx{m.x0, m.x1, left, left + pw, false}, sy{m.y0, m.y1, top + ph, top, false};
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << num(H) << "\" viewBox=\"0 0 "
      << W << ' ' << num(H)
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << W / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">" << esc(m.title) << "</text>\n";
    const double cw = pw / m.nx, ch = ph / m.ny;
    for (int j = 0; j < m.ny; ++j)
        for (int i = 0; i < m.nx; ++i) {
            const double v =
                m.value[static_cast<std::size_t>(j) * static_cast<std::size_t>(m.nx) + static_cast<std::size_t>(i)];
            if (!std::isfinite(v)) continue;
            o << "<rect x=\"" << num(left + i * cw) << "\" y=\"" << num(top + ph - (j + 1) * ch) << "\" width=\""
              << num(cw + 0.3) << "\" height=\"" << num(ch + 0.3) << "\" fill=\""
              << colour((v - m.vmin) / (m.vmax - m.vmin), m.diverging) << "\"/>\n";
        }
    for (std::size_t k = 0; k < m.overlays.size(); ++k) {
        const auto& s = m.overlays[k];
        const std::string col = s.color.empty() ? "#000" : s.color;
        o << "<polyline fill=\"none\" stroke=\"" << col << "\" stroke-width=\"" << s.width << "\""
          << (s.dashed ? " stroke-dasharray=\"6,3\"" : "") << " points=\"";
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
    o << "<text x=\"" << left + pw / 2 << "\" y=\"" << num(H - 12) << "\" text-anchor=\"middle\">" << esc(m.x_label)
      << "</text>\n"
      << "<text transform=\"translate(18," << num(top + ph / 2) << ") rotate(-90)\" text-anchor=\"middle\">"
      << esc(m.y_label) << "</text>\n";
    const double bx = left + pw + 20, bh = std::max(ph, 120.0);
    for (int k = 0; k < 50; ++k)
        o << "<rect x=\"" << bx << "\" y=\"" << num(top + bh * (1 - (k + 1) / 50.0)) << "\" width=\"18\" height=\""
          << num(bh / 50 + 0.5) << "\" fill=\"" << colour((k + 0.5) / 50.0, m.diverging) << "\"/>\n";
    o << "<text x=\"" << bx + 22 << "\" y=\"" << top + 10 << "\">" << tick_label(m.vmax) << "</text>\n"
      << "<text x=\"" << bx + 22 << "\" y=\"" << num(top + bh) << "\">" << tick_label(m.vmin) << "</text>\n"
      << "<text transform=\"translate(" << bx + 70 << "," << num(top + bh / 2)
      << ") rotate(-90)\" text-anchor=\"middle\">" << esc(m.colorbar_label) << "</text>\n"
      << "</svg>\n";
    return o.str();
}

}  // namespace granvisc::plot
