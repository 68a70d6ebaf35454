// Fig. 3: yield surfaces in the deviatoric (pi) plane. Principal stresses are drawn compression
// positive, sigma_i = -T_i, with the sigma_1 axis up and sigma_2, sigma_3 at 210 and 330 deg.
// A deviatoric direction at polar angle w has sigma_i = (2/sqrt3) cos(w - beta_i), of unit norm
// (eq. 8); the aligned strain rate is D = -sigma (D parallel to T_dev), so the radius drawn at w
// is the model's ||T_dev||/p for that D. Barodesy is not aligned: its stress is drawn where it
// falls, for strain rates sweeping all directions.
#include "element_figure.hpp"

#include <cmath>

#include "cli_common.hpp"
#include "granvisc/plot/svg.hpp"

namespace granvisc::app {

namespace {
namespace rh = granvisc::rheology;
namespace el = granvisc::element;
constexpr double beta[3] = {rh::pi / 2, rh::pi / 2 + 2 * rh::pi / 3, rh::pi / 2 + 4 * rh::pi / 3};

/// Plane coordinates of a tensor's principal deviatoric stress (compression positive), scaled
/// so that the distance from the origin is ||dev T|| / p.
void project(const rh::Sym3& t, double p, double& x, double& y) {
    const rh::Principal pr = rh::principal(rh::deviator(t));
    // Compression-positive principal stresses, sorted: sigma_1 >= sigma_2 >= sigma_3 along the
    // axes x, y, z would need the directions; an isotropic picture only needs the values, each
    // placed on the axis of its own direction. Use the tensor's diagonal when it is diagonal.
    const bool diagonal = t.xy == 0 && t.xz == 0 && t.yz == 0;
    double s[3];
    if (diagonal) {
        const rh::Sym3 d = rh::deviator(t);
        s[0] = -d.xx;
        s[1] = -d.yy;
        s[2] = -d.zz;
    } else {
        s[0] = -pr.value[2];
        s[1] = -pr.value[1];
        s[2] = -pr.value[0];
    }
    x = y = 0;
    for (int i = 0; i < 3; ++i) {
        x += s[i] * std::cos(beta[i]);
        y += s[i] * std::sin(beta[i]);
    }
    x /= (rh::sqrt3 * p);
    y /= (rh::sqrt3 * p);
}
}  // namespace

std::string deviatoric_plane_svg(const el::Setup& setup, const std::vector<el::Report>& reports) {
    plot::Figure f;
    f.title = "Yield surfaces in the deviatoric plane (paper Fig. 3), phi = " +
              fmt(setup.viscosity.friction.phi * 180 / rh::pi, 4) + " deg";
    f.notes = {"radius ||T_dev||/p, ||A|| = sqrt(tr(A^2)/2); principal stresses compression positive",
               "TXC triaxial compression (theta = -30 deg), TXE extension (+30 deg), SHR isochoric shear (0)"};
    f.equal_aspect = true;
    f.hide_axes = true;
    f.width = 760;
    f.height = 720;
    el::Setup s = setup;
    if (!(s.p > 0)) s.p = 1;
    const int n = 720;
    double rmax = 0;
    for (el::Model m : setup.models) {
        plot::Series ser;
        ser.label = el::long_name(m);
        s.models = {m};
        for (int k = 0; k <= n; ++k) {
            const double w = 2 * rh::pi * k / n;
            rh::Sym3 d;  // D = -sigma_dev, unit norm
            d.xx = -2 / rh::sqrt3 * std::cos(w - beta[0]);
            d.yy = -2 / rh::sqrt3 * std::cos(w - beta[1]);
            d.zz = -2 / rh::sqrt3 * std::cos(w - beta[2]);
            const el::Report r = el::evaluate(d, s);
            double x, y;
            project(r.results[0].t, s.p, x, y);
            ser.x.push_back(x);
            ser.y.push_back(y);
            rmax = std::fmax(rmax, std::hypot(x, y));
        }
        if (m == el::Model::barodesy) ser.dashed = true;
        f.series.push_back(ser);
    }
    const double R = 1.2 * rmax;
    const char* axis_names[3] = {"-T1", "-T2", "-T3"};
    for (int i = 0; i < 3; ++i) {
        plot::Series ax;
        ax.color = "#999";
        ax.width = 1;
        ax.x = {0, R * std::cos(beta[i])};
        ax.y = {0, R * std::sin(beta[i])};
        f.series.push_back(ax);
        f.labels.push_back({1.08 * R * std::cos(beta[i]), 1.08 * R * std::sin(beta[i]), axis_names[i]});
        f.labels.push_back({0.95 * R * std::cos(beta[i] + 0.12), 0.95 * R * std::sin(beta[i] + 0.12), "TXC"});
        const double e = beta[i] + rh::pi / 3;
        f.labels.push_back({0.95 * R * std::cos(e), 0.95 * R * std::sin(e), "TXE"});
        const double sh = beta[i] + rh::pi / 6;
        f.labels.push_back({0.80 * R * std::cos(sh), 0.80 * R * std::sin(sh), "SHR"});
    }
    for (const auto& r : reports) {
        if (r.at_rest) continue;
        for (const auto& m : r.results) {
            plot::Series pt;
            pt.line = false;
            pt.markers = true;
            pt.color = "#000";
            double x, y;
            project(m.t, r.p > 0 ? r.p : 1, x, y);
            pt.x = {x};
            pt.y = {y};
            f.series.push_back(pt);
        }
    }
    f.x.min = -R * 1.15;
    f.x.max = R * 1.15;
    f.y.min = -R * 1.15;
    f.y.max = R * 1.15;
    return plot::to_svg(f);
}

}  // namespace granvisc::app
