// granvisc solver1d: the shallow-flow scaling of the Lode angle (paper section 5, eqs. 38-45).
//
// With H/L = epsilon << 1 (eq. 38), x, y, z = L (x^, y^, z^) (eq. 39), u = (g L)^(1/2) u^ (eq. 40),
// the strain rate is (eq. 41)
//     D = (g/L)^(1/2) [[D^xx, D^xy, D^xz/eps], [., D^yy, D^yz/eps], [., ., D^zz]],
// so that at leading order I2(D) = (g/L) I2(D^) / eps^2 and I3(D) = (g/L)^(3/2) I3(D^) / eps^2
// (eqs. 42, 43), where I2(D^) and I3(D^) are the leading-order parts:
//     -I2(D^) = D^xz^2 + D^yz^2,
//      I3(D^) = 2 D^xy D^xz D^yz - D^xx D^yz^2 - D^yy D^xz^2.
// The Lode angle (eq. 44) is theta = (1/3) asin(eps (3^(3/2)/2) I3(D^) (-I2(D^))^(-3/2)), and for
// small angles
//     theta ~ eps (3^(3/2)/6) I3(D^) (-I2(D^))^(-3/2)                                      (eq. 45)
// Note: the paper prints eq. 45 without the 1/3 of eq. 44 (sin x ~ x applied to asin(.)/3 gives
// a factor 1/3); granvisc evaluates the small-angle form of eq. 44, i.e. with the 1/3, so that it
// is the leading-order approximation of the exact theta. The printed form is 3 times larger.
// The estimate is returned in rad; it is not clamped to [-30, 30] deg (it is an estimate).
// D^ is evaluated from a dimensional D (kinematic, 1/s) for given eps, L [m] and g [m/s^2].
#pragma once

#include <cmath>

#include <granvisc/rheology/tensor.hpp>

namespace granvisc::solver1d {

/// The eq. 45 estimate of theta [rad] (small-angle form of eq. 44, see above) from the
/// dimensionless fields of D. Returns 0 where the leading-order shear D^xz, D^yz vanishes.
inline double lode_eq45(const rheology::Sym3& d, double eps, double length, double gravity) {
    const double s = std::sqrt(length / gravity);  // D^ = sqrt(L/g) D in the plane ...
    const double xx = s * d.xx, yy = s * d.yy, xy = s * d.xy;
    const double xz = eps * s * d.xz, yz = eps * s * d.yz;  // ... and eps sqrt(L/g) D across it
    const double minus_i2 = xz * xz + yz * yz;
    if (!(minus_i2 > 0.0)) return 0.0;
    const double i3 = 2.0 * xy * xz * yz - xx * yz * yz - yy * xz * xz;
    return eps * (std::sqrt(27.0) / 6.0) * i3 / (minus_i2 * std::sqrt(minus_i2));
}

}  // namespace granvisc::solver1d
