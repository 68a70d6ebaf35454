// granvisc shallow: the figures of the depth profiles (see profile_figures.hpp).
#include "granvisc/shallow/profile_figures.hpp"

#include <algorithm>
#include <cmath>

#include "granvisc/io/number.hpp"
#include "granvisc/plot/svg.hpp"
#include "granvisc/rheology/registry.hpp"

namespace granvisc::shallow {

namespace rh = granvisc::rheology;
namespace s1 = granvisc::solver1d;

namespace {

constexpr double deg = rh::pi / 180.0;

std::string fmt(double x, int digits = 3) { return io::significant(x, digits); }

struct Look {
    const char* colour;
    plot::Marker marker;
};
Look look(rh::Surface m) {
    switch (m) {
        case rh::Surface::drucker_prager: return {"#0072B2", plot::Marker::circle};
        case rh::Surface::mohr_coulomb: return {"#D55E00", plot::Marker::square};
        case rh::Surface::matsuoka_nakai: return {"#009E73", plot::Marker::triangle};
        default: return {"#555555", plot::Marker::diamond};
    }
}

/// A value between the faces of stations k and k+1 at weight t in x and at sigma (linear in both).
double at(const std::vector<s1::Station>& st, std::vector<double> s1::Station::*field, std::size_t k, double t,
          double sigma) {
    auto column = [&](const s1::Station& s) {
        const std::vector<double>& v = s.*field;
        const double pos = sigma * static_cast<double>(v.size() - 1);
        const std::size_t f = std::min(static_cast<std::size_t>(pos), v.size() - 2);
        const double w = pos - static_cast<double>(f);
        return v[f] + w * (v[f + 1] - v[f]);
    };
    const double a = column(st[k]);
    return k + 1 < st.size() ? a + t * (column(st[k + 1]) - a) : a;
}

}  // namespace

std::string velocity_svg(const std::vector<ProfileRun>& runs, const std::vector<double>& error_max,
                         const s1::LayerParams& layer) {
    plot::Figure fig;
    fig.title = "1D layer: u(z) against Bagnold's exact profile";
    fig.x = plot::Axis{"downslope velocity u [m/s]", false, {}, {}};
    fig.y = plot::Axis{"height above the bed z [m]", false, {}, {}};
    fig.legend_place = plot::LegendPlace::inside_top_left;
    const double h = layer.depth;
    fig.notes.push_back("slope " + fmt(layer.slope / deg, 4) + " deg, depth " + fmt(h) + " m, mu(I); markers: the " +
                        "solver's u at a subset of the faces");
    plot::Series exact;
    exact.label = "Bagnold (exact)";
    exact.color = "#999999";
    exact.width = 5;
    for (int k = 0; k <= 200; ++k) {
        const double z = h * k / 200.0;
        const double u = s1::bagnold_velocity(layer, h, z);
        if (!std::isfinite(u)) break;
        exact.x.push_back(u);
        exact.y.push_back(z);
    }
    if (!exact.x.empty()) fig.series.push_back(exact);
    else fig.notes.push_back("no Bagnold solution: tan(slope) outside (mu_s, mu_2)");
    std::string errors;
    for (std::size_t r = 0; r < runs.size(); ++r) {
        const s1::Station& st = runs[r].stations.front();
        const std::size_t nf = st.u.size();
        const std::size_t step = std::max<std::size_t>(1, (nf - 1) / 16);
        plot::Series s;
        s.label = rh::long_name(runs[r].model);
        if (r < error_max.size() && std::isfinite(error_max[r]))
            errors +=
                std::string(errors.empty() ? "" : ", ") + rh::short_name(runs[r].model) + " " + fmt(error_max[r], 2);
        s.color = look(runs[r].model).colour;
        s.marker = look(runs[r].model).marker;
        s.line = false;
        const std::size_t offset = (r * step) / std::max<std::size_t>(runs.size(), 1);
        for (std::size_t f = offset; f < nf; f += step) {
            s.x.push_back(st.u[f]);
            s.y.push_back(h * static_cast<double>(f) / static_cast<double>(nf - 1));
        }
        fig.series.push_back(s);
    }
    if (!errors.empty()) fig.notes.push_back("max |u - u_exact| / u_s at the cell centres: " + errors);
    return plot::to_svg(fig);
}

std::string lode_map_name(const ProfileRun& run) {
    return std::string("theta_") + rh::short_name(run.model) + "_eps" + io::shortest(run.eps) + ".svg";
}

std::string lode_map_svg(const ProfileRun& run, const s1::LayerParams& layer, double flow_floor) {
    const std::vector<s1::Station>& st = run.stations;
    const double H = layer.depth, L = H / run.eps;
    double h_max = 0;
    for (const auto& s : st) h_max = std::max(h_max, s.depth);
    plot::FieldMap m;
    m.title = "Lode angle theta(x, z), " + std::string(rh::long_name(run.model)) + ", eps = " + io::shortest(run.eps);
    m.colorbar_label = "theta [deg] (Lode angle of D)";
    m.nx = 240;
    m.ny = 200;
    m.x0 = 0;
    m.x1 = st.back().x / L;
    m.y0 = 0;
    m.y1 = h_max / H;
    m.width = 900;
    m.x_label = "x / L [1] (down the slope; L = H / eps = " + fmt(L) + " m)";
    m.y_label = "z / H [1] (H = " + fmt(H) + " m)";
    m.classes.push_back({"not flowing: ||D|| < " + fmt(flow_floor) + " max ||D|| at the station", "#bdbdbd"});
    m.value.assign(static_cast<std::size_t>(m.nx * m.ny), std::nan(""));
    m.cell_class.assign(m.value.size(), 0);
    std::vector<double> dmax(st.size(), 0.0);
    for (std::size_t k = 0; k < st.size(); ++k)
        for (double d : st[k].norm_d) dmax[k] = std::max(dmax[k], d);
    double vmax = 0;
    for (int i = 0; i < m.nx; ++i) {
        const double x = (m.x1 * (i + 0.5) / m.nx) * L;
        std::size_t k = 0;
        while (k + 2 < st.size() && st[k + 1].x < x) ++k;
        const double t = std::clamp((x - st[k].x) / (st[k + 1].x - st[k].x), 0.0, 1.0);
        const double h = st[k].depth + t * (st[k + 1].depth - st[k].depth);
        const double floor = flow_floor * (dmax[k] + t * (dmax[k + 1] - dmax[k]));
        for (int j = 0; j < m.ny; ++j) {
            const double z = (m.y1 * (j + 0.5) / m.ny) * H;
            if (z > h) continue;  // above the free surface: not drawn
            const double sigma = z / h;
            const std::size_t c = static_cast<std::size_t>(j) * m.nx + i;
            m.value[c] = at(st, &s1::Station::theta, k, t, sigma) / deg;
            if (at(st, &s1::Station::norm_d, k, t, sigma) < floor) m.cell_class[c] = 1;
            else vmax = std::max(vmax, std::fabs(m.value[c]));
        }
    }
    // the colour bar: symmetric, to the flowing region's largest |theta|, rounded up
    const double mag = vmax > 0 ? std::pow(10.0, std::floor(std::log10(vmax))) : 1.0;
    double top = std::min(30.0, std::ceil(vmax / mag * 2.0) / 2.0 * mag);
    if (!(top > 0)) top = 1;
    m.vmin = -top;
    m.vmax = top;
    m.diverging = true;
    m.bands = 100;  // steps of top / 50 on map and bar: smooth to the eye, long runs (a small file)
    for (int q = -2; q <= 2; ++q) m.colorbar_ticks.push_back({q * top / 2, io::significant(q * top / 2, 3)});
    plot::Series surface;
    surface.color = "#000000";
    surface.width = 1.5;
    for (const auto& s : st) {
        surface.x.push_back(s.x / L);
        surface.y.push_back(s.depth / H);
    }
    m.overlays.push_back(surface);
    return plot::to_svg(m);
}

}  // namespace granvisc::shallow
