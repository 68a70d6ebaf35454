// granvisc solver1d: the 1D mode (equations and discretisation in layer1d.hpp).
#include "granvisc/solver1d/layer1d.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>

namespace granvisc::solver1d {

void validate(const Layer1dOptions& o) {
    auto bad = [](const std::string& field, double v, const std::string& range) {
        std::ostringstream s;
        s << field << " = " << v << ": expected " << range;
        throw std::invalid_argument(s.str());
    };
    if (!(o.nz >= 4 && o.nz <= 100000)) bad("nz", o.nz, "an integer in [4, 100000]");
    validate(o.ida);
    if (!(o.steady_tol > 0 && std::isfinite(o.steady_tol))) bad("steady_tol", o.steady_tol, "> 0");
    if (!(o.t_max > 0 && std::isfinite(o.t_max))) bad("t_max", o.t_max, "> 0");
}

namespace {

/// The const problem the residual reads (scaled units, see layer1d.hpp).
struct Problem1d {
    const LayerParams* prm = nullptr;
    int n = 0;
    double dz = 0;     ///< cell size [m]
    double u_ref = 0;  ///< sqrt(g H) [m/s]
    double sin_z = 0, g_cos = 0;
};

/// The viscosity and the dimensional gradient at face f (0..n) of the scaled state y.
struct Face {
    double grad = 0;          ///< du/dz [1/s]
    double nu = 0;            ///< [m^2/s]
    double eta_over_rho = 0;  ///< uncapped [m^2/s]
    double theta = 0;
    double p = 0;  ///< lithostatic pressure [Pa]
};

Face face_state(const Problem1d& pb, const double* y, int f, bool full) {
    const int n = pb.n;
    const double spacing = (f == 0 || f == n) ? 0.5 * pb.dz : pb.dz;
    Face out;
    out.grad = pb.u_ref * (y[f + 1] - y[f]) / spacing;
    rheology::Sym3 d;
    d.xz = 0.5 * out.grad;
    const double z = f * pb.dz;
    const double p = std::fmax(pb.prm->viscosity.rho * pb.g_cos * (pb.prm->depth - z), 0.0);
    if (!full) {
        out.nu = rheology::kinematic_viscosity(pb.prm->viscosity, d, p);
        return out;
    }
    out.p = p;
    const auto yv = rheology::yield_viscosity(pb.prm->viscosity, d, p);
    out.eta_over_rho = yv.eta / pb.prm->viscosity.rho;
    out.nu = rheology::capped_kinematic_viscosity(pb.prm->viscosity, yv.eta);
    out.theta = rheology::deviatoric_invariants(d).theta;
    return out;
}

/// F(t, y, y') = 0: rows 0 and n+1 algebraic (boundary conditions), rows 1..n momentum.
int residual(double, N_Vector yy, N_Vector yp, N_Vector rr, void* user) {
    const auto& pb = *static_cast<const Problem1d*>(user);
    const double* y = N_VGetArrayPointer(yy);
    const double* dy = N_VGetArrayPointer(yp);
    double* r = N_VGetArrayPointer(rr);
    const int n = pb.n;
    const double g = pb.prm->gravity;
    r[0] = y[0];                 // no slip
    r[n + 1] = y[n + 1] - y[n];  // stress free
    double flux_below = 0;
    for (int f = 0; f <= n; ++f) {
        const Face fs = face_state(pb, y, f, false);
        const double flux = fs.nu * fs.grad;  // tau / rho [m^2/s^2]
        if (f > 0) {
            // cell f lies between faces f-1 and f; scaled: du^/dt^ = sin + (dtau/dz)/(rho g)
            r[f] = dy[f] - pb.sin_z - (flux - flux_below) / (pb.dz * g);
        }
        flux_below = flux;
    }
    for (int i = 0; i <= n + 1; ++i)
        if (!std::isfinite(r[i])) return 1;  // recoverable: IDA retries with a smaller step
    return 0;
}

}  // namespace

Layer1dResult solve_layer1d(const LayerParams& prm, const Layer1dOptions& opt, const StepHook& stop) {
    validate(prm);
    validate(opt);
    const auto start = std::chrono::steady_clock::now();
    Problem1d pb;
    pb.prm = &prm;
    pb.n = opt.nz;
    pb.dz = prm.depth / opt.nz;
    pb.u_ref = std::sqrt(prm.gravity * prm.depth);
    pb.sin_z = std::sin(prm.slope);
    pb.g_cos = prm.gravity * std::cos(prm.slope);
    const long m = opt.nz + 2;
    const double t_ref = std::sqrt(prm.depth / prm.gravity);

    Context ctx;
    Vector y(ctx, m), yp(ctx, m), id(ctx, m), constraints(ctx, m);
    for (long i = 0; i < m; ++i) {
        id[i] = (i == 0 || i == m - 1) ? 0.0 : 1.0;
        constraints[i] = 1.0;      // u >= 0: the layer flows down the slope
        yp[i] = id[i] * pb.sin_z;  // at rest the viscous term vanishes: du/dt = g sin(zeta)
    }
    Ida ida(ctx, "t [s]");
    void* mem = ida.get();
    ida.check(IDAInit(mem, residual, 0.0, y.get(), yp.get()), "IDAInit", 0.0);
    ida.check(IDASStolerances(mem, opt.ida.rtol, opt.ida.atol), "IDASStolerances", 0.0);
    ida.check(IDASetUserData(mem, &pb), "IDASetUserData", 0.0);
    LinearSystem ls(ctx, y, LinearSystem::Kind::band, 1);
    ida.check(IDASetLinearSolver(mem, ls.solver(), ls.matrix()), "IDASetLinearSolver", 0.0);
    ida.check(IDASetId(mem, id.get()), "IDASetId", 0.0);
    ida.check(IDASetConstraints(mem, constraints.get()), "IDASetConstraints", 0.0);
    ida.check(IDASetMaxNumSteps(mem, opt.ida.max_steps), "IDASetMaxNumSteps", 0.0);
    ida.check(IDASetMaxOrd(mem, opt.ida.max_order), "IDASetMaxOrd", 0.0);
    ida.check(IDACalcIC(mem, IDA_YA_YDP_INIT, 1e-3), "IDACalcIC", 0.0);

    Layer1dResult res;
    double t = 0, tout = 1.0;
    while (true) {
        if (!ida.advance(tout, t, y.get(), yp.get(), stop, t_ref, opt.ida.max_steps)) {
            res.stopped = true;
            break;
        }
        double rate = 0;
        for (long i = 1; i < m - 1; ++i) rate = std::fmax(rate, std::fabs(yp[i]));
        if (rate < opt.steady_tol) {
            res.steady = true;
            break;
        }
        if (tout >= opt.t_max) break;
        tout = std::fmin(2.0 * tout, opt.t_max);
    }
    res.t_steady = t * t_ref;
    res.stats = ida.stats();
    if (res.stopped) return res;

    const double us_exact = bagnold_velocity(prm, prm.depth, prm.depth);
    const double* yv = y.data();
    res.error_max = std::isfinite(us_exact) ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    for (int i = 1; i <= opt.nz; ++i) {
        const double z = (i - 0.5) * pb.dz;
        res.z.push_back(z);
        res.u.push_back(pb.u_ref * yv[i]);
        res.u_exact.push_back(bagnold_velocity(prm, prm.depth, z));
        if (std::isfinite(us_exact))
            res.error_max = std::fmax(res.error_max, std::fabs(res.u.back() - res.u_exact.back()) / us_exact);
    }
    res.surface_velocity = pb.u_ref * yv[opt.nz + 1];
    Station& st = res.profile;
    st.depth = prm.depth;
    st.surface_velocity = res.surface_velocity;
    st.u = face_velocities(yv, opt.nz, pb.u_ref);
    std::vector<FaceSample> faces(opt.nz + 1);
    double sum = 0;
    for (double v : res.u) sum += v;
    st.mean_velocity = sum / opt.nz;
    for (int f = 0; f <= opt.nz; ++f) {
        const Face fs = face_state(pb, yv, f, true);
        faces[f].d.xz = 0.5 * fs.grad;
        faces[f].p = fs.p;
        faces[f].nu = fs.nu;
        if (!(fs.eta_over_rho >= prm.viscosity.nu_min && fs.eta_over_rho <= prm.viscosity.nu_max)) ++res.capped_faces;
        res.nu_max_used = std::fmax(res.nu_max_used, fs.nu);
        res.lode_max = std::fmax(res.lode_max, std::fabs(fs.theta));
        if (f == 0) res.basal_shear_stress = prm.viscosity.rho * fs.nu * fs.grad;
    }
    set_depth_profile(st, faces, prm.viscosity.rho);
    st.basal_shear_stress = res.basal_shear_stress;
    st.lode_max = res.lode_max;
    res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return res;
}

}  // namespace granvisc::solver1d
