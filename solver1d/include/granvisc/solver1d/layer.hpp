// granvisc solver1d: the inclined granular layer shared by the 1D and quasi-2D modes, and the
// exact steady solution it is verified against.
//
// Coordinates: x down the slope, y across it, z normal to the bed (z = 0 the bed, z = h the
// free surface); the bed is inclined at zeta to the horizontal; gravity g.
// Lithostatic pressure (the shallow-flow assumption, normal acceleration and normal deviatoric
// stress neglected):  p(z) = rho g cos(zeta) (h - z).
// The viscosity is the project's kernel, granvisc::rheology::kinematic_viscosity(prm, D, p),
// with the full strain-rate tensor D and the norm ||D|| = sqrt(tr(D^2)/2) (paper eq. 8): a
// simple shear du/dz has D_xz = du/dz / 2, ||D|| = |du/dz| / 2 and |gamma_dot| = 2 ||D||.
//
// Bagnold profile (Jop, Forterre & Pouliquen 2006; see ../shared/REFERENCES.md): with
// mu(I) = mu_s + (mu_2 - mu_s) I / (I_0 + I) and mu_s < tan(zeta) < mu_2 the steady uniform
// flow has mu = tan(zeta) at every depth, so I is uniform,
//     I = I_0 (tan(zeta) - mu_s) / (mu_2 - tan(zeta)),
//     u(z) = (2/3) (I / d) sqrt(phi_s g cos(zeta)) (h^(3/2) - (h - z)^(3/2)),  phi_s = rho / rho_s,
// with surface velocity u_s = (2/3) (I/d) sqrt(phi_s g cos zeta) h^(3/2) and depth average
// 3 u_s / 5. It holds where the viscosity cap [nu_min, nu_max] is not active: for the defaults
// (nu_min 1e-5, nu_max 0.01 m^2/s) nu_min is reached only within ~1e-6 m of the free surface
// (p -> 0) and the largest yield viscosity, at the bed, is 1.3e-3 m^2/s < nu_max.
#pragma once

#include <granvisc/rheology/rheology.hpp>
#include <string>
#include <vector>

namespace granvisc::solver1d {

/// The kernel parameters of the layer's default material: glass beads with mu(I) (Jop et al.).
rheology::ViscosityParams default_layer_viscosity();

/// The physical description of the layer. Angles in rad inside (the CLI takes degrees).
struct LayerParams {
    double slope = 25.0 * rheology::pi / 180.0;  ///< zeta [rad], bed inclination; in (0, 90) deg
    double depth = 0.05;                         ///< H [m], layer depth (quasi-2D: at the inlet); > 0
    double gravity = 9.81;                       ///< g [m/s^2]; in (0, 10000]
    rheology::ViscosityParams viscosity =
        default_layer_viscosity();  ///< the kernel's parameters (surface, mu(I), rho, cap)
};

/// The parameters of the layer a user sets besides the material's (rheology/material.hpp):
/// slope (typed in degrees), depth and gravity, each bound to its field of p. Their ranges are
/// checked by validate_ranges() (called by validate()) and nowhere else; the shallow command's
/// scene keys are made from them.
std::vector<rheology::Parameter> layer_parameters(LayerParams& p);

/// Every declared range of the layer's own fields (rheology::ParameterError otherwise:
/// "depth = -1 m: expected > 0 m").
void validate_ranges(const LayerParams& p);

/// Throws std::invalid_argument naming the field, its value and the expected range.
void validate(const LayerParams& p);

/// The uniform inertial number of the Bagnold solution; NaN when tan(zeta) is outside
/// (mu_s, mu_2) or the friction law is not mu(I) (no steady uniform flow then).
double bagnold_inertial_number(const LayerParams& p);

/// The Bagnold velocity u(z) [m/s] at height z in [0, h] of a layer of depth h (NaN when there
/// is no Bagnold solution).
double bagnold_velocity(const LayerParams& p, double h, double z);

/// One face of a station: the full strain-rate tensor of the solution, the pressure and the
/// viscosity used.
struct FaceSample {
    rheology::Sym3 d;  ///< strain rate [1/s]
    double p = 0;      ///< pressure [Pa]
    double nu = 0;     ///< capped kinematic viscosity [m^2/s]
};

/// One output station of a run (the 1D mode's one station, x = 0; the quasi-2D stations).
struct Station {
    double x = 0;                   ///< [m]
    double depth = 0;               ///< h [m]
    double width_ratio = 1;         ///< b(x) / b(0) [-]
    double mean_velocity = 0;       ///< Q / (b h) [m/s]
    double surface_velocity = 0;    ///< u_s [m/s]
    double basal_shear_stress = 0;  ///< tau_xz at the bed [Pa]
    double lode_max = 0;            ///< max |theta| over its flowing faces [rad]
    /// the depth profile at the faces z / h = f / N_z, f = 0 (the bed) .. N_z (the surface):
    std::vector<double> u;       ///< downslope velocity [m/s] (face_velocities)
    std::vector<double> theta;   ///< Lode angle of D [rad]
    std::vector<double> norm_d;  ///< ||D|| = sqrt(tr(D^2)/2) [1/s] (eq. 8)
    std::vector<double> tau_xx, tau_yy, tau_zz,
        tau_xz;             ///< deviatoric stress 2 rho nu D [Pa] (tau_xy = tau_yz = 0: plane shear, or the axis)
    std::vector<double> p;  ///< pressure [Pa]; the stress is -p I + tau (positive in tension)
};

/// The velocity at the N_z + 1 faces of a column whose solver keeps u at the cell centres:
/// `u` holds N_z + 2 values (u_b at the bed, the N_z cell centres, u_s at the surface), times
/// `scale` [m/s]. Face 0 is u_b, face N_z is u_s, an interior face the mean of its two cells:
/// the piecewise-linear profile through the centres whose slope at each face is the solver's
/// two-point face gradient (the du/dz in D_xz, ||D|| and tau_xz), so its depth integral by the
/// trapezoidal rule differs from the solver's midpoint flux by dsigma u_1 / 2 = O(dz^2).
std::vector<double> face_velocities(const double* u, int nz, double scale);

/// The depth profile of `st` from its N_z + 1 faces (u is not touched): theta, ||D||, tau = 2 rho
/// nu D (rho: the mixture density [kg/m^3]) and p.
void set_depth_profile(Station& st, const std::vector<FaceSample>& faces, double rho);

}  // namespace granvisc::solver1d
