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
#include <vector>
#include <string>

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

}  // namespace granvisc::solver1d
