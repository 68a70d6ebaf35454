// granvisc axisym: the sand volume fraction alpha, transported conservatively, bounded and sharp.
//
//   d(alpha)/dt + div(alpha u) = 0,   div u = 0.
// Geometric VOF (PLIC) with direction splitting and the divergence correction of Weymouth &
// Yue (2010, J. Comput. Phys. 229:2853): each sweep d (r, then z; the order alternates every
// step) updates
//   alpha* V = alpha V - sum_faces F_f + dt alpha_c sum_faces (A u)_f,      alpha_c = [alpha^n > 1/2],
// where F_f = A_f u_f dt f_f is the sand volume crossing face f and f_f the sand fraction of the
// swept strip of the upwind cell, cut by that cell's interface line. Everything is measured in
// the axisymmetric volume (the weight r): the line (Youngs normal from a 3 x 3 stencil) is placed
// so that the r-weighted volume under it is alpha V (the planar constant of Scardovelli &
// Zaleski 2000 refined by regula falsi), the strip's width is chosen so that its annular volume
// is exactly A_f u_f dt, and f_f is the r-weighted fraction of the clipped polygon. Then the
// strip is a part of the cell in the same measure, which is what bounds alpha in [0, 1] (for a
// per-direction Courant number <= 1/2); areas A_f = r_f h (r-faces) or r_i h (z-faces), volumes
// V = r_i h^2 (per radian). Since alpha_c is fixed over the sweeps and sum_d sum_f (A u)_f = 0
// for a discretely divergence-free u, the sand volume sum alpha V changes only through the open
// boundary (to round-off), and full and empty cells stay exactly full and empty. The sweeps
// are sub-cycled so that the per-direction Courant number stays <= max_sweep_courant.
// Boundaries: no flux through the axis, the outer wall and a wall base; zero-gradient alpha
// at an open top/base.
#pragma once

#include <functional>
#include <vector>

#include "granvisc/axisym/grid.hpp"

namespace granvisc::axisym {

struct VofStats {
    int substeps = 0;
    double clipped = 0;            ///< largest |alpha - clamp(alpha, 0, 1)| removed after the sweeps
    double max_sweep_courant = 0;  ///< largest per-direction Courant number of a sub-step
};

/// Fraction of the unit square [0,1]^2 where nx x + ny y <= a (any signs of nx, ny).
double line_area(double nx, double ny, double a);
/// The a with line_area(nx, ny, a) = c, for c in [0, 1].
double line_constant(double nx, double ny, double c);

/// What one direction-split sweep moved, handed to an observer (momentum_transport.hpp).
/// Fluxes in the VOF's units: volumes per radian divided by h^3 (a cell holds r_i / h).
struct SweepFluxes {
    int dir = 0;                                     ///< 0: r (u-faces), 1: z (w-faces)
    double dt = 0;                                   ///< the sub-step [s]
    const std::vector<double>* velocity = nullptr;   ///< the face velocities of the sweep [m/s]
    const std::vector<double>* sand_flux = nullptr;  ///< sand volume through each face
    const std::vector<double>* alpha_c = nullptr;    ///< Weymouth & Yue's cell indicator [alpha > 1/2]
};
using SweepObserver = std::function<void(const SweepFluxes&)>;

/// Advance alpha by dt with the face velocities u (r-faces) and w (z-faces).
/// `r_first` picks the sweep order. Writes the Courant and clipping statistics to stats.
void advect_volume_fraction(const Grid& g, std::vector<double>& alpha, const std::vector<double>& u,
                            const std::vector<double>& w, double dt, bool r_first, double max_sweep_courant,
                            VofStats& stats, const SweepObserver& observer = {});

}  // namespace granvisc::axisym
