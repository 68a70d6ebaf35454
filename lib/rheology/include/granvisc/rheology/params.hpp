// granvisc rheology kernel: validation of the viscosity parameters.
//
// One validate() per parameter struct; each throws std::invalid_argument naming the field,
// its value and the allowed range, in the units of the field (angles in rad inside; the
// message also gives degrees where a user sets degrees).
#ifndef GRANVISC_RHEOLOGY_PARAMS_HPP
#define GRANVISC_RHEOLOGY_PARAMS_HPP

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "constants.hpp"
#include "friction.hpp"
#include "viscosity.hpp"

namespace granvisc {
namespace rheology {

namespace detail {
inline std::string num(double v) {
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
}
inline void require(bool ok, const std::string& field, double value, const std::string& range) {
    if (!ok) throw std::invalid_argument(field + " = " + num(value) + ": expected " + range);
}
}  // namespace detail

/// Physical ranges: outside them the model is meaningless (and its numbers overflow), so every
/// validate() and scene key refuses such values.
namespace physical {
/// Densities (sand, grains, air) [kg/m^3]: from a rarefied gas to above the densest solid
/// (osmium, 22,590 kg/m^3).
constexpr double density_min = 1e-2, density_max = 3e4;
/// |g| [m/s^2]: up to about 1000 g, the largest geotechnical centrifuges.
constexpr double gravity_max = 1e4;
inline std::string density_range() { return "in [0.01, 30000] kg/m^3 (a rarefied gas ... above the densest solid)"; }
inline bool density_ok(double rho) { return std::isfinite(rho) && rho >= density_min && rho <= density_max; }
inline bool gravity_ok(double g) { return std::isfinite(g) && g > 0 && g <= gravity_max; }
inline std::string gravity_range() { return "in (0, 10000] m/s^2 (up to about 1000 g)"; }
}  // namespace physical

inline void validate(const FrictionParams& f) {
    using detail::require;
    const double phi_deg = f.phi * 180.0 / pi;
    if (!(std::isfinite(f.phi) && f.phi > 0 && f.phi < pi / 2))
        throw std::invalid_argument("phi = " + detail::num(phi_deg) + " deg: expected a friction angle in (0, 90) deg");
    if (f.law == FrictionLaw::constant) return;
    require(std::isfinite(f.grain_diameter) && f.grain_diameter > 0, "grain_diameter", f.grain_diameter, "> 0 m");
    require(physical::density_ok(f.rho_s), "rho_s", f.rho_s, physical::density_range());
    require(std::isfinite(f.i_0) && f.i_0 > 0, "i_0", f.i_0, "> 0");
    require(std::isfinite(f.mu_s) && f.mu_s > 0 && f.mu_s < 1, "mu_s", f.mu_s, "in (0, 1)");
    if (f.law == FrictionLaw::mu_i) {
        require(std::isfinite(f.mu_2) && f.mu_2 > f.mu_s && f.mu_2 < 1, "mu_2", f.mu_2,
                "in (mu_s = " + detail::num(f.mu_s) + ", 1)");
        return;
    }
    require(std::isfinite(f.mu_d) && f.mu_d > f.mu_s && f.mu_d < 1, "mu_d", f.mu_d,
            "in (mu_s = " + detail::num(f.mu_s) + ", 1)");
    require(std::isfinite(f.mu_inf) && f.mu_inf >= 0, "mu_inf", f.mu_inf, ">= 0");
    require(std::isfinite(f.alpha_reg) && f.alpha_reg > 0, "alpha_reg", f.alpha_reg, "> 0");
    require(std::isfinite(f.i_1n) && f.i_1n > 0, "i_1n", f.i_1n,
            "> 0 (I_1^N of Barker & Gray 2017; the CLI computes it from C(I) when not given)");
}

inline void validate(const ViscosityParams& p) {
    using detail::require;
    validate(p.friction);
    require(physical::density_ok(p.rho), "rho", p.rho, physical::density_range());
    require(std::isfinite(p.nu_min) && p.nu_min >= 0, "nu_min", p.nu_min, ">= 0 m^2/s");
    require(std::isfinite(p.nu_max) && p.nu_max > p.nu_min, "nu_max", p.nu_max, "> nu_min m^2/s");
    require(std::isfinite(p.strain_rate_floor) && p.strain_rate_floor >= 0, "strain_rate_floor", p.strain_rate_floor,
            ">= 0 1/s");
    require(std::isfinite(p.p_min) && p.p_min >= 0, "p_min", p.p_min, ">= 0 Pa");
    if (p.surface == Surface::von_mises)
        require(std::isfinite(p.tau_y) && p.tau_y > 0, "tau_y", p.tau_y, "> 0 Pa for von Mises");
}

}  // namespace rheology
}  // namespace granvisc

#endif
