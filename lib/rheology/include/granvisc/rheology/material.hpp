// granvisc rheology kernel: the material parameters a user sets, declared once.
//
// One row (parameter.hpp) per field of ViscosityParams (and of its FrictionParams) that a
// scene or a flag sets, bound to the field: its name, the unit and the range in the units the
// user types (degrees for phi, radians in the field), a one-line meaning; the default is the
// field's own value. The scene keys, flags and the table of every command that reads material
// parameters come from these rows (granvisc::scene), the OpenFOAM plug-in reads its entries
// through them (lib/foam/plugin/granularCoeffs.H names the entries); validate() (params.hpp)
// checks each range here, through check_range(), and nowhere else.
#ifndef GRANVISC_RHEOLOGY_MATERIAL_HPP
#define GRANVISC_RHEOLOGY_MATERIAL_HPP

#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "constants.hpp"
#include "friction.hpp"
#include "parameter.hpp"
#include "registry.hpp"
#include "viscosity.hpp"

namespace granvisc {
namespace rheology {

/// Physical ranges: outside them the model is meaningless (and its numbers overflow), so every
/// validate() and scene key refuses such values.
namespace physical {
/// Densities (sand, grains, air) [kg/m^3]: from a rarefied gas to above the densest solid
/// (osmium, 22,590 kg/m^3).
constexpr double density_min = 1e-2, density_max = 3e4;
/// |g| [m/s^2]: up to about 1000 g, the largest geotechnical centrifuges.
constexpr double gravity_max = 1e4;
inline bool gravity_ok(double g) { return std::isfinite(g) && g > 0 && g <= gravity_max; }
inline std::string gravity_range() { return "in (0, 10000] m/s^2 (up to about 1000 g)"; }
}  // namespace physical

/// The material parameters of v, each bound to its field, in the order the schemas list them.
inline std::vector<Parameter> material_parameters(ViscosityParams& v) {
    constexpr double inf = std::numeric_limits<double>::infinity();
    namespace ph = physical;
    FrictionParams& f = v.friction;
    return {
        angle("phi", f.phi, "friction angle phi (mu = sin phi)").range(0, 90, true, true),
        number("rho", v.rho, "kg/m^3", "bulk density rho (nu = eta / rho)").range(ph::density_min, ph::density_max),
        number("nu_min", v.nu_min, "m^2/s", "lower viscosity cap").range(0, inf),
        number("nu_max", v.nu_max, "m^2/s", "upper viscosity cap").range(0, inf, true),
        number("strain_rate_floor", v.strain_rate_floor, "1/s", "||D|| at or below which the material is at rest")
            .range(0, inf),
        number("p_min", v.p_min, "Pa", "pressure floor applied before the rheology").range(0, inf),
        number("grain_diameter", f.grain_diameter, "m", "grain diameter d in I (mu(I) laws)").range(0, inf, true),
        number("rho_s", f.rho_s, "kg/m^3", "grain density rho_s in I = 2||D|| d / sqrt(p/rho_s)")
            .range(ph::density_min, ph::density_max),
        number("mu_s", f.mu_s, "", "mu_s of mu(I) (Jop et al. 2006: tan 20.9 deg)").range(0, 1, true, true),
        number("mu_2", f.mu_2, "", "mu_2 of mu(I) (tan 32.76 deg)").range(0, 1, true, true),
        number("i_0", f.i_0, "", "I_0 of mu(I)").range(0, inf, true),
        number("mu_d", f.mu_d, "", "mu_d of the regularised mu(I) (Barker & Gray 2017)").range(0, 1, true, true),
        number("mu_inf", f.mu_inf, "", "mu_inf of the regularised mu(I)").range(0, inf),
        number("alpha_reg", f.alpha_reg, "", "alpha of the regularised mu(I)").range(0, inf, true),
        number("i_1n", f.i_1n, "",
               "I_1^N of the regularised mu(I) (null: the lower root of its well-posedness condition C(I))")
            .range(0, inf, true)
            .unset_when_zero(),
        number("tau_y", v.tau_y, "Pa", "von Mises yield stress (default sin(phi) p: agrees with DP)")
            .range(0, inf, true)
            .unset_when_zero(),
    };
}

/// The sand's choices, bound to v: its friction law and the calibration of Matsuoka-Nakai's k_MN.
inline std::vector<Parameter> effect_parameters(ViscosityParams& v) {
    std::vector<Parameter> rows = {
        choice(
            "friction", v.friction.law,
            "friction law: constant (mu = sin phi), mu_i (Jop et al. 2006) or mu_i_regularised (Barker & Gray 2017)"),
        choice("mn_calibration", v.mn_calibration, "k_MN: isochoric (eq. 34) or meridian (MN = MC at +-30 deg)"),
    };
    for (Parameter& p : rows) p.in(ParamGroup::effects);
    return rows;
}

/// Whether the list of field names `list` ("mu_s, mu_2, i_0": registry.hpp) names `name`.
inline bool names_field(const char* list, const char* name) {
    const std::size_t n = std::strlen(name);
    for (const char* s = list; *s;) {
        while (*s == ',' || *s == ' ') ++s;
        const char* e = s;
        while (*e && *e != ',' && *e != ' ') ++e;
        if (static_cast<std::size_t>(e - s) == n && std::strncmp(s, name, n) == 0) return true;
        s = e;
    }
    return false;
}

/// Whether the parameter is a field of FrictionParams (one that some friction law reads).
inline bool friction_field(const Parameter& p) {
    for (const FrictionLawInfo& e : friction_law_registry)
        if (names_field(e.parameters, p.name.c_str())) return true;
    return false;
}

/// Whether a model with the friction law `law` uses the parameter: every law uses the
/// ViscosityParams fields, and the FrictionParams fields its registry entry names.
inline bool law_uses(const Parameter& p, FrictionLaw law) {
    return !friction_field(p) || names_field(info(law).parameters, p.name.c_str());
}

/// Every declared range of the fields of v and its friction, in the table's order (an optional
/// field at 0, not given, is skipped).
inline void validate_ranges(const ViscosityParams& v) {
    ViscosityParams bound = v;
    check_ranges(material_parameters(bound));
}
/// Every declared range of the fields of f.
inline void validate_ranges(const FrictionParams& f) {
    ViscosityParams bound;
    bound.friction = f;
    for (const Parameter& p : material_parameters(bound)) {
        if (!friction_field(p)) continue;
        if (p.zero_unset && p.typed() == 0.0) continue;
        check_range(p, p.typed());
    }
}

}  // namespace rheology
}  // namespace granvisc

#endif
