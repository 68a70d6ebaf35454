// granvisc rheology kernel: the material parameters a user sets, declared once.
//
// One row per field of ViscosityParams (and of its FrictionParams) that a scene or a flag sets:
// the field, its scene key and command-line flag, the unit and the range in the units the user
// types (degrees for phi, radians in the field), and a one-line meaning. The default is the
// field's own initial value. The scene schemas of element, shallow and collapse are generated
// from this table (granvisc/scene/material_keys.hpp); validate() (params.hpp) checks each range
// here, through check_range(), and nowhere else. The last column is the parameter's entry in the
// OpenFOAM plug-in's dictionary: the case writer (lib/foam) writes and the plug-in
// (granularViscosity.C) reads the entries through it.
#ifndef GRANVISC_RHEOLOGY_MATERIAL_HPP
#define GRANVISC_RHEOLOGY_MATERIAL_HPP

#include <cmath>
#include <cstddef>
#include <algorithm>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "constants.hpp"
#include "friction.hpp"
#include "registry.hpp"
#include "viscosity.hpp"

namespace granvisc {
namespace rheology {

/// How the OpenFOAM plug-in reads a parameter's dictionary entry.
enum class FoamRead {
    none,      ///< the plug-in has no such entry
    always,    ///< required, whatever the friction law
    optional,  ///< read when given, the field's default otherwise
    by_law,    ///< required when the friction law's parameters (registry.hpp) name the field
};

/// A parameter's entry in the <model>Coeffs dictionary of the OpenFOAM plug-in, in the unit of
/// the typed value (degrees for phi; the dimensions follow from the unit: foam_dimensions()).
struct FoamEntry {
    const char* name;  ///< entry name: "muS"; "" when the plug-in has none
    FoamRead read;
    int order;         ///< position among the entries, as the case writer writes them
    const char* note;  ///< the case writer's comment after the value; "" for none
};

struct MaterialParam {
    const char* name;  ///< the field's name, as the kernel's messages name it: "phi", "mu_s"
    const char* key;   ///< scene key: "material.phi_deg"
    const char* flag;  ///< command-line flag: "--phi"
    const char* unit;  ///< unit of the value the user types: "deg", "kg/m^3", "" (dimensionless)
    const char* help;  ///< one line: meaning, and reference where it has one
    double lo, hi;     ///< range of the typed value
    bool lo_open, hi_open;
    bool degrees;                            ///< typed in degrees, stored in radians
    bool optional;                           ///< 0 in the field: not given (the scene default is null)
    double ViscosityParams::*field;          ///< the field, or null for a friction field
    double FrictionParams::*friction_field;  ///< the FrictionParams field, or null
    FoamEntry foam;                          ///< the OpenFOAM plug-in's entry (name "": none)
};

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

/// The table, in the order the schemas list the keys.
inline const MaterialParam* material_params_begin() {
    constexpr double inf = std::numeric_limits<double>::infinity();
    using V = ViscosityParams;
    using F = FrictionParams;
    // one row per parameter, not reflowed
    // clang-format off
    static const MaterialParam table[] = {
        {"phi", "material.phi_deg", "--phi", "deg", "friction angle phi (mu = sin phi)", 0, 90, true, true, true, false,
         nullptr, &F::phi, {"phi", FoamRead::always, 0, "friction angle [deg]"}},
        {"rho", "material.rho", "--rho", "kg/m^3", "bulk density rho (nu = eta / rho)", physical::density_min,
         physical::density_max, false, false, false, false, &V::rho, nullptr, {"rho", FoamRead::always, 10, "[kg/m^3], nu = eta/rho"}},
        {"nu_min", "material.nu_min", "--nu-min", "m^2/s", "lower viscosity cap", 0, inf, false, false, false, false,
         &V::nu_min, nullptr, {"nuMin", FoamRead::always, 11, "[m^2/s]"}},
        {"nu_max", "material.nu_max", "--nu-max", "m^2/s", "upper viscosity cap", 0, inf, true, false, false, false,
         &V::nu_max, nullptr, {"nuMax", FoamRead::always, 12, "[m^2/s]"}},
        {"strain_rate_floor", "material.strain_rate_floor", "--strain-rate-floor", "1/s",
         "||D|| at or below which the material is at rest", 0, inf, false, false, false, false, &V::strain_rate_floor,
         nullptr, {"strainRateFloor", FoamRead::optional, 14, "||D|| at rest [1/s]"}},
        {"p_min", "material.p_min", "--p-min", "Pa", "pressure floor applied before the rheology", 0, inf, false, false,
         false, false, &V::p_min, nullptr, {"pMin", FoamRead::always, 13, "pressure floor [Pa]"}},
        {"grain_diameter", "material.grain_diameter", "--grain-diameter", "m", "grain diameter d in I (mu(I) laws)", 0,
         inf, true, false, false, false, nullptr, &F::grain_diameter, {"d", FoamRead::by_law, 8, "grain diameter [m]"}},
        {"rho_s", "material.rho_s", "--rho-s", "kg/m^3", "grain density rho_s in I = 2||D|| d / sqrt(p/rho_s)",
         physical::density_min, physical::density_max, false, false, false, false, nullptr, &F::rho_s, {"rhoS", FoamRead::by_law, 9, "grain density in I [kg/m^3]"}},
        {"mu_s", "material.mu_s", "--mu-s", "", "mu_s of mu(I) (Jop et al. 2006: tan 20.9 deg)", 0, 1, true, true,
         false, false, nullptr, &F::mu_s, {"muS", FoamRead::by_law, 6, ""}},
        {"mu_2", "material.mu_2", "--mu-2", "", "mu_2 of mu(I) (tan 32.76 deg)", 0, 1, true, true, false, false,
         nullptr, &F::mu_2, {"mu2", FoamRead::by_law, 1, ""}},
        {"i_0", "material.i_0", "--i0", "", "I_0 of mu(I)", 0, inf, true, false, false, false, nullptr, &F::i_0, {"I0", FoamRead::by_law, 7, ""}},
        {"mu_d", "material.mu_d", "--mu-d", "", "mu_d of the regularised mu(I) (Barker & Gray 2017)", 0, 1, true, true,
         false, false, nullptr, &F::mu_d, {"muD", FoamRead::by_law, 2, ""}},
        {"mu_inf", "material.mu_inf", "--mu-inf", "", "mu_inf of the regularised mu(I)", 0, inf, false, false, false,
         false, nullptr, &F::mu_inf, {"muInf", FoamRead::by_law, 3, ""}},
        {"alpha_reg", "material.alpha_reg", "--alpha-reg", "", "alpha of the regularised mu(I)", 0, inf, true, false,
         false, false, nullptr, &F::alpha_reg, {"alphaReg", FoamRead::by_law, 4, ""}},
        {"i_1n", "material.i_1n", "--i1n", "",
         "I_1^N of the regularised mu(I) (null: the lower root of its well-posedness condition C(I))", 0, inf, true,
         false, false, true, nullptr, &F::i_1n, {"I1N", FoamRead::by_law, 5, "where the low-I branch takes over"}},
        {"tau_y", "material.tau_y", "--tau-y", "Pa", "von Mises yield stress (default sin(phi) p: agrees with DP)", 0,
         inf, true, false, false, true, &V::tau_y, nullptr, {"", FoamRead::none, 0, ""}},
    };
    // clang-format on
    return table;
}
constexpr std::size_t material_param_count = 16;
inline const MaterialParam* material_params_end() { return material_params_begin() + material_param_count; }

/// The row of a scene key ("material.mu_s") or field name ("mu_s"); null when there is none.
inline const MaterialParam* find_material_param(const std::string& key_or_name) {
    for (const MaterialParam* p = material_params_begin(); p != material_params_end(); ++p)
        if (key_or_name == p->key || key_or_name == p->name) return p;
    return nullptr;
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

/// Whether a model with the friction law `law` uses the parameter: every law uses the
/// ViscosityParams fields, and the FrictionParams fields its registry entry names.
inline bool law_uses(const MaterialParam& p, FrictionLaw law) {
    return p.field != nullptr || names_field(info(law).parameters, p.name);
}

/// Whether the OpenFOAM plug-in reads the parameter's entry when the friction law is `law`.
inline bool foam_reads(const MaterialParam& p, FrictionLaw law) {
    switch (p.foam.read) {
        case FoamRead::none: return false;
        case FoamRead::by_law: return law_uses(p, law);
        case FoamRead::always:
        case FoamRead::optional: return true;
    }
    return false;
}

/// The parameters with a plug-in entry, in the order the case writer writes them.
inline std::vector<const MaterialParam*> foam_entries() {
    std::vector<const MaterialParam*> out;
    for (const MaterialParam* p = material_params_begin(); p != material_params_end(); ++p)
        if (p->foam.read != FoamRead::none) out.push_back(p);
    std::sort(out.begin(), out.end(),
              [](const MaterialParam* a, const MaterialParam* b) { return a->foam.order < b->foam.order; });
    return out;
}

/// The OpenFOAM dimensions (mass, length, time, temperature, moles, current, luminous
/// intensity) of a unit of the table; false for a unit it has none for. "" and "deg" are
/// dimensionless.
inline bool foam_dimensions(const char* unit, int (&dims)[7]) {
    struct Unit {
        const char* unit;
        int dims[7];
    };
    static const Unit units[] = {
        {"", {0, 0, 0, 0, 0, 0, 0}},       {"deg", {0, 0, 0, 0, 0, 0, 0}},  {"kg/m^3", {1, -3, 0, 0, 0, 0, 0}},
        {"m^2/s", {0, 2, -1, 0, 0, 0, 0}}, {"Pa", {1, -1, -2, 0, 0, 0, 0}}, {"1/s", {0, 0, -1, 0, 0, 0, 0}},
        {"m", {0, 1, 0, 0, 0, 0, 0}},
    };
    for (const Unit& u : units)
        if (std::strcmp(u.unit, unit) == 0) {
            std::copy(u.dims, u.dims + 7, dims);
            return true;
        }
    return false;
}
inline bool dimensionless(const int (&dims)[7]) {
    return std::all_of(dims, dims + 7, [](int d) { return d == 0; });
}

/// The typed value (degrees for phi) of the field; `v` may be null for a friction field.
inline double typed_value(const MaterialParam& p, const ViscosityParams* v, const FrictionParams& f) {
    const double si = p.field ? v->*(p.field) : f.*(p.friction_field);
    return p.degrees ? si * 180.0 / pi : si;
}
inline double typed_value(const MaterialParam& p, const ViscosityParams& v) { return typed_value(p, &v, v.friction); }
/// Set the field in v from the typed value (degrees to radians for phi).
inline void set_typed_value(const MaterialParam& p, ViscosityParams& v, double typed) {
    const double si = p.degrees ? typed * pi / 180.0 : typed;
    if (p.field) v.*(p.field) = si;
    else v.friction.*(p.friction_field) = si;
}

// The range functions take a row of this table or of another parameter struct's table with the
// same columns (name, key, unit, lo, hi, lo_open, hi_open): collapse::CaseParam.

/// The range as the schema table and the messages show it: "(0, 90)", "[0.01, 30000]", "> 0".
template <class Param>
std::string range_text(const Param& p) {
    std::ostringstream o;
    o.precision(6);
    const bool lo = std::isfinite(p.lo), hi = std::isfinite(p.hi);
    if (lo && hi) o << (p.lo_open ? "(" : "[") << p.lo << ", " << p.hi << (p.hi_open ? ")" : "]");
    else if (lo) o << (p.lo_open ? "> " : ">= ") << p.lo;
    else if (hi) o << (p.hi_open ? "< " : "<= ") << p.hi;
    return o.str();
}

template <class Param>
bool in_range(const Param& p, double typed) {
    return std::isfinite(typed) && (p.lo_open ? typed > p.lo : typed >= p.lo) &&
           (p.hi_open ? typed < p.hi : typed <= p.hi);
}

namespace detail {
inline const MaterialParam* material_row(const MaterialParam& p) { return &p; }
template <class Param>
const MaterialParam* material_row(const Param&) {
    return nullptr;
}
}  // namespace detail

/// A parameter value out of its declared range: which parameter, and the value as typed.
struct ParameterError : std::invalid_argument {
    template <class Param>
    ParameterError(const Param& p, double typed, const std::string& what)
        : std::invalid_argument(what), param(detail::material_row(p)), key(p.key), value(typed) {}
    const MaterialParam* param;  ///< the row of the material table; null for another table's
    const char* key;             ///< the parameter's scene key: "material.mu_s"
    double value;
};

/// Throws ParameterError ("mu_s = 1.5: expected in (0, 1)") unless `typed` is in p's range.
template <class Param>
void check_range(const Param& p, double typed) {
    if (in_range(p, typed)) return;
    std::ostringstream o;
    o.precision(12);
    const std::string unit = *p.unit ? std::string(" ") + p.unit : std::string();
    const bool interval = std::isfinite(p.lo) && std::isfinite(p.hi);
    o << p.name << " = " << typed << unit << ": expected " << (interval ? "in " : "") << range_text(p) << unit;
    throw ParameterError(p, typed, o.str());
}

namespace detail {
inline void validate_ranges(const ViscosityParams* v, const FrictionParams& f) {
    for (const MaterialParam* p = material_params_begin(); p != material_params_end(); ++p) {
        if (p->field && !v) continue;
        const double typed = typed_value(*p, v, f);
        if (p->optional && typed == 0.0) continue;
        check_range(*p, typed);
    }
}
}  // namespace detail

/// Every declared range of the fields of f (an optional field at 0, not given, is skipped).
inline void validate_ranges(const FrictionParams& f) { detail::validate_ranges(nullptr, f); }
/// Every declared range of the fields of v and its friction, in the table's order.
inline void validate_ranges(const ViscosityParams& v) { detail::validate_ranges(&v, v.friction); }

}  // namespace rheology
}  // namespace granvisc

#endif
