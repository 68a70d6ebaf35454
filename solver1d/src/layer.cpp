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

namespace {
namespace ph = rheology::physical;
constexpr double inf = std::numeric_limits<double>::infinity();
// one row per parameter, not reflowed
// clang-format off
const LayerParam table[] = {
    {"slope", "geometry.slope_deg", "--slope-deg", "deg", "bed inclination zeta", 0, 90, true, true, true,
     &LayerParams::slope},
    {"depth", "geometry.depth", "--depth", "m", "layer (inlet) depth H", 0, inf, true, false, false,
     &LayerParams::depth},
    {"gravity", "geometry.gravity", "--gravity", "m/s^2", "gravitational acceleration g", 0, ph::gravity_max, true,
     false, false, &LayerParams::gravity},
};
// clang-format on
}  // namespace

const LayerParam* layer_params_begin() { return std::begin(table); }
const LayerParam* layer_params_end() { return std::end(table); }

const LayerParam* find_layer_param(const std::string& key_or_name) {
    for (const LayerParam* p = layer_params_begin(); p != layer_params_end(); ++p)
        if (key_or_name == p->key || key_or_name == p->name) return p;
    return nullptr;
}

double typed_value(const LayerParam& row, const LayerParams& p) {
    const double si = p.*(row.field);
    return row.degrees ? si * 180.0 / rheology::pi : si;
}

void set_typed_value(const LayerParam& row, LayerParams& p, double typed) {
    p.*(row.field) = row.degrees ? typed * rheology::pi / 180.0 : typed;
}

void validate_ranges(const LayerParams& p) {
    for (const LayerParam* row = layer_params_begin(); row != layer_params_end(); ++row)
        rheology::check_range(*row, typed_value(*row, p));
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

}  // namespace granvisc::solver1d
