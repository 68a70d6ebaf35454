// granvisc foam: the OpenFOAM dictionaries of a collapse case, as text.
//
// Each function returns one file of the case, with its FoamFile header, from the one
// description of the case (CollapseCase: geometry, sand rheology, air, numerics) and the
// OpenFOAM-only options. The mapping, so that OpenFOAM runs the physics of granvisc's module:
//   sand   transportModel granular<Surface> (the plug-in: granvisc's kernel), coefficients
//          phi [deg], rho [kg/m^3], nuMin, nuMax [m^2/s] (kinematic), pMin [Pa],
//          strainRateFloor [1/s], calibration (MN); with mu(I) also friction muI, muS, mu2,
//          I0, d [m], rhoS [kg/m^3]; rho also as the phase's density
//   air    Newtonian, nu [m^2/s], rho [kg/m^3]; no surface tension (sigma 0)
//   g      (0 0 -gravity);  hRef = domain_z, so p = p_rgh + rho g (hRef - z) is the static
//          pressure relative to the open top (p = 0 there and >= 0 in the initial guess: the
//          granular pressure entering the rheology is not shifted by an arbitrary datum);
//          on the slope g is tilted and hRef = H cos b / cos 2b (p = 0 at the top's highest point)
//   time   endTime t_end, maxCo = maxAlphaCo = max_courant, maxDeltaT = min(max_dt,
//          viscous_number cell^2 / nu_max) (see OpenfoamOptions::viscous_number; max_dt alone
//          with TimeStepping::courant), written every gcd(write_times) so that every requested
//          time is among the written ones
//   walls  bottom and outer no slip (U), fixedFluxPressure (p_rgh), zeroGradient (alpha);
//   top    open: totalPressure p0 = 0, pressureInletOutletVelocity, air flows in
//   sand   setFields: cylinderToCell, cylinderAnnulusToCell (ring) or boxToCell (slope box)
//   functions  granularDiagnostics (the plug-in's function object) when options.diagnostics
// The PIMPLE loop solves the momentum predictor (TimeStepping::viscous_limit): the solvers take
// the Laplacian part of the viscous term implicitly; its remainder div(mu dev2(T(grad U))) is
// explicit, hence maxDeltaT. With TimeStepping::courant there is no predictor (momentumPredictor
// no): the pressure corrector alone gives the velocity, stable at the Courant limit.
#pragma once

#include <string>

#include "granvisc/collapse/case.hpp"
#include "granvisc/foam/options.hpp"

namespace granvisc::foam {

/// The plug-in's run-time name for a surface: granularDruckerPrager, granularMohrCoulomb,
/// granularMatsuokaNakai; throws std::invalid_argument for a surface it does not offer.
std::string plugin_model_name(rheology::Surface s);

/// File name of the plug-in library built by Allrun: plugin/lib/libgranularViscosity.so.
inline constexpr const char* plugin_library = "plugin/lib/libgranularViscosity.so";

/// The interval at which fields are written [s]: the greatest common divisor of the write
/// times (on a 1 microsecond grid), or t_end / 10 when there are none.
double write_interval(const collapse::Numerics& n);

// system/
std::string control_dict(const collapse::CollapseCase& c, const OpenfoamOptions& o);
std::string fv_schemes(const OpenfoamOptions& o);
std::string fv_solution(const OpenfoamOptions& o);
std::string set_fields_dict(const collapse::CollapseCase& c, const OpenfoamOptions& o);
/// simple: the split n_x n_y n_z of the mesh cutting the fewest faces; or scotch.
std::string decompose_par_dict(const collapse::CollapseCase& c, const OpenfoamOptions& o);

// constant/
std::string transport_properties(const collapse::CollapseCase& c, const OpenfoamOptions& o);
/// g = (0 0 -gravity), tilted to |g| (sin b, 0, -cos b) on the slope.
std::string gravity(const collapse::CollapseCase& c, const OpenfoamOptions& o);
/// hRef [m]: domain_z, or on the slope H cos b / cos 2b (gh = 0 at the top's highest point).
double h_ref_value(const collapse::CollapseCase& c, const OpenfoamOptions& o);
std::string h_ref(const collapse::CollapseCase& c, const OpenfoamOptions& o);
std::string turbulence_properties();

// 0/
std::string field_u();
std::string field_p_rgh();
/// alpha.<phase>: `value_inside` initially everywhere (setFields places the sand), and
/// `value_above` flowing in through the open top (0 for sand, 1 for air).
std::string field_alpha(const std::string& phase, double value_inside, double value_above);

// the scripts
std::string allrun(const collapse::CollapseCase& c, const OpenfoamOptions& o);
std::string allclean();
/// case.foam: the empty file ParaView opens the case by.
inline std::string case_foam() { return {}; }

}  // namespace granvisc::foam
