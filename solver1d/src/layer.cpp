// granvisc solver1d: layer parameters and the Bagnold solution (equations in layer.hpp).
#include "granvisc/solver1d/layer.hpp"

#include "granvisc/rheology/material.hpp"
#include "granvisc/rheology/params.hpp"

#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace granvisc::solver1d {

rheology::ViscosityParams default_layer_viscosity() {
    rheology::ViscosityParams v;
    v.friction.law = rheology::FrictionLaw::mu_i;  // Jop et al. glass beads (kernel defaults)
    // The upper cap: 0.01 m^2/s, about 10x the largest yield viscosity of the default Bagnold
    // flow (1.3e-3 m^2/s at the bed), so it never touches a flowing layer; the paper's 1 m^2/s
    // makes the start from rest (where every face passes from the cap to the yield branch)
    // about 5x more expensive without changing the steady state.
    v.nu_max = 0.01;
    return v;
}

std::vector<rheology::Parameter> layer_parameters(LayerParams& p) {
    namespace ph = rheology::physical;
    using rheology::ParamGroup;
    constexpr double inf = std::numeric_limits<double>::infinity();
    return {
        rheology::angle("slope", p.slope, "bed inclination zeta").range(0, 90, true, true).in(ParamGroup::geometry),
        rheology::number("depth", p.depth, "m", "layer (inlet) depth H").range(0, inf, true).in(ParamGroup::geometry),
        rheology::number("gravity", p.gravity, "m/s^2", "gravitational acceleration g")
            .range(0, ph::gravity_max, true)
            .in(ParamGroup::geometry),
    };
}

void validate_ranges(const LayerParams& p) {
    LayerParams bound = p;
    rheology::check_ranges(layer_parameters(bound));
}

void validate(const LayerParams& p) {
    validate_ranges(p);
    if (p.viscosity.surface == rheology::Surface::von_mises)
        throw std::invalid_argument(
            "surface = vm: expected a pressure-dependent yield surface (dp, mc, mn) for a "
            "granular layer");
    rheology::validate(p.viscosity);
}

double bagnold_inertial_number(const LayerParams& p) {
    const auto& f = p.viscosity.friction;
    const double t = std::tan(p.slope);
    if (f.law != rheology::FrictionLaw::mu_i || !(t > f.mu_s && t < f.mu_2))
        return std::numeric_limits<double>::quiet_NaN();
    return f.i_0 * (t - f.mu_s) / (f.mu_2 - t);
}

double bagnold_velocity(const LayerParams& p, double h, double z) {
    const double i = bagnold_inertial_number(p);
    const auto& f = p.viscosity.friction;
    const double phi_s = p.viscosity.rho / f.rho_s;
    const double c = (2.0 / 3.0) * (i / f.grain_diameter) * std::sqrt(phi_s * p.gravity * std::cos(p.slope));
    const double s = std::fmax(h - z, 0.0);
    return c * (h * std::sqrt(h) - s * std::sqrt(s));
}

std::vector<double> face_velocities(const double* u, int nz, double scale) {
    std::vector<double> out(nz + 1);
    out[0] = scale * u[0];
    for (int f = 1; f < nz; ++f) out[f] = scale * 0.5 * (u[f] + u[f + 1]);
    out[nz] = scale * u[nz + 1];
    return out;
}

void set_depth_profile(Station& st, const std::vector<FaceSample>& faces, double rho) {
    const std::size_t n = faces.size();
    for (auto* v : {&st.theta, &st.norm_d, &st.tau_xx, &st.tau_yy, &st.tau_zz, &st.tau_xz, &st.p}) v->resize(n);
    for (std::size_t f = 0; f < n; ++f) {
        const FaceSample& fs = faces[f];
        const auto inv = rheology::deviatoric_invariants(fs.d);
        st.theta[f] = inv.theta;
        st.norm_d[f] = inv.norm;
        const double two_eta = 2.0 * rho * fs.nu;
        st.tau_xx[f] = two_eta * fs.d.xx;
        st.tau_yy[f] = two_eta * fs.d.yy;
        st.tau_zz[f] = two_eta * fs.d.zz;
        st.tau_xz[f] = two_eta * fs.d.xz;
        st.p[f] = fs.p;
    }
}

}  // namespace granvisc::solver1d
