// granvisc foam: the axisymmetric wedge mesh of a collapse case (system/blockMeshDict).
//
// OpenFOAM represents an axisymmetric (r, z) problem by one layer of cells spanning a small
// angle a about the z axis (r = x, axis along z, gravity -z). The mesh is a single collapsed
// hex, `hex (0 1 2 3 0 4 5 3) (n_r n_z 1)`, whose axis points 0 and 3 are repeated:
//     0 = (0, 0, 0)                  3 = (0, 0, H)
//     1 = (R cos a/2, +R sin a/2, 0)   2 = (R cos a/2, +R sin a/2, H)   (back, y > 0)
//     4 = (R cos a/2, -R sin a/2, 0)   5 = (R cos a/2, -R sin a/2, H)   (front, y < 0)
// with R = domain_r, H = domain_z. Patches: front and back (type wedge, at -a/2 and +a/2, so
// symmetric about the x-z plane), axis (type empty; it ends up with no faces), bottom and
// outer (walls, no slip), top (open to the atmosphere). Cells are square in (r, z):
// n_r = domain_r / cell, n_z = domain_z / cell (CollapseCase::validate checks whole numbers).
//
// Volumes: a region r_i < r < r_o, 0 < z < h of the axisymmetric body covers the sector
// (a / 2 pi) pi (r_o^2 - r_i^2) h of the wedge; the wedge's planar cells hold
// sin(a)/a of that (0.13 % less at 5 deg, 0.5 % at 10 deg).
#pragma once

#include <string>

#include "granvisc/collapse/case.hpp"
#include "granvisc/foam/options.hpp"

namespace granvisc::foam {

struct WedgeMesh {
    double radius = 0;  ///< R = domain_r [m]
    double height = 0;  ///< H = domain_z [m]
    double angle = 0;   ///< a, total opening angle [rad]
    int n_r = 0;        ///< cells in r
    int n_z = 0;        ///< cells in z
};

/// The wedge of a case (assumes validate(case) and validate(options) passed).
WedgeMesh wedge_mesh(const collapse::CollapseCase& c, const OpenfoamOptions& o);

/// system/blockMeshDict for the wedge.
std::string block_mesh_dict(const WedgeMesh& m);

/// Volume of the initial sand inside the wedge sector [m^3]: sand_volume() * a / (2 pi).
double sand_volume_in_wedge(const collapse::CollapseCase& c, double angle);

}  // namespace granvisc::foam
