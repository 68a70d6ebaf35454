// granvisc solver1d: the quasi-2D downslope march (equations and assumptions in march.hpp).
#include "granvisc/solver1d/march.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "granvisc/solver1d/quasi2d_stats.hpp"

namespace granvisc::solver1d {

const rheology::NameTable<WidthShape>& name_table(WidthShape) {
    static const rheology::NameTable<WidthShape> t{
        "width shape", {{WidthShape::exponential, "exponential"}, {WidthShape::linear, "linear"}}};
    return t;
}

const rheology::NameTable<Formulation>& name_table(Formulation) {
    static const rheology::NameTable<Formulation> t{
        "formulation", {{Formulation::transient, "transient"}, {Formulation::march, "march"}}};
    return t;
}

const rheology::NameTable<TransientSolver>& name_table(TransientSolver) {
    static const rheology::NameTable<TransientSolver> t{
        "linear solver", {{TransientSolver::spgmr, "spgmr"}, {TransientSolver::band, "band"}}};
    return t;
}

namespace {
[[noreturn]] void bad(const std::string& field, double v, const std::string& range) {
    std::ostringstream s;
    s.precision(12);
    s << field << " = " << v << ": expected " << range;
    throw std::invalid_argument(s.str());
}
}  // namespace

void validate(const SpreadingParams& s) {
    if (!(s.eps >= 1e-6 && s.eps <= 10)) bad("eps", s.eps, "a shallowness H/L in [1e-6, 10]");
    if (!(s.width_ratio >= 0.2 && s.width_ratio <= 50)) bad("width_ratio", s.width_ratio, "b(x_end)/b(0) in [0.2, 50]");
    if (!(s.length_factor > 0 && s.length_factor <= 100)) bad("length_factor", s.length_factor, "x_end/L in (0, 100]");
    if (!(s.shallow_eps_max > 0 && std::isfinite(s.shallow_eps_max))) bad("shallow_eps_max", s.shallow_eps_max, "> 0");
}

void width_profile(const SpreadingParams& s, double xs, double& w, double& beta) {
    const double r = s.width_ratio, lf = s.length_factor;
    if (s.width_shape == WidthShape::exponential) {
        const double a = std::log(r) / lf;
        w = std::exp(a * xs);
        beta = a;
    } else {
        w = 1.0 + (r - 1.0) * xs / lf;
        beta = (r - 1.0) / lf / w;
    }
}

void validate(const MarchOptions& o) {
    if (!(o.nz >= 4 && o.nz <= 4096)) bad("nz", o.nz, "an integer in [4, 4096]");
    if (!(o.stations >= 2 && o.stations <= 100000)) bad("stations", o.stations, "an integer in [2, 100000]");
    if (!(o.nx >= 2 && o.nx <= 4096)) bad("nx", o.nx, "an integer in [2, 4096]");
    if (!(o.x_stretch >= 1 && o.x_stretch <= 1000))
        bad("x_stretch", o.x_stretch, "a spacing ratio dx_last/dx_first in [1, 1000]");
    if (!(o.steady_tol > 0 && o.steady_tol < 1)) bad("steady_tol", o.steady_tol, "a scaled rate in (0, 1)");
    if (!(o.t_max > 0 && std::isfinite(o.t_max))) bad("t_max", o.t_max, "> 0 (units of L/U0)");
    validate(o.ida);
    if (!(o.flow_floor >= 0 && o.flow_floor < 1)) bad("flow_floor", o.flow_floor, "a fraction of max ||D|| in [0, 1)");
    if (!(o.lode_bin_deg > 0 && o.lode_bin_deg <= 30))
        bad("lode_bin_deg", o.lode_bin_deg, "a bin width in (0, 30] deg");
}

namespace {

/// The const problem: scales, geometry and material (scaled unknowns, see march.hpp).
struct Problem : Quasi2dScales {  // H, L, U0, sin(zeta), g cos(zeta), forcing
    const LayerParams* prm = nullptr;
    const SpreadingParams* spread = nullptr;
    int n = 0;
    double dsigma = 0;  ///< 1 / N_z
    double q = 0;       ///< scaled flux, w(0) h^(0) dsigma sum u^_k(0)
    double x_end = 0;   ///< x_end / L

    /// b(x)/b(0) and beta^ = L b'/b at scaled station xs = x / L.
    void width(double xs, double& w, double& beta) const { width_profile(*spread, xs, w, beta); }
};

/// Per-face state computed from (y, y') at a station.
struct FaceState {
    rheology::Sym3 d;  ///< strain rate [1/s]
    double p = 0;      ///< [Pa]
    double dudz = 0;   ///< [1/s]
    double nu = 0;     ///< capped kinematic viscosity [m^2/s]
};

/// Scratch space reused across residual calls (never shared between threads).
struct Workspace {
    std::vector<double> grad, xcell, wface;
    std::vector<FaceState> face;
};

struct UserData {
    const Problem* pb;
    Workspace* ws;
};

/// Fills ws with the face states and the cell du/dx, w for the scaled state (y, yp) at xs.
/// for_viscosity: the tensor the residual's viscosity sees (D_xx left out, see march.hpp);
/// otherwise the full tensor of the solution (diagnostics).
void evaluate(const Problem& pb, double xs, const double* y, const double* yp, Workspace& ws, bool for_viscosity) {
    const int n = pb.n;
    double w = 1, beta = 0;
    pb.width(xs, w, beta);
    // dh/dx from the differentiated flux row, d/dx [b h sum u] = 0 (index reduction): h' is a
    // function of u', so h stays a purely algebraic unknown (implicit h' makes the march unstable)
    const double h = y[n + 2];
    double su = 0, sdu = 0;
    for (int k = 1; k <= n; ++k) {
        su += y[k];
        sdu += yp[k];
    }
    const double dh = -h * (beta + sdu / su);
    for (int f = 0; f <= n; ++f) {
        const double s = (f == 0 || f == n) ? 0.5 * pb.dsigma : pb.dsigma;
        ws.grad[f] = (y[f + 1] - y[f]) / s;  // du^/dsigma at face f
    }
    ws.wface[0] = 0.0;
    for (int k = 1; k <= n; ++k) {
        const double sigma = (k - 0.5) * pb.dsigma;
        const double gc = 0.5 * (ws.grad[k - 1] + ws.grad[k]);
        ws.xcell[k] = yp[k] - sigma * (dh / h) * gc;  // du^/dx^ at fixed z
        ws.wface[k] = ws.wface[k - 1] - h * pb.dsigma * (ws.xcell[k] + y[k] * beta);
    }
    const auto& prm = *pb.prm;
    const rheology::ViscosityModel model(prm.viscosity);  // constants once per residual, not per face
    for (int f = 0; f <= n; ++f) {
        FaceState& fs = ws.face[f];
        const double sigma = f * pb.dsigma;
        const double uf = (f == 0) ? y[0] : (f == n ? y[n + 1] : 0.5 * (y[f] + y[f + 1]));
        const double xf = (f == 0) ? 0.0 : (f == n ? ws.xcell[n] : 0.5 * (ws.xcell[f] + ws.xcell[f + 1]));
        fs.dudz = pb.U0 * ws.grad[f] / (pb.H * h);
        fs.d = rheology::Sym3{};
        fs.d.xz = 0.5 * fs.dudz;
        fs.d.xx = for_viscosity ? 0.0 : pb.U0 * xf / pb.L;  // see march.hpp: D_xx and the viscosity
        fs.d.yy = pb.U0 * uf * beta / pb.L;
        fs.d.zz = -(fs.d.xx + fs.d.yy);
        fs.p = std::fmax(prm.viscosity.rho * pb.g_cos * pb.H * h * (1.0 - sigma), 0.0);
        fs.nu = model.kinematic_viscosity(fs.d, fs.p);
    }
}

int residual(double xs, N_Vector yy, N_Vector yp, N_Vector rr, void* user) {
    const auto& ud = *static_cast<const UserData*>(user);
    const Problem& pb = *ud.pb;
    Workspace& ws = *ud.ws;
    const double* y = N_VGetArrayPointer(yy);
    const double* dy = N_VGetArrayPointer(yp);
    double* r = N_VGetArrayPointer(rr);
    const int n = pb.n;
    const double h = y[n + 2];
    if (!(h > 0.0) || !std::isfinite(h)) return 1;  // recoverable: IDA retries a smaller step
    evaluate(pb, xs, y, dy, ws, true);
    double w = 1, beta = 0;
    pb.width(xs, w, beta);
    const double g = pb.prm->gravity;
    double sum = 0;
    for (int k = 1; k <= n; ++k) {
        const double gc = 0.5 * (ws.grad[k - 1] + ws.grad[k]);
        const double wc = 0.5 * (ws.wface[k - 1] + ws.wface[k]);
        const double inertia = y[k] * ws.xcell[k] + wc * gc / h;
        const double flux_up = ws.face[k].nu * ws.face[k].dudz;
        const double flux_dn = ws.face[k - 1].nu * ws.face[k - 1].dudz;
        // no hydrostatic pressure gradient -g cos(zeta) dh/dx: see march.hpp (it makes the march
        // ill-posed); the driving force is gravity along the bed
        const double accel = g * pb.sin_z + (flux_up - flux_dn) / (pb.H * h * pb.dsigma);
        r[k] = inertia - pb.forcing * accel;
        sum += y[k];
    }
    r[0] = y[0];                                // no slip at the bed
    r[n + 1] = y[n + 1] - y[n];                 // stress-free surface
    r[n + 2] = w * h * pb.dsigma * sum - pb.q;  // flux constraint
    for (int i = 0; i < n + 3; ++i)
        if (!std::isfinite(r[i])) return 1;  // recoverable: IDA retries a smaller step
    return 0;
}

}  // namespace

void validate_quasi2d(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt) {
    validate(prm);
    validate(spread);
    validate(opt);
    if (!std::isfinite(bagnold_inertial_number(prm)))
        throw std::invalid_argument(
            "slope: the quasi-2D inlet is the Bagnold profile, which needs the mu_i friction law "
            "and mu_s < tan(slope) < mu_2");
}

Quasi2dScales quasi2d_scales(const LayerParams& prm, const SpreadingParams& spread) {
    Quasi2dScales s;
    s.H = prm.depth;
    s.L = prm.depth / spread.eps;
    s.U0 = 0.6 * bagnold_velocity(prm, prm.depth, prm.depth);
    s.sin_z = std::sin(prm.slope);
    s.g_cos = prm.gravity * std::cos(prm.slope);
    s.forcing = s.L / (s.U0 * s.U0);
    return s;
}

double Quasi2dScales::froude_inlet() const { return U0 / std::sqrt(g_cos * H); }

void add_shallowness_warning(const SpreadingParams& spread, std::vector<std::string>& warnings) {
    if (!(spread.eps > spread.shallow_eps_max)) return;
    std::ostringstream s;
    s << "eps = " << spread.eps << " > " << spread.shallow_eps_max
      << ": the shallowness assumption (lithostatic pressure, neglected d tau_xx/dx and dw/dx) "
         "is violated; the quasi-2D result is indicative only";
    warnings.push_back(s.str());
}

MarchResult solve_march(const LayerParams& prm, const SpreadingParams& spread, const MarchOptions& opt,
                        const StepHook& stop) {
    validate_quasi2d(prm, spread, opt);
    const auto start = std::chrono::steady_clock::now();
    const int n = opt.nz;
    Problem pb;
    pb.prm = &prm;
    pb.spread = &spread;
    pb.n = n;
    pb.dsigma = 1.0 / n;
    static_cast<Quasi2dScales&>(pb) = quasi2d_scales(prm, spread);
    pb.x_end = spread.length_factor;
    Workspace ws;
    ws.grad.assign(n + 1, 0.0);
    ws.xcell.assign(n + 1, 0.0);
    ws.wface.assign(n + 1, 0.0);
    ws.face.assign(n + 1, FaceState{});
    UserData ud{&pb, &ws};

    const long m = n + 3;
    Context ctx;
    Vector y(ctx, m), yp(ctx, m), id(ctx, m), constraints(ctx, m);
    // The inlet: the discrete equilibrium of the plane layer. At steady state the face fluxes
    // are exact, so the face gradients are the exact Bagnold du/dz(z_f) (theta = 0 there for
    // every surface) and the cell values their sums; starting from it avoids an initial layer
    // in x (which the exact u(z_k) would cause, the two differing by O(dz^(3/2))).
    double sum = 0;
    auto bagnold_gradient = [&](double z) {
        const double dz = 1e-7 * prm.depth;  // not used for the value: closed form below
        (void)dz;
        const double i = bagnold_inertial_number(prm);
        const double phi_s = prm.viscosity.rho / prm.viscosity.friction.rho_s;
        return (i / prm.viscosity.friction.grain_diameter) *
               std::sqrt(phi_s * prm.gravity * std::cos(prm.slope) * std::fmax(prm.depth - z, 0.0));
    };
    for (int k = 1; k <= n; ++k) {
        const double zf = (k - 1) * pb.dsigma * prm.depth;  // the face below cell k
        const double spacing = (k == 1 ? 0.5 : 1.0) * pb.dsigma * prm.depth;
        y[k] = y[k - 1] + bagnold_gradient(zf) * spacing / pb.U0;
        sum += y[k];
        id[k] = 1.0;
        constraints[k] = 1.0;  // u >= 0
    }
    y[0] = 0.0;
    y[n + 1] = y[n];
    y[n + 2] = 1.0;  // h is algebraic (id 0): fixed by the flux row
    constraints[0] = 0.0;
    constraints[n + 1] = 1.0;
    constraints[n + 2] = 2.0;  // h > 0
    pb.q = pb.dsigma * sum;

    Ida ida(ctx, "x [m]");
    void* mem = ida.get();
    ida.check(IDAInit(mem, residual, 0.0, y.get(), yp.get()), "IDAInit", 0.0);
    ida.check(IDASStolerances(mem, opt.ida.rtol, opt.ida.atol), "IDASStolerances", 0.0);
    ida.check(IDASetUserData(mem, &ud), "IDASetUserData", 0.0);
    LinearSystem ls(ctx, y, LinearSystem::Kind::dense);
    ida.check(IDASetLinearSolver(mem, ls.solver(), ls.matrix()), "IDASetLinearSolver", 0.0);
    ida.check(IDASetId(mem, id.get()), "IDASetId", 0.0);
    ida.check(IDASetConstraints(mem, constraints.get()), "IDASetConstraints", 0.0);
    ida.check(IDASetMaxNumSteps(mem, opt.ida.max_steps), "IDASetMaxNumSteps", 0.0);
    ida.check(IDASetMaxOrd(mem, opt.ida.max_order), "IDASetMaxOrd", 0.0);
    ida.check(IDASetStopTime(mem, pb.x_end), "IDASetStopTime", 0.0);
    // Consistent inlet: u_b, u_s, h (algebraic) and du/dx (from the momentum rows).
    ida.check(IDASetMaxNumItersIC(mem, 50), "IDASetMaxNumItersIC", 0.0);
    ida.check(IDASetMaxNumJacsIC(mem, 20), "IDASetMaxNumJacsIC", 0.0);
    // tout1 only sets the Newton iteration's step scale: a stiffer (smaller) one is tried when
    // the first fails (fine grids at small eps, where du/dx at the inlet is large for MC, MN)
    {
        const std::vector<double> y0 = y.copy(), yp0 = yp.copy();
        int flag = 0;
        for (double scale : {1e-3, 1e-5, 1e-7}) {
            std::copy(y0.begin(), y0.end(), y.data());
            std::copy(yp0.begin(), yp0.end(), yp.data());
            ida.check(IDAReInit(mem, 0.0, y.get(), yp.get()), "IDAReInit", 0.0);
            flag = IDACalcIC(mem, IDA_YA_YDP_INIT, scale * pb.x_end);
            if (flag >= 0) break;
        }
        ida.check(flag, "IDACalcIC", 0.0);
    }
    ida.check(IDAGetConsistentIC(mem, y.get(), yp.get()), "IDAGetConsistentIC", 0.0);

    MarchResult res;
    res.froude_inlet = pb.froude_inlet();
    res.formulation = Formulation::march;
    add_shallowness_warning(spread, res.warnings);
    Quasi2dStatistics statistics(prm, spread, opt, pb.L, res);
    const double dx = pb.x_end / opt.stations * pb.L;  // station spacing [m]
    std::vector<FaceSample> faces(n + 1);
    auto sample = [&](double xs, int index) {
        evaluate(pb, xs, y.data(), yp.data(), ws, false);
        double w = 1, beta = 0;
        pb.width(xs, w, beta);
        Station st;
        st.x = xs * pb.L;
        st.depth = y[n + 2] * pb.H;
        st.width_ratio = w;
        st.mean_velocity = pb.q * pb.U0 / (w * y[n + 2]);
        st.surface_velocity = y[n + 1] * pb.U0;
        st.u = face_velocities(y.data(), n, pb.U0);
        st.basal_shear_stress = prm.viscosity.rho * ws.face[0].nu * ws.face[0].dudz;
        for (int f = 0; f <= n; ++f) faces[f] = FaceSample{ws.face[f].d, ws.face[f].p, ws.face[f].nu};
        // the inlet's du/dx is IDACalcIC's response to the imposed profile, not the march's:
        // it is left out of the statistics; stations 1..N carry dx each (right-endpoint rule)
        statistics.add(st, faces, index == 0 ? 0.0 : dx);
    };

    sample(0.0, 0);
    double xs = 0;
    for (int s = 1; s <= opt.stations; ++s) {
        const double xout = pb.x_end * s / opt.stations;
        if (!ida.advance(xout, xs, y.get(), yp.get(), stop, pb.L, opt.ida.max_steps)) {  // asked to stop: no stations
            MarchResult stopped;
            stopped.formulation = Formulation::march;
            stopped.stopped = true;
            stopped.stats = ida.stats();
            stopped.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            return stopped;
        }
        sample(xs, s);
    }
    statistics.finish();
    {
        const Station& last = res.stations.back();
        res.froude_outlet = last.mean_velocity / std::sqrt(prm.gravity * std::cos(prm.slope) * last.depth);
    }
    res.stats = ida.stats();
    res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return res;
}

}  // namespace granvisc::solver1d
