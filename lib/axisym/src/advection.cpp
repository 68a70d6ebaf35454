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
    AdvectionWork work;
    momentum_advection(g, u, w, dt, scheme, a_u, a_w, work);
}

void momentum_advection(const Grid& g, const std::vector<double>& u, const std::vector<double>& w, double dt,
                        AdvectionScheme scheme, std::vector<double>& a_u, std::vector<double>& a_w,
                        AdvectionWork& work) {
    const int nr = g.nr, nz = g.nz;
    const double h = g.h, k_dt = dt / h;
    const bool tvd = scheme == AdvectionScheme::tvd;
    const bool open_base = g.base == BaseBoundary::open;
    using detail::Line;
    auto face_value = detail::face_value;
    auto U = [&](int i, int j) { return u[g.u(i, j)]; };
    auto W = [&](int i, int j) { return w[g.w(i, j)]; };
    // Each face between two CVs is the east (north) face of one and the west (south) face of the
    // other, with the same line of values and the same flux: its flux F (area times normal
    // velocity) and carried value phi_f are computed once, and each CV adds F (phi_f - phi_c).
    const std::size_t faces = static_cast<std::size_t>(nr + 1) * static_cast<std::size_t>(nz + 1);
    for (auto* v : {&work.f_u_rad, &work.v_u_rad, &work.f_u_ver, &work.v_u_ver, &work.f_w_cen, &work.v_w_cen,
                    &work.f_w_rad, &work.v_w_rad})
        v->resize(faces);
    const auto at = [&](int i, int j) { return static_cast<std::size_t>(j) * static_cast<std::size_t>(nr + 1) + i; };
    auto rows = [&](int n, auto&& f) { parallel_rows(n, static_cast<std::ptrdiff_t>(n) * nr, f); };
    rows(nz + 1, [&](int j) {
        if (j < nz)  // u: radial faces at the cell centres i = 0..nr-1 of row j
            for (int i = 0; i < nr; ++i) {
                const double v = 0.5 * (U(i, j) + U(i + 1, j));
                Line s{i >= 1 ? U(i - 1, j) : 0.0,      U(i, j), U(i + 1, j),
                       i + 2 <= nr ? U(i + 2, j) : 0.0, i >= 1,  i + 2 <= nr};
                work.v_u_rad[at(i, j)] = g.r_centre(i) * h * v;
                work.f_u_rad[at(i, j)] = face_value(s, v, k_dt, tvd);
            }
        if (j >= 1 && j < nz)  // u: the faces z = j h between rows j - 1 and j
            for (int i = 1; i < nr; ++i) {
                const double v = 0.5 * (W(i - 1, j) + W(i, j));
                Line s{j >= 2 ? U(i, j - 2) : 0.0,     U(i, j - 1), U(i, j),
                       j + 1 < nz ? U(i, j + 1) : 0.0, j >= 2,      j + 1 < nz};
                work.v_u_ver[at(i, j)] = g.r_face(i) * h * v;
                work.f_u_ver[at(i, j)] = face_value(s, v, k_dt, tvd);
            }
        if (j < nz)  // w: the faces at the cell centres of row j, between w rows j and j + 1
            for (int i = 0; i < nr; ++i) {
                const double v = 0.5 * (W(i, j) + W(i, j + 1));
                Line s{j >= 1 ? W(i, j - 1) : 0.0,      W(i, j), W(i, j + 1),
                       j + 2 <= nz ? W(i, j + 2) : 0.0, j >= 1,  j + 2 <= nz};
                work.v_w_cen[at(i, j)] = g.r_centre(i) * h * v;
                work.f_w_cen[at(i, j)] = face_value(s, v, k_dt, tvd);
            }
        {  // w: the faces r = m h of w row j, m = 1..nr-1; the radial velocity is the mean of the
           // two u-faces beside it (the nearest one for a half CV)
            const double hz = (j == 0 || j == nz) ? 0.5 * h : h;
            for (int m = 1; m < nr; ++m) {
                const double v = j == nz ? U(m, nz - 1) : (j == 0 ? U(m, 0) : 0.5 * (U(m, j - 1) + U(m, j)));
                Line s{m >= 2 ? W(m - 2, j) : 0.0,     W(m - 1, j), W(m, j),
                       m + 1 < nr ? W(m + 1, j) : 0.0, m >= 2,      m + 1 < nr};
                work.v_w_rad[at(m, j)] = g.r_face(m) * hz * v;
                work.f_w_rad[at(m, j)] = face_value(s, v, k_dt, tvd);
            }
        }
    });
    const auto &Fr = work.v_u_rad, &fr = work.f_u_rad, &Fv = work.v_u_ver, &fv = work.f_u_ver;
    rows(nz, [&](int j) {
        a_u[g.u(0, j)] = 0;
        a_u[g.u(nr, j)] = 0;
        for (int i = 1; i < nr; ++i) {
            const std::size_t k = g.u(i, j);
            const double uc = u[k];
            double sum = 0;
            sum += Fr[at(i, j)] * (fr[at(i, j)] - uc);          // east face, at the centre of cell i
            sum -= Fr[at(i - 1, j)] * (fr[at(i - 1, j)] - uc);  // west face, at the centre of cell i - 1
            const double a_z = g.r_face(i) * h;                 // area of the CV's horizontal faces
            if (j + 1 == nz) {                                  // north face: the open top, u = 0 flows in
                const double v = 0.5 * (W(i - 1, nz) + W(i, nz));
                sum += a_z * v * ((v < 0 ? 0.0 : uc) - uc);
            } else sum += Fv[at(i, j + 1)] * (fv[at(i, j + 1)] - uc);
            if (j == 0) {  // south face: a wall base has w = 0 there (no flux); an open base lets u = 0 in
                const double v = 0.5 * (W(i - 1, 0) + W(i, 0));
                sum -= a_z * v * (((open_base && v > 0) ? 0.0 : uc) - uc);
            } else sum -= Fv[at(i, j)] * (fv[at(i, j)] - uc);
            a_u[k] = sum / (g.r_face(i) * h * h);
        }
    });
    const auto &Fc = work.v_w_cen, &fc = work.f_w_cen, &Fm = work.v_w_rad, &fm = work.f_w_rad;
    rows(nz + 1, [&](int j) {
        const bool half = j == 0 || j == nz;  // half CV on the open top (or an open base)
        const double hz = half ? 0.5 * h : h;
        for (int i = 0; i < nr; ++i) {
            const std::size_t k = g.w(i, j);
            if (!g.w_free(j)) {
                a_w[k] = 0;
                continue;
            }
            const double wc = w[k];
            double sum = 0;
            if (j < nz) sum += Fc[at(i, j)] * (fc[at(i, j)] - wc);              // north face (the open top carries wc)
            if (j > 0) sum -= Fc[at(i, j - 1)] * (fc[at(i, j - 1)] - wc);       // south face (an open base: wc)
            if (i + 1 < nr) sum += Fm[at(i + 1, j)] * (fm[at(i + 1, j)] - wc);  // east (the outer wall: no flux)
            if (i > 0) sum -= Fm[at(i, j)] * (fm[at(i, j)] - wc);               // west (the axis has no area)
            a_w[k] = sum / (g.r_centre(i) * h * hz);
        }
    });
}

}  // namespace granvisc::axisym
