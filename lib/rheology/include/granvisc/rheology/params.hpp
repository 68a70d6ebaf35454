// granvisc rheology kernel: validation of the viscosity parameters.
//
// One validate() per parameter struct; each throws std::invalid_argument naming the field, its
// value and what was expected. The range of each field a user sets is declared in material.hpp
// and checked there (ParameterError, in the units the user types: degrees for phi); what
// follows adds the conditions between fields and those of the friction law.
#ifndef GRANVISC_RHEOLOGY_PARAMS_HPP
#define GRANVISC_RHEOLOGY_PARAMS_HPP

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "constants.hpp"
#include "friction.hpp"
#include "material.hpp"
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

/// What the friction law needs beyond the ranges: mu_2 > mu_s (mu_i); mu_d > mu_s and I_1^N set
/// (mu_i_regularised).
inline void validate_law(const FrictionParams& f) {
    if (f.law == FrictionLaw::mu_i)
        require(f.mu_2 > f.mu_s, "mu_2", f.mu_2, "in (mu_s = " + detail::num(f.mu_s) + ", 1)");
    if (f.law != FrictionLaw::mu_i_regularised) return;
    require(f.mu_d > f.mu_s, "mu_d", f.mu_d, "in (mu_s = " + detail::num(f.mu_s) + ", 1)");
    require(f.i_1n > 0, "i_1n", f.i_1n,
            "> 0 (I_1^N of Barker & Gray 2017; the CLI computes it from C(I) when not given)");
}
}  // namespace detail

/// The declared ranges of f (material.hpp), then what its law needs.
inline void validate(const FrictionParams& f) {
    validate_ranges(f);
    detail::validate_law(f);
}

/// The declared ranges of v and its friction (material.hpp), the friction law's needs,
/// nu_max > nu_min, and tau_y given (its range is declared) for von Mises.
inline void validate(const ViscosityParams& p) {
    using detail::require;
    validate_ranges(p);
    detail::validate_law(p.friction);
    require(p.nu_max > p.nu_min, "nu_max", p.nu_max, "> nu_min m^2/s");
    if (p.surface == Surface::von_mises) require(p.tau_y != 0.0, "tau_y", p.tau_y, "> 0 Pa for von Mises");
}

}  // namespace rheology
}  // namespace granvisc

#endif
