// granvisc foam: the axisymmetric wedge mesh (see wedge.hpp for the vertex layout).
#include "granvisc/foam/wedge.hpp"

#include <cmath>

#include "format.hpp"
#include "granvisc/rheology/constants.hpp"

namespace granvisc::foam {

using detail::num;
using detail::vec;

WedgeMesh wedge_mesh(const collapse::CollapseCase& c, const OpenfoamOptions& o) {
    WedgeMesh m;
    m.radius = c.geometry.domain_r;
    m.height = c.geometry.domain_z;
    m.angle = o.wedge_angle;
    m.n_r = c.numerics.cells_r(c.geometry);
    m.n_z = c.numerics.cells_z(c.geometry);
    return m;
}

std::string block_mesh_dict(const WedgeMesh& m) {
    const double x = m.radius * std::cos(0.5 * m.angle), y = m.radius * std::sin(0.5 * m.angle);
    const double h = m.height;
    std::string s = detail::header("dictionary", "system", "blockMeshDict");
    s += "// Axisymmetric wedge: r = x, axis along z, opening angle " + num(m.angle * 180.0 / rheology::pi) +
         " deg,\n// symmetric about the x-z plane; square cells of " + num(m.radius / m.n_r) + " m.\n";
    s += "scale 1;\n\nvertices\n(\n";
    s += "    " + vec(0, 0, 0) + "    // 0 axis, base\n";
    s += "    " + vec(x, y, 0) + "    // 1 back, base\n";
    s += "    " + vec(x, y, h) + "    // 2 back, top\n";
    s += "    " + vec(0, 0, h) + "    // 3 axis, top\n";
    s += "    " + vec(x, -y, 0) + "    // 4 front, base\n";
    s += "    " + vec(x, -y, h) + "    // 5 front, top\n";
    s += ");\n\nblocks\n(\n    hex (0 1 2 3 0 4 5 3) (" + std::to_string(m.n_r) + " " + std::to_string(m.n_z) +
         " 1) simpleGrading (1 1 1)\n);\n\nedges\n(\n);\n\n";
    s += "boundary\n(\n"
         "    front  { type wedge; faces ((0 3 5 4)); }\n"
         "    back   { type wedge; faces ((0 1 2 3)); }\n"
         "    axis   { type empty; faces ((0 3 3 0)); }\n"
         "    bottom { type wall;  faces ((0 4 1 0)); }\n"
         "    outer  { type wall;  faces ((1 4 5 2)); }\n"
         "    top    { type patch; faces ((3 2 5 3)); }\n"
         ");\n\nmergePatchPairs\n(\n);\n";
    s += detail::footer();
    return s;
}

double sand_volume_in_wedge(const collapse::CollapseCase& c, double angle) {
    return c.geometry.sand_volume() * angle / (2.0 * rheology::pi);
}

}  // namespace granvisc::foam
