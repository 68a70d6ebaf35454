// granvisc rheology kernel: the granular viscosity eta(D, p) and the viscosity cap.
//
//   eta = p * y(theta, mu) / (2 ||D||)        (eqs. 24, 25, 28, 30; y from yield_surface.hpp)
//   nu  = clamp(eta / rho, nu_min, nu_max)    (paper section 2.4 and 4: nu in [1e-5, 1] m^2/s)
// ||D|| is the eq. 8 norm of dev(D). This is the one function that the element test, the 1D
// IDA solver, the axisymmetric module and the OpenFOAM plug-in evaluate.
//
// Regularisations, each a named parameter (ViscosityParams):
//   strain_rate_floor  ||D|| at or below it counts as at rest: eta = +inf (reported), nu = nu_max,
//                      stress hydrostatic. Default 0: only an exactly zero ||D||, so that the
//                      viscosity is scale invariant down to ||D|| ~ 1e-300.
//   p_min              the pressure entering the rheology is max(p, p_min), default 0 (a
//                      granular material carries no tension). p = 0 gives eta = 0 -> nu_min.
//   nu_min, nu_max     the cap on the kinematic viscosity.
// Only what the surface and the friction law need is computed: no Lode angle for DP and von
// Mises, no inertial number for a constant friction coefficient.
#ifndef GRANVISC_RHEOLOGY_VISCOSITY_HPP
#define GRANVISC_RHEOLOGY_VISCOSITY_HPP

#include <cmath>
#include <limits>

#include "friction.hpp"
#include "lode.hpp"
#include "tensor.hpp"
#include "yield_surface.hpp"

namespace granvisc {
namespace rheology {

/// Everything that defines a granular viscosity. Ranges are checked by validate() (params.hpp).
struct ViscosityParams {
    Surface surface = Surface::drucker_prager;  ///< yield surface
    MnCalibration mn_calibration = MnCalibration::isochoric;  ///< k_MN: eq. 34 or the meridians
    FrictionParams friction;      ///< mu = sin(phi), mu(I) or regularised mu(I)
    double rho = 1430.0;          ///< bulk density rho [kg/m^3] for nu = eta/rho; > 0
    double nu_min = 1e-5;         ///< lower viscosity cap [m^2/s]; >= 0
    double nu_max = 1.0;          ///< upper viscosity cap [m^2/s]; > nu_min
    double tau_y = 0.0;           ///< von Mises yield stress [Pa]; > 0 when surface is von Mises
    double strain_rate_floor = 0.0;  ///< ||D|| [1/s] at or below which the material is at rest; >= 0
    double p_min = 0.0;           ///< pressure floor [Pa] applied before the rheology; >= 0
};

/// The yield-surface viscosity before the cap, with what it was computed from.
struct YieldViscosity {
    double eta = 0;        ///< dynamic viscosity on the yield surface [Pa s]; +inf at rest
    double mu = 0;         ///< friction coefficient used [-]
    double radius = 0;     ///< y = ||T_dev|| / p on the surface [-] (von Mises: tau_y / p)
    double pressure = 0;   ///< pressure after the floor [Pa]
    double inertial_number = 0;  ///< I [-], 0 when the friction law does not use it
    DeviatoricInvariants inv;    ///< ||dev D||, and theta when the surface needs it
    bool at_rest = false;        ///< ||D|| <= strain_rate_floor
};

/// eta(D, p) on the yield surface, uncapped.
inline YieldViscosity yield_viscosity(const ViscosityParams& prm, const Sym3& d, double p) {
    YieldViscosity out;
    out.pressure = std::fmax(p, prm.p_min);
    if (depends_on_lode_angle(prm.surface)) {
        out.inv = deviatoric_invariants(d);
    } else {
        out.inv.norm = scaled_norm(deviator(d));
        out.inv.at_rest = !(out.inv.norm > 0.0);
    }
    const double r = out.inv.norm;
    out.at_rest = out.inv.at_rest || r <= prm.strain_rate_floor;
    if (prm.surface == Surface::von_mises) {
        out.eta = out.at_rest ? std::numeric_limits<double>::infinity() : prm.tau_y / (2.0 * r);
        out.radius = out.pressure > 0 ? prm.tau_y / out.pressure : 0.0;
        return out;
    }
    if (needs_inertial_number(prm.friction))
        out.inertial_number = out.at_rest ? 0.0 : inertial_number(r, out.pressure, prm.friction);
    if (!(out.pressure > 0.0) && !out.at_rest) return out;  // no pressure, no friction: eta = 0
    out.mu = friction_coefficient(prm.friction, out.inertial_number);
    if (out.at_rest) {  // the yield radius is undefined without a direction; eta -> +inf
        out.eta = std::numeric_limits<double>::infinity();
        return out;
    }
    out.radius = deviatoric_radius(prm.surface, out.mu, out.inv, prm.mn_calibration);
    out.eta = out.pressure * out.radius / (2.0 * r);
    return out;
}

/// The cap: nu = clamp(eta / rho, nu_min, nu_max) [m^2/s]; eta = +inf gives nu_max.
inline double capped_kinematic_viscosity(const ViscosityParams& prm, double eta) {
    const double nu = eta / prm.rho;
    return nu < prm.nu_min ? prm.nu_min : (nu > prm.nu_max ? prm.nu_max : nu);
}

/// The hot-loop entry point: capped kinematic viscosity nu [m^2/s] for D [1/s] and p [Pa].
inline double kinematic_viscosity(const ViscosityParams& prm, const Sym3& d, double p) {
    return capped_kinematic_viscosity(prm, yield_viscosity(prm, d, p).eta);
}

/// Capped dynamic viscosity rho * nu [Pa s].
inline double dynamic_viscosity(const ViscosityParams& prm, const Sym3& d, double p) {
    return prm.rho * kinematic_viscosity(prm, d, p);
}

}  // namespace rheology
}  // namespace granvisc

#endif
