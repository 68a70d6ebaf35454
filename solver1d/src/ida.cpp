// granvisc solver1d: the SUNDIALS RAII wrappers and the single flag check (see ida.hpp).
#include "granvisc/solver1d/ida.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace granvisc::solver1d {

std::string ida_flag_name(int flag) {
    char* name = IDAGetReturnFlagName(flag);
    std::string out = name ? name : "unknown";
    std::free(name);
    return out;
}

void validate(const IdaOptions& o) {
    auto bad = [](const std::string& field, double v, const std::string& range) {
        std::ostringstream s;
        s << field << " = " << v << ": expected " << range;
        throw std::invalid_argument(s.str());
    };
    if (!(o.rtol > 0 && o.rtol < 0.1)) bad("rtol", o.rtol, "a relative tolerance in (0, 0.1)");
    if (!(o.atol > 0 && std::isfinite(o.atol))) bad("atol", o.atol, "> 0");
    if (!(o.max_steps >= 1)) bad("max_steps", static_cast<double>(o.max_steps), ">= 1");
    if (!(o.max_order >= 1 && o.max_order <= 5)) bad("max_order", o.max_order, "an integer in [1, 5]");
}

Context::Context() {
    if (SUNContext_Create(nullptr, &ctx_) != 0 || !ctx_) throw std::runtime_error("SUNContext_Create failed");
}
Context::~Context() { SUNContext_Free(&ctx_); }

Vector::Vector(const Context& ctx, long n) : n_(n) {
    v_ = N_VNew_Serial(static_cast<sunindextype>(n), ctx.get());
    if (!v_) throw std::runtime_error("N_VNew_Serial(" + std::to_string(n) + ") failed");
    N_VConst(0.0, v_);
}
Vector::~Vector() {
    if (v_) N_VDestroy(v_);
}

LinearSystem::LinearSystem(const Context& ctx, const Vector& y, Kind kind, long half_bandwidth, long lower_bandwidth) {
    const auto n = static_cast<sunindextype>(y.size());
    if (kind == Kind::band) {
        const auto b = static_cast<sunindextype>(half_bandwidth);
        const auto l = static_cast<sunindextype>(lower_bandwidth < 0 ? half_bandwidth : lower_bandwidth);
        a_ = SUNBandMatrix(n, b, l, ctx.get());
        if (a_) ls_ = SUNLinSol_Band(y.get(), a_, ctx.get());
    } else if (kind == Kind::dense) {
        a_ = SUNDenseMatrix(n, n, ctx.get());
        if (a_) ls_ = SUNLinSol_Dense(y.get(), a_, ctx.get());
    } else {
        ls_ = SUNLinSol_SPGMR(y.get(), SUN_PREC_LEFT, static_cast<int>(half_bandwidth), ctx.get());
        if (!ls_) throw std::runtime_error("creating the SUNDIALS SPGMR linear solver failed");
        return;
    }
    if (!a_ || !ls_) {
        if (a_) SUNMatDestroy(a_);
        throw std::runtime_error("creating the SUNDIALS matrix/linear solver failed");
    }
}
LinearSystem::~LinearSystem() {
    if (ls_) SUNLinSolFree(ls_);
    if (a_) SUNMatDestroy(a_);
}

namespace {
void capture_error(int, const char* module, const char* function, char* msg, void* user) {
    auto* s = static_cast<std::string*>(user);
    *s = std::string(module ? module : "") + "/" + (function ? function : "") + ": " + (msg ? msg : "");
}
}  // namespace

Ida::Ida(const Context& ctx, std::string independent)
    : message_(std::make_unique<std::string>()), independent_(std::move(independent)) {
    mem_ = IDACreate(ctx.get());
    if (!mem_) throw std::runtime_error("IDACreate failed");
    check(IDASetErrHandlerFn(mem_, capture_error, message_.get()), "IDASetErrHandlerFn", 0.0);
}
Ida::~Ida() {
    if (mem_) IDAFree(&mem_);
}

void Ida::check(int flag, const char* function, double reached) const {
    if (flag >= 0) return;
    const std::string name = ida_flag_name(flag);
    std::ostringstream s;
    s.precision(6);
    s << function << " failed with " << name << " (flag " << flag << ") at " << independent_ << " = " << reached;
    if (!message_->empty()) s << " [" << *message_ << "]";
    throw IdaError(s.str(), function, name, reached);
}

bool Ida::advance(double tout, double& t, N_Vector y, N_Vector yp, const StepHook& stop, double scale,
                  long max_steps) const {
    double tn = 0;
    check(IDAGetCurrentTime(mem_, &tn), "IDAGetCurrentTime", t * scale);
    for (long steps = 0; tn < tout; ++steps) {
        if (steps >= max_steps) {
            std::ostringstream s;
            s.precision(6);
            s << "IDA/IDASolve: at " << independent_ << " = " << tn * scale << ", mxstep = " << max_steps
              << " steps taken before reaching tout = " << tout * scale;
            *message_ = s.str();
            check(IDA_TOO_MUCH_WORK, "IDASolve", tn * scale);
        }
        if (stop && stop()) return false;
        check(IDASolve(mem_, tout, &t, y, yp, IDA_ONE_STEP), "IDASolve", t * scale);  // t: where IDA stopped
        tn = t;
    }
    check(IDAGetDky(mem_, tout, 0, y), "IDAGetDky", tn * scale);
    check(IDAGetDky(mem_, tout, 1, yp), "IDAGetDky", tn * scale);
    t = tout;
    return true;
}

IdaStats Ida::stats() const {
    IdaStats st;
    long nre_ls = 0;
    IDAGetNumSteps(mem_, &st.steps);
    IDAGetNumResEvals(mem_, &st.residual_evals);
    IDAGetNumLinResEvals(mem_, &nre_ls);
    st.residual_evals += nre_ls;
    IDAGetNumJacEvals(mem_, &st.jacobian_evals);
    long npe = 0;
    if (IDAGetNumPrecEvals(mem_, &npe) == IDA_SUCCESS) st.jacobian_evals += npe;
    IDAGetNumLinIters(mem_, &st.linear_iters);
    IDAGetNumNonlinSolvIters(mem_, &st.nonlinear_iters);
    IDAGetNumNonlinSolvConvFails(mem_, &st.nonlinear_conv_fails);
    IDAGetNumErrTestFails(mem_, &st.error_test_fails);
    IDAGetLastOrder(mem_, &st.last_order);
    IDAGetLastStep(mem_, &st.last_step);
    return st;
}

}  // namespace granvisc::solver1d
