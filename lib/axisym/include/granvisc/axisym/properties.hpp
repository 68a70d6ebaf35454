// granvisc axisym: the mixture properties of a time step (the "properties" stage).
//
// Strain rate at cell centres from the staggered velocities (u radial, w axial):
//   D_rr = du/dr,  D_zz = dw/dz,  D_tt = u / r (the hoop component),  D_rz = (du/dz + dw/dr)/2,
// where du/dz + dw/dr is evaluated at the cell corners (corner_shear, the same stencil the
// viscous operator is built from) and averaged to the centre. In the rheology kernel's Sym3 the
// axisymmetric tensor is {xx = D_rr, yy = D_tt, zz = D_zz, xz = D_rz}: theta-theta is a principal
// direction, so the Lode angle of the full 3D tensor is used. ||D|| = sqrt(tr(D^2)/2) (eq. 8).
//
// Mixture (paper eqs. 36, 37): rho = alpha rho_s + (1 - alpha) rho_a,
//   eta = alpha rho_s nu_s(D, p) + (1 - alpha) rho_a nu_a,
// with nu_s = rheology::kinematic_viscosity (capped to [nu_min, nu_max]) evaluated at the
// mechanical pressure p of the last projection, floored at p_min = 0 by the kernel. Densities on
// faces use the face-averaged alpha (or the CV's mass, see compute_density); viscosities on
// faces and corners are the arithmetic mean
// of the adjacent cells. With air_viscous_stress = false the air is inviscid (eta_a = 0: the
// air's momentum is only advected and projected; its viscous stress, ~1e-5 of the sand's at
// the cap, is neglected).
#pragma once

#include <string>
#include <vector>

#include "granvisc/axisym/grid.hpp"
#include "granvisc/axisym/mixture.hpp"
#include "granvisc/rheology/rheology.hpp"
#include "granvisc/rheology/names.hpp"

namespace granvisc::axisym {

struct Materials {
    rheology::ViscosityParams sand;  ///< sand rheology and density (rho_s = sand.rho) [SI]
    double rho_air = 1.0;            ///< air density rho_a [kg/m^3]; > 0
    double nu_air = 1.48e-5;         ///< air kinematic viscosity nu_a [m^2/s]; > 0
    bool air_viscous_stress = true;  ///< false: inviscid air (eta_a = 0)
};
void validate(const Materials& m);

/// One term of a linear stencil on the staggered velocities: component 0 = u, 1 = w.
struct StencilTerm {
    int component = 0;
    std::size_t index = 0;  ///< index into the u or w array
    double coef = 0;
};
/// du/dz + dw/dr at corner (i h, j h), i = 0..nr, j = 0..nz, with the boundary rules: no-slip
/// wall base and outer wall (ghost velocity -v, so the derivative is 2 v / h); at an open top or
/// base the tangential velocity u is 0 (an inlet-outlet boundary that lets fluid through only
/// normally, p = 0; consistent with fully developed flow); u = 0 and dw/dr = 0 on the axis. `fraction` is the share of
/// the h x h corner control area inside the domain (1/2 on a boundary, 1/4 in a boundary corner).
struct CornerStencil {
    StencilTerm t[4];
    int n = 0;
    double fraction = 1;
};
CornerStencil corner_shear(const Grid& g, int i, int j);
inline std::size_t corner_index(const Grid& g, int i, int j) { return static_cast<std::size_t>(j) * (g.nr + 1) + i; }

struct Properties {
    std::vector<double> rho_u, rho_w;            ///< density on u- and w-faces [kg/m^3]
    std::vector<double> eta;                     ///< mixture viscosity in cells [Pa s]
    std::vector<double> eta_sand;                ///< sand viscosity in cells, rho_s nu_s [Pa s] (0 where alpha = 0)
    std::vector<double> eta_corner;              ///< at corners [Pa s]
    std::vector<double> eta_u;                   ///< on u-faces (for the hoop term) [Pa s]
    std::vector<double> d_rr, d_zz, d_tt, d_rz;  ///< strain rate in cells [1/s]
    std::vector<double> gamma_corner;            ///< du/dz + dw/dr at corners [1/s]
    void resize(const Grid& g);
};

/// Strain rate in cells from the velocities.
void compute_strain_rate(const Grid& g, const std::vector<double>& u, const std::vector<double>& w, Properties& pr);
/// Face densities from alpha: rho of the face-averaged alpha; with mass_weighted the u-faces take
/// the mass of their control volume (half of each adjacent cell) over its volume, i.e. alpha
/// weighted by the cells' volumes r_i h^2 (the density momentum_transport.hpp moves).
void compute_density(const Grid& g, const std::vector<double>& alpha, const Materials& m, Properties& pr,
                     bool mass_weighted = false);
/// The viscosity at the corners on a no-slip wall (the base and the outer wall), which sets the
/// wall's shear stress eta (du/dz or dw/dr, from the ghost velocity -v: 2 v / h):
///   cell_mean  the mean of the adjacent cells' viscosities, as at every other corner. Their shear
///              rate is the cell-centre mean of the wall's and the next corner's, their pressure
///              half a cell from the wall: for sand sliding on a shear zone one cell thick the
///              wall's stress exceeds its Coulomb value mu p by up to 2x.
///   wall       the kernel evaluated at the corner itself: the wall's shear rate (D_rz = half the
///              corner's du/dz + dw/dr), D_rr, D_zz, D_tt and alpha of the adjacent cells, and the
///              pressure at the wall, p_w = p_1 + (p_1 - p_2) rho_1 / (rho_1 + rho_2) (the
///              wall-normal gradient between the first two cells shared by their densities, as
///              dp/dn = -rho (g + a).n in each; 3/2 p_1 - 1/2 p_2 where the density is uniform;
///              floored at 0), so that a layer thinner than a cell presses the base with its
///              weight. p_w is the mean normal stress on the wall segment, carried by the share
///              alpha of it that the sand covers: the sand's pressure is p_w / alpha and the
///              corner's viscosity alpha eta_s(D, p_w / alpha), which gives the segment Coulomb's
///              mu p_w whatever the sand's shape in the cell. Then the wall's stress obeys the
///              yield condition of the wall's own strain rate and pressure (Coulomb friction
///              |tau| <= mu p_wall for DP) also under a layer thinner than a cell, which slides
///              to rest at mu g as a thick one does.
/// The default is `wall` (SolverOptions): the base of a collapse carries Coulomb friction by construction.
enum class WallViscosity { cell_mean, wall };
/// Its names (rheology/names.hpp): cell-mean, wall.
const rheology::NameTable<WallViscosity>& name_table(WallViscosity);

/// Cell, face and corner viscosities from alpha, the strain rate in pr and the pressure p.
void compute_viscosity(const Grid& g, const std::vector<double>& alpha, const std::vector<double>& p,
                       const Materials& m, Properties& pr, WallViscosity wall = WallViscosity::wall);

/// The strain-rate tensor of cell k as the kernel's Sym3.
inline rheology::Sym3 cell_strain_rate(const Properties& pr, std::size_t k) {
    return {pr.d_rr[k], pr.d_tt[k], pr.d_zz[k], 0.0, pr.d_rz[k], 0.0};
}

}  // namespace granvisc::axisym
