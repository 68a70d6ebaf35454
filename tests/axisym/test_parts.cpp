// granvisc axisym: the parts of the solver against exact properties.
//   - PLIC: line_constant inverts line_area;
//   - the viscous matrix is symmetric, and zero for rigid vertical translation away from walls;
//   - the fixed-width (ELL) copy of a matrix gives the CSR's products bit for bit;
//   - multigrid-CG, Jacobi-CG and the direct LDLT solve give the same pressure;
//   - the multigrid's cycle (V, W on the finest levels, W) is a symmetric preconditioner, and each
//     level of W takes CG no more iterations to the same solution;
//   - runout of a synthetic profile, the sand beyond it; dissipation of simple shear lies at theta = 0;
//   - the well-posedness shares of cells with known inertial numbers (Jop et al.'s mu(I), the
//     regularised law, a law ill-posed at every I);
//   - deposit differences of cones whose radius differs by 2%, and of a local bump;
//   - the busy-core sample behind --threads 0 sees a thread that spins; parallel_for runs on
//     the threads set_threads asks for, and outside OpenMP on one thread or below its threshold;
//   - a layer thinner than a cell gets the base friction mu rho_s g s of its own weight; a trace
//     of sand (alpha subnormal) a finite corner viscosity under every friction law;
//   - the base's shear stress of sliding sand: Coulomb's mu p_wall with the "wall" rule, up to
//     2x that with "cell-mean".
#include <catch2/catch.hpp>
#include <omp.h>

#include <cmath>
#include <atomic>
#include <random>
#include <set>
#include <thread>
#include <vector>

#include "granvisc/axisym/diagnostics.hpp"
#include "granvisc/axisym/linear_solver.hpp"
#include "granvisc/axisym/momentum.hpp"
#include "granvisc/axisym/multigrid.hpp"
#include "granvisc/axisym/parallel.hpp"
#include "granvisc/axisym/projection.hpp"
#include "granvisc/axisym/threads.hpp"
#include "granvisc/axisym/vof.hpp"
#include "granvisc/rheology/well_posedness.hpp"
#include "helpers.hpp"

using namespace granvisc::axisym;

TEST_CASE("PLIC line constant inverts the cut area", "[axisym][vof]") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1), c01(0, 1);
    for (int n = 0; n < 2000; ++n) {
        const double nx = u(rng), ny = u(rng), c = c01(rng);
        const double a = line_constant(nx, ny, c);
        CHECK(line_area(nx, ny, a) == Approx(c).margin(1e-12));
    }
}

namespace {
/// Properties of a random mixture (alpha in [0, 1]) under a uniform pressure, sheared by random
/// velocities (u inside the domain, w everywhere).
Properties random_properties(const Grid& g, unsigned seed, double pressure, std::mt19937& rng) {
    rng.seed(seed);
    std::uniform_real_distribution<double> a01(0, 1);
    std::vector<double> alpha(g.cells()), p(g.cells(), pressure);
    for (double& a : alpha) a = a01(rng);
    std::vector<double> u(g.u_size(), 0.0), w(g.w_size(), 0.0);
    for (std::size_t k = 0; k < u.size(); ++k) {
        const int i = static_cast<int>(k % (g.nr + 1));
        if (i > 0 && i < g.nr) u[k] = a01(rng) - 0.5;
    }
    for (double& v : w) v = a01(rng) - 0.5;
    const Materials m = test::paper_materials();
    Properties pr;
    pr.resize(g);
    compute_density(g, alpha, m, pr);
    compute_strain_rate(g, u, w, pr);
    compute_viscosity(g, alpha, p, m, pr);
    return pr;
}

/// The momentum matrix of random properties on g, with the generator that made them for more draws.
struct RandomMomentum {
    Grid g;
    std::mt19937 rng;
    Properties pr;
    Momentum mom;
    RandomMomentum(const Grid& grid, unsigned seed, double pressure)
        : g(grid), pr(random_properties(g, seed, pressure, rng)), mom(g, LinearSolverOptions{}) {}
    double centred() { return std::uniform_real_distribution<double>(-0.5, 0.5)(rng); }
};
}  // namespace

TEST_CASE("viscous matrix is symmetric and positive semi-definite", "[axisym][momentum]") {
    RandomMomentum rm(Grid{6, 5, 0.1, BaseBoundary::open}, 3, 1000.0);
    const Csr& a = rm.mom.assemble(rm.pr, 1.0, false);
    for (int i = 0; i < a.n; ++i)
        for (std::int64_t k = a.ptr[i]; k < a.ptr[i + 1]; ++k) {
            const std::int64_t t = a.position(a.col[k], i);
            REQUIRE(t >= 0);
            CHECK(a.val[t] == Approx(a.val[k]).epsilon(1e-12));
        }
    // x^T A x >= 0 for random x
    std::vector<double> x(a.n), y(a.n);
    for (int rep = 0; rep < 20; ++rep) {
        for (double& v : x) v = rm.centred();
        multiply(a, x.data(), y.data());
        double q = 0;
        for (int i = 0; i < a.n; ++i) q += x[i] * y[i];
        CHECK(q >= 0);
    }
}

TEST_CASE("viscous matrix: a rigid vertical translation dissipates only at the outer wall", "[axisym][momentum]") {
    // u = 0, w = W everywhere: D = 0 in every cell and at every corner off the outer wall, whose
    // no-slip ghost gives dw/dr = -2 W / h. So A x vanishes in every row but the w-rows of the
    // last column, and x^T A x is the wall's dissipation sum_j eta_corner (2 W / h)^2 V_corner.
    RandomMomentum rm(Grid{6, 5, 0.1, BaseBoundary::open}, 5, 700.0);
    const Grid& g = rm.g;
    const Csr& a = rm.mom.assemble(rm.pr, 1.0, false);
    const double W = 0.37;
    std::vector<double> x(a.n, 0.0), y(a.n);
    for (std::size_t k = 0; k < g.w_size(); ++k)
        if (rm.mom.w_id()[k] >= 0) x[rm.mom.w_id()[k]] = W;
    multiply(a, x.data(), y.data());
    double scale = 0;  // the size of a row's terms: |diagonal| W
    for (int r = 0; r < a.n; ++r) scale = std::max(scale, std::fabs(a.val[a.diag[r]]) * W);
    int wall_rows = 0;
    for (std::size_t k = 0; k < g.u_size(); ++k)
        if (rm.mom.u_id()[k] >= 0) CHECK(std::fabs(y[rm.mom.u_id()[k]]) <= 1e-12 * scale);
    for (std::size_t k = 0; k < g.w_size(); ++k) {
        const int id = rm.mom.w_id()[k];
        if (id < 0) continue;
        if (static_cast<int>(k % g.nr) < g.nr - 1) {
            CHECK(std::fabs(y[id]) <= 1e-12 * scale);
        } else {
            CHECK(y[id] > 0);  // the wall drags against the motion
            ++wall_rows;
        }
    }
    CHECK(wall_rows == g.nz + 1);
    double q = 0, wall = 0;
    for (int r = 0; r < a.n; ++r) q += x[r] * y[r];
    for (int j = 0; j <= g.nz; ++j) {
        const CornerStencil s = corner_shear(g, g.nr, j);
        const double v = g.r_face(g.nr) * g.h * g.h * s.fraction;
        wall += rm.pr.eta_corner[corner_index(g, g.nr, j)] * std::pow(2.0 * W / g.h, 2) * v;
    }
    CHECK(q == Approx(wall).epsilon(1e-12));
}

TEST_CASE("fixed-width rows give the CSR's products bit for bit", "[axisym][linear]") {
    // the momentum matrix: rows of 4 to 9 entries (walls and axis drop neighbours), so the
    // ELL copy pads; padding must change no sum
    RandomMomentum rm(Grid{7, 6, 0.1, BaseBoundary::wall}, 11, 800.0);
    const Csr& a = rm.mom.assemble(rm.pr, 1e-3, true);
    const Ell e = Ell::from(a);
    int shortest = e.width;
    for (int i = 0; i < a.n; ++i) shortest = std::min(shortest, static_cast<int>(a.ptr[i + 1] - a.ptr[i]));
    CHECK(e.width == 9);
    CHECK(shortest < e.width);  // padding is exercised
    std::vector<double> x(a.n), b(a.n), y1(a.n), y2(a.n), r(a.n);
    for (double& v : x) v = rm.centred();
    for (double& v : b) v = rm.centred();
    multiply(a, x.data(), y1.data());
    multiply(e, x.data(), y2.data());
    for (int i = 0; i < a.n; ++i) REQUIRE(y1[i] == y2[i]);
    residual(e, b.data(), x.data(), r.data());
    for (int i = 0; i < a.n; ++i) REQUIRE(r[i] == b[i] - y1[i]);
    const double xy = multiply_dot(e, x.data(), y2.data());
    CHECK(xy == parallel_sum(a.n, [&](std::ptrdiff_t k) { return x[k] * y1[k]; }));
    // new values on the same pattern
    const Csr& a2 = rm.mom.assemble(rm.pr, 1e-4, true);
    Ell e2 = e;
    e2.assign_values(a2);
    multiply(a2, x.data(), y1.data());
    multiply(e2, x.data(), y2.data());
    for (int i = 0; i < a.n; ++i) REQUIRE(y1[i] == y2[i]);
}

TEST_CASE("multigrid-CG, Jacobi-CG and LDLT give the same pressure", "[axisym][linear]") {
    set_threads(1);
    Grid g{40, 24, 0.005, BaseBoundary::wall};
    Materials m = test::paper_materials();
    std::vector<double> alpha(g.cells(), 0.0);
    for (int j = 0; j < 12; ++j)
        for (int i = 0; i < 20; ++i) alpha[g.c(i, j)] = 1.0;  // a column: a 1430:1 density jump
    Properties pr;
    pr.resize(g);
    compute_density(g, alpha, m, pr);
    std::vector<std::vector<double>> p;
    for (Preconditioner pc : {Preconditioner::multigrid, Preconditioner::jacobi, Preconditioner::ldlt}) {
        LinearSolverOptions o;
        o.preconditioner = pc;
        o.rel_tol = 1e-12;
        o.max_iterations = 5000;
        Projection proj(g, o);
        std::vector<double> q(g.cells(), 0.0);
        const SolveStats st = proj.hydrostatic(pr, 9.81, q);
        CHECK(st.converged);
        p.push_back(q);
    }
    double pmax = 0;
    for (double v : p[2]) pmax = std::max(pmax, std::fabs(v));
    for (std::size_t k = 0; k < g.cells(); ++k) {
        CHECK(std::fabs(p[0][k] - p[2][k]) < 1e-8 * pmax);
        CHECK(std::fabs(p[1][k] - p[2][k]) < 1e-8 * pmax);
    }
}

TEST_CASE("the multigrid cycle is symmetric, and W on more levels takes no more CG iterations", "[axisym][linear]") {
    // the coupled viscous system of random sand and air under 800 Pa: viscosity jumps of many
    // decades, the system the W levels are for
    set_threads(1);
    RandomMomentum rm(Grid{64, 48, 0.005, BaseBoundary::wall}, 3, 800.0);
    const Grid& g = rm.g;
    const Csr& a = rm.mom.assemble(rm.pr, 1.0, true);  // a long step: the viscous part dominates
    std::vector<UnknownKey> keys(a.n);
    for (std::size_t k = 0; k < g.u_size(); ++k)
        if (rm.mom.u_id()[k] >= 0)
            keys[rm.mom.u_id()[k]] = {0, static_cast<int>(k % (g.nr + 1)), static_cast<int>(k / (g.nr + 1))};
    for (std::size_t k = 0; k < g.w_size(); ++k)
        if (rm.mom.w_id()[k] >= 0) keys[rm.mom.w_id()[k]] = {1, static_cast<int>(k % g.nr), static_cast<int>(k / g.nr)};
    std::vector<double> b(a.n), r1(a.n), r2(a.n);
    for (double& v : b) v = rm.centred();
    for (double& v : r1) v = rm.centred();
    for (double& v : r2) v = rm.centred();
    std::vector<double> x_ref;
    int last_iterations = 1 << 30, levels = 0;
    for (int w_levels : {0, 1, 2, 99}) {
        LinearSolverOptions o;
        o.w_levels = w_levels;
        o.smoothing_sweeps = 2;
        o.coarse_scale = 1.3;
        StructuredMultigrid mg(a, keys, o);
        mg.update(a);
        levels = mg.levels();
        // symmetric: r2 . M^-1 r1 = r1 . M^-1 r2, in the grid layout
        std::vector<double> v1(mg.size(), 0.0), v2(mg.size(), 0.0), z1(mg.size()), z2(mg.size());
        mg.gather(r1.data(), v1.data());
        mg.gather(r2.data(), v2.data());
        mg.apply(v1.data(), z1.data());
        mg.apply(v2.data(), z2.data());
        double d12 = 0, d21 = 0, d11 = 0, d22 = 0;
        for (std::size_t k = 0; k < mg.size(); ++k) {
            d12 += v2[k] * z1[k];
            d21 += v1[k] * z2[k];
            d11 += v1[k] * z1[k];
            d22 += v2[k] * z2[k];
        }
        CHECK(d11 > 0);
        CHECK(d22 > 0);
        CHECK(std::fabs(d12 - d21) <= 1e-5 * std::sqrt(d11 * d22));  // up to the smoother's float copies
        // CG to 1e-10: the same solution, and no more iterations for more W levels
        o.rel_tol = 1e-10;
        LinearSolver cg(a, keys, o);
        std::vector<double> x(a.n, 0.0);
        const SolveStats st = cg.solve(a, b, x);
        REQUIRE(st.converged);
        CHECK(st.iterations <= last_iterations);
        last_iterations = st.iterations;
        if (x_ref.empty()) x_ref = x;
        double dx = 0, xm = 0;
        for (int k = 0; k < a.n; ++k) {
            dx = std::max(dx, std::fabs(x[k] - x_ref[k]));
            xm = std::max(xm, std::fabs(x_ref[k]));
        }
        CHECK(dx <= 1e-6 * xm);
    }
    CHECK(levels >= 4);  // W on 1, 2 and all levels differ
}

TEST_CASE(
    "deposit difference: a cone 2% wider moves each contour by 2%, a bump only the volume, equal deposits nothing",
    "[axisym][diagnostics]") {
    Grid g{100, 4, 0.005, BaseBoundary::wall};
    const double H = 0.1, R = 0.3;
    std::vector<double> ref(g.nr), wide(g.nr), same(g.nr);
    for (int i = 0; i < g.nr; ++i) {
        const double r = g.r_centre(i);
        ref[i] = std::max(0.0, H * (1 - r / R));
        wide[i] = std::max(0.0, H * (1 - r / (1.02 * R)));
    }
    // linear profiles: the interpolated contours are exact, so every radius moves by 2% (levels
    // whose crossing lies between two unclipped columns)
    const DepositDifference d = deposit_difference(g, ref, wide, 3e-3, 0.0, {0.005, 0.01, 0.02});
    CHECK(d.runout == Approx(0.02).epsilon(1e-9));
    REQUIRE(d.contours.size() == 3);
    for (double c : d.contours) CHECK(c == Approx(0.02).epsilon(1e-9));
    // volume moved: int |h - h_ref| r dr over int h_ref r dr, by the midpoint sums the function uses
    double num = 0, den = 0;
    for (int i = 0; i < g.nr; ++i) {
        num += std::fabs(wide[i] - ref[i]) * g.r_centre(i);
        den += ref[i] * g.r_centre(i);
    }
    CHECK(d.volume == Approx(num / den).epsilon(1e-12));
    CHECK(d.volume == Approx(1.02 * 1.02 - 1).epsilon(0.02));  // a cone 2% wider holds 1.02^2 - 1 more
    // a bump of 1 mm on one column inside the body: no contour moves, the volume share is exact
    std::vector<double> bump = ref;
    bump[10] += 1e-3;
    const DepositDifference b = deposit_difference(g, ref, bump, 1e-3, 0.0, {0.005});
    CHECK(b.runout == 0.0);
    CHECK(b.contours[0] == 0.0);
    CHECK(b.volume == Approx(1e-3 * g.r_centre(10) / den).epsilon(1e-12));
    CHECK(b.height == Approx(1e-3 / ref[0]).epsilon(1e-12));
    const DepositDifference z = deposit_difference(g, ref, ref, 1e-3, 0.0, {0.005});
    CHECK(z.runout == 0.0);
    CHECK(z.volume == 0.0);
    CHECK(z.height == 0.0);
    CHECK_THROWS_AS(deposit_difference(g, ref, std::vector<double>(3, 0.0), 1e-3, 0.0, {}), std::invalid_argument);
    // nothing to compare with: a level no column reaches, an empty reference -> NaN, not inf
    const DepositDifference high = deposit_difference(g, ref, wide, 3e-3, 0.0, {2 * H});
    CHECK(std::isnan(high.contours[0]));
    const std::vector<double> empty(g.nr, 0.0);
    const DepositDifference e = deposit_difference(g, empty, ref, 3e-3, 0.0, {0.005});
    CHECK(std::isnan(e.runout));
    CHECK(std::isnan(e.volume));
    CHECK(std::isnan(e.height));
    CHECK(std::isnan(e.contours[0]));
}

TEST_CASE("the well-posedness shares count the sand cells by their known inertial numbers", "[axisym][diagnostics]") {
    namespace rh = granvisc::rheology;
    rh::ViscosityParams sand;                   // nu_max 1 m^2/s, rho 1430: the cap at eta = 1430 Pa s
    sand.friction.law = rh::FrictionLaw::mu_i;  // Jop et al.: well-posed for 0.0198 < I < 0.852
    sand.friction.grain_diameter = 0.5e-3;
    sand.friction.rho_s = 2500.0;  // I = 2 ||D|| d / sqrt(p / rho_s) = 0.05 ||D|| / sqrt(p)
    const double i1 = rh::well_posed_i1n(sand.friction), i2 = rh::well_posed_i2n(sand.friction);
    CHECK(std::fabs(rh::well_posedness_coefficient(sand.friction, i2)) < 1e-9);  // a root of C
    CHECK(rh::well_posedness_coefficient(sand.friction, 0.99 * i2) < 0);
    CHECK(rh::well_posedness_coefficient(sand.friction, 1.01 * i2) > 0);
    REQUIRE(i1 == Approx(0.0198).epsilon(0.02));
    REQUIRE(i2 == Approx(0.852).epsilon(0.01));
    // p = 100 Pa: I = 0.005 ||D||. Cells: air; at rest (||D|| = 0, and at the cap); I = 1e-3
    // (ill-posed, below I_1^N), 0.1 and 0.3 (well-posed), 5 (ill-posed, above I_2^N); and
    // ||D|| > 0 at p = 0, I = inf (ill-posed, above)
    const std::vector<double> alpha = {0.2, 1, 0.9, 1, 1, 1, 0.6, 1};
    const std::vector<double> norm_d = {20, 0, 1e-3, 0.2, 20, 60, 1000, 5};
    const std::vector<double> p = {100, 100, 100, 100, 100, 100, 100, 0};
    const std::vector<double> eta = {1, 1430, 1430, 1, 1, 1, 1, 0};
    const WellPosedShares w = well_posed_shares(sand, alpha, norm_d, p, eta, 0.5);
    CHECK(w.sand_cells == 7);
    CHECK(w.at_rest == Approx(2.0 / 7));
    CHECK(w.well_posed == Approx(2.0 / 7));
    CHECK(w.ill_posed == Approx(3.0 / 7));
    CHECK(w.ill_posed_low == Approx(1.0 / 7));
    CHECK(w.ill_posed_high == Approx(2.0 / 7));
    CHECK(w.below_i1n == Approx(1.0 / 7));
    CHECK(w.i_1n == i1);
    CHECK(w.i_2n == i2);
    CHECK(w.i_median == Approx(0.3));  // of 1e-3, 0.1, 0.3, 5, inf

    // the regularised law: below I_1^N its low branch is well-posed (alpha = 1.9), so the cell at
    // I = 1e-3 lies below I_1^N but is not ill-posed
    rh::ViscosityParams reg = sand;
    reg.friction.law = rh::FrictionLaw::mu_i_regularised;
    reg.friction.i_1n = rh::well_posed_i1n(reg.friction);
    const WellPosedShares wr = well_posed_shares(reg, alpha, norm_d, p, eta, 0.5);
    CHECK(wr.below_i1n == Approx(1.0 / 7));
    CHECK(wr.ill_posed_low == 0.0);
    CHECK(wr.at_rest == Approx(2.0 / 7));
    CHECK(wr.ill_posed == Approx(wr.ill_posed_high));

    // the paper's mu_s = sin 36.5 deg with Jop et al.'s mu_2 - mu_s: C > 0 at every I, so every
    // flowing cell is ill-posed and there is no range to split by
    rh::ViscosityParams steep = sand;
    steep.friction.mu_s = std::sin(36.5 * rh::pi / 180);
    steep.friction.mu_2 = steep.friction.mu_s + (0.643 - 0.382);
    const WellPosedShares ws = well_posed_shares(steep, alpha, norm_d, p, eta, 0.5);
    CHECK(ws.ill_posed == Approx(5.0 / 7));
    CHECK(ws.well_posed == Approx(0.0).margin(1e-15));
    CHECK(std::isnan(ws.i_1n));
    CHECK(std::isnan(ws.ill_posed_low));

    rh::ViscosityParams constant = sand;
    constant.friction.law = rh::FrictionLaw::constant;
    CHECK_THROWS_WITH(well_posed_shares(constant, alpha, norm_d, p, eta, 0.5), Catch::Contains("constant"));
}

TEST_CASE("runout is where h falls below the threshold, a ring's outer front, and simple shear dissipates at theta = 0",
          "[axisym][diagnostics]") {
    Grid g{10, 4, 0.01, BaseBoundary::wall};
    std::vector<double> h = {0.05, 0.05, 0.04, 0.03, 0.02, 0.002, 0.0, 0.0, 0.0, 0.0};
    // h falls below 1 mm between r = 0.055 (2 mm) and r = 0.065 (0)
    CHECK(runout_radius(g, h, 1e-3) == Approx(0.055 + 0.5 * 0.01));
    // a ring deposit that starts away from the axis
    std::vector<double> ring = {0.0, 0.0, 0.02, 0.03, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    CHECK(runout_radius(g, ring, 1e-3) == Approx(0.035 + (0.03 - 0.001) / 0.03 * 0.01));
    // a ring whose inner deposit reached the axis: the outer front counts, from r_start outward
    std::vector<double> both = {0.01, 0.005, 0.0, 0.0, 0.02, 0.03, 0.01, 0.0, 0.0, 0.0};
    CHECK(runout_radius(g, both, 1e-3) == Approx(0.015 + (0.005 - 0.001) / 0.005 * 0.01));
    CHECK(runout_radius(g, both, 1e-3, 0.03) == Approx(0.065 + (0.01 - 0.001) / 0.01 * 0.01));
    // the sand beyond the runout: a droplet of 3 mm in the column at r = 0.085 m, beyond the front
    // at 0.06 m; the share of the r-weighted volume (columns' r_i = 0.005 + 0.01 i)
    std::vector<double> thrown = h;
    thrown[8] = 0.003;
    double total = 0;
    for (int i = 0; i < g.nr; ++i) total += thrown[i] * g.r_centre(i);
    CHECK(sand_beyond(g, thrown, runout_radius(g, thrown, 1e-3)) == Approx(0.003 * 0.085 / total));
    CHECK(sand_beyond(g, h, runout_radius(g, h, 1e-3)) == 0.0);       // nothing beyond the front
    CHECK(sand_beyond(g, std::vector<double>(10, 0.0), 0.0) == 0.0);  // no sand

    // simple shear w = gamma r: theta = 0 everywhere away from the axis
    set_threads(1);
    Grid s{8, 8, 0.01, BaseBoundary::open};
    Materials m = test::paper_materials();
    SolverOptions o;
    Simulation sim(s, m, o, std::vector<double>(s.cells(), 1.0));
    std::vector<double> u(s.u_size(), 0.0), w(s.w_size(), 0.0), p(s.cells(), 500.0);
    for (std::size_t k = 0; k < w.size(); ++k) w[k] = 2.0 * s.r_centre(static_cast<int>(k % s.nr));
    sim.set_state(std::vector<double>(s.cells(), 1.0), u, w, p, 0.0);
    DissipationHistogram d;
    d.reset(12);
    d.accumulate(sim, 1e-3, DiagnosticParams{});
    CHECK(d.total() > 0);
    CHECK(d.fraction_within(5.0) == Approx(1.0));
}

TEST_CASE("the wall rule gives sliding sand the base's Coulomb friction, the cell mean up to twice it",
          "[axisym][properties][wall]") {
    // sand 8 cm deep sliding over the base at 0.5 m/s (a plug on a shear zone of one cell), at
    // hydrostatic pressure: the base's shear stress eta_corner (2 u / h) against mu p_wall,
    // p_wall = rho_s g H the weight above the base
    const Grid g{30, 12, 0.01, BaseBoundary::wall};
    const Materials m = test::paper_materials();
    const double H = 0.08, rho = m.sand.rho, grav = 9.81, U = 0.5;
    std::vector<double> alpha(g.cells(), 0.0), p(g.cells(), 0.0), u(g.u_size(), 0.0), w(g.w_size(), 0.0);
    for (int j = 0; j < g.nz; ++j)
        for (int i = 0; i < g.nr; ++i)
            if (g.z_centre(j) < H) {
                alpha[g.c(i, j)] = 1.0;
                p[g.c(i, j)] = rho * grav * (H - g.z_centre(j));
                if (i > 0) u[g.u(i, j)] = U;
            }
    for (int j = 0; j < g.nz; ++j) u[g.u(g.nr, j)] = 0.0;  // the outer wall
    const double mu = granvisc::rheology::ViscosityModel(m.sand).constant_mu();
    const double coulomb = mu * rho * grav * H;
    for (WallViscosity rule : {WallViscosity::wall, WallViscosity::cell_mean}) {
        Properties pr;
        pr.resize(g);
        compute_strain_rate(g, u, w, pr);
        compute_viscosity(g, alpha, p, m, pr, rule);
        double lo = 1e300, hi = 0;
        for (int i = 10; i < g.nr - 2; ++i) {  // r > 0.1 m: the hoop rate u / r is < 5% of 2 u / h
            const std::size_t k = corner_index(g, i, 0);
            const double tau = pr.eta_corner[k] * pr.gamma_corner[k];
            lo = std::min(lo, tau / coulomb);
            hi = std::max(hi, tau / coulomb);
        }
        INFO(granvisc::rheology::name_of(rule) << ": base stress / (mu p_wall) in [" << lo << ", " << hi << "]");
        if (rule == WallViscosity::wall) {
            CHECK(hi <= 1.0 + 1e-12);  // never above the yield stress of the wall's own tensor
            CHECK(lo > 0.99);          // and at it, the hoop rate aside
        } else {
            // the cells' mean shear rate is about half the wall's (less the hoop rate), their
            // pressure a half cell lower: close to twice Coulomb's friction
            CHECK(lo > 1.8);
            CHECK(hi < 2.0);
        }
    }
}

TEST_CASE("a sand layer thinner than a cell gets the base's Coulomb friction of its weight",
          "[axisym][properties][wall]") {
    // a layer of thickness s = a h in the base row (alpha = a), air above, sliding at 0.5 m/s at
    // the discrete hydrostatic pressure of the projection (p_1 = 0 in the air row above, p_0 = p_1
    // + g h (rho_0 + rho_1) / 2): the base's stress against mu rho_s g s, the weight of the layer.
    // Counting the fraction once in the pressure and again in the mixture (a eta_s(p_wall)), with
    // the linear extrapolation 3/2 p_0 - 1/2 p_1, gives about 3/4 a of it: 0.22 at a = 0.3
    const Grid g{30, 6, 0.01, BaseBoundary::wall};
    const Materials m = test::paper_materials();
    const double rho = m.sand.rho, grav = 9.81, U = 0.5;
    const double mu = granvisc::rheology::ViscosityModel(m.sand).constant_mu();
    for (double a : {0.1, 0.3, 0.6}) {
        std::vector<double> alpha(g.cells(), 0.0), p(g.cells(), 0.0), u(g.u_size(), 0.0), w(g.w_size(), 0.0);
        const double rho0 = a * rho + (1 - a) * m.rho_air, rho1 = m.rho_air;
        for (int i = 0; i < g.nr; ++i) {
            alpha[g.c(i, 0)] = a;
            p[g.c(i, 0)] = grav * g.h * 0.5 * (rho0 + rho1);
            if (i > 0) u[g.u(i, 0)] = U;
        }
        Properties pr;
        pr.resize(g);
        compute_strain_rate(g, u, w, pr);
        compute_viscosity(g, alpha, p, m, pr, WallViscosity::wall);
        const double coulomb = mu * rho * grav * a * g.h;
        double lo = 1e300, hi = 0;
        for (int i = 10; i < g.nr - 2; ++i) {  // r > 0.1 m: the hoop rate u / r is small
            const std::size_t k = corner_index(g, i, 0);
            const double tau = pr.eta_corner[k] * pr.gamma_corner[k];
            lo = std::min(lo, tau / coulomb);
            hi = std::max(hi, tau / coulomb);
        }
        INFO("alpha " << a << ": base stress / (mu rho_s g a h) in [" << lo << ", " << hi << "]");
        CHECK(lo > 0.97);  // the air's weight in p_0 adds (rho_a / (a rho_s)) / 2, the hoop rate takes
        CHECK(hi < 1.01);
    }
}

TEST_CASE("a trace of sand at the wall (alpha subnormal) gives a finite corner viscosity under every law",
          "[axisym][properties][wall]") {
    // the base row holds a trace of sand under a pressure of 0.56 Pa, sheared at the base: the
    // wall rule's sand pressure p_wall / alpha overflows for a subnormal alpha. The corner's
    // viscosity must stay finite, within alpha rho_s nu_max of the air's, for every friction law
    // (mu(I) at an infinite pressure is 0 inf in the kernel; the regularised law blew up so)
    using granvisc::rheology::FrictionLaw;
    const Grid g{12, 4, 0.01, BaseBoundary::wall};
    for (FrictionLaw law : {FrictionLaw::constant, FrictionLaw::mu_i, FrictionLaw::mu_i_regularised}) {
        Materials m = test::paper_materials();
        m.sand.friction.law = law;
        if (law == FrictionLaw::mu_i_regularised)
            m.sand.friction.i_1n = granvisc::rheology::well_posed_i1n(m.sand.friction);
        const double eta_air = m.rho_air * m.nu_air;
        for (double a : {1.5e-309, 4.9e-324, 1e-300, 1e-12}) {
            std::vector<double> alpha(g.cells(), 0.0), p(g.cells(), 0.0), u(g.u_size(), 0.0), w(g.w_size(), 0.0);
            for (int i = 0; i < g.nr; ++i) {
                alpha[g.c(i, 0)] = a;
                p[g.c(i, 0)] = 0.56;
                if (i > 0) u[g.u(i, 0)] = 0.5;
            }
            Properties pr;
            pr.resize(g);
            compute_strain_rate(g, u, w, pr);
            compute_viscosity(g, alpha, p, m, pr, WallViscosity::wall);
            for (int i = 1; i <= g.nr; ++i) {
                const double e = pr.eta_corner[corner_index(g, i, 0)];
                INFO(granvisc::rheology::name_of(law) << ", alpha " << a << ", corner " << i << ": eta " << e);
                REQUIRE(std::isfinite(e));
                CHECK(e >= 0.0);
                CHECK(e <= eta_air + a * m.sand.rho * m.sand.nu_max * (1 + 1e-12));
            }
        }
    }
}

TEST_CASE("the busy-core sample behind --threads 0 sees a spinning thread", "[axisym][threads]") {
    const double cpus = static_cast<double>(std::max(1u, std::thread::hardware_concurrency()));
    const double idle = busy_cores_sampled();
    REQUIRE(std::isfinite(idle));  // Linux has /proc/stat
    CHECK(idle >= 0.0);
    CHECK(idle <= cpus);
    std::atomic<bool> stop{false};
    std::thread spin([&] {
        volatile double x = 1;
        while (!stop.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
    });
    const double busy = busy_cores_sampled();  // every window holds the whole spinning core
    stop = true;
    spin.join();
    CHECK(busy >= 0.5);
    CHECK(busy <= cpus);
    const int n = set_threads(0);
    CHECK(n >= 1);
    CHECK(n <= static_cast<int>(cpus));
    set_threads(1);
}

TEST_CASE("parallel_for runs on the threads set_threads asks for, and below its threshold on one",
          "[axisym][threads]") {
    // The bitwise 1-versus-2-threads comparisons mean something only if 2 threads really run the
    // module's loops (OMP_NUM_THREADS=1 is set for these tests; set_threads overrides it).
    auto distinct_threads = [](std::ptrdiff_t n) {
        std::vector<std::thread::id> who(static_cast<std::size_t>(n));
        parallel_for(n, [&](std::ptrdiff_t k) {
            volatile double x = 0;
            for (int j = 0; j < 200; ++j) x = x + 1e-9 * j;  // long enough for both threads to take part
            who[static_cast<std::size_t>(k)] = std::this_thread::get_id();
        });
        std::set<std::thread::id> ids(who.begin(), who.end());
        return ids.size();
    };
    // Whether the loop's body ran inside an OpenMP region (omp_get_level counts inactive ones too:
    // a region of one thread, or with a false if clause, still ends in libgomp's barrier and its
    // futex system call, parallel.hpp)
    auto in_region = [](std::ptrdiff_t n) {
        int level = 0;
        parallel_for(n, [&](std::ptrdiff_t k) {
            if (k == 0) level = omp_get_level();
        });
        return level > 0;
    };
    set_threads(2);
    CHECK(distinct_threads(4 * kParallelThreshold) == 2);  // static schedule: each thread a half
    CHECK(distinct_threads(kParallelThreshold - 1) == 1);
    CHECK(in_region(4 * kParallelThreshold));
    CHECK_FALSE(in_region(kParallelThreshold - 1));  // below the threshold: a plain loop
    set_threads(1);
    CHECK(distinct_threads(4 * kParallelThreshold) == 1);
    CHECK_FALSE(in_region(4 * kParallelThreshold));  // one thread: a plain loop, however long
}
