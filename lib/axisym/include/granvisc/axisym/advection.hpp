// granvisc axisym: the explicit momentum advection (v . grad) v on the staggered faces.
//
// Advective form written from face fluxes over each face's own control volume (CV): for a
// velocity component phi (u on u-faces, w on w-faces)
//   (v . grad) phi = [div(v phi) - phi div v]_CV = (1/V) sum_{CV faces f} F_f (phi_f - phi_c),
// F_f = the outward volume flux through the CV face (per radian: area r h times the face-normal
// velocity averaged from the two staggered neighbours), V = the CV volume (r h^2; half of it for
// the w-faces on an open top or base). In axisymmetry this is exactly u dphi/dr + w dphi/dz
// (the flux divergence minus phi times the discrete divergence of the same fluxes), so a uniform
// phi is never accelerated, whatever the fluxes. phi_f, the value carried through f:
//   upwind: phi_f = phi_U (the upstream neighbour): first order, numerical viscosity |v| h (1 - c)/2;
//   tvd:    phi_f = phi_U + (1/2) psi(r) (1 - c) (phi_D - phi_U), r = (phi_U - phi_UU) / (phi_D - phi_U),
//           psi = van Leer's limiter (r + |r|) / (1 + |r|), c = |v_f| dt / h the face's Courant
//           number. This is Sweby's (1984) flux-limited Lax-Wendroff scheme: second order in space
//           and time where the profile is smooth and monotone, TVD in 1D for c <= 1 (van Leer's psi
//           lies in Sweby's region psi <= min(2r, 2)), first order at extrema. psi (phi_D - phi_U)
//           is the harmonic mean of the two slopes, 2 d_up d / (d_up + d), 0 when they differ in sign.
// Boundaries: a CV face on the domain boundary carries phi_c out (outflow) or the boundary value in
// (inflow: u = 0 on an open top or base, zero gradient of w); walls and the axis carry no flux.
// Where phi_UU would lie outside the domain the face falls back to upwind (psi = 0).
#pragma once

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "granvisc/axisym/grid.hpp"
#include "granvisc/rheology/names.hpp"

namespace granvisc::axisym {

enum class AdvectionScheme { upwind, tvd };

/// Its names (rheology/names.hpp): tvd, upwind.
const rheology::NameTable<AdvectionScheme>& name_table(AdvectionScheme);

namespace detail {
/// The values of phi along a CV face's normal, in increasing coordinate: l2, l | face | r, r2.
/// has_l2 / has_r2: whether the outer neighbour exists (else the face falls back to upwind).
struct Line {
    double l2 = 0, l = 0, r = 0, r2 = 0;
    bool has_l2 = false, has_r2 = false;
};

/// phi carried through a face with normal velocity v (positive in increasing coordinate):
/// upwind, or van Leer's limiter in Sweby's flux-limited Lax-Wendroff form (tvd).
inline double face_value(const Line& s, double v, double dt_over_h, bool tvd) {
    const bool pos = v > 0;
    const double up = pos ? s.l : s.r, dn = pos ? s.r : s.l;
    if (!tvd || !(pos ? s.has_l2 : s.has_r2)) return up;
    const double uu = pos ? s.l2 : s.r2;
    const double d = dn - up, d_up = up - uu;
    if (!(d * d_up > 0)) return up;  // extremum or flat: first order (psi = 0)
    const double c = std::min(1.0, std::fabs(v) * dt_over_h);
    // van Leer: (1/2) psi(r) d = d_up d / (d_up + d) with psi = 2 r / (1 + r), r = d_up / d > 0
    return up + (1.0 - c) * d * d_up / (d + d_up);
}
}  // namespace detail

/// The faces' fluxes and carried values of one momentum_advection call (kept between calls to
/// save the allocation).
struct AdvectionWork {
    std::vector<double> f_u_rad, v_u_rad, f_u_ver, v_u_ver, f_w_cen, v_w_cen, f_w_rad, v_w_rad;
};

/// (v . grad) v at the faces [m/s^2] (a_u on u-faces, a_w on w-faces; 0 on Dirichlet faces).
/// dt [s] enters the tvd scheme's (1 - c) factor only.
void momentum_advection(const Grid& g, const std::vector<double>& u, const std::vector<double>& w, double dt,
                        AdvectionScheme scheme, std::vector<double>& a_u, std::vector<double>& a_w);
/// The same with the faces' values in `work`.
void momentum_advection(const Grid& g, const std::vector<double>& u, const std::vector<double>& w, double dt,
                        AdvectionScheme scheme, std::vector<double>& a_u, std::vector<double>& a_w,
                        AdvectionWork& work);

}  // namespace granvisc::axisym
