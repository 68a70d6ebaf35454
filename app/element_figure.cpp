// Fig. 3: yield surfaces in the deviatoric plane, drawn. The geometry (the plane points of the
// stresses, the sweep of D) is element/deviatoric_plane.hpp; here the colours, rings, axes and
// labels.
#include "element_figure.hpp"

#include <cmath>

#include "cli_common.hpp"
#include "granvisc/element/deviatoric_plane.hpp"
#include "granvisc/plot/svg.hpp"

namespace granvisc::app {

namespace {
namespace rh = granvisc::rheology;
namespace el = granvisc::element;
constexpr const double (&beta)[3] = el::plane_axis_angle;

struct Look {
    const char* colour;
    plot::Dash dash;
};
/// The colour and dash of a model; a surface without its own is drawn black and solid.
Look look(el::Model m) {
    if (m.is_barodesy()) return {"#CC79A7", plot::Dash::dotted};
    switch (m.surface()) {
        case rh::Surface::drucker_prager: return {"#0072B2", plot::Dash::solid};
        case rh::Surface::mohr_coulomb: return {"#D55E00", plot::Dash::dashed};
        case rh::Surface::matsuoka_nakai: return {"#009E73", plot::Dash::dash_dot};
        case rh::Surface::von_mises: return {"#555555", plot::Dash::long_dash};
        default: return {"#000000", plot::Dash::solid};
    }
}

/// The ring radii of the radial scale: a 1-2-5 step giving 3 to 6 rings up to r_max.
std::vector<double> ring_radii(double r_max) {
    double step = 0.05;
    for (double s : {0.05, 0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 5.0})
        if (r_max / s <= 6) {
            step = s;
            break;
        }
    std::vector<double> r;
    for (int k = 1; k * step <= r_max * (1 + 1e-9); ++k) r.push_back(k * step);
    return r;
}
}  // namespace

std::string deviatoric_plane_svg(const el::Setup& setup, const std::vector<el::Report>& reports) {
    plot::Figure f;
    f.title = "Yield surfaces in the deviatoric plane (paper Fig. 3), phi = " +
              fmt(setup.viscosity.friction.phi * 180 / rh::pi, 4) + " deg";
    f.notes = {"radius ||T_dev||/p with ||A|| = sqrt(tr(A^2)/2), grey rings; principal stresses compression positive",
               "TXC triaxial compression (theta = -30 deg), TXE triaxial extension (+30 deg), SHR shear (0)"};
    f.equal_aspect = true;
    f.hide_axes = true;
    f.legend_place = plot::LegendPlace::inside_top_left;
    f.width = 640;
    f.height = 670;
    const int n = 720;
    double rmax = 0;
    std::vector<plot::Series> surfaces;
    for (el::Model m : setup.models) {
        plot::Series ser;
        ser.label = el::long_name(m);
        ser.color = look(m).colour;
        ser.dash = look(m).dash;
        for (const el::PlanePoint& q : el::plane_curve(m, setup, n)) {
            ser.x.push_back(q.x);
            ser.y.push_back(q.y);
            rmax = std::fmax(rmax, std::hypot(q.x, q.y));
        }
        surfaces.push_back(std::move(ser));
    }
    for (const auto& r : reports)
        if (!r.at_rest)
            for (const auto& m : r.results) {
                const el::PlanePoint q = el::plane_point(m.t, r.p > 0 ? r.p : 1);
                rmax = std::fmax(rmax, std::hypot(q.x, q.y));
            }
    if (!(rmax > 0)) rmax = 1;
    // radial scale: rings of constant ||T_dev||/p, labelled along the ray half-way between the
    // sigma_1 axis (TXC) and the next shear direction
    const double label_angle = beta[0] - rh::pi / 12;
    for (double rr : ring_radii(rmax)) {
        plot::Series ring;
        ring.color = "#c8c8c8";
        ring.width = 0.8;
        for (int k = 0; k <= 180; ++k) {
            ring.x.push_back(rr * std::cos(2 * rh::pi * k / 180));
            ring.y.push_back(rr * std::sin(2 * rh::pi * k / 180));
        }
        f.series.push_back(ring);
        f.labels.push_back({rr * std::cos(label_angle) + 0.01 * rmax, rr * std::sin(label_angle) + 0.01 * rmax,
                            fmt(rr, 3), "start", 10, "#666666", true});
    }
    const double R = 1.12 * rmax;
    const char* axis_names[3] = {"-T1", "-T2", "-T3"};
    for (int i = 0; i < 3; ++i) {
        plot::Series ax;
        ax.color = "#999";
        ax.width = 1;
        ax.x = {0, R * std::cos(beta[i])};
        ax.y = {0, R * std::sin(beta[i])};
        f.series.push_back(ax);
        const double la = 1.19 * rmax;
        f.labels.push_back({la * std::cos(beta[i]), la * std::sin(beta[i]) - 0.03 * rmax, axis_names[i]});
    }
    // the six directions of each kind: TXC on the axes, TXE opposite them, SHR half-way between
    for (int k = 0; k < 6; ++k) {
        const double w = beta[0] + k * rh::pi / 3;
        const bool txc = k % 2 == 0;
        const double off = txc ? 0.07 : 0.0;  // TXC beside its axis line
        const double lr = 1.06 * rmax;
        f.labels.push_back({lr * std::cos(w + off), lr * std::sin(w + off) - 0.02 * rmax, txc ? "TXC" : "TXE", "middle",
                            11, "#333333"});
        const double ws = w + rh::pi / 6;
        f.labels.push_back({lr * std::cos(ws), lr * std::sin(ws) - 0.02 * rmax, "SHR", "middle", 11, "#333333"});
    }
    // Barodesy lies on Matsuoka-Nakai at the meridians and close to it between: drawn first and
    // wide, its dots show on both sides of the surface drawn over it.
    for (std::size_t k = 0; k < surfaces.size(); ++k)
        if (setup.models[k].is_barodesy()) {
            surfaces[k].width = 4.0;
            f.series.push_back(surfaces[k]);
        }
    for (std::size_t k = 0; k < surfaces.size(); ++k)
        if (!setup.models[k].is_barodesy()) f.series.push_back(std::move(surfaces[k]));
    bool first = true;
    for (const auto& r : reports) {
        if (r.at_rest) continue;
        for (const auto& m : r.results) {
            plot::Series pt;
            pt.line = false;
            pt.marker = plot::Marker::circle;
            pt.color = "#000";
            if (first) pt.label = "evaluated stress";
            first = false;
            const el::PlanePoint q = el::plane_point(m.t, r.p > 0 ? r.p : 1);
            pt.x = {q.x};
            pt.y = {q.y};
            f.series.push_back(pt);
        }
    }
    const double extent = 1.26 * rmax;
    f.x.min = -extent;
    f.x.max = extent;
    f.y.min = -extent;
    f.y.max = extent;
    return plot::to_svg(f);
}

}  // namespace granvisc::app
