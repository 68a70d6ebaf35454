// tests/solver1d: the depth profiles a run keeps per station (layer.hpp, Station) and the step
// hook that stops a run (ida.hpp, StepHook).
// Checks: the 1D profile is Bagnold's exact u(z) to the solver's own error and its stress is the
// steady momentum balance tau_xz = rho g sin(zeta) (H - z); the quasi-2D u at the faces is the
// cell-centre state's piecewise-linear profile (bed 0, surface u_s, the flux up to the
// trapezoidal rule's exact difference) and the u in the tensor's D_yy = u b'/b; a stop request
// ends a run before its next step (no step is taken after it), in every formulation.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <granvisc/solver1d/layer1d.hpp>
#include <granvisc/solver1d/quasi2d.hpp>
#include <granvisc/solver1d/transient.hpp>

using namespace granvisc;
using namespace granvisc::solver1d;

namespace {

/// max_f |u(z_f) - Bagnold(z_f)| / u_s over the faces of the 1D profile (below the surface face
/// when `below_surface`).
double face_error(const Layer1dResult& r, const LayerParams& prm, bool below_surface = false) {
    const Station& st = r.profile;
    const std::size_t nf = st.u.size();
    const double us = bagnold_velocity(prm, prm.depth, prm.depth);
    double e = 0;
    for (std::size_t f = 0; f + (below_surface ? 1 : 0) < nf; ++f) {
        const double z = prm.depth * static_cast<double>(f) / static_cast<double>(nf - 1);
        e = std::max(e, std::fabs(st.u[f] - bagnold_velocity(prm, prm.depth, z)) / us);
    }
    return e;
}

Layer1dResult run_1d(int nz) {
    Layer1dOptions o;
    o.nz = nz;
    return solve_layer1d(LayerParams{}, o);
}

/// A stop hook that lets `allowed` steps go, then asks to stop; counts how often it was asked.
struct CountingStop {
    long allowed = 0;
    long asked = 0;
    StepHook hook() {
        return [this] { return ++asked > allowed; };
    }
};

}  // namespace

TEST_CASE("profiles: the 1D u at the faces is Bagnold's exact profile to the solver's error, order 3/2", "[solver1d]") {
    const LayerParams prm;
    const Layer1dResult coarse = run_1d(32), fine = run_1d(64);
    const double e32 = face_error(coarse, prm), e64 = face_error(fine, prm);
    INFO("face errors " << e32 << ", " << e64 << "; cell-centre errors " << coarse.error_max << ", " << fine.error_max);
    // below the surface the faces carry the cell centres' error (the piecewise-linear profile
    // through them); the surface face is the solver's u_s = u_N (the stress-free row), whose
    // error (dz/2)^(3/2) is the largest
    CHECK(face_error(fine, prm, true) <= 2.0 * fine.error_max);
    const double us = bagnold_velocity(prm, prm.depth, prm.depth);
    CHECK(e64 == Approx(std::fabs(fine.surface_velocity - us) / us).epsilon(1e-12));
    CHECK(std::log2(e32 / e64) > 1.3);  // the grid's order 3/2 (layer1d.hpp)
    const Station& st = fine.profile;
    REQUIRE(st.u.size() == 65);
    CHECK(std::fabs(st.u.front()) <= 1e-12 * fine.surface_velocity);  // no slip (an algebraic row, to IDA's tolerance)
    CHECK(st.u.back() == fine.surface_velocity);
    CHECK(st.tau_xz.front() == fine.basal_shear_stress);
}

TEST_CASE("profiles: the 1D stress is the steady momentum balance, theta = 0, p lithostatic", "[solver1d]") {
    const LayerParams prm;
    const Layer1dResult r = run_1d(64);
    REQUIRE(r.steady);
    const Station& st = r.profile;
    const double rho = prm.viscosity.rho, g = prm.gravity;
    for (std::size_t f = 0; f + 1 < st.u.size(); ++f) {  // the surface face: tau = 0 by the stress-free row
        const double z = prm.depth * static_cast<double>(f) / 64.0;
        INFO("face " << f);
        // d tau_xz / dz = -rho g sin(zeta) with tau = 0 at z = H
        CHECK(st.tau_xz[f] == Approx(rho * g * std::sin(prm.slope) * (prm.depth - z)).epsilon(1e-5));
        CHECK(st.p[f] == Approx(rho * g * std::cos(prm.slope) * (prm.depth - z)).epsilon(1e-12));
        CHECK(st.theta[f] == 0.0);  // simple shear: plane strain
        CHECK(st.tau_xx[f] == 0.0);
        // simple shear: ||D|| = |du/dz| / 2 and tau_xz = rho nu du/dz, so tau_xz / ||D|| = 2 rho nu > 0
        CHECK(st.norm_d[f] > 0.0);
    }
}

TEST_CASE("profiles: the quasi-2D u at the faces is the cell-centre state's profile and the u of D_yy", "[solver1d]") {
    const LayerParams prm;
    SpreadingParams sp;
    MarchOptions o;
    o.nz = 16;
    o.nx = 6;
    TransientState state;
    const MarchResult r = solve_transient(prm, sp, o, &state);
    REQUIRE(r.steady);
    const int n = state.nz, m = n + 2;
    const double dsigma = 1.0 / n;
    REQUIRE(r.stations.size() == state.h.size());
    for (std::size_t i = 0; i < r.stations.size(); ++i) {
        INFO("station " << i);
        const Station& st = r.stations[i];
        const double* c = state.u.data() + i * m;  // u_b, cells, u_s (scaled by U0)
        REQUIRE(st.u.size() == static_cast<std::size_t>(n + 1));
        CHECK(std::fabs(st.u.front()) <= 1e-12 * st.surface_velocity);  // no slip, to IDA's tolerance
        CHECK(st.u.back() == st.surface_velocity);
        for (int f = 1; f < n; ++f) CHECK(st.u[f] == Approx(state.u_scale * 0.5 * (c[f] + c[f + 1])).epsilon(1e-14));
        // the flux: the trapezoidal rule over the faces differs from the solver's midpoint sum
        // by exactly dsigma (u_1 + u_N - u_b - u_s) / 2
        double trapezoid = 0;
        for (int f = 0; f < n; ++f) trapezoid += 0.5 * (st.u[f] + st.u[f + 1]) * dsigma;
        const double gap = state.u_scale * dsigma * 0.5 * (c[1] + c[n] - c[0] - c[n + 1]);
        CHECK(st.mean_velocity - trapezoid == Approx(gap).epsilon(1e-9).margin(1e-15));
        CHECK(std::fabs(gap) < 0.05 * st.mean_velocity);  // O(dz^2): small already at N_z = 16
        // D_yy = u b'/b on the axis, with the face u: D_ij = tau_ij ||D|| / ||tau|| (nu cancels)
        for (int f = 1; f < n; ++f) {
            const double t2 =
                0.5 * (st.tau_xx[f] * st.tau_xx[f] + st.tau_yy[f] * st.tau_yy[f] + st.tau_zz[f] * st.tau_zz[f]) +
                st.tau_xz[f] * st.tau_xz[f];
            const double dyy = st.tau_yy[f] * st.norm_d[f] / std::sqrt(t2);
            CHECK(dyy == Approx(st.u[f] * state.spread[i]).epsilon(1e-10));
        }
    }
}

TEST_CASE("profiles: a stop request ends a run before its next step, in every formulation", "[solver1d]") {
    const LayerParams prm;
    SECTION("1d") {
        CountingStop stop{25};
        Layer1dOptions o;
        o.nz = 16;
        const Layer1dResult r = solve_layer1d(prm, o, stop.hook());
        CHECK(r.stopped);
        CHECK(stop.asked == stop.allowed + 1);  // not asked again once it said stop
        CHECK(r.stats.steps == stop.allowed);   // no step after the request
        CHECK(r.u.empty());
    }
    for (Formulation form : {Formulation::transient, Formulation::march}) {
        INFO(static_cast<int>(form));
        CountingStop stop{40};
        SpreadingParams sp;
        MarchOptions o;
        o.formulation = form;
        o.nz = 16;
        o.nx = 6;
        const MarchResult r = solve_quasi2d(prm, sp, o, stop.hook());
        CHECK(r.stopped);
        CHECK(stop.asked == stop.allowed + 1);
        CHECK(r.stats.steps == stop.allowed);
        CHECK(r.stations.empty());
        // and without a request the run reaches its end, having asked once per step
        CountingStop never{1L << 40};
        const MarchResult full = solve_quasi2d(prm, sp, o, never.hook());
        CHECK_FALSE(full.stopped);
        CHECK(never.asked == full.stats.steps);
    }
}
