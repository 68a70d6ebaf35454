// granvisc axisym: strain rate, density and viscosity of the mixture (see properties.hpp).
#include "granvisc/axisym/properties.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "granvisc/axisym/parallel.hpp"

namespace granvisc::axisym {

void validate(const Materials& m) {
    using rheology::detail::require;
    rheology::validate(m.sand);
    require(m.rho_air > 0 && std::isfinite(m.rho_air), "air.rho", m.rho_air, "> 0 kg/m^3");
    require(m.nu_air > 0 && std::isfinite(m.nu_air), "air.nu", m.nu_air, "> 0 m^2/s");
}

CornerStencil corner_shear(const Grid& g, int i, int j) {
    CornerStencil s;
    const int nr = g.nr, nz = g.nz;
    const double ih = 1.0 / g.h;
    if (i == 0) {  // on the axis: u = 0 and dw/dr = 0 (symmetry); the r-weight is 0 anyway
        s.fraction = 0;
        return s;
    }
    if (j == 0 || j == nz) s.fraction *= 0.5;
    if (i == nr) s.fraction *= 0.5;
    // du/dz
    if (i < nr) {
        if (j == 0) {
            s.t[s.n++] = {0, g.u(i, 0), 2.0 * ih};
        } else if (j == nz) {
            s.t[s.n++] = {0, g.u(i, nz - 1), -2.0 * ih};
        } else {
            s.t[s.n++] = {0, g.u(i, j), ih};
            s.t[s.n++] = {0, g.u(i, j - 1), -ih};
        }
    }
    // dw/dr
    if (g.w_free(j)) {
        if (i == nr) {
            s.t[s.n++] = {1, g.w(nr - 1, j), -2.0 * ih};
        } else {
            s.t[s.n++] = {1, g.w(i, j), ih};
            s.t[s.n++] = {1, g.w(i - 1, j), -ih};
        }
    }
    return s;
}

void Properties::resize(const Grid& g) {
    rho_u.assign(g.u_size(), 0.0);
    rho_w.assign(g.w_size(), 0.0);
    eta.assign(g.cells(), 0.0);
    eta_sand.assign(g.cells(), 0.0);
    eta_u.assign(g.u_size(), 0.0);
    eta_corner.assign(static_cast<std::size_t>(g.nr + 1) * (g.nz + 1), 0.0);
    gamma_corner.assign(eta_corner.size(), 0.0);
    for (auto* v : {&d_rr, &d_zz, &d_tt, &d_rz}) v->assign(g.cells(), 0.0);
}

void compute_strain_rate(const Grid& g, const std::vector<double>& u, const std::vector<double>& w, Properties& pr) {
    const int nr = g.nr;
    const std::ptrdiff_t nc = static_cast<std::ptrdiff_t>(pr.gamma_corner.size());
    parallel_for(nc, [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % (nr + 1)), j = static_cast<int>(k / (nr + 1));
        const CornerStencil s = corner_shear(g, i, j);
        double v = 0;
        for (int m = 0; m < s.n; ++m) v += s.t[m].coef * (s.t[m].component == 0 ? u[s.t[m].index] : w[s.t[m].index]);
        pr.gamma_corner[k] = v;
    });
    const double ih = 1.0 / g.h;
    parallel_for(static_cast<std::ptrdiff_t>(g.cells()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % nr), j = static_cast<int>(k / nr);
        const double ue = u[g.u(i + 1, j)], uw = u[g.u(i, j)];
        pr.d_rr[k] = (ue - uw) * ih;
        pr.d_zz[k] = (w[g.w(i, j + 1)] - w[g.w(i, j)]) * ih;
        pr.d_tt[k] = 0.5 * (ue + uw) / g.r_centre(i);
        pr.d_rz[k] =
            0.125 * (pr.gamma_corner[corner_index(g, i, j)] + pr.gamma_corner[corner_index(g, i + 1, j)] +
                     pr.gamma_corner[corner_index(g, i, j + 1)] + pr.gamma_corner[corner_index(g, i + 1, j + 1)]);
    });
}

void compute_density(const Grid& g, const std::vector<double>& alpha, const Materials& m, Properties& pr,
                     bool mass_weighted) {
    const int nr = g.nr, nz = g.nz;
    const double rs = m.sand.rho, ra = m.rho_air;
    auto rho = [&](double a) { return mixture(a, rs, ra); };
    parallel_for(static_cast<std::ptrdiff_t>(g.u_size()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % (nr + 1)), j = static_cast<int>(k / (nr + 1));
        const int il = i > 0 ? i - 1 : 0, ir = i < nr ? i : nr - 1;
        const double al = alpha[g.c(il, j)], ar = alpha[g.c(ir, j)];
        const double vl = mass_weighted ? g.r_centre(il) : 1.0, vr = mass_weighted ? g.r_centre(ir) : 1.0;
        pr.rho_u[k] = rho((vl * al + vr * ar) / (vl + vr));
    });
    parallel_for(static_cast<std::ptrdiff_t>(g.w_size()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % nr), j = static_cast<int>(k / nr);
        const double ab = alpha[g.c(i, j > 0 ? j - 1 : 0)], at = alpha[g.c(i, j < nz ? j : nz - 1)];
        pr.rho_w[k] = rho(0.5 * (ab + at));
    });
}

const rheology::NameTable<WallViscosity>& name_table(WallViscosity) {
    static const rheology::NameTable<WallViscosity> t{
        "wall viscosity", {{WallViscosity::cell_mean, "cell-mean"}, {WallViscosity::wall, "wall"}}};
    return t;
}

void compute_viscosity(const Grid& g, const std::vector<double>& alpha, const std::vector<double>& p,
                       const Materials& m, Properties& pr, WallViscosity wall) {
    const int nr = g.nr, nz = g.nz;
    const double eta_air = m.air_viscous_stress ? m.rho_air * m.nu_air : 0.0;
    const double rs = m.sand.rho;
    const rheology::ViscosityModel sand(m.sand);  // sin(phi), the MN cubic: once, not per cell
    // The sand cells through the kernel's vector loop (batch.hpp: sand.kinematic_viscosity's values,
    // several cells per instruction, mu(I) included), gathered block by block.
    const rheology::ViscosityBatch sand_cells(sand);
    const std::ptrdiff_t n_cells = static_cast<std::ptrdiff_t>(g.cells());
    constexpr std::ptrdiff_t block = 256;
    parallel_chunks(n_cells, 64, [&](int, std::ptrdiff_t begin, std::ptrdiff_t end) {
        rheology::Sym3 d[block];
        double pk[block], nu[block];
        std::ptrdiff_t at[block];
        for (std::ptrdiff_t k0 = begin; k0 < end; k0 += block) {
            const std::ptrdiff_t k1 = std::min(k0 + block, end);
            std::size_t n = 0;
            for (std::ptrdiff_t k = k0; k < k1; ++k) {
                pr.eta_sand[k] = 0.0;
                if (!(alpha[k] > 0)) continue;
                d[n] = cell_strain_rate(pr, static_cast<std::size_t>(k));
                pk[n] = p[k];
                at[n++] = k;
            }
            sand_cells(d, pk, nu, n);
            for (std::size_t i = 0; i < n; ++i) pr.eta_sand[at[i]] = rs * nu[i];
            for (std::ptrdiff_t k = k0; k < k1; ++k) pr.eta[k] = mixture(alpha[k], pr.eta_sand[k], eta_air);
        }
    });
    parallel_for(static_cast<std::ptrdiff_t>(pr.eta_corner.size()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % (nr + 1)), j = static_cast<int>(k / (nr + 1));
        double s = 0;
        int n = 0;
        for (int dj = -1; dj <= 0; ++dj)
            for (int di = -1; di <= 0; ++di) {
                const int ci = i + di, cj = j + dj;
                if (ci < 0 || ci >= nr || cj < 0 || cj >= nz) continue;
                s += pr.eta[g.c(ci, cj)];
                ++n;
            }
        pr.eta_corner[k] = s / n;
    });
    if (wall == WallViscosity::wall) {
        // the corners on the no-slip walls: the kernel at the wall's own strain rate and pressure.
        // cells: the two cells beside corner k (one in a boundary corner); next: the cell beyond
        // each, away from the wall, for the pressure's extrapolation (none: the cell's own)
        auto wall_corner = [&](std::size_t k, int ncells, const int(*cells)[2], const int(*next)[2]) {
            double a = 0, pw = 0, drr = 0, dzz = 0, dtt = 0;
            for (int e = 0; e < ncells; ++e) {
                const std::size_t c = g.c(cells[e][0], cells[e][1]);
                const int ni = next[e][0], nj = next[e][1];
                a += alpha[c];
                drr += pr.d_rr[c];
                dzz += pr.d_zz[c];
                dtt += pr.d_tt[c];
                if (ni >= 0 && ni < nr && nj >= 0 && nj < nz) {
                    // the wall-normal pressure gradient between the two cells shared in proportion
                    // to their densities (dp/dn = -rho (g + a).n in each): the half cell next to
                    // the wall carries its own density's share, so a layer thinner than a cell
                    // presses the base with its weight (3/2 p_1 - 1/2 p_2 where the density is
                    // uniform)
                    const std::size_t cn = g.c(ni, nj);
                    const double rc = mixture(alpha[c], rs, m.rho_air), rn = mixture(alpha[cn], rs, m.rho_air);
                    pw += p[c] + (p[c] - p[cn]) * rc / (rc + rn);
                } else {
                    pw += p[c];
                }
            }
            const int n = ncells;
            a /= n;
            pw = std::max(0.0, pw / n);
            const rheology::Sym3 d{drr / n, dtt / n, dzz / n, 0.0, 0.5 * pr.gamma_corner[k], 0.0};
            // pw is the mean normal stress on the corner's wall segment, carried by the share of it
            // that the sand covers (the air's part is negligible): the sand's own pressure there is
            // pw / a, and a eta_s(pw / a) gives the segment Coulomb's mu pw whatever the sand's
            // shape in the cell (a layer of thickness a h on the base, or a column over a of it).
            // eta_s(pw) would count the fraction twice: a layer of thickness a h would slide at
            // a mu g.
            // Where a is a trace (subnormal: the VOF's remainder) pw / a overflows: the sand's
            // pressure is then beyond every finite one, its viscosity the cap, and a eta_s
            // vanishes with a (the kernel's mu(I) at p = inf would be 0 inf, NaN).
            const double ps = pw / a;
            const double es = !(a > 0)            ? 0.0
                              : std::isfinite(ps) ? rs * sand.kinematic_viscosity(d, ps)
                                                  : rs * m.sand.nu_max;
            pr.eta_corner[k] = mixture(a, es, eta_air);
        };
        if (!g.w_free(0))  // the base: corners (i, 0), i = 1..nr
            parallel_for(nr, [&](std::ptrdiff_t q) {
                const int i = static_cast<int>(q) + 1;
                const int cells[2][2] = {{i - 1, 0}, {i, 0}}, next[2][2] = {{i - 1, 1}, {i, 1}};
                wall_corner(corner_index(g, i, 0), i < nr ? 2 : 1, cells, next);
            });
        // the outer wall: corners (nr, j), j = 1..nz-1 between two cells, and its ends where it meets
        // an open boundary, (nr, nz) at the top and (nr, 0) at an open base, beside one cell (a
        // wall base's corner (nr, 0) is done above). All of the wall, so that a flow that is
        // uniform along it (a pipe) stays so.
        const int j0 = g.w_free(0) ? 0 : 1;
        parallel_for(nz + 1 - j0, [&](std::ptrdiff_t q) {
            const int j = static_cast<int>(q) + j0;
            if (j == 0 || j == nz) {
                const int jc = j == 0 ? 0 : nz - 1;
                const int cells[1][2] = {{nr - 1, jc}}, next[1][2] = {{nr - 2, jc}};
                wall_corner(corner_index(g, nr, j), 1, cells, next);
                return;
            }
            const int cells[2][2] = {{nr - 1, j - 1}, {nr - 1, j}}, next[2][2] = {{nr - 2, j - 1}, {nr - 2, j}};
            wall_corner(corner_index(g, nr, j), 2, cells, next);
        });
    }
    parallel_for(static_cast<std::ptrdiff_t>(g.u_size()), [&](std::ptrdiff_t k) {
        const int i = static_cast<int>(k % (nr + 1)), j = static_cast<int>(k / (nr + 1));
        if (i == 0 || i == nr) {
            pr.eta_u[k] = 0;
            return;
        }
        pr.eta_u[k] = 0.5 * (pr.eta[g.c(i - 1, j)] + pr.eta[g.c(i, j)]);
    });
}

}  // namespace granvisc::axisym
