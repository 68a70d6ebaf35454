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
// Mises, no inertial number for a constant friction coefficient, and no theta itself (only
// sin/cos of 3 theta) in the hot loop. Hot loops hold a ViscosityModel, which computes what is
// constant across cells (sin(phi), the MN cubic) once.
#ifndef GRANVISC_RHEOLOGY_VISCOSITY_HPP
#define GRANVISC_RHEOLOGY_VISCOSITY_HPP

#include <cmath>
#include <limits>

#include "constants.hpp"
#include "friction.hpp"
#include "lode.hpp"
#include "registry.hpp"
#include "tensor.hpp"
#include "yield_surface.hpp"

namespace granvisc {
namespace rheology {

/// The viscosity cap (section 2.4): nu limited to [nu_min, nu_max]; +inf gives nu_max, NaN passes.
inline double viscosity_cap(double nu, double nu_min, double nu_max) {
    return nu < nu_min ? nu_min : (nu > nu_max ? nu_max : nu);
}

/// Everything that defines a granular viscosity. Ranges are checked by validate() (params.hpp).
struct ViscosityParams {
    Surface surface = Surface::drucker_prager;                ///< yield surface
    MnCalibration mn_calibration = MnCalibration::isochoric;  ///< k_MN: eq. 34 or the meridians
    FrictionParams friction;                                  ///< mu = sin(phi), mu(I) or regularised mu(I)
    double rho = 1430.0;                                      ///< bulk density rho [kg/m^3] for nu = eta/rho; > 0
    double nu_min = 1e-5;                                     ///< lower viscosity cap [m^2/s]; >= 0
    double nu_max = 1.0;                                      ///< upper viscosity cap [m^2/s]; > nu_min
    double tau_y = 0.0;              ///< von Mises yield stress [Pa]; > 0 when surface is von Mises
    double strain_rate_floor = 0.0;  ///< ||D|| [1/s] at or below which the material is at rest; >= 0
    double p_min = 0.0;              ///< pressure floor [Pa] applied before the rheology; >= 0
};

/// The yield-surface viscosity before the cap, with what it was computed from.
struct YieldViscosity {
    double eta = 0;              ///< dynamic viscosity on the yield surface [Pa s]; +inf at rest
    double mu = 0;               ///< friction coefficient used [-]
    double radius = 0;           ///< y = ||T_dev|| / p on the surface [-] (von Mises: tau_y / p)
    double pressure = 0;         ///< pressure after the floor [Pa]
    double inertial_number = 0;  ///< I [-], 0 when the friction law does not use it
    DeviatoricInvariants inv;    ///< ||dev D||, and theta when the surface needs it
    bool at_rest = false;        ///< ||D|| <= strain_rate_floor
};

/// A viscosity law ready for evaluation: the parameters plus what is constant across cells
/// (sin(phi), the Matsuoka-Nakai cubic for constant friction), computed once. Construct one
/// per solver or per field update and call it in the hot loop. It does not validate: call
/// validate(params) (params.hpp) where the parameters enter.
class ViscosityModel {
public:
    explicit ViscosityModel(const ViscosityParams& prm)
        : prm_(prm),
          mu_const_(std::sin(prm.friction.phi)),
          mn_const_(lode_surface_mu(mu_const_), prm.mn_calibration),
          i_scale_(inertial_number_scale(prm.friction)),
          constant_friction_(!needs_inertial_number(prm.friction)) {}

    const ViscosityParams& params() const { return prm_; }
    /// sin(phi), the friction coefficient when it is constant [-].
    double constant_mu() const { return mu_const_; }
    /// Whether the friction coefficient is constant (no inertial number needed).
    bool constant_friction() const { return constant_friction_; }
    /// The Matsuoka-Nakai cubic for constant friction (mu limited to mu_limit).
    const MatsuokaNakaiCubic& mn_cubic() const { return mn_const_; }

    /// eta(D, p) on the yield surface, uncapped, with what it was computed from (theta included).
    YieldViscosity yield_viscosity(const Sym3& d, double p) const {
        YieldViscosity out;
        out.eta = eta<true>(d, p, &out);
        return out;
    }

    /// The hot-loop entry point: capped kinematic viscosity nu [m^2/s] for D [1/s] and p [Pa].
    /// The same arithmetic as yield_viscosity, without theta itself and without the report.
    double kinematic_viscosity(const Sym3& d, double p) const { return capped(eta<false>(d, p, nullptr)); }

    /// Capped dynamic viscosity rho * nu [Pa s].
    double dynamic_viscosity(const Sym3& d, double p) const { return prm_.rho * kinematic_viscosity(d, p); }

    /// The cap: nu = clamp(eta / rho, nu_min, nu_max) [m^2/s]; eta = +inf gives nu_max.
    double capped(double eta) const { return viscosity_cap(eta / prm_.rho, prm_.nu_min, prm_.nu_max); }

private:
    /// The one implementation: eta on the yield surface; with Report, `out` receives the
    /// intermediate quantities (and theta).
    template <bool Report>
    inline double eta(const Sym3& d, double p_in, YieldViscosity* out) const {
        const double p = p_in > prm_.p_min ? p_in : prm_.p_min;
        DeviatoricInvariants inv;
        if (depends_on_lode_angle(prm_.surface)) {
            inv = deviatoric_invariants(d, Report, Report || prm_.surface == Surface::mohr_coulomb);
        } else {
            const Sym3 dev = deviator(d);
            const double n2 = norm_squared(dev);
            inv.norm =
                (n2 > quadratic_safe_norm2_lo && n2 < quadratic_safe_norm2_hi) ? std::sqrt(n2) : scaled_norm(dev);
            inv.at_rest = !(inv.norm > 0.0);
        }
        const double r = inv.norm;
        const bool at_rest = inv.at_rest || r <= prm_.strain_rate_floor;
        const double inf = std::numeric_limits<double>::infinity();
        double result = 0.0, mu = 0.0, radius = 0.0, i_num = 0.0;
        if (prm_.surface == Surface::von_mises) {
            result = at_rest ? inf : prm_.tau_y / (2.0 * r);
            radius = p > 0 ? prm_.tau_y / p : 0.0;
        } else {
            if (!constant_friction_) i_num = at_rest ? 0.0 : inertial_number_of_scale(i_scale_, r, p);
            if (p > 0.0 || at_rest) {  // no pressure (and moving): no friction, eta = 0
                mu = constant_friction_ ? mu_const_ : friction_coefficient(prm_.friction, i_num);
                if (at_rest) {
                    result = inf;  // the yield radius needs a direction; eta -> +inf
                } else {
                    radius = deviatoric_radius(prm_.surface, mu, inv, prm_.mn_calibration,
                                               constant_friction_ ? &mn_const_ : nullptr);
                    result = p * radius / (2.0 * r);
                }
            }
        }
        if (Report) {
            out->mu = mu;
            out->radius = radius;
            out->pressure = p;
            out->inertial_number = i_num;
            out->inv = inv;
            out->at_rest = at_rest;
        }
        return result;
    }

    ViscosityParams prm_;
    double mu_const_;
    MatsuokaNakaiCubic mn_const_;
    double i_scale_;  ///< k of I = k ||D|| / sqrt(p) (friction.hpp)
    bool constant_friction_;
};

/// eta(D, p) on the yield surface, uncapped (convenience: builds a ViscosityModel per call).
inline YieldViscosity yield_viscosity(const ViscosityParams& prm, const Sym3& d, double p) {
    return ViscosityModel(prm).yield_viscosity(d, p);
}

/// The cap: nu = clamp(eta / rho, nu_min, nu_max) [m^2/s]; eta = +inf gives nu_max.
inline double capped_kinematic_viscosity(const ViscosityParams& prm, double eta) {
    return viscosity_cap(eta / prm.rho, prm.nu_min, prm.nu_max);
}

/// Capped kinematic viscosity nu [m^2/s] (convenience; hot loops hold a ViscosityModel).
inline double kinematic_viscosity(const ViscosityParams& prm, const Sym3& d, double p) {
    return ViscosityModel(prm).kinematic_viscosity(d, p);
}

/// Capped dynamic viscosity rho * nu [Pa s].
inline double dynamic_viscosity(const ViscosityParams& prm, const Sym3& d, double p) {
    return prm.rho * kinematic_viscosity(prm, d, p);
}

}  // namespace rheology
}  // namespace granvisc

#endif
