// granvisc foam: the domain an OpenFOAM collapse case is meshed in (blockMesh only).
//
//   wedge    the axisymmetric (r, z) problem as one layer of cells spanning a small angle about
//            the z axis (wedge.hpp); granvisc's own module solves the same problem.
//   quarter  the same axisymmetric column in 3D: the box [0, domain_r]^2 x [0, domain_z] with
//            symmetry planes x = 0 and y = 0 (the column's axis is the z axis), no-slip walls at
//            x = domain_r, y = domain_r and z = 0, open top; cubic cells of numerics.cell. It
//            holds a quarter of the body; it checks the wedge (same physics, no axisymmetry
//            assumed) and is the start of 3D studies.
//   slope    a column released on a plane inclined at `slope` (SlopeScene): not axisymmetric.
//            Coordinates follow the plane: x down the slope, z normal to it, y across; the
//            half domain [0, length] x [0, half_width] x [0, domain_z] with a symmetry plane
//            y = 0 through the column's centre, no-slip walls at z = 0 (the slope), x = 0
//            (upslope), x = length and y = half_width, open top. Gravity is tilted:
//            g = |g| (sin b, 0, -cos b). The column stands normal to the plane, its height h0
//            measured normal to the plane: a cylinder of radius r0 (geometry.r0) or a box of
//            length 2 r0 along the slope and column_width across, centred at x = column_x.
// Cells are cubic, numerics.cell on every side; each length must be a whole number of cells.
#pragma once

#include <cmath>
#include <string>

#include "granvisc/rheology/constants.hpp"
#include "granvisc/rheology/names.hpp"

namespace granvisc::foam {

enum class Domain { wedge, quarter, slope };

/// Its names (rheology/names.hpp): wedge, quarter, slope.
const rheology::NameTable<Domain>& name_table(Domain);

enum class ColumnShape { cylinder, box };
/// Its names (rheology/names.hpp): cylinder, box.
const rheology::NameTable<ColumnShape>& name_table(ColumnShape);

constexpr double max_slope = 45.0 * rheology::pi / 180.0;  ///< slopes accepted: [0, 45) deg [rad]

/// The slope scene (Domain::slope); lengths in m, the angle in rad. A length of 0 takes its
/// default, from the column's r0 (resolve_slope).
struct SlopeScene {
    double slope = 15.0 * rheology::pi / 180.0;  ///< inclination of the base plane [rad]; [0, 45) deg
    ColumnShape column = ColumnShape::cylinder;
    double column_width = 0;  ///< box: full width across the slope [m]; 0: 2 r0
    double column_x = 0;      ///< centre of the column from the upslope wall [m]; 0: 1.5 r0
    double length = 0;        ///< domain length along the slope [m]; 0: column_x + 4.5 r0
    double half_width = 0;    ///< domain half width across the slope [m]; 0: 2 r0, or column_width
};

/// The scene with its defaults filled in from the column radius (or half length) r0 [m].
SlopeScene resolve_slope(const SlopeScene& s, double r0);

/// Throws std::invalid_argument naming the field and the range, for a resolved scene whose
/// column of radius r0 (a box: half length r0) must fit in the domain.
void validate(const SlopeScene& s, double r0);

}  // namespace granvisc::foam
