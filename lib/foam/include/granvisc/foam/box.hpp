// granvisc foam: the 3D box meshes of the quarter and slope domains (system/blockMeshDict).
//
// One hex block [0, lx] x [0, ly] x [0, lz] of n_x x n_y x n_z cubic cells (see domain.hpp for
// the two domains). Vertices 0-3 at z = 0 and 4-7 at z = lz, counter-clockwise from the origin:
//     0 (0, 0)   1 (lx, 0)   2 (lx, ly)   3 (0, ly)
// Patches: bottom (z = 0, wall), top (z = lz, open), outer (walls), and symmetry planes
// (OpenFOAM type symmetryPlane): quarter  symmetryX (x = 0) and symmetryY (y = 0), outer at
// x = lx and y = ly;  slope  symmetryY (y = 0), outer at x = 0, x = lx and y = ly. The fields'
// bottom/outer/top entries are those of the wedge; the symmetry planes take their constraint
// types from OpenFOAM's caseDicts/setConstraintTypes.
#pragma once

#include <string>

#include "granvisc/collapse/case.hpp"
#include "granvisc/foam/options.hpp"

namespace granvisc::foam {

struct BoxMesh {
    Domain domain = Domain::quarter;  ///< quarter or slope
    double lx = 0, ly = 0, lz = 0;    ///< [m]
    int nx = 0, ny = 0, nz = 0;       ///< cells
    long cells() const { return static_cast<long>(nx) * ny * nz; }
};

/// The box of a quarter or slope case (assumes validate_for_openfoam passed; the slope resolved).
BoxMesh box_mesh(const collapse::CollapseCase& c, const OpenfoamOptions& o);

/// system/blockMeshDict for the box.
std::string box_block_mesh_dict(const BoxMesh& m);

/// The initial sand volume inside the case's mesh [m^3]: the wedge's sector, a quarter of the
/// body (quarter), or half the column (slope: the symmetry plane halves it).
double sand_volume_in_mesh(const collapse::CollapseCase& c, const OpenfoamOptions& o);

}  // namespace granvisc::foam
