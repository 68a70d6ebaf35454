// granvisc solver1d: the transient quasi-2D formulation's driver - the scaled problem, the
// initial state, IDA to the steady state and the final statistics (equations, discretisation
// and limits in transient.hpp; the residual and the preconditioner in their own files).
#include "granvisc/solver1d/transient.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "granvisc/solver1d/quasi2d_stats.hpp"
#include "transient_problem.hpp"

namespace granvisc::solver1d {

namespace {

using namespace transient_detail;

/// The scaled problem: the stations, their upwind weights and widths, and the inlet station.
Problem make_problem(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt) {
    const int n = opt.nz;
    Problem pb;
    pb.prm = &prm;
    pb.n = n;
    pb.nx = opt.nx;
    pb.m = n + 3;
    pb.dsigma = 1.0 / n;
    static_cast<Quasi2dScales&>(pb) = quasi2d_scales(prm, spread);
    pb.xs = station_positions(spread.length_factor, opt.nx, opt.x_stretch);
    pb.c.assign(opt.nx + 1, {0.0, 0.0, 0.0});
    for (int i = 1; i <= opt.nx; ++i)
        pb.c[i] = upwind_weights(pb.xs[i], pb.xs[i - 1], i >= 2 ? pb.xs[i - 2] : 0.0, i >= 2);
    pb.w.resize(opt.nx + 1);
    pb.beta.resize(opt.nx + 1);
    for (int i = 0; i <= opt.nx; ++i) width_profile(spread, pb.xs[i], pb.w[i], pb.beta[i]);
    // The inlet: the plane layer's discrete equilibrium (face gradients = the exact Bagnold
    // du/dz, as in march.cpp), scaled by U0 and H.
    pb.inlet.assign(pb.m, 0.0);
    const double i_num = bagnold_inertial_number(prm);
    const double phi_s = prm.viscosity.rho / prm.viscosity.friction.rho_s;
    for (int k = 1; k <= n; ++k) {
        const double zf = (k - 1) * pb.dsigma * prm.depth;
        const double spacing = (k == 1 ? 0.5 : 1.0) * pb.dsigma * prm.depth;
        const double dudz = (i_num / prm.viscosity.friction.grain_diameter) *
                            std::sqrt(phi_s * pb.g_cos * std::fmax(prm.depth - zf, 0.0));
        pb.inlet[k] = pb.inlet[k - 1] + dudz * spacing / pb.U0;
    }
    pb.inlet[n + 1] = pb.inlet[n];
    pb.inlet[n + 2] = 1.0;
    return pb;
}

/// The initial state (the local plane equilibrium carrying the inlet's flux, transient.hpp),
/// which unknowns are differential (id) and their sign constraints (u >= 0, h > 0).
void initial_state(const Problem& pb, double* y, double* id, double* constraints) {
    const int n = pb.n;
    for (int i = 1; i <= pb.nx; ++i) {
        const double hi = std::pow(1.0 / pb.w[i], 0.4);
        const double su = std::pow(hi, 1.5);
        double* s = y + (i - 1) * pb.m;
        double* is = id + (i - 1) * pb.m;
        double* cs = constraints + (i - 1) * pb.m;
        for (int k = 0; k <= n + 1; ++k) {
            s[k] = pb.inlet[k] * su;
            is[k] = (k == 0 || k == n + 1) ? 0.0 : 1.0;
            cs[k] = k == 0 ? 0.0 : 1.0;  // u >= 0
        }
        s[n + 2] = hi;
        is[n + 2] = 1.0;
        cs[n + 2] = 2.0;  // h > 0
    }
}

/// Integrates with output times doubling from 1/4 L/U0 until the largest |y'| of the
/// differential unknowns falls below opt.steady_tol, or t_max, or `stop` asks (before a step).
/// Sets steady, steady_rate, t_steady (the time reached) and stopped.
void integrate_to_steady(Ida& ida, const Problem& pb, const MarchOptions& opt, Vector& y, Vector& yp, const Vector& id,
                         const StepHook& stop, MarchResult& res) {
    const double t_ref = pb.L / pb.U0;  // [s] per unit of scaled time
    const long size = static_cast<long>(pb.nx) * pb.m;
    double t = 0, tout = 0.25;
    while (true) {
        if (!ida.advance(tout, t, y.get(), yp.get(), stop, t_ref, opt.ida.max_steps)) {
            res.stopped = true;
            break;
        }
        double rate = 0;
        for (long j = 0; j < size; ++j)
            if (id[j] > 0) rate = std::fmax(rate, std::fabs(yp[j]));
        res.steady_rate = rate;
        if (rate < opt.steady_tol) {
            res.steady = true;
            break;
        }
        if (tout >= opt.t_max) {
            res.steady = false;
            break;
        }
        tout = std::fmin(2.0 * tout, opt.t_max);
    }
    res.t_steady = t * t_ref;
}

/// The stations and statistics of the final state, with the very tensors the residual hands
/// to the kernel; the outlet Froude number.
void final_statistics(const Problem& pb, const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt,
                      const double* y, Workspace& ws, MarchResult& res) {
    const int n = pb.n;
    Quasi2dStatistics statistics(prm, spread, opt, pb.L, res);
    const rheology::ViscosityModel model(prm.viscosity);
    std::vector<FaceSample> faces(n + 1);
    for (int i = 0; i <= opt.nx; ++i) {
        const double* yi = pb.station(y, i);
        if (i == 0) {  // the inlet: uniform upstream, D_xx = 0
            StationKinematics kin;
            kin.nz = n;
            kin.weight[0] = 1.0;  // u[0] == u[1]: D_xx = 0 whatever the weights
            kin.weight[1] = -1.0;
            kin.spread = pb.beta[0] / pb.L;
            kin.u[0] = kin.u[1] = yi;
            kin.h[0] = kin.h[1] = yi[n + 2];
            kin.u_scale = pb.U0;
            kin.h_scale = pb.H;
            face_strain_rates(kin, ws.d.data());
        } else {
            station_faces(pb, y, i, ws);
        }
        const double h = yi[n + 2];
        double su = 0;
        for (int k = 1; k <= n; ++k) su += yi[k];
        Station st;
        st.x = pb.xs[i] * pb.L;
        st.depth = h * pb.H;
        st.width_ratio = pb.w[i];
        st.mean_velocity = pb.U0 * su * pb.dsigma;
        st.surface_velocity = pb.U0 * yi[n + 1];
        st.u = face_velocities(yi, n, pb.U0);
        for (int f = 0; f <= n; ++f) {
            const double p = std::fmax(prm.viscosity.rho * pb.g_cos * pb.H * h * (1.0 - f * pb.dsigma), 0.0);
            faces[f] = FaceSample{ws.d[f], p, model.kinematic_viscosity(ws.d[f], p)};
        }
        st.basal_shear_stress = prm.viscosity.rho * faces[0].nu * 2.0 * faces[0].d.xz;
        statistics.add(st, faces, i == 0 ? 0.0 : (pb.xs[i] - pb.xs[i - 1]) * pb.L);
    }
    statistics.finish();
    const Station& last = res.stations.back();
    res.froude_outlet = last.mean_velocity / std::sqrt(pb.g_cos * last.depth);
}

/// The final fields in SI units (stations, u per station, depths, b'/b), for the caller.
void export_state(const Problem& pb, const double* y, TransientState& state) {
    state.nz = pb.n;
    state.x.clear();
    for (double x : pb.xs) state.x.push_back(x * pb.L);
    state.u_scale = pb.U0;
    state.u.clear();
    state.h.clear();
    state.spread.clear();
    for (int i = 0; i <= pb.nx; ++i) {
        const double* yi = pb.station(y, i);
        state.u.insert(state.u.end(), yi, yi + pb.n + 2);
        state.h.push_back(yi[pb.n + 2] * pb.H);
        state.spread.push_back(pb.beta[i] / pb.L);
    }
}

}  // namespace

double inlet_froude(const LayerParams& prm) {
    return quasi2d_scales(prm, SpreadingParams{}).froude_inlet();  // independent of eps and the width
}

void require_supercritical_inlet(const LayerParams& prm) {
    const double fr = inlet_froude(prm);
    if (fr > 1.0) return;
    std::ostringstream s;
    s.precision(3);
    s << "slope = " << prm.slope * 180.0 / rheology::pi << " deg: the inlet Froude number is " << fr
      << ", expected > 1 (a supercritical inlet) for the transient quasi-2D formulation, whose "
         "upwind outflow cannot take an upstream-running wave; use a steeper slope, or "
         "--formulation march (no hydrostatic gradient)";
    throw std::invalid_argument(s.str());
}

MarchResult solve_transient(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt,
                            const StepHook& stop) {
    return solve_transient(prm, spread, opt, nullptr, stop);
}

MarchResult solve_transient(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt,
                            TransientState* state, const StepHook& stop) {
    validate_quasi2d(prm, spread, opt);
    require_supercritical_inlet(prm);
    const auto start = std::chrono::steady_clock::now();
    const Problem pb = make_problem(prm, spread, opt);
    const int n = pb.n;
    Workspace ws;
    ws.d.assign(n + 1, rheology::Sym3{});
    ws.flux.assign(n + 1, 0.0);
    ws.grad.assign(n + 1, 0.0);
    ws.g.assign(n + 1, 0.0);
    ws.omega.assign(n + 1, 0.0);
    UserData ud{&pb, &ws};

    const long size = static_cast<long>(opt.nx) * pb.m;
    Context ctx;
    Vector y(ctx, size), yp(ctx, size), id(ctx, size), constraints(ctx, size), r0(ctx, size);
    initial_state(pb, y.data(), id.data(), constraints.data());
    // y' from the residual at y' = 0 (it is linear in y' with unit coefficients), then IDACalcIC
    if (residual(0.0, y.get(), yp.get(), r0.get(), &ud) != 0)
        throw std::runtime_error("transient quasi-2D: the initial state gives a non-finite residual");
    for (long j = 0; j < size; ++j) yp[j] = id[j] > 0 ? -r0[j] : 0.0;

    // IDA with the banded direct solver or SPGMR with the block preconditioner
    Ida ida(ctx, "t [s]");
    void* mem = ida.get();
    ida.check(IDAInit(mem, residual, 0.0, y.get(), yp.get()), "IDAInit", 0.0);
    ida.check(IDASStolerances(mem, opt.ida.rtol, opt.ida.atol), "IDASStolerances", 0.0);
    ida.check(IDASetUserData(mem, &ud), "IDASetUserData", 0.0);
    const bool krylov = opt.linear_solver == TransientSolver::spgmr;
    LinearSystem ls = krylov ? LinearSystem(ctx, y, LinearSystem::Kind::spgmr, 5)
                             : LinearSystem(ctx, y, LinearSystem::Kind::band, pb.m - 1, 3 * pb.m - 1);
    BlockPreconditioner pre(krylov ? opt.nx : 0, pb.m);
    pre.id = id.data();
    ud.pre = &pre;
    ida.check(IDASetLinearSolver(mem, ls.solver(), ls.matrix()), "IDASetLinearSolver", 0.0);
    if (krylov) ida.check(IDASetPreconditioner(mem, precond_setup, precond_solve), "IDASetPreconditioner", 0.0);
    ida.check(IDASetId(mem, id.get()), "IDASetId", 0.0);
    ida.check(IDASetConstraints(mem, constraints.get()), "IDASetConstraints", 0.0);
    ida.check(IDASetMaxNumSteps(mem, opt.ida.max_steps), "IDASetMaxNumSteps", 0.0);
    ida.check(IDASetMaxOrd(mem, opt.ida.max_order), "IDASetMaxOrd", 0.0);
    ida.check(IDACalcIC(mem, IDA_YA_YDP_INIT, 1e-3), "IDACalcIC", 0.0);
    ida.check(IDAGetConsistentIC(mem, y.get(), yp.get()), "IDAGetConsistentIC", 0.0);

    MarchResult res;
    res.formulation = Formulation::transient;
    integrate_to_steady(ida, pb, opt, y, yp, id, stop, res);
    res.froude_inlet = pb.froude_inlet();
    if (res.stopped) {  // asked to stop: no statistics of a state on its way
        res.stats = ida.stats();
        res.stats.residual_evals += pre.residual_evals;
        res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return res;
    }
    add_shallowness_warning(spread, res.warnings);
    if (!res.steady) {
        std::ostringstream s;
        s << "no steady state within t_max = " << opt.t_max << " L/U0 at eps = " << spread.eps << " (rate "
          << res.steady_rate << " > steady_tol " << opt.steady_tol << "): the statistics are those of the last state";
        res.warnings.push_back(s.str());
    }

    final_statistics(pb, prm, spread, opt, y.data(), ws, res);
    if (!(res.froude_outlet > 1.0)) {
        std::ostringstream s;
        s << "the flow turned subcritical downstream at eps = " << spread.eps << " (outlet Froude number "
          << res.froude_outlet
          << " <= 1): the upwind outflow is no valid outlet condition, the steady state is not valid";
        res.warnings.push_back(s.str());
    }
    if (state) export_state(pb, y.data(), *state);
    res.stats = ida.stats();
    res.stats.residual_evals += pre.residual_evals;
    res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return res;
}

}  // namespace granvisc::solver1d
