// granvisc axisym: the staggered (MAC) grid in axisymmetric (r, z) coordinates.
//
// Uniform square cells of size h on [0, R] x [0, Z]; the axis is r = 0, the base z = 0.
//   cell (i, j):      centre (r_i, z_j) = ((i + 1/2) h, (j + 1/2) h), i < n_r, j < n_z
//   u-face (i, j):    radial velocity u at (i h, z_j), i = 0..n_r (i = 0 axis, i = n_r outer wall)
//   w-face (i, j):    axial velocity w at (r_i, j h), j = 0..n_z (j = 0 base, j = n_z top)
// Volumes and areas are per radian (the 2 pi of the full body is applied only where a physical
// volume is reported): cell volume r_i h^2, u-face area i h * h, w-face area r_i h.
#pragma once

#include <cstddef>

namespace granvisc::axisym {

/// What the base z = 0 is: a no-slip wall (the collapse) or an open boundary (p = 0, zero
/// velocity gradient: used to verify fully developed pipe flow).
enum class BaseBoundary { wall, open };

struct Grid {
    int nr = 0, nz = 0;  ///< cells in r and z
    double h = 0;        ///< cell size [m]
    BaseBoundary base = BaseBoundary::wall;

    double r_centre(int i) const { return (i + 0.5) * h; }
    double z_centre(int j) const { return (j + 0.5) * h; }
    double r_face(int i) const { return i * h; }
    double z_face(int j) const { return j * h; }
    std::size_t cells() const { return static_cast<std::size_t>(nr) * nz; }
    std::size_t u_size() const { return static_cast<std::size_t>(nr + 1) * nz; }
    std::size_t w_size() const { return static_cast<std::size_t>(nr) * (nz + 1); }
    std::size_t c(int i, int j) const { return static_cast<std::size_t>(j) * nr + i; }
    std::size_t u(int i, int j) const { return static_cast<std::size_t>(j) * (nr + 1) + i; }
    std::size_t w(int i, int j) const { return static_cast<std::size_t>(j) * nr + i; }
    /// Cell volume per radian [m^3/rad].
    double cell_volume(int i) const { return r_centre(i) * h * h; }
    /// Is the w-face at row j an unknown (not a wall)?
    bool w_free(int j) const { return j > 0 || base == BaseBoundary::open; }
};

}  // namespace granvisc::axisym
