// granvisc element test: the geometry of the paper's Fig. 3, the yield surfaces in the
// deviatoric (pi) plane.
//
// Principal stresses are drawn compression positive, sigma_i = -T_i, with the sigma_1 axis up
// and sigma_2, sigma_3 at 210 and 330 deg. A stress is drawn at the plane point
//     (x, y) = sum_i sigma_i (cos beta_i, sin beta_i) / (sqrt3 p),
// whose distance from the origin is ||dev T|| / p (eq. 8 norm). A deviatoric direction at polar
// angle w has sigma_i = (2/sqrt3) cos(w - beta_i), of unit norm; the aligned strain rate is
// D = -sigma (D parallel to T_dev), so the curve of a surface is the plane points of its stress
// for the strain rates of every w. Barodesy is not aligned: its stress is drawn where it falls.
#pragma once

#include <vector>

#include "granvisc/element/element.hpp"

namespace granvisc::element {

/// The polar angles [rad] of the sigma_1, sigma_2 and sigma_3 axes: 90, 210 and 330 deg.
constexpr double plane_axis_angle[3] = {rheology::pi / 2, rheology::pi / 2 + 2 * rheology::pi / 3,
                                        rheology::pi / 2 + 4 * rheology::pi / 3};

struct PlanePoint {
    double x = 0, y = 0;
};

/// The plane point of a stress t [Pa] at pressure p [Pa] > 0. A diagonal t is placed by its
/// components (each on the axis of its own direction); another by its sorted principal values.
PlanePoint plane_point(const rheology::Sym3& t, double p);

/// The unit-norm strain rate whose aligned stress lies at polar angle w [rad]: D = -sigma_dev.
rheology::Sym3 plane_strain_rate(double w);

/// The curve of model m: the plane points of its stress for w = 2 pi k / n, k = 0 ... n
/// (setup's parameters; p = 1 Pa when setup.p is not > 0).
std::vector<PlanePoint> plane_curve(Model m, const Setup& setup, int n);

}  // namespace granvisc::element
