// granvisc axisym: explicit momentum advection, upwind or TVD (see advection.hpp).
#include "granvisc/axisym/advection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "granvisc/axisym/parallel.hpp"

namespace granvisc::axisym {

const rheology::NameTable<AdvectionScheme>& name_table(AdvectionScheme) {
    static const rheology::NameTable<AdvectionScheme> t{
        "advection", {{AdvectionScheme::tvd, "tvd"}, {AdvectionScheme::upwind, "upwind"}}};
    return t;
}

void momentum_advection(const Grid& g, const std::vector<double>& u, const std::vector<double>& w, double dt,
                        AdvectionScheme scheme, std::vector<double>& a_u, std::vector<double>& a_w) {
    const int nr = g.nr, nz = g.nz;
    const double h = g.h, k_dt = dt / h;
    const bool tvd = scheme == AdvectionScheme::tvd;
    const bool open_base = g.base == BaseBoundary::open;
    using detail::Line;
    auto face_value = detail::face_value;
    auto U = [&](int i, int j) { return u[g.u(i, j)]; };
    auto W = [&](int i, int j) { return w[g.w(i, j)]; };

    parallel_for(static_cast<std::ptrdiff_t>(g.u_size()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % (nr + 1)), j = static_cast<int>(k / (nr + 1));
        if (i == 0 || i == nr) {
            a_u[k] = 0;
            return;
        }
        const double uc = u[k];
        double sum = 0;
        {  // east face, at the centre of cell i
            const double v = 0.5 * (uc + U(i + 1, j));
            Line s{U(i - 1, j), uc, U(i + 1, j), i + 2 <= nr ? U(i + 2, j) : 0.0, true, i + 2 <= nr};
            sum += g.r_centre(i) * h * v * (face_value(s, v, k_dt, tvd) - uc);
        }
        {  // west face, at the centre of cell i - 1
            const double v = 0.5 * (U(i - 1, j) + uc);
            Line s{i >= 2 ? U(i - 2, j) : 0.0, U(i - 1, j), uc, U(i + 1, j), i >= 2, true};
            sum -= g.r_centre(i - 1) * h * v * (face_value(s, v, k_dt, tvd) - uc);
        }
        const double a_z = g.r_face(i) * h;  // area of the CV's horizontal faces
        {                                    // north face, z = (j + 1) h
            const double v = 0.5 * (W(i - 1, j + 1) + W(i, j + 1));
            double f;
            if (j + 1 == nz) f = v < 0 ? 0.0 : uc;  // open top: u = 0 flows in
            else {
                Line s{j >= 1 ? U(i, j - 1) : 0.0, uc, U(i, j + 1), j + 2 < nz ? U(i, j + 2) : 0.0, j >= 1, j + 2 < nz};
                f = face_value(s, v, k_dt, tvd);
            }
            sum += a_z * v * (f - uc);
        }
        {  // south face, z = j h (a wall base has w = 0 there: no flux)
            const double v = 0.5 * (W(i - 1, j) + W(i, j));
            double f;
            if (j == 0) f = (open_base && v > 0) ? 0.0 : uc;  // open base: u = 0 flows in
            else {
                Line s{j >= 2 ? U(i, j - 2) : 0.0, U(i, j - 1), uc, j + 1 < nz ? U(i, j + 1) : 0.0, j >= 2, j + 1 < nz};
                f = face_value(s, v, k_dt, tvd);
            }
            sum -= a_z * v * (f - uc);
        }
        a_u[k] = sum / (g.r_face(i) * h * h);
    });

    parallel_for(static_cast<std::ptrdiff_t>(g.w_size()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % nr), j = static_cast<int>(k / nr);
        if (!g.w_free(j)) {
            a_w[k] = 0;
            return;
        }
        const double wc = w[k];
        const bool half = j == 0 || j == nz;  // half CV on the open top (or an open base)
        const double hz = half ? 0.5 * h : h;
        double sum = 0;
        if (j < nz) {  // north face, at the centre of cell j (the open top carries wc: no term)
            const double v = 0.5 * (wc + W(i, j + 1));
            Line s{j >= 1 ? W(i, j - 1) : 0.0, wc, W(i, j + 1), j + 2 <= nz ? W(i, j + 2) : 0.0, j >= 1, j + 2 <= nz};
            sum += g.r_centre(i) * h * v * (face_value(s, v, k_dt, tvd) - wc);
        }
        if (j > 0) {  // south face, at the centre of cell j - 1 (an open base carries wc: no term)
            const double v = 0.5 * (W(i, j - 1) + wc);
            Line s{j >= 2 ? W(i, j - 2) : 0.0, W(i, j - 1), wc, j + 1 <= nz ? W(i, j + 1) : 0.0, j >= 2, j + 1 <= nz};
            sum -= g.r_centre(i) * h * v * (face_value(s, v, k_dt, tvd) - wc);
        }
        // radial velocity on the CV's vertical faces: mean of the two u-faces beside it (the
        // nearest one for a half CV)
        auto u_side = [&](int iu) {
            if (j == nz) return U(iu, nz - 1);
            if (j == 0) return U(iu, 0);
            return 0.5 * (U(iu, j - 1) + U(iu, j));
        };
        if (i + 1 < nr) {  // east face, r = (i + 1) h (the outer wall has u = 0: no flux)
            const double v = u_side(i + 1);
            Line s{i >= 1 ? W(i - 1, j) : 0.0, wc, W(i + 1, j), i + 2 < nr ? W(i + 2, j) : 0.0, i >= 1, i + 2 < nr};
            sum += g.r_face(i + 1) * hz * v * (face_value(s, v, k_dt, tvd) - wc);
        }
        if (i > 0) {  // west face, r = i h (the axis has no area)
            const double v = u_side(i);
            Line s{i >= 2 ? W(i - 2, j) : 0.0, W(i - 1, j), wc, i + 1 < nr ? W(i + 1, j) : 0.0, i >= 2, i + 1 < nr};
            sum -= g.r_face(i) * hz * v * (face_value(s, v, k_dt, tvd) - wc);
        }
        a_w[k] = sum / (g.r_centre(i) * h * hz);
    });
}

}  // namespace granvisc::axisym
