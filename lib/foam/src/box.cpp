// granvisc foam: the 3D box meshes (see box.hpp for the vertex layout and the patches).
#include "granvisc/foam/box.hpp"

#include <cmath>

#include "format.hpp"
#include "granvisc/foam/wedge.hpp"
#include "granvisc/rheology/constants.hpp"

namespace granvisc::foam {

using detail::num;
using detail::vec;

namespace {
int cells_along(double length, double cell) { return static_cast<int>(std::lround(length / cell)); }
}  // namespace

BoxMesh box_mesh(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    BoxMesh m;
    m.domain = o.domain;
    const double h = c.numerics.cell;
    if (o.domain == Domain::slope) {
        m.lx = o.slope.length;
        m.ly = o.slope.half_width;
    } else {
        m.lx = m.ly = c.geometry.domain_r;
    }
    m.lz = c.geometry.domain_z;
    m.nx = cells_along(m.lx, h);
    m.ny = cells_along(m.ly, h);
    m.nz = cells_along(m.lz, h);
    return m;
}

std::string box_block_mesh_dict(const BoxMesh& m) {
    const bool quarter = m.domain == Domain::quarter;
    std::string s = detail::header("dictionary", "system", "blockMeshDict");
    s += quarter ? "// 3D quarter of the axisymmetric collapse: the column's axis is the z axis, symmetry planes\n"
                   "// x = 0 and y = 0; cubic cells of " +
                       num(m.lx / m.nx) + " m.\n"
                 : "// Column on an inclined plane, in the plane's coordinates: x down the slope, z normal to\n"
                   "// it (gravity is tilted, constant/g); symmetry plane y = 0; cubic cells of " +
                       num(m.lx / m.nx) + " m.\n";
    s += "scale 1;\n\nvertices\n(\n";
    const double xs[4] = {0, m.lx, m.lx, 0}, ys[4] = {0, 0, m.ly, m.ly};
    for (double z : {0.0, m.lz})
        for (int k = 0; k < 4; ++k) s += "    " + vec(xs[k], ys[k], z) + "\n";
    s += ");\n\nblocks\n(\n    hex (0 1 2 3 4 5 6 7) (" + std::to_string(m.nx) + " " + std::to_string(m.ny) + " " +
         std::to_string(m.nz) + ") simpleGrading (1 1 1)\n);\n\nedges\n(\n);\n\nboundary\n(\n";
    if (quarter)
        s += "    symmetryX { type symmetryPlane; faces ((0 4 7 3)); }\n"
             "    symmetryY { type symmetryPlane; faces ((0 1 5 4)); }\n"
             "    bottom    { type wall;  faces ((0 3 2 1)); }\n"
             "    outer     { type wall;  faces ((1 2 6 5) (3 7 6 2)); }\n"
             "    top       { type patch; faces ((4 5 6 7)); }\n";
    else
        s += "    symmetryY { type symmetryPlane; faces ((0 1 5 4)); }\n"
             "    bottom    { type wall;  faces ((0 3 2 1)); }\n"
             "    outer     { type wall;  faces ((0 4 7 3) (1 2 6 5) (3 7 6 2)); }\n"
             "    top       { type patch; faces ((4 5 6 7)); }\n";
    s += ");\n\nmergePatchPairs\n(\n);\n";
    s += detail::footer();
    return s;
}

double sand_volume_in_mesh(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    switch (o.domain) {
        case Domain::wedge: return sand_volume_in_wedge(c, o.wedge_angle);
        case Domain::quarter: return 0.25 * c.geometry.sand_volume();
        case Domain::slope: {
            const double r0 = c.geometry.r0, h0 = c.geometry.h0;
            return o.slope.column == ColumnShape::cylinder ? 0.5 * rheology::pi * r0 * r0 * h0
                                                           : 2.0 * r0 * 0.5 * o.slope.column_width * h0;
        }
    }
    return 0;
}

}  // namespace granvisc::foam
