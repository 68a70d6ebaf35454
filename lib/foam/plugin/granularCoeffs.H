/*---------------------------------------------------------------------------*\
  granvisc OpenFOAM plug-in: the entries of the <model>Coeffs dictionary.

  One row per material parameter the plug-in reads (the parameter itself,
  its unit, range and default, is declared once in the kernel:
  granvisc/rheology/material.hpp), giving its OpenFOAM entry name, how the
  plug-in reads it and the case writer's comment; the case writer
  (granvisc::foam, constant_dicts.cpp) writes the entries in this order and
  the plug-in (granularViscosity.C) reads them through the same rows.  The
  air phase's two entries and the OpenFOAM dimensions of the kernel's units
  follow.  Plain C++14, as the rest of the plug-in.
\*---------------------------------------------------------------------------*/

#ifndef GRANVISC_FOAM_GRANULAR_COEFFS_H
#define GRANVISC_FOAM_GRANULAR_COEFFS_H

#include <algorithm>
#include <cstring>

#include "granvisc/rheology/material.hpp"

namespace granvisc
{
namespace foam
{

//- How the plug-in reads an entry
enum class CoeffRead
{
    always,    //!< required, whatever the friction law
    optional,  //!< read when given, the parameter's default otherwise
    byLaw      //!< required when the friction law's parameters name it
};

//- One entry of the <model>Coeffs dictionary
struct CoeffEntry
{
    const char* parameter;  //!< the kernel's parameter: "mu_s"
    const char* entry;      //!< its OpenFOAM entry: "muS"
    CoeffRead read;
    const char* note;       //!< the case writer's comment ("" for none)
};

//- The sand's entries, in the order the case writer writes them
constexpr CoeffEntry sandCoeffs[] =
{
    {"phi", "phi", CoeffRead::always, "friction angle [deg]"},
    {"mu_2", "mu2", CoeffRead::byLaw, ""},
    {"mu_d", "muD", CoeffRead::byLaw, ""},
    {"mu_inf", "muInf", CoeffRead::byLaw, ""},
    {"alpha_reg", "alphaReg", CoeffRead::byLaw, ""},
    {"i_1n", "I1N", CoeffRead::byLaw, "where the low-I branch takes over"},
    {"mu_s", "muS", CoeffRead::byLaw, ""},
    {"i_0", "I0", CoeffRead::byLaw, ""},
    {"grain_diameter", "d", CoeffRead::byLaw, "grain diameter [m]"},
    {"rho_s", "rhoS", CoeffRead::byLaw, "grain density in I [kg/m^3]"},
    {"rho", "rho", CoeffRead::always, "[kg/m^3], nu = eta/rho"},
    {"nu_min", "nuMin", CoeffRead::always, "[m^2/s]"},
    {"nu_max", "nuMax", CoeffRead::always, "[m^2/s]"},
    {"p_min", "pMin", CoeffRead::always, "pressure floor [Pa]"},
    {"strain_rate_floor", "strainRateFloor", CoeffRead::optional,
     "||D|| at rest [1/s]"},
};

//- The air phase's entries (the case's air_nu and air_rho), in their order
constexpr CoeffEntry airCoeffs[] =
{
    {"air_nu", "nu", CoeffRead::always, ""},
    {"air_rho", "rho", CoeffRead::always, ""},
};

//- Whether the plug-in reads the entry when the friction law is law
inline bool reads
(
    const CoeffEntry& e,
    const rheology::Parameter& p,
    rheology::FrictionLaw law
)
{
    return e.read != CoeffRead::byLaw || rheology::law_uses(p, law);
}

//- The OpenFOAM dimensions (mass, length, time, temperature, moles, current,
//  luminous intensity) of a unit of the kernel's parameters; false for a
//  unit it has none for.  "" and "deg" are dimensionless.
inline bool dimensionsOf(const std::string& unit, int (&dims)[7])
{
    struct Unit
    {
        const char* unit;
        int dims[7];
    };
    static const Unit units[] =
    {
        {"", {0, 0, 0, 0, 0, 0, 0}},
        {"deg", {0, 0, 0, 0, 0, 0, 0}},
        {"kg/m^3", {1, -3, 0, 0, 0, 0, 0}},
        {"m^2/s", {0, 2, -1, 0, 0, 0, 0}},
        {"Pa", {1, -1, -2, 0, 0, 0, 0}},
        {"1/s", {0, 0, -1, 0, 0, 0, 0}},
        {"m", {0, 1, 0, 0, 0, 0, 0}},
    };
    for (const Unit& u : units)
    {
        if (unit == u.unit)
        {
            std::copy(u.dims, u.dims + 7, dims);
            return true;
        }
    }
    return false;
}

inline bool dimensionless(const int (&dims)[7])
{
    return std::all_of(dims, dims + 7, [](int d) { return d == 0; });
}

} // End namespace foam
} // End namespace granvisc

#endif
