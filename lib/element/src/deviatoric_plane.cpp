#include "granvisc/element/deviatoric_plane.hpp"

#include <cmath>

namespace granvisc::element {

namespace rh = granvisc::rheology;

PlanePoint plane_point(const rh::Sym3& t, double p) {
    const rh::Principal pr = rh::principal(rh::deviator(t));
    // Compression-positive principal stresses: an isotropic picture only needs the values, each
    // placed on the axis of its own direction; a diagonal tensor's directions are x, y, z.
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
    PlanePoint q;
    for (int i = 0; i < 3; ++i) {
        q.x += s[i] * std::cos(plane_axis_angle[i]);
        q.y += s[i] * std::sin(plane_axis_angle[i]);
    }
    q.x /= (rh::sqrt3 * p);
    q.y /= (rh::sqrt3 * p);
    return q;
}

rh::Sym3 plane_strain_rate(double w) {
    // The unit strain rate at Lode angle w with its x and y axes exchanged: d_x = -(2/sqrt3) sin w
    // = -(2/sqrt3) cos(w - beta_1), and d_y, d_z likewise for beta_2, beta_3.
    const rh::Sym3 u = rh::unit_strain_rate(w);
    return rh::Sym3::diagonal(u.yy, u.xx, u.zz);
}

std::vector<PlanePoint> plane_curve(Model m, const Setup& setup, int n) {
    Setup s = setup;
    if (!(s.p > 0)) s.p = 1;
    s.models = {m};
    std::vector<PlanePoint> out;
    for (int k = 0; k <= n; ++k) {
        const Report r = evaluate(plane_strain_rate(2 * rh::pi * k / n), s);
        out.push_back(plane_point(r.results[0].t, s.p));
    }
    return out;
}

}  // namespace granvisc::element
