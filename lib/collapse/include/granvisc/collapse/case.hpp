// granvisc collapse: one description of an axisymmetric granular collapse (paper section 4).
//
// The same CollapseCase feeds both granvisc's own axisymmetric finite-volume module
// (granvisc::axisym) and the OpenFOAM case writer (granvisc::foam), so both describe the very
// same geometry, material and numerics. Lengths in m, times in s, SI throughout.
//
// Geometry (r, z), axis at r = 0, base at z = 0:
//   cylinder: sand fills r < r0, z < h0.
//   ring:     sand fills r_inner < r < r_inner + r0, z < h0 (r0 is the ring's radial width).
// Domain [0, domain_r] x [0, domain_z]; no-slip base and outer wall, open top, symmetry axis.
// Grid: n_r = round(domain_r / cell), n_z = round(domain_z / cell); a cell that does not divide
// both lengths into whole cells to within cell_tolerance is refused (validate()). The paper's
// 1.67 mm is 1/600 m: 300 x 120 cells on the low cylinder's 0.5 m x 0.2 m.
//
// Presets (paper section 4 and ../shared/REFERENCES.md):
//   cylinder-low   h0 = 0.1, r0 = 0.2, domain 0.5 x 0.2  (a = h0/r0 = 1/2)
//   cylinder-tall  h0 = 0.2, r0 = 0.1, domain 0.4 x 0.3  (a = 2)
//   ring           h0 = 0.1, r0 = 0.1, r_inner = 2.5 h0 = 0.25, domain 0.6 x 0.2  (a = 1)
// Material: the sand is the kernel's defaults (rheology::ViscosityParams, FrictionParams), which
// are the paper's collapse sand (section 4 and REFERENCES.md: rho = 1430 kg/m^3, phi = 36.5 deg,
// nu in [1e-5, 1] m^2/s); air rho = 1 kg/m^3, nu = 1.48e-5 m^2/s (Air).
#pragma once

#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "granvisc/rheology/constants.hpp"
#include "granvisc/rheology/material.hpp"
#include "granvisc/rheology/params.hpp"
#include "granvisc/rheology/viscosity.hpp"

namespace granvisc::collapse {

enum class Shape { cylinder, ring };

struct Geometry {
    Shape shape = Shape::cylinder;
    double h0 = 0.1;        ///< initial height [m]; > 0, < domain_z
    double r0 = 0.2;        ///< cylinder radius, or ring width [m]; > 0
    double r_inner = 0.0;   ///< ring inner radius [m]; 0 for a cylinder, > 0 for a ring
    double domain_r = 0.5;  ///< domain radius [m]; > outer radius of the sand
    double domain_z = 0.2;  ///< domain height [m]; > h0
    double outer_radius() const { return shape == Shape::ring ? r_inner + r0 : r0; }
    double aspect_ratio() const { return h0 / r0; }
    /// Initial sand volume of the full (360 deg) body [m^3].
    double sand_volume() const {
        const double ro = outer_radius(), ri = shape == Shape::ring ? r_inner : 0.0;
        return rheology::pi * (ro * ro - ri * ri) * h0;
    }
};

struct Air {
    double rho = 1.0;     ///< air density [kg/m^3]; > 0
    double nu = 1.48e-5;  ///< air kinematic viscosity [m^2/s]; > 0
};

struct Numerics {
    double cell = 1.0 / 600.0;                          ///< cell size [m] (square cells); divides the domain
    double t_end = 0.5;                                 ///< end time [s]; > 0
    double max_courant = 0.5;  ///< advective Courant number dt (|u| + |w|) / h limiting the time step; (0, 5]
    double max_dt = 5e-3;                               ///< upper bound of the time step [s]; > 0
    std::vector<double> write_times = {0.1, 0.2, 0.5};  ///< profile/VTK output times [s]
    double cell_tolerance = 5e-3;                       ///< relative mismatch allowed between cell and domain/n
    int cells_r(const Geometry& g) const { return static_cast<int>(std::lround(g.domain_r / cell)); }
    int cells_z(const Geometry& g) const { return static_cast<int>(std::lround(g.domain_z / cell)); }
};

struct CollapseCase {
    std::string name = "cylinder-low";
    Geometry geometry;
    rheology::ViscosityParams sand;  ///< surface, friction, rho, cap: the kernel's defaults
    Air air;
    Numerics numerics;
    double gravity = 9.81;           ///< |g| [m/s^2], acting in -z
    double runout_threshold = 1e-3;  ///< h(r) below which the deposit ends [m]
};

/// The parameters of a case a user sets besides the sand's (rheology/material.hpp): the air's
/// and gravity, declared once, with the material table's columns (the field: of Air, or of the
/// case). Their scene keys are generated from this table (app/collapse_keys.cpp), their ranges
/// checked by validate_ranges() (called by validate()) and nowhere else, and the OpenFOAM case
/// writer writes the air phase's entries through the last column.
struct CaseParam {
    const char* name;  ///< the field's name, as the messages name it: "air.rho"
    const char* key;   ///< scene key: "material.air_rho"
    const char* flag;  ///< command-line flag: "--rho-air"
    const char* unit;  ///< unit of the value the user types: "kg/m^3"
    const char* help;  ///< one line: meaning
    double lo, hi;     ///< range of the typed value
    bool lo_open, hi_open;
    bool degrees;                 ///< typed in degrees, stored in radians
    bool optional;                ///< 0 in the field: not given
    double Air::*air_field;       ///< the Air field, or null
    double CollapseCase::*field;  ///< the CollapseCase field, or null for an Air field
    rheology::FoamEntry foam;     ///< the entry of the OpenFOAM air phase (name "": none)
};

/// The table, in the order of the collapse schema.
inline const CaseParam* case_params_begin() {
    namespace ph = rheology::physical;
    constexpr double inf = std::numeric_limits<double>::infinity();
    using R = rheology::FoamRead;
    // one row per parameter, not reflowed
    // clang-format off
    static const CaseParam table[] = {
        {"gravity", "geometry.gravity", "--gravity", "m/s^2", "|g|, acting in -z", 0, ph::gravity_max, true, false,
         false, false, nullptr, &CollapseCase::gravity, {"", R::none, 0, ""}},
        {"air.rho", "material.air_rho", "--rho-air", "kg/m^3", "air density", ph::density_min, ph::density_max, false,
         false, false, false, &Air::rho, nullptr, {"rho", R::always, 1, ""}},
        {"air.nu", "material.air_nu", "--nu-air", "m^2/s", "air kinematic viscosity", 0, inf, true, false, false, false,
         &Air::nu, nullptr, {"nu", R::always, 0, ""}},
    };
    // clang-format on
    return table;
}
constexpr std::size_t case_param_count = 3;
inline const CaseParam* case_params_end() { return case_params_begin() + case_param_count; }

/// The row of a scene key ("material.air_rho") or name ("air.rho"); null when there is none.
inline const CaseParam* find_case_param(const std::string& key_or_name) {
    for (const CaseParam* p = case_params_begin(); p != case_params_end(); ++p)
        if (key_or_name == p->key || key_or_name == p->name) return p;
    return nullptr;
}

/// The field of c a row sets (SI; none of them is typed in degrees).
inline double& field(const CaseParam& p, CollapseCase& c) { return p.field ? c.*(p.field) : c.air.*(p.air_field); }
inline double field(const CaseParam& p, const CollapseCase& c) { return p.field ? c.*(p.field) : c.air.*(p.air_field); }

/// Every declared range of the table's fields of c (rheology::ParameterError otherwise).
inline void validate_ranges(const CollapseCase& c) {
    for (const CaseParam* p = case_params_begin(); p != case_params_end(); ++p) {
        if (p->optional && field(*p, c) == 0.0) continue;
        rheology::check_range(*p, field(*p, c));
    }
}

/// The three cases of the paper by name: "cylinder-low", "cylinder-tall", "ring".
inline CollapseCase preset(const std::string& name) {
    CollapseCase c;
    c.name = name;  // the sand stays ViscosityParams{}: the paper's section 4 values
    if (name == "cylinder-low") {
        c.geometry = {Shape::cylinder, 0.1, 0.2, 0.0, 0.5, 0.2};
    } else if (name == "cylinder-tall") {
        c.geometry = {Shape::cylinder, 0.2, 0.1, 0.0, 0.4, 0.3};
    } else if (name == "ring") {
        c.geometry = {Shape::ring, 0.1, 0.1, 0.25, 0.6, 0.2};
    } else {
        throw std::invalid_argument("case '" + name + "': expected one of cylinder-low, cylinder-tall, ring");
    }
    return c;
}

/// Lube et al. (2004) final runout r_inf [m] for a cylinder of aspect ratio a = h0/r0:
/// (r_inf - r0)/r0 = 1.24 a for a < 1.7, 1.6 a^(1/2) above.
inline double lube_runout(double h0, double r0) {
    const double a = h0 / r0;
    return r0 * (1.0 + (a < 1.7 ? 1.24 * a : 1.6 * std::sqrt(a)));
}

inline void validate(const CollapseCase& c) {
    using rheology::detail::require;
    const Geometry& g = c.geometry;
    rheology::validate(c.sand);
    require(g.h0 > 0 && std::isfinite(g.h0), "geometry.h0", g.h0, "> 0 m");
    require(g.r0 > 0 && std::isfinite(g.r0), "geometry.r0", g.r0, "> 0 m");
    if (g.shape == Shape::ring)
        require(g.r_inner > 0 && std::isfinite(g.r_inner), "geometry.r_inner", g.r_inner, "> 0 m for a ring");
    else require(g.r_inner == 0, "geometry.r_inner", g.r_inner, "0 for a cylinder (r_inner is a ring's inner radius)");
    require(std::isfinite(g.domain_z), "geometry.domain_z", g.domain_z, "a finite height in m");
    require(g.domain_z > g.h0, "geometry.h0", g.h0,
            "< geometry.domain_z = " + rheology::detail::num(g.domain_z) + " m");
    require(g.domain_r > g.outer_radius() && std::isfinite(g.domain_r), "geometry.domain_r", g.domain_r,
            "> the outer radius of the sand m");
    const Numerics& n = c.numerics;
    require(n.cell > 0 && std::isfinite(n.cell), "numerics.cell", n.cell, "> 0 m");
    for (double len : {g.domain_r, g.domain_z}) {
        const long k = std::lround(len / n.cell);
        if (k < 4 || std::fabs(len / static_cast<double>(k) - n.cell) > n.cell_tolerance * n.cell)
            throw std::invalid_argument("numerics.cell = " + rheology::detail::num(n.cell) +
                                        " m does not divide the domain length " + rheology::detail::num(len) +
                                        " m into whole cells (at least 4): expected domain/n for a whole n");
    }
    require(n.t_end > 0 && std::isfinite(n.t_end), "numerics.t_end", n.t_end, "> 0 s");
    require(n.max_courant > 0 && n.max_courant <= 5, "numerics.max_courant", n.max_courant, "in (0, 5]");
    require(n.max_dt > 0 && std::isfinite(n.max_dt), "numerics.max_dt", n.max_dt, "> 0 s");
    for (double t : n.write_times) require(t > 0 && std::isfinite(t), "numerics.write_times", t, "> 0 s");
    validate_ranges(c);
    require(c.sand.rho > c.air.rho, "material.rho", c.sand.rho,
            "> air.rho = " + rheology::detail::num(c.air.rho) + " kg/m^3 (the sand must be denser than the air)");
    require(c.runout_threshold > 0 && std::isfinite(c.runout_threshold), "runout_threshold", c.runout_threshold,
            "> 0 m");
}

}  // namespace granvisc::collapse
