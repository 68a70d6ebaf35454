// Random strain-rate tensors for property tests: random principal values (with a chosen share
// near the hard cases theta = +-30 deg and theta = 0) in a random orientation.
#pragma once

#include <cmath>
#include <random>

#include "granvisc/rheology/tensor.hpp"

namespace granvisc::test {

inline rheology::Sym3 rotate(const rheology::Sym3& d, const double q[3][3]) {
    double a[3][3] = {{d.xx, d.xy, d.xz}, {d.xy, d.yy, d.yz}, {d.xz, d.yz, d.zz}}, t[3][3] = {}, r[3][3] = {};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) t[i][j] += q[i][k] * a[k][j];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k) r[i][j] += t[i][k] * q[j][k];
    return {r[0][0], r[1][1], r[2][2], 0.5 * (r[0][1] + r[1][0]), 0.5 * (r[0][2] + r[2][0]), 0.5 * (r[1][2] + r[2][1])};
}

/// A random rotation (unit quaternion, uniform on SO(3)).
inline void random_rotation(std::mt19937_64& g, double q[3][3]) {
    std::normal_distribution<double> n(0, 1);
    double w = n(g), x = n(g), y = n(g), z = n(g);
    const double s = 1 / std::sqrt(w * w + x * x + y * y + z * z);
    w *= s;
    x *= s;
    y *= s;
    z *= s;
    const double m[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) q[i][j] = m[i][j];
}

/// A random deviatoric tensor: 1/3 general, 1/3 within 1e-6 of theta = +-30 deg, 1/3 near 0.
inline rheology::Sym3 random_deviatoric(std::mt19937_64& g, bool rotated = true) {
    std::uniform_real_distribution<double> u(-1, 1);
    std::uniform_int_distribution<int> kind(0, 2);
    double a = u(g), b = u(g);
    switch (kind(g)) {
        case 1: b = a * (1 + 1e-6 * u(g)); break;   // two nearly equal values: theta -> +-30 deg
        case 2: b = -a * (1 + 1e-6 * u(g)); break;  // third value ~ 0: theta -> 0
        default: break;
    }
    const double c = -a - b;
    rheology::Sym3 d = rheology::Sym3::diagonal(a, b, c);
    if (!rotated) return d;
    double q[3][3];
    random_rotation(g, q);
    return rheology::deviator(rotate(d, q));
}

}  // namespace granvisc::test
